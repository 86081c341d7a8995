# stdlib diamond.csc renders at draft quality without NaN or Inf, and the
# stone shows fire: strongly saturated pixels of several hues in the upper
# part of the picture (about 630 of them at 320x240; none when the stone
# is given a plain ior, without dispersion).
. "$(dirname "$0")/stdlib_lib.bash"
render_scene draft 320 240 diamond.exr diamond.csc
check_fire diamond.exr
exit 0
