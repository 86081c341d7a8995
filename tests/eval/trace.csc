// trace(Object, A, B [, N]): the first hit and its normal (the surface's,
// outward: also from inside the sphere, last line),
// <0, 0, 0> for both on a miss; a CSG, a scaled sphere and an isosurface.
// The output is POV-Ray's (povray -D +W1 +H1 on this file prints it),
// but for the isosurface's last line: cscene bisects to the exact hit
// (z = 3 - sqrt(0.24)), where POV-Ray stops within its accuracy 0.001
// (2.51074, its normal a little off).
#declare S = sphere { <0, 1, 0>, 1 scale <1, 2, 1> }
#declare B = union { box { -1, 1 } sphere { <0, 2, 0>, 0.5 } translate x }
#declare N = <9, 9, 9>;
#declare P = trace(S, <0, 10, 0>, -y, N);
#debug concat(vstr(3, P, ",", 0, 6), " ", vstr(3, N, ",", 0, 6), "\n")
#declare P = trace(B, <1, 10, 0.2>, <0, -1, 0>, N);
#debug concat(vstr(3, P, ",", 0, 6), " ", vstr(3, N, ",", 0, 6), "\n")
#declare P = trace(B, <5, 10, 0>, <0, -1, 0>, N);
#debug concat(vstr(3, P, ",", 0, 6), " ", vstr(3, N, ",", 0, 6), "\n")
#declare P = trace(S, <0.5, 1, -5>, <0, 0.1, 1>);
#debug concat(vstr(3, P, ",", 0, 6), "\n")
#declare I = isosurface { function { sqrt(x*x + y*y + z*z) - 0.5 } contained_by { box { -1, 1 } } translate <0, 0, 3> }
#declare P = trace(I, <0.1, 0, 0>, z, N);
#debug concat(vstr(3, P, ",", 0, 5), " ", vstr(3, N, ",", 0, 5), "\n")
#declare P = trace(sphere { 0, 2 }, 0, z, N);
#debug concat(vstr(3, P, ",", 0, 6), " ", vstr(3, N, ",", 0, 6), "\n")
