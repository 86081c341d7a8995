# POV-Ray 3.7's projections against POV-Ray itself: fisheye, ultra wide
# angle, omnimax, panoramic, the four cylinders and spherical (with and
# without its two angles), 40x30 without anti-aliasing; the export of a
# spherical camera renders in POV-Ray as the original does.
. "$(dirname "$0")/pov_lib.sh"
i=0
for cam in "fisheye angle 180" "ultra_wide_angle angle 150" "omnimax angle 180" \
	"panoramic" "cylinder 1 angle 120" "cylinder 2 angle 120" \
	"cylinder 3 angle 120" "cylinder 4 angle 100" "spherical angle 270, 120" \
	"spherical"; do
	i=$((i + 1))
	cat >"$TEST_TMP/cam$i.pov" <<POV
#version 3.7;
// $cam
camera { $cam location <0, 1, -3> look_at <0.5, 1, 0> }
light_source { <3, 5, -4> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <1, 0.9, 0.7>] [1 rgb <0.1, 0.2, 0.8>] } } }
sphere { <0, 1, 0>, 0.7 pigment { rgb <1, 0.3, 0.2> } }
box { <1, 0, -1>, <2, 1.5, 0> pigment { rgb <0.2, 1, 0.2> } }
cone { <-2, 0, -1>, 0.5, <-2, 2, -1>, 0 pigment { rgb <0.2, 0.2, 1> } }
plane { y, 0 pigment { checker rgb 1 rgb 0.3 } }
POV
	echo "$cam"
	pov_match "cam$i" 40 30 0.03
done
(cd "$TEST_TMP" && "$CSCENE" -q -W 40 -H 30 --export-pov back.pov cam9.pov) ||
	die "export failed"
grep -q 'spherical' "$TEST_TMP/back.pov" || die "the export has no spherical camera"
(cd "$TEST_TMP" && povray +Iback.pov +W40 +H30 -D -GA +Oback.png >povray.log 2>&1) ||
	die "povray failed on the export"
mae=$(compare -metric MAE "$TEST_TMP/back.png" "$TEST_TMP/cam9.pov.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.005) }' || die "the export renders differently"
exit 0
