# A scene of #version below 3.7 without assumed_gamma, against POV-Ray 3.7,
# which turns gamma correction off for it (its colours are the image's
# values: incdemo/woods/ash.pov and its kin); with #version 3.7 the same
# scene is linear.  48x36 without anti-aliasing; and the export, rendered
# by POV-Ray.
. "$(dirname "$0")/pov_lib.sh"
scene() {
	cat >"$TEST_TMP/$1.pov" <<POV
#version $2;
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.5, 0.2, 0.05> }
sphere { <0, 0.5, 0>, 1 pigment { rgb <0.8, 0.4, 0.1> } finish { specular 0.5 } }
plane { y, -0.5 pigment { checker rgb 0.9 rgb 0.1 } }
POV
}
scene old 3.6
pov_match old 48 36 0.01
scene new 3.7
pov_match new 48 36 0.01
grep -q 'gamma none' <(cd "$TEST_TMP" && "$CSCENE" --dump-scene old.pov 2>/dev/null) ||
	die "the 3.6 scene's dump does not say gamma none"
(cd "$TEST_TMP" && "$CSCENE" -q -W 48 -H 36 --export-pov back.pov old.pov) ||
	die "export of the 3.6 scene failed"
(cd "$TEST_TMP" && povray +Iback.pov +W48 +H36 -D -GA +Oback.png >povray.log 2>&1) ||
	die "povray failed on the export"
mae=$(compare -metric MAE "$TEST_TMP/back.png" "$TEST_TMP/old.pov.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.005) }' || die "the export renders differently"
exit 0
