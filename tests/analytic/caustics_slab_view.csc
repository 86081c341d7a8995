// Issue 22's slab: a 20 x 40 glass slab (n = 1.5) under a parallel light
// over a floor, the floor under it seen from below the slab's height at
// POV-Ray's photons { spacing 0.01 }: every pixel is 0.6 (1 - R) / (1 + R)
// = 0.553846 (R = 0.04), and most of the slab's light lands unseen.
#version 3.7;
global_settings { assumed_gamma 1 photons { spacing 0.01 } }
camera { location <0, 4, -6> look_at <0, 0, 0> angle 50 }
light_source { <0, 30, 0> color rgb 1 parallel point_at <0, 0, 0> }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.6 } }
box { <-10, 8, -20>, <10, 9, 20>
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } }
