# make check-heavy: stdlib diamond.csc at the high preset renders without
# NaN or Inf and shows fire.  The preset sets the light pass, the spectral
# samples and the depths; the image stays 320x240, as a larger one only
# adds eye-pass time.  At least 3 % of it is clearly coloured (4.2 % at
# 800x600, 1.4 % before the stone was lit for fire; issue 16).
. "$(dirname "$0")/../cli/stdlib_lib.bash"
render_scene high 320 240 diamond.exr diamond.csc
check_fire diamond.exr
check_colourful diamond.exr 3
exit 0
