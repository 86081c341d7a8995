// mesh.csc: a generated mesh of about Triangles triangles (-D Triangles=N,
// default 1000) for the scaling runs: a rippled sheet of N/2 quads, each
// split in two, diffuse, over a floor, no caustics.  It spends about 3.5
// units of the evaluation budget a triangle: from about 3e6 triangles it
// needs --loop-limit above the default 1e7.
#version 3.7;
#ifndef (Triangles) #declare Triangles = 1000; #end
global_settings { assumed_gamma 1 caustics { off } }
camera { location <0, 3, -4> look_at <0, 0, 0> angle 45 }
light_source { <3, 8, -5> color rgb 1 }
plane { y, -0.5 pigment { rgb 0.5 } }
#declare Cells = max(1, floor(sqrt(Triangles / 2)));
#macro P(I, J) <I / Cells * 4 - 2, 0.1 * sin(I * 0.7) * cos(J * 0.5), J / Cells * 4 - 2> #end
mesh {
  #for (I, 0, Cells - 1)
    #for (J, 0, Cells - 1)
      triangle { P(I, J), P(I + 1, J), P(I + 1, J + 1) }
      triangle { P(I, J), P(I + 1, J + 1), P(I, J + 1) }
    #end
  #end
  pigment { rgb <0.8, 0.6, 0.4> }
}
