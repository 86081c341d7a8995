// POV-Ray 3.7's cells pattern, value for value: its random number at the
// Hash3d of each unit cube, the coordinates floored after adding 1e-10
// (so a point a rounding error below a face is in the cube above), with
// the pattern's frequency and turbulence.  cells_povray.out is what
// POV-Ray 3.7.0.10 printed for this file (povray -D +W1 +H1, generated
// once); cscene must print the same.
#version 3.7;
#declare Cells = function { pattern { cells } }
#declare Cells2 = function { pattern { cells frequency 2 turbulence 0.3 scale 0.7 } }
#declare Edge = array[10] { 0, -1e-12, -1e-10, -2e-10, -1e-9, 1 - 1e-11, 1 - 1e-9, -1, 4096, -4097 }
#for (I, 0, 9)
  #debug concat(str(Cells(0.5, 0.5, Edge[I]), 0, 9), " ",
		str(Cells(Edge[I], -0.5, 0.5), 0, 9), " ",
		str(Cells(7.5, Edge[I], -3.5), 0, 9), "\n")
#end
#for (I, 0, 29)
  #declare P = <I * 1.37 - 20, I * 0.71 - 9, I * 2.13 - 30> * (1 + mod(I, 5) * 37.3);
  #debug concat(str(Cells(P.x, P.y, P.z), 0, 9), " ",
		str(Cells2(P.x / 50, P.y / 50, P.z / 50), 0, 9), "\n")
#end
