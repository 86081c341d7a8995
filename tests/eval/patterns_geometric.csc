// planar, spherical, quilted with control0 and control1 (defaults 1, 1),
// spiral1 with its arms and POV-Ray's default triangle_wave, and mandel
// with its iterations (and a normal's amount after them).  POV-Ray
// reads the same (povray +W8 +H6 -D on this file: no error); the renders
// are compared in tests/cli/povray_patterns.sh.
plane { y, 0 pigment { planar } }
plane { y, 0 pigment { spherical scale 2 } }
plane { y, 0 pigment { quilted } }
plane { y, 0 normal { quilted 0.5 control0 0.2 control1 0.9 } }
plane { y, 0 pigment { spiral1 5 } }
plane { y, 0 pigment { mandel 50 } }
plane { y, 0 normal { mandel 200, 5.6 } }
