# stdlib prism.csc renders at draft quality without NaN or Inf, and the
# spectrum it throws on the back wall runs from red through green to blue
# in order, red (deviated least) furthest to the left; with caustics off
# the wall has no saturated pixel at all.  The spectrum fans out from the
# prism across the floor to the wall: in the caustics layer its colours
# span a quarter of the picture's width at least (0.35 at draft; 0.056
# when the beam ran level at minimum deviation, before issue 16).
. "$(dirname "$0")/stdlib_lib.bash"
render_scene draft 320 240 prism.exr --aov caustics prism.csc
check_spectrum prism.exr
check_fan prism.exr 0.25
exit 0
