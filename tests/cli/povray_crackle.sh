# shellcheck shell=bash source-path=SCRIPTDIR
# crackle against POV-Ray 3.7's render of the same file.  cscene's cell
# points come from a hash, not POV-Ray's random table, so the cells lie
# elsewhere and the images are compared by their statistics: the mean and
# the spread of the grey values within 0.03 (measured: means 0.416 and
# 0.425, at 128 x 96), for the default form and for form <1, 0, 0> metric
# 1.  solid is left out: its cells' values spread more than POV-Ray's
# (grey mean 0.80 sd 0.14, POV-Ray's 0.74 and 0.07), POV-Ray's points being
# placed more evenly than one uniform point per cube.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
command -v convert >/dev/null 2>&1 || exit 77
# stats NAME: "mean deviation" of the grey values of $TEST_TMP/NAME.png
stats() {
	convert "$TEST_TMP/$1" -colorspace gray -format '%[fx:mean] %[fx:standard_deviation]' info:
}
for form in "" "form <1, 0, 0> metric 1"; do
	cat >"$TEST_TMP/c.pov" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 }
#default { finish { ambient 1 diffuse 0 } }
plane { z, 0 pigment { crackle $form scale 0.4 } }
SCENE
	(cd "$TEST_TMP" && povray +Ic.pov +W128 +H96 -D -GA +Oc.pov.png >povray.log 2>&1) ||
		die "povray failed: $(tail -3 "$TEST_TMP/povray.log")"
	run -q --no-aa -W 128 -H 96 -o "$TEST_TMP/c.png" "$TEST_TMP/c.pov"
	expect_status 0
	read -r m1 s1 <<<"$(stats c.png)"
	read -r m2 s2 <<<"$(stats c.pov.png)"
	awk -v a="$m1" -v b="$m2" -v c="$s1" -v d="$s2" \
		'BEGIN { exit !(a - b < 0.03 && b - a < 0.03 && c - d < 0.03 && d - c < 0.03) }' ||
		die "crackle $form: cscene mean $m1 sd $s1, POV-Ray mean $m2 sd $s2"
done
exit 0
