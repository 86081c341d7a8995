// A union's children are read as its body runs (streamed): the first
// error in reading order is the one reported (POV-Ray 3.7: line 5 too)
union {
  sphere { 0, 1 }
  sphere { 0 }
  #error "never reached"
}
