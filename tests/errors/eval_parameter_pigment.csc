sphere { 0, 1 pigment { marble turbulense 0.5 } }
