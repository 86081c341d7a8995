// Two rainbows against POV-Ray 3.7: a whole bow over a layered sky, and
// an arc fading out past its falloff_angle, both over a sphere near enough
// (distance) to show through partly; the map's filter tints what is
// behind, its transmit lets it through.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -6> look_at <0, 2, 0> angle 80 }
light_source { <5, 10, -10> color rgb 1 }
background { rgb <0.2, 0.3, 0.6> }
sphere { <1.5, 1.2, 2>, 1.2 pigment { rgb <0.9, 0.9, 0.9> } }
plane { y, 0 pigment { checker rgb <0.2, 0.5, 0.2> rgb <0.6, 0.7, 0.3> } }
rainbow {
  angle 30 width 8 distance 20
  direction <0, -0.3, 1>
  colour_map {
    [0.0 rgbf <1, 0, 1, 1>] [0.3 rgbf <0, 0, 1, 0.5>]
    [0.6 rgbt <0, 1, 0, 0.3>] [1.0 rgb <1, 0, 0>]
  }
}
rainbow {
  angle 18 width 6 distance 1e7
  direction <0.1, -0.2, 1> up <0.3, 1, 0>
  arc_angle 150 falloff_angle 60
  color_map { [0 rgb <1, 1, 0>] [0.5 rgbt <1, 0.5, 0, 0.4>] [1 rgbf <0, 1, 1, 0.8>] }
}
