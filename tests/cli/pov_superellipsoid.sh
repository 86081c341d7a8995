# superellipsoid against POV-Ray 3.7: a rounded box, a sphere (<1, 1>), a
# pinched star and an octahedron (<2, 2>), turned, 64x48 without
# anti-aliasing; the export renders in POV-Ray as the original does.
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/se.pov" <<'POV'
#version 3.7;
global_settings { photons { count 2000 } }
camera { location <0, 3, -7> look_at <0, 0.3, 0> angle 50 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
superellipsoid { <0.2, 0.3> pigment { rgb <1, 0.5, 0.2> } scale 0.8 rotate <20, 30, 0> translate x * -2.2 }
superellipsoid { <1, 1> pigment { rgb <0.3, 1, 0.3> } scale 0.8 translate x * -0.6 }
superellipsoid { <2.5, 0.5> pigment { rgb <0.3, 0.3, 1> } scale 0.8 rotate <-30, 10, 0> translate x * 0.9 }
superellipsoid { <2, 2> pigment { rgb <1, 1, 0.3> } scale 0.8 rotate y * 30 translate x * 2.4 }
plane { y, -1 pigment { checker rgb 1 rgb 0.5 } }
POV
pov_match se 64 48 0.03
(cd "$TEST_TMP" && "$CSCENE" -q -W 64 -H 48 --export-pov back.pov se.pov) ||
	die "export failed"
grep -q 'superellipsoid' "$TEST_TMP/back.pov" || die "the export has no superellipsoid"
(cd "$TEST_TMP" && povray +Iback.pov +W64 +H48 -D -GA +Oback.png >povray.log 2>&1) ||
	die "povray failed on the export"
mae=$(compare -metric MAE "$TEST_TMP/back.png" "$TEST_TMP/se.pov.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.005) }' || die "the export renders differently"
exit 0
