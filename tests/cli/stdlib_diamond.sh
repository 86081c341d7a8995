# stdlib diamond.csc renders at draft quality without NaN or Inf, and the
# stone shows fire: strongly saturated pixels of several hues in the upper
# part of the picture (about 630 of them at 320x240; none when the stone
# is given a plain ior, without dispersion), and at least 3 % of the
# picture is clearly coloured as the eye sees it (about 3.6 % at draft at
# any size from 160x120 to 320x240; 1.3 % before the stone was lit for
# fire, issue 16).
. "$(dirname "$0")/stdlib_lib.bash"
render_scene draft 320 240 diamond.exr diamond.csc
check_fire diamond.exr
check_colourful diamond.exr 3
exit 0
