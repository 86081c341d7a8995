// poly, cubic, quartic and quadric are one kind, dumped as poly with
// POV-Ray's coefficient order; quadric's A..J land on order 2's terms
// x^2, xy, xz, x, y^2, yz, y, z^2, z, 1.  POV-Ray 3.7 renders these
// (tests/cli/pov_poly.sh).
quadric { <1, 2, 3>, <4, 5, 6>, <7, 8, 9>, 10 }
poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> sturm }
cubic { <1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0> }
quartic { <1, 0, 0, 0, 2, 0, 0, 2, 0, -2.18, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
  1, 0, 0, 2, 0, 1.82, 0, 0, 0, 0, 1, 0, -2.18, 0, 0.8281> translate y }
