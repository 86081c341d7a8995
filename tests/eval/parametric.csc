// parametric { } and height_field { function W, H { } } dumped: the
// functions written back as POV-Ray's text (u and v as x and y), the
// corners, the container and numbers, precompute's axes; the function's
// image size.  POV-Ray renders the same (tests/cli/pov_parametric.sh,
// pov_height_field.sh)
parametric { function { u * cos(v) } function { u * sin(v) } function { v / 4 }
  <0, 0>, <1, 2 * pi>
  contained_by { sphere { 0, 2 } }
  max_gradient 3 accuracy 0.01 precompute 4 x, z }
height_field { function 3, 2 { x * y } smooth water_level 0.1 }
