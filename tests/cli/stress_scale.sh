# Scene-scale sweep (issue 6): tests/stress/scale.csc, a glass sphere
# focusing a point light onto a checkered floor, scaled uniformly by
# 1e-4, 1e-2, 1e3 and 1e5 must render the image it renders at 1, caustic
# included.  Tolerance mrse 1e-6 (and maxabs 1e-3): only rounding may
# differ (measured mrse <= 3e-14, maxabs <= 7e-6); the caustic alone is
# mrse 2.1 against the image without it, so a caustic 0.1 % too bright
# or dim fails, as does one pixel off by 10 % (acne, a leak, a missed
# re-entry).  The light pass's power sent must scale as S^2 (its units
# carry D^2 d_omega) to the 6 digits --stats prints.  The same for the
# kinds of their own scenes: a glass height field (hf_scale.csc).
. "$(dirname "$0")/../stress/lib.bash"
size=(-W 64 -H 48 --no-aa)
# the sanitizer pass (tests/README) sweeps the two extreme scales only
all_scales="1e-4 1e-2 1e3 1e5"
[ "${TEST_SANITIZED:-0}" = 1 ] && all_scales="1e-4 1e5"
# sweep SCENE MRSE MAXABS [DEFINES]: the sweep above over one scene
sweep() {
	local scene=$1 p1 p s
	local -a defs=("${@:4}")
	render one.exr "$scene" "${size[@]}" "${defs[@]}"
	render none.exr "$scene" "${size[@]}" -D NoCaustics=1 "${defs[@]}"
	"$IMGDIFF" --metric mrse --tol 0.5 "$TEST_TMP/none.exr" "$TEST_TMP/one.exr" >/dev/null 2>&1 &&
		fail "the caustic is missing from $scene: the test would prove nothing"
	p1=$(light_power one.exr "power sent")
	is_finite "$p1" || fail "$scene: power sent at scale 1 is '$p1'"
	for s in ${scales:-$all_scales}; do
		render "s$s.exr" "$scene" "${size[@]}" -D S="$s" "${defs[@]}"
		same "s$s.exr" one.exr mrse "$2"
		same "s$s.exr" one.exr maxabs "$3"
		p=$(light_power "s$s.exr" "power sent")
		awk -v p="$p" -v p1="$p1" -v s="$s" 'BEGIN {
			r = p / (p1 * s * s); exit !(r > 1 - 1e-5 && r < 1 + 1e-5) }' ||
			fail "$scene scale $s: power sent $p, expected $p1 * $s^2"
	done
}
sweep scale.csc 1e-6 1e-3
cp "$TEST_TMP/one.exr" "$TEST_TMP/sphere.exr"
# The sphere as a one-component glass blob: the same image, caustic
# included, at every scale (the blob's exact quartic roots; measured:
# mrse 5e-17 against the sphere, 3e-8 and maxabs 6e-4 at scale 1e5)
sweep scale.csc 1e-6 1e-3 -D Blob=1
same one.exr sphere.exr mrse 1e-6
# The sphere as a glass Julia set (c = 0, the unit ball to 1e-10): the
# same image, caustic included, at every scale, but for rays that graze
# it: a chord near one step (1 / precision) long is caught or stepped
# over as a rounding falls, as in POV-Ray (measured: mrse <= 1.2e-5,
# maxabs 0.021 between scales and against the sphere)
# (the two extreme scales only: its stepping makes it the slowest kind)
scales="1e-4 1e5" sweep scale.csc 3e-5 0.05 -D Julia=1
same one.exr sphere.exr mrse 3e-5
# A glass height field (hf_scale.csc: a smooth dome cut by a box): rays
# inside it reflect many times off facets whose shading normals jump
# where a rounding moves a hit across an edge, so a few pixels of the
# caustic differ by scale (measured mrse <= 5.6e-6, maxabs <= 0.021;
# without the caustic mrse is above 0.5).
sweep hf_scale.csc 2e-5 0.05
exit 0
