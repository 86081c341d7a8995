sphere { 0, 1 pigment { rgbf 1 } interior { ior 1.5 fade_distanse 2 } }
