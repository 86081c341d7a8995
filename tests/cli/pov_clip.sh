# clipped_by against POV-Ray 3.7: a sphere cut open by a plane (a bowl, its
# inside seen), an unbounded quadric cylinder clipped by a box and a sphere
# at once, a box rounded by a sphere, each moved after clipped_by (the clip
# moves with it); the export renders in POV-Ray as the original does.
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/clip.pov" <<'POV'
#version 3.7;
global_settings { photons { count 2000 } }
camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
sphere { <0, 1, 0>, 1.2 pigment { rgb <1, 0.5, 0.2> } clipped_by { plane { y, 1.3 } } translate x * -1.5 }
quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.25 pigment { rgb <0.3, 0.3, 1> }
  clipped_by { box { <-1, -1, -1>, <1, 2, 1> } sphere { <0, 0, 0>, 1.8 } } translate x * 1.5 }
box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> pigment { rgb <0.3, 1, 0.3> } clipped_by { sphere { 0, 0.8 } } rotate y * 30 scale 1.2 }
plane { y, -1 pigment { checker rgb 1 rgb 0.5 } }
POV
pov_match clip 64 48 0.03
(cd "$TEST_TMP" && "$CSCENE" -q -W 64 -H 48 --export-pov back.pov clip.pov) ||
	die "export failed"
grep -q 'clipped_by' "$TEST_TMP/back.pov" || die "the export has no clipped_by"
(cd "$TEST_TMP" && povray +Iback.pov +W64 +H48 -D -GA +Oback.png >povray.log 2>&1) ||
	die "povray failed on the export"
mae=$(compare -metric MAE "$TEST_TMP/back.png" "$TEST_TMP/clip.pov.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.005) }' || die "the export renders differently"
exit 0
