plane { y, 0 pigment { mandel 0 } }
