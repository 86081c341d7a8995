// projected_through against POV-Ray 3.7: a light that reaches the floor
// and the wall only through a ring and a moved box (which are not drawn,
// and whose copy in the scene casts none of its shadow), a sphere in its
// beam that does shadow it, and a shadowless light projected too.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -7> look_at <0, 1, 0> angle 70 }
plane { y, 0 pigment { rgb 0.8 } }
plane { z, 3 pigment { rgb <0.3, 0.4, 0.6> } }
#declare Ring = torus { 0.8, 0.25 rotate x * 90 translate <-0.8, 2, -2> }
object { Ring pigment { rgb <1, 0.8, 0.2> } }
sphere { <-0.6, 1, 0.5>, 0.3 pigment { rgb <1, 0.3, 0.3> } }
light_source { <-1.5, 3, -6> rgb 1.5 projected_through { Ring } }
light_source { <2, 4, -5> rgb <0.4, 0.6, 1> shadowless
  projected_through { box { <-0.5, -0.5, -0.1>, <0.5, 0.5, 0.1> } translate <1.5, 2.5, -2> } }
light_source { <0, 8, -3> rgb 0.25 }
