// A colour_map whose values decrease somewhere (woods.inc's M_Wood18A has
// [0.95 ...] before [0.90 ...]) is read as POV-Ray reads it: a value at
// or past the last entry's takes the last colour; below that, the first
// entry at or above the value is blended with the one before it.  The
// map is kept sorted, as the renderer expects: entry [0.4 green] is
// reached only above 0.6, the largest value before it.
sphere { 0, 1 pigment { gradient x colour_map {
  [0.2 rgb 0] [0.6 rgb 1] [0.4 rgb <0, 1, 0>] [0.8 rgb <0, 0, 1>]
  [0.7 rgb <1, 0, 0>] } } }
