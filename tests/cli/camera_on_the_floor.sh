# tests/bugs/camera_on_the_floor (issues 18, 19): the default camera at the
# origin sits on the floor plane and on the glass ball.  The view texel
# there went to zero, and with it the view unit (the pixel footprint at
# the casters' centre, at depth 0): no splat was binned and every splat
# was capped at the chart's finest level, so the light pass's maps ran to
# 578 MiB at 3e5 rays (3.4 GB at the scene's own density) and the map
# building did not stop on TERM.  Now the view's footprint is taken at no
# less than an eighth of the casters' radius (viewgrid.h), splat levels
# are capped from the chart's unit, not from the floor, and the map
# building stops on request.
. "$(dirname "$0")/lib.sh"
bugs=$(cd "$(dirname "$0")/../bugs" && pwd)
printf 'global_settings { caustics { max_rays 3e5 } }\n#include "camera_on_the_floor.csc"\n' \
	>"$TEST_TMP/capped.csc"
# the sanitizers reserve terabytes of address space
case $CSCENE in *build-asan/*) limit=unlimited ;; *) limit=524288 ;; esac
(
	ulimit -v $limit
	MALLOC_ARENA_MAX=2 timeout 300 "$CSCENE" -q -j 2 --stats -W 8 -H 8 -I "$bugs" \
		-o "$TEST_TMP/capped.png" "$TEST_TMP/capped.csc" \
		>"$TEST_TMP/stdout" 2>"$TEST_TMP/stderr"
)
status=$?
expect_status 0
[ -s "$TEST_TMP/capped.png" ] || die "no image"
maps=$(sed -n 's/.* map memory \([0-9.]*\) MiB sparse.*/\1/p' "$TEST_TMP/stderr")
[ -n "$maps" ] || die "no map memory in --stats"
awk -v m="$maps" 'BEGIN { exit !(m <= 32) }' ||
	die "the light pass's maps took $maps MiB (at most 32; 578 before)"
grep -q ' within a view texel, as [1-9]' "$TEST_TMP/stderr" ||
	die "no splat was binned: the view texel is degenerate"

# at the scene's own density (seconds of light pass): TERM stops it within
# seconds (the bound allows for a loaded machine), no image
"$CSCENE" -q -j 2 -W 8 -H 8 -o "$TEST_TMP/full.png" "$bugs/camera_on_the_floor.csc" \
	2>"$TEST_TMP/stderr" &
pid=$!
sleep 3
kill -TERM $pid
start=$(date +%s%N)
(sleep 60; kill -KILL $pid 2>/dev/null) >/dev/null 2>&1 &
watchdog=$!
wait $pid
status=$?
kill $watchdog 2>/dev/null
ms=$((($(date +%s%N) - start) / 1000000))
expect_status 2
expect_stderr "interrupted: no image written"
[ $ms -le 5000 ] || die "SIGTERM in the light pass: it took $ms ms to stop"
[ ! -e "$TEST_TMP/full.png" ] || die "an image was written"
exit 0
