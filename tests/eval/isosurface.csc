// isosurface { } dumped: its function written back as POV-Ray's text (a
// declared function inlined, ?: as select), its container and numbers;
// POV-Ray renders the same (tests/cli/pov_isosurface.sh)
#declare F = function(a, b) { a < 0.5 ? sin(a * 3) : a * b + 2 }
isosurface { function { F(x, z) - y / 2 }
  contained_by { sphere { <0, 1, 0>, 2 } }
  threshold 0.25 accuracy 0.01 max_gradient 4 open }
