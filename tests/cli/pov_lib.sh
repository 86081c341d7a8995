# shellcheck shell=bash source-path=SCRIPTDIR
# Shared by the tests that hold a render up to POV-Ray 3.7, the oracle:
# pov_match renders one scene with both programs at the same small size,
# without anti-aliasing, and compares them by their mean absolute
# difference per channel (ImageMagick's normalised MAE, 0..1).
# Scenes keep cscene's light pass small with POV-Ray's photons { count },
# which POV-Ray ignores without photon targets.
. "$(dirname "$0")/lib.sh"

# Both programs and ImageMagick's compare, or the test is skipped.
command -v povray >/dev/null 2>&1 || exit 77
command -v compare >/dev/null 2>&1 || exit 77

# pov_match NAME W H TOL [clipped]: $TEST_TMP/NAME.pov renders in both
# within a mean absolute difference of TOL; prints it.  clipped: for a
# scene with colours outside sRGB (brighter than white), cscene's float
# EXR is encoded by ImageMagick clipping each channel, as POV-Ray does,
# instead of by cscene's PNG, which maps them into the gamut keeping hue.
pov_match() {
	local name=$1 w=$2 h=$3 tol=$4 mode=${5:-} mae
	(cd "$TEST_TMP" && povray +I"$name.pov" +W"$w" +H"$h" -D -GA \
		+O"$name.pov.png" >povray.log 2>&1) ||
		die "povray failed on $name: $(tail -5 "$TEST_TMP/povray.log")"
	if [ "$mode" = clipped ]; then
		(cd "$TEST_TMP" && "$CSCENE" -q --no-aa -W "$w" -H "$h" "$name.pov" \
			--exr-float --exr-primaries rec709 -o "$name.exr" \
			>stdout 2>stderr &&
			convert "$name.exr" -set colorspace RGB -colorspace sRGB \
				-depth 8 "$name.png") ||
			die "cscene failed on $name: $(head -5 "$TEST_TMP/stderr")"
	else
		(cd "$TEST_TMP" && "$CSCENE" -q --no-aa -W "$w" -H "$h" "$name.pov" \
			-o "$name.png" >stdout 2>stderr) ||
			die "cscene failed on $name: $(head -5 "$TEST_TMP/stderr")"
	fi
	mae=$(compare -metric MAE "$TEST_TMP/$name.png" "$TEST_TMP/$name.pov.png" \
		null: 2>&1 | sed -n 's/.*(\(.*\)).*/\1/p')
	[ -n "$mae" ] || die "compare gave no difference for $name"
	echo "$name: mean absolute difference $mae (tolerance $tol)"
	awk -v m="$mae" -v t="$tol" 'BEGIN { exit !(m <= t) }' ||
		die "$name differs from POV-Ray's render by $mae > $tol"
}
