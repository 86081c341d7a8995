# Issue 22: the light pass shoots where the camera looks.  A lens whose
# focus lies outside the view (caustics_offscreen.csc, Away = 1) may
# trace at most 5 % of the rays it traces with its focus in view, and
# caustics { view_density off } shoots it uniformly, as in view.
. "$(dirname "$0")/common.bash"
rays() {	# rays shot, from --stats in $TEST_TMP/$1.err
	awk '/rays shot/ { sub(/,/, "", $3); print $3 }' "$TEST_TMP/$1.err"
}
render in.exr "$here/caustics_offscreen.csc" -W 64 -H 64 --stats
render out.exr "$here/caustics_offscreen.csc" -W 64 -H 64 --stats -D Away=1
render uniform.exr "$here/caustics_offscreen.csc" -W 64 -H 64 --stats \
	-D Away=1 -D View=0
in=$(rays in.exr) out=$(rays out.exr) uniform=$(rays uniform.exr)
echo "rays shot: focus in view $in, out of view $out, uniform $uniform"
[ -n "$in" ] && [ "$in" -gt 0 ] || { echo "no light pass in view"; exit 1; }
awk -v i="$in" -v o="${out:-0}" 'BEGIN { exit !(o <= 0.05 * i) }' || {
	echo "out of view: $out rays, more than 5 % of $in"; exit 1; }
[ "$uniform" -ge "$in" ] || {
	echo "view_density off shot $uniform rays, fewer than in view ($in)"
	exit 1; }
