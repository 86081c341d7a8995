# shellcheck shell=bash source-path=SCRIPTDIR
# caustics { max_depth N } exports as the photons' max_trace_level N + 1:
# POV-Ray counts the flight from the light as a level, so a ball lens's two
# refractions at max_depth 2 store no photon at level 2 and the focus goes
# dark.  POV-Ray renders the export of the analytic lens (tilted 80 degrees,
# as it shoots no photons at a no_image target); the focus must be far
# brighter than the lit floor beside the ball.
. "$(dirname "$0")/export_lib.sh"
have_povray || exit 77
command -v convert >/dev/null || exit 77
lens=$(dirname "$0")/../analytic/caustics_lens.csc
run -q --export-pov "$TEST_TMP/lens.pov" -D Tilt=80 -D Spacing=0.01 "$lens"
expect_status 0
grep -q 'max_trace_level 3' "$TEST_TMP/lens.pov" || die "max_depth 2 not exported as 3"
# a light a fifth as bright, so that the PNG does not clip the focus
sed -i 's/color rgbft <1, 1, 1, 0, 0>/color rgbft <0.2, 0.2, 0.2, 0, 0>/' "$TEST_TMP/lens.pov"
povray +I"$TEST_TMP/lens.pov" +W48 +H48 -D -GA -A +O"$TEST_TMP/lens.png" \
	>"$TEST_TMP/povray.log" 2>&1 || { cat "$TEST_TMP/povray.log"; die "povray failed"; }
# luminance (0..1) of pixel X,Y
lum() { convert "$TEST_TMP/lens.png" -colorspace Gray -format "%[fx:p{$1,$2}]" info:; }
focus=$(lum 24 24) floor=$(lum 4 24)
echo "focus $focus, floor $floor"
awk -v f="$focus" -v b="$floor" 'BEGIN { exit !(b > 0.05 && f > 2 * b) }' ||
	die "POV-Ray's render of the export shows no focus ($focus against the floor's $floor)"
exit 0
