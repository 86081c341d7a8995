# camera { normal { } } against POV-Ray 3.7: each ray's direction is
# perturbed by the normal taken at the ray's screen point <sx, sy, 0>
# (CreateCameraRay), in screen space, which the camera's transforms leave;
# 48x36 without anti-aliasing; and the export, rendered by POV-Ray.
. "$(dirname "$0")/pov_lib.sh"
scene() {
	cat >"$TEST_TMP/$1.pov" <<POV
#version 3.7;
camera { location <0, 1, -4> look_at <0, 1, 0> angle 60 $2 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.3, 0.4, 0.8> }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 scale 0.5 } }
POV
}
scene plain ""
scene waves "normal { waves 0.4 frequency 6 phase 0.5 }"
pov_match waves 48 36 0.03
scene turned "normal { gradient x 1 scale 0.2 } rotate 10 * y"
pov_match turned 48 36 0.03
# the normal changes the image: the plain camera is far from it
(cd "$TEST_TMP" && "$CSCENE" -q --no-aa -W 48 -H 36 plain.pov -o plain.png) ||
	die "cscene failed on the plain camera"
mae=$(compare -metric MAE "$TEST_TMP/plain.png" "$TEST_TMP/waves.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "plain against waves: $mae"
awk -v m="$mae" 'BEGIN { exit !(m >= 0.03) }' || die "the camera normal changes nothing"
(cd "$TEST_TMP" && "$CSCENE" -q -W 48 -H 36 --export-pov back.pov waves.pov) ||
	die "export of the camera normal failed"
grep -q 'normal' "$TEST_TMP/back.pov" || die "the export has no camera normal"
(cd "$TEST_TMP" && povray +Iback.pov +W48 +H36 -D -GA +Oback.png >povray.log 2>&1) ||
	die "povray failed on the export"
mae=$(compare -metric MAE "$TEST_TMP/back.png" "$TEST_TMP/waves.pov.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.005) }' || die "the export renders differently"
exit 0
