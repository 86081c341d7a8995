# shellcheck shell=bash source-path=SCRIPTDIR
# Renders held up to POV-Ray 3.7's own, stored: each scene of REFS renders
# in cscene without anti-aliasing at the size of POV-Ray's render of it in
# povray_refs/ (NAME.png), within the mean absolute difference TOL per
# channel (imgdiff's mae).  A NAME.pov is a scene here; examples/PATH is
# one of POV-Ray's example scenes (Debian's povray-examples, skipped
# without it), run in its folder as bench/corpus --compare runs it, its
# render stored as examples_PATH with / as _.  POV-Ray is not needed: the
# references were made with
#     tests/cli/povray_refs.sh --make-refs
# which renders them again (povray +W +H -A, one thread).  Where POV-Ray
# is installed it also renders cscene's exports of the local scenes.
. "$(dirname "$0")/lib.sh"
refs=$(cd "$(dirname "$0")" && pwd)/povray_refs
examples=/usr/share/doc/povray/examples
includes=/usr/share/povray-3.7/include

# NAME W H TOL (TOL: measured when written, with a margin)
REFS="
rainbow.pov			64 48 0.002
sky36.pov			64 48 0.002
projected.pov			64 48 0.002
sweeps.pov			64 48 0.002
sweep_tolerance.pov		64 48 0.002
examples/interior/rainbow1.pov	80 60 0.01
examples/interior/skysph2.pov	80 60 0.06
examples/camera/panoramic.pov	80 60 0.005
examples/objects/isosurfaces.pov	80 60 0.01
examples/lights/arealit3.pov	80 60 0.005
examples/lights/projected_through.pov	80 60 0.02
"

# where NAME runs, what it is called there, and its reference
place() {
	case $1 in
	examples/*)
		dir=$examples/$(dirname "${1#examples/}") file=$(basename "$1")
		ref=$refs/$(echo "$1" | tr / _ | sed 's/\.pov$/.png/') ;;
	*) dir=$refs file=$1 ref=$refs/${1%.pov}.png ;;
	esac
}

if [ "${1:-}" = --make-refs ]; then
	while read -r name w h tol; do
		[ -n "$name" ] || continue
		place "$name"
		(cd "$dir" && povray +I"$file" +W"$w" +H"$h" -A -D +FN +WT1 \
			+O"$ref" >/dev/null 2>&1) || echo "povray failed on $name"
	done <<<"$REFS"
	exit 0
fi

bad=0
while read -r name w h tol; do
	[ -n "$name" ] || continue
	place "$name"
	if [ ! -f "$dir/$file" ]; then
		echo "skip $name: not installed"
		continue
	fi
	(cd "$dir" && "$CSCENE" -q --no-aa -j 1 -I "$includes" -W "$w" -H "$h" \
		-o "$TEST_TMP/out.png" "$file" >/dev/null 2>"$TEST_TMP/stderr") ||
		{ echo "FAIL $name: cscene failed: $(grep -m 1 error "$TEST_TMP/stderr")"
		  bad=1; continue; }
	if "$IMGDIFF" --metric mae --tol "$tol" "$TEST_TMP/out.png" "$ref" \
		>"$TEST_TMP/diff"; then
		echo "ok   $name: $(cat "$TEST_TMP/diff") (tolerance $tol)"
	else
		echo "FAIL $name: $(cat "$TEST_TMP/diff") > $tol"
		bad=1
	fi
done <<<"$REFS"

# --export-pov writes the rainbows, the 3.6 sky, projected_through and the
# sweeps back:
# POV-Ray, where
# installed, renders the exports as the references
if command -v povray >/dev/null 2>&1; then
	for name in rainbow sky36 projected sweeps sweep_tolerance; do
		(cd "$TEST_TMP" && "$CSCENE" -q -W 64 -H 48 --export-pov back.pov \
			"$refs/$name.pov" && povray +Iback.pov +W64 +H48 -A -D +FN \
			+WT1 +Oback.png >/dev/null 2>&1) ||
			{ echo "FAIL export of $name"; bad=1; continue; }
		if "$IMGDIFF" --metric mae --tol 0.002 "$TEST_TMP/back.png" \
			"$refs/$name.png" >"$TEST_TMP/diff"; then
			echo "ok   export of $name: $(cat "$TEST_TMP/diff")"
		else
			echo "FAIL export of $name: $(cat "$TEST_TMP/diff") > 0.002"
			bad=1
		fi
	done
fi
exit $bad
