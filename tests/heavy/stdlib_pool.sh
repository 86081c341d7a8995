# make check-heavy: stdlib pool.csc at the high preset, from above and from
# below, renders without NaN or Inf and shows the caustic network on the
# floor, and from below the sky in Snell's window.  The preset sets the
# light pass, the spectral samples and the depths; the image stays
# 320x240, as a larger one only adds eye-pass time.
. "$(dirname "$0")/../cli/stdlib_lib.bash"
render_scene high 320 240 pool.exr pool.csc
check_contrast pool.exr 0.3125 0.6875 0.29 0.583 floor
check_tint pool.exr 0.3125 0.6875 0.29 0.583 1.4
render_scene high 320 240 below.exr -D view=below pool.csc
check_sky below.exr
check_contrast below.exr 0 1 0.79 1 floor
exit 0
