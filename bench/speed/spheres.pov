// spheres.pov: issue 15's ordinary scene, read unchanged by cscene and by
// POV-Ray 3.7: 40 000 small reflective spheres on a 200 x 200 grid, a
// rippled 20 000-triangle mesh, a checkered reflective plane and two point
// lights, all made by #for loops; no glass, so nothing in it focuses light.
// bench/speed/run renders it with both at 640x480, +A0.3, 2 threads.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 }
camera { location <0, 3.5, -9> look_at <0, 0, -1> angle 50 }
light_source { <-10, 20, -10> color rgb 0.8 }
light_source { <12, 15, -6> color rgb 0.5 }
background { rgb <0.2, 0.3, 0.5> }
plane {
  y, 0
  pigment { checker rgb 0.9 rgb 0.2 scale 1 }
  finish { diffuse 0.7 reflection 0.2 }
}
#declare N = 200;
union {
  #for (I, 0, N - 1)
    #for (J, 0, N - 1)
      sphere {
        <(I - N / 2 + 0.5) * 0.1, 0.04 + 0.02 * sin(I * 0.3 + J * 0.2), (J - N / 2 + 0.5) * 0.1 - 3>,
        0.04
        pigment { rgb <0.3 + 0.6 * I / N, 0.5, 0.9 - 0.6 * J / N> }
        finish { diffuse 0.6 specular 0.4 reflection 0.3 }
      }
    #end
  #end
}
#declare C = 100;
#macro P(I, J) <I / C * 8 - 4, 1.5 + 0.4 * sin(I * 0.25) * cos(J * 0.2), J / C * 4 + 4> #end
mesh {
  #for (I, 0, C - 1)
    #for (J, 0, C - 1)
      triangle { P(I, J), P(I + 1, J), P(I + 1, J + 1) }
      triangle { P(I, J), P(I + 1, J + 1), P(I, J + 1) }
    #end
  #end
  pigment { rgb <0.8, 0.6, 0.4> }
  finish { diffuse 0.8 }
}
