# Issue 19: the light pass's memory follows the image, not the rays.  The
# ball lens at photon spacing 0.002 (0.9 M rays, 1.7 M splats) renders at
# 300 x 300 in 128 MiB of address space: 1.4 M sub-pixel splats are
# binned into pixel-sized texels per block (viewgrid.h), about 0.2 M bins
# (some 85 MB resident).  Before, every splat was kept until the maps were
# built (80 bytes each) and the maps ran to the rays' resolution: 254 MB
# resident, and 256 MiB of address space did not suffice.
. "$(dirname "$0")/lib.sh"
# the sanitizers reserve terabytes of address space
case $CSCENE in *build-asan/*) exit 77 ;; esac
scene=$(dirname "$0")/../analytic/caustics_lens.csc
(
	ulimit -v 131072
	MALLOC_ARENA_MAX=2 "$CSCENE" -q -j 2 --stats -W 300 -H 300 \
		-D Spacing=0.002 -o "$TEST_TMP/lens.exr" "$scene" \
		>"$TEST_TMP/stdout" 2>"$TEST_TMP/stderr"
)
status=$?
expect_status 0
expect_stderr "within a view texel"
exit 0
