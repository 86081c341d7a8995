// height_field's "function W, H { pigment }" (benchmark.pov, landscape.pov):
// a function block whose items are the image's size and the function.
height_field {
  function 300, 2 * 150 { pigment { gradient x } }
  smooth
}
