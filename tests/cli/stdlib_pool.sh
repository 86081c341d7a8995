# stdlib pool.csc, seen from above, renders at draft quality without NaN or
# Inf, and the pool floor seen through the water carries a high-contrast
# caustic network: in the middle of the pool the brightest 5% of pixels
# are at least 1.6 times the median (about 1.06 with caustics off, where the
# tiles alone make the spread; about 2.2 with them).  The water absorbs
# red: there the mean blue is 1.4 times the mean red at least (white tiles
# under the water; 1.2 before the water had a fade, issue 16).
. "$(dirname "$0")/stdlib_lib.bash"
render_scene draft 320 240 pool.exr pool.csc
check_contrast pool.exr 0.3125 0.6875 0.29 0.583 floor
check_tint pool.exr 0.3125 0.6875 0.29 0.583 1.4
exit 0
