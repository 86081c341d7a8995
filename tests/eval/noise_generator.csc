// noise_generator 1, 2 or 3 in global_settings and in a pattern (POV-Ray
// 3.7's default 2) is read and kept, silently: cscene has POV-Ray's three
// generators (tests/eval/noise_povray).  POV-Ray reads this file without
// error.
global_settings { noise_generator 1 }
plane { y, 0 pigment { bozo noise_generator 3 } }
plane { y, 0 normal { bumps 0.5 noise_generator 1 } }
plane { y, 0 pigment { granite } }
