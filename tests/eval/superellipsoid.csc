// superellipsoid { <e, n> } dumped with its two exponents; POV-Ray 3.7
// renders the same (tests/cli/pov_superellipsoid.sh)
superellipsoid { <0.25, 0.5> scale 2 }
