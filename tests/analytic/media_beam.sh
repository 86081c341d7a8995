# Issue 14: the in-scattered light of a slab lit through the light pass's
# beams (media_beam.csc) against single scattering's closed form, to 1 %
# (isotropic and Henyey-Greenstein; +0.19 % when written, most of it the
# light pass's grid carrying 0.27 % more power than the slab's top
# receives).  The beams' count shows in --stats.
. "$(dirname "$0")/common.bash"
check() {	# check PHASE FACTOR
	local v
	v=$(awk "BEGIN { printf \"%.9g\", $2 * 0.3 * exp(-0.35) * \
		(1 - exp(-0.7)) / 0.35 }")
	render "b$1.exr" "$here/media_beam.csc" -W 4 -H 4 -D Phase="$1" \
		--stats
	grep -q "beams [1-9][0-9]* in media" "$TEST_TMP/b$1.exr.err" || {
		echo "no beams:"; cat "$TEST_TMP/b$1.exr.err"; exit 1; }
	flat "w$1.exr" "$v" "$v" "$v" -W 4 -H 4
	same "b$1.exr" "w$1.exr" mrse 1e-4
}
check 1 1
check 5 "(1 - 0.16) / (1 + 0.16) ^ 1.5"
