// A sky_sphere of three layers in a scene of #version 3.6, which POV-Ray
// 3.7 stacks as 3.6 did: the layers under a filtering or transmitting one
// show through by the products of the filters and of the transmits,
// untinted, and the background under them all by the filters' colour.
#version 3.6;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -4> look_at <0, 2, 0> angle 90 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.6, 0.2, 0.1> }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { reflection 0.5 } }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 scale 2 } }
sky_sphere {
  pigment { gradient y color_map { [0 rgbt <1, 0.9, 0.7, 0.5>] [0.6 rgbf <0.2, 0.4, 0.9, 0.6>] [1 rgb <0, 0, 0.4>] } }
  pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbf <1, 0.2, 0.2, 0.5>] [1 rgbt <0, 1, 0, 0.3>] } }
  pigment { gradient z color_map { [0 rgbft <0.5, 0.5, 1, 0.3, 0.4>] [1 rgbf <1, 1, 0.5, 0.7>] } scale 0.5 }
  emission 0.9
}
