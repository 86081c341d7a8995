# Issue 19: the light pass's memory follows the image, not the rays.
# 1. The ball lens at photon spacing 0.002 (0.9 M rays, 1.7 M splats)
# renders at 300 x 300 in 128 MiB of address space: 1.4 M sub-pixel
# splats are binned into pixel-sized texels per block (viewgrid.h), about
# 0.2 M bins (some 85 MB resident).  Before, every splat was kept until
# the maps were built (80 bytes each) and the maps ran to the rays'
# resolution: 254 MB resident, and 256 MiB of address space did not
# suffice.
# 2. The same lens as a user writes it (Reflect=1: reflected wavefronts
# too, to the default depth) at spacing 0.0014, 1.8 M rays, peaks under
# 300 MB (135 MB measured at 100 x 100, 201 MB at spacing 0.001): with
# the camera known the light pass traces and splats a run of blocks at a
# time and keeps only the maps, whose texels are no finer than half a
# pixel.  Before, at spacing 0.001, it held all 7 M splats and maps down
# to the rays' spacing: 1.78 GB (1.1 GB of it maps, 800 MB for horizon
# rays at a capped level).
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
run -q -j 2 --stats -W 100 -H 100 -D Spacing=0.0014 -D Reflect=1 \
	-o "$TEST_TMP/reflect.exr" "$scene"
expect_status 0
# the process's peak resident set, as --stats prints it
peak=$(sed -n 's/^peak memory: \([0-9.]*\) MiB$/\1/p' "$TEST_TMP/stderr")
[ -n "$peak" ] || die "no peak memory in --stats"
awk -v p="$peak" 'BEGIN { exit !(p <= 300) }' ||
	die "the lens with reflections at S = 0.0014 peaked at $peak MiB (at most 300)"
exit 0
