# make check-heavy: stdlib prism.csc at the high preset renders without
# NaN or Inf and throws its spectrum, red to blue, on the wall.  The preset
# sets the light pass, the spectral samples and the depths; the image stays
# 320x240, as a larger one only adds eye-pass time.
. "$(dirname "$0")/../cli/stdlib_lib.bash"
render_scene high 320 240 prism.exr --aov caustics prism.csc
check_spectrum prism.exr
check_fan prism.exr 0.25
exit 0
