# shellcheck shell=bash source-path=SCRIPTDIR
# Shared by the tests that compare a render with POV-Ray 3.7's render of
# the same file, made in the test: both without anti-aliasing, and the
# mean absolute difference of each channel (imgdiff's mae) at most the
# tolerance, 0.03 unless given.
. "$(dirname "$0")/lib.sh"

have_povray() { command -v povray >/dev/null 2>&1; }

# povray_match NAME W H [TOL]: renders $TEST_TMP/NAME.pov with both.
povray_match() {
	local name=$1 w=$2 h=$3 tol=${4:-0.03}
	(cd "$TEST_TMP" && povray +I"$name.pov" +W"$w" +H"$h" -D -GA \
		+O"$name.pov.png" >povray.log 2>&1) ||
		die "povray failed on $name: $(tail -5 "$TEST_TMP/povray.log")"
	(cd "$TEST_TMP" && "$CSCENE" -q --no-aa -W "$w" -H "$h" -o "$name.png" \
		"$name.pov" >stdout 2>stderr)
	status=$?
	expect_status 0
	"$IMGDIFF" --metric mae --tol "$tol" "$TEST_TMP/$name.png" \
		"$TEST_TMP/$name.pov.png" >"$TEST_TMP/imgdiff.out" ||
		die "$name differs from POV-Ray's render: $(cat "$TEST_TMP/imgdiff.out")"
}
