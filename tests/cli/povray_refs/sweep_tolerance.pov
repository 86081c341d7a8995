// sphere_sweep's tolerance against POV-Ray 3.7: hits nearer than it along
// a ray, in world lengths (here through a scale), are ignored, so the
// camera sees into the sweeps (geom/sphere_sweep.c).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at <0, 0, 0> angle 50 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
sphere_sweep { linear_spline 2, <-5, 0, 0>, 2, <5, 0, 0>, 2 tolerance 4.4 scale 0.5
  pigment { rgb <1, 0.5, 0.2> } translate x * -1.5 }
sphere_sweep { cubic_spline 4, <-2, 0, 0>, 1, <-1, 0, 0>, 1, <1, 0.5, 0>, 1, <2, 0, 0>, 1 tolerance 4.2
  pigment { rgb <0.3, 1, 0.3> } translate x * 1.5 }
plane { z, 3 pigment { checker rgb 1 rgb 0.5 } }
