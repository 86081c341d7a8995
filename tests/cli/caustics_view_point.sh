# Issue 22: a point light's ray grid is graded by what the image asks
# (raygrid.h), as parallel and cylinder lights' are.  The slab of
# caustics_view_point.csc shot 88 200 rays with the view when a point
# light kept one density, 67 676 graded (the uniform reference: 3.5 M);
# it must shoot fewer than 80 000 and stay within mae 0.0014 of the
# reference (graded 1.07e-3; one density 1.66e-3; maxabs 0.25 either
# way, at the slab's shadow edge).  Grading was off for point lights
# because it made tests/cli/stress_scale differ by scale: a view level at
# an exact power of two and a box edge's exit face fell to rounding.
# The pixels holding the slab's edges asked for all the density (--stats:
# at most inf cells a pixel side); they ask a bounded multiple of their
# unfocused span's cells now (64.6), which must stay finite and below 200.
. "$(dirname "$0")/lib.sh"
fail() { echo "$*"; exit 1; }
here=$(dirname "$0")
"$CSCENE" -q --stats --exr-float -j 1 -W 64 -H 48 --no-aa \
	-o "$TEST_TMP/point.exr" "$here/caustics_view_point.csc" \
	2>"$TEST_TMP/point.err" || fail "cscene failed: $(cat "$TEST_TMP/point.err")"
rays=$(sed -n 's/^  rays shot \([0-9]*\),.*/\1/p' "$TEST_TMP/point.err")
echo "rays shot: $rays"
most=$(sed -n 's/.*asking at most \([^ ]*\) cells a pixel side.*/\1/p' "$TEST_TMP/point.err")
awk -v m="$most" 'BEGIN { exit !(m + 0 > 0 && m + 0 < 200) }' ||
	fail "the pixels ask at most '$most' cells a side, not below 200"
[ -n "$rays" ] && [ "$rays" -lt 80000 ] || fail "the slab took $rays rays, not fewer than 80 000"
"$IMGDIFF" --metric mae --tol 0.0014 "$here/caustics_view_point.ref.exr" \
	"$TEST_TMP/point.exr" || fail "the graded slab differs from the uniform one"
# Dispersed lights are graded too: the dispersive slab's one grid for its
# three wavefronts shot 264 600 rays when it was only pruned (its grid as
# dense as its density everywhere), 235 494 graded, for the same image
# (mae 6.7e-5, the half-float reference's rounding).
"$CSCENE" -q --stats --exr-float -j 1 -W 64 -H 48 --no-aa -D Disp=1 \
	-o "$TEST_TMP/disp.exr" "$here/caustics_view_point.csc" \
	2>"$TEST_TMP/disp.err" || fail "cscene failed: $(cat "$TEST_TMP/disp.err")"
rays=$(sed -n 's/^  rays shot \([0-9]*\),.*/\1/p' "$TEST_TMP/disp.err")
echo "dispersive rays shot: $rays"
[ -n "$rays" ] && [ "$rays" -lt 250000 ] ||
	fail "the dispersive slab took $rays rays, not fewer than 250 000"
"$IMGDIFF" --metric mae --tol 2e-4 "$here/caustics_view_point_disp.ref.exr" \
	"$TEST_TMP/disp.exr" || fail "the graded dispersive slab differs from the pruned one"
exit 0
