// warp { black_hole }: POV-Ray 3.7's black hole at a pattern's point,
// drawing points near its centre toward it (falloff, strength, strength
// above 1 clipped), pushing them away with inverse, repeated per block
// with each copy moved by turbulence (POV-Ray's random table at the
// block's Hash3d), and type 1 (no effect).  black_hole_warp.out is what
// POV-Ray 3.7.0.10 printed for this file (povray -D +W1 +H1); cscene
// must print the same.
#version 3.7;
#declare F0 = function { pattern { gradient x warp { black_hole <0.2, 0.1, 0>, 0.8 } } }
#declare F1 = function { pattern { gradient x warp { black_hole <0, 0, 0>, 1 falloff 3 strength 0.75 inverse } } }
#declare F2 = function { pattern { gradient x warp { black_hole <0, 0, 0>, 1 falloff 2 strength 3 } scale 2 } }
#declare F3 = function { pattern { gradient x warp { black_hole <0.15, 0.125, 0>, 0.5 falloff 7 repeat <1.25, 1.25, 0> turbulence <0.25, 0.25, 0> inverse } } }
#declare F4 = function { pattern { gradient x warp { black_hole <0, 0, 0>, 0.5 repeat <2, 1.5, 0> turbulence <1, 0.5, 0> } } }
#declare F5 = function { pattern { gradient x warp { black_hole <0, 0, 0>, 1 type 1 } } }
#for (I, 0, 11)
  #declare P = <I * 0.37 - 2.1, I * 0.29 - 1.7, I * 0.11 - 0.3>;
  #debug concat(str(F0(P.x, P.y, P.z), 0, 6), " ", str(F1(P.x, P.y, P.z), 0, 6), " ",
		str(F2(P.x, P.y, P.z), 0, 6), " ", str(F3(P.x, P.y, P.z), 0, 6), " ",
		str(F4(P.x, P.y, P.z), 0, 6), " ", str(F5(P.x, P.y, P.z), 0, 6), "\n")
#end
