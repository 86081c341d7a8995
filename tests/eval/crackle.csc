// crackle and its parameters form, metric, offset and solid (POV-Ray 3.7's
// defaults: form <-1, 1, 0>, metric 2, offset 0), and agate_turb; a new
// pattern keyword keeps them, as POV-Ray's do.  POV-Ray reads the same
// (checked with povray +W8 +H6 on this file: no error).
plane { y, 0 pigment { crackle } }
plane { y, 0 pigment { crackle form <1, 0, 0> metric 1 offset 0.1 solid scale 2 } }
plane { y, 0 normal { crackle 0.5 metric 3 } }
plane { y, 0 pigment { agate agate_turb 0.5 } }
