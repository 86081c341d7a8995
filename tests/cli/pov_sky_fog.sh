# sky_sphere and fog against POV-Ray 3.7: a layered sky (the top layer
# filters and transmits), the sky in a mirror ball, constant fog with
# transmit, ground fog with filter; 48x36 without anti-aliasing; and the
# export of them, rendered by POV-Ray.
. "$(dirname "$0")/pov_lib.sh"
scene() {
	cat >"$TEST_TMP/$1.pov" <<POV
#version 3.7;
global_settings { photons { count 2000 } }
camera { location <0, 1, -4> look_at <0, 1, 0> angle 90 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.3, 0, 0> }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { reflection 0.5 } }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 scale 2 } }
$2
POV
}
sky='sky_sphere {
  pigment { gradient y color_map { [0 rgb <1, 0.9, 0.7>] [0.5 rgb <0.2, 0.4, 0.9>] [1 rgb <0, 0, 0.4>] } }
  pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbf <1, 0.2, 0.2, 0.5>] [1 rgbt <0, 1, 0, 0.3>] } }
  rotate z * 20 emission 0.9
}'
scene sky "$sky"
pov_match sky 48 36 0.03
scene fog "$sky
fog { distance 6 color rgbt <0.7, 0.7, 0.8, 0.1> }"
pov_match fog 48 36 0.03
scene ground "$sky
fog { fog_type 2 distance 2 color rgbf <0.9, 0.8, 0.6, 0.3> fog_offset 0.3 fog_alt 0.4 }"
pov_match ground 48 36 0.03
# --export-pov writes them back: POV-Ray renders the export as the original
(cd "$TEST_TMP" && "$CSCENE" -q -W 48 -H 36 --export-pov back.pov ground.pov) ||
	die "export of the ground fog scene failed"
grep -q 'sky_sphere' "$TEST_TMP/back.pov" || die "the export has no sky_sphere"
grep -q 'fog_type 2' "$TEST_TMP/back.pov" || die "the export has no ground fog"
(cd "$TEST_TMP" && povray +Iback.pov +W48 +H36 -D -GA +Oback.png >povray.log 2>&1) ||
	die "povray failed on the export"
mae=$(compare -metric MAE "$TEST_TMP/back.png" "$TEST_TMP/ground.pov.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.005) }' || die "the export renders differently"
exit 0
