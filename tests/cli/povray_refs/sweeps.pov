// sphere_sweep and ovus against POV-Ray 3.7: the three splines, a
// b_spline cut by a box (difference), a linear sweep intersected with a
// sphere, a cubic one with its tolerance, and two eggs, one inverse in a
// difference (geom/sphere_sweep.c, geom/ovus.c).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -7> look_at <0, 0.2, 0> angle 55 }
light_source { <3, 6, -4> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker rgb 1 rgb 0.5 } }
difference {
  sphere_sweep { b_spline 6, <-3.5, -1, 0>, 0.3, <-3, 1.5, 0>, 0.4,
    <-2.5, -0.5, 0>, 0.6, <-2, 1.5, 0.5>, 0.3, <-1.5, -0.5, 0>, 0.4,
    <-1.2, 1, 0>, 0.2 }
  box { <-4, 0.3, -2>, <-1, 2, 0> }
  pigment { rgb <0.3, 1, 0.3> }
}
intersection {
  sphere_sweep { linear_spline 4, <-0.8, -0.9, 0>, 0.2, <-0.4, 1.2, 0>, 0.5,
    <0.4, 0.2, 0.5>, 0.3, <0.8, 1.2, -0.3>, 0.15 }
  sphere { <0, 0.4, 0>, 1.1 }
  pigment { rgb <1, 0.5, 0.2> }
}
sphere_sweep { cubic_spline 6, <0.8, 0, 0>, 0.2, <1.5, -0.5, 0>, 0.3,
  <2, 1, -0.5>, 0.25, <2.8, 0.5, 0>, 0.35, <3, -0.5, 0.3>, 0.2,
  <3.5, 0, 0>, 0.2
  tolerance 1e-4
  pigment { rgb <0.5, 0.6, 1> }
  translate z * -1
}
ovus { 0.5, 0.3 pigment { rgb <1, 0.9, 0.3> } translate <-0.5, -1, -2> }
difference {
  box { <1.2, -1, -2.6>, <2.2, -0.2, -1.6> }
  ovus { 0.3, 0.4 inverse translate <1.7, -0.5, -2.1> }
  pigment { rgb <0.9, 0.3, 0.9> }
}
