sphere { 0, 1 pigment { rgbf 1 } photons { targt refraction on } }
