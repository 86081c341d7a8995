# text against POV-Ray 3.7: a string in timrom.ttf (povray-includes) with
# holes ('o', 'A'), an offset and a turn, 96x72 without anti-aliasing; the
# export (a bezier prism) renders in POV-Ray as cscene renders it; a glass
# letter throws a caustic in the light pass.
. "$(dirname "$0")/pov_lib.sh"
inc=/usr/share/povray-3.7/include
[ -e "$inc/timrom.ttf" ] || exit 77
cat >"$TEST_TMP/text.pov" <<'POV'
#version 3.7;
global_settings { photons { count 2000 } }
camera { location <1.5, 1.5, -4> look_at <1.5, 0.4, 0> angle 45 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
text { ttf "timrom.ttf" "cSo A!" 0.5, <0.05, 0> pigment { rgb <1, 0.6, 0.2> } rotate y*-20 }
plane { y, -0.2 pigment { checker rgb 1 rgb 0.5 } }
POV
cp "$inc/timrom.ttf" "$TEST_TMP/"
pov_match text 96 72 0.02
(cd "$TEST_TMP" && "$CSCENE" -q -W 96 -H 72 --export-pov back.pov text.pov) ||
	die "export failed"
grep -q 'prism { bezier_spline' "$TEST_TMP/back.pov" || die "the export has no prism"
(cd "$TEST_TMP" && povray +Iback.pov +W96 +H72 -D -GA +Oback.png >povray.log 2>&1) ||
	die "povray failed on the export"
mae=$(compare -metric MAE "$TEST_TMP/back.png" "$TEST_TMP/text.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "export in POV-Ray against cscene's render: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.01) }' || die "the export renders differently"
cat >"$TEST_TMP/glass.csc" <<'CSC'
global_settings { caustics { max_rays 3e4 } }
camera { location <0.3, 2, -2> look_at <0.3, 0, 0> }
light_source { <0.3, 4, -1> color rgb 1 spotlight point_at <0.3, 0, 0> radius 20 falloff 25 }
text { ttf "timrom.ttf" "O" 0.3, 0 rotate x * 90 translate y * 0.6
  material { texture { pigment { rgbf 1 } } interior { ior 1.5 } } }
plane { y, 0 pigment { rgb 1 } }
CSC
(cd "$TEST_TMP" && "$CSCENE" -q -W 16 -H 12 --stats glass.csc -o glass.png 2>glass.stats) ||
	die "the glass letter failed to render"
grep -q 'casters' "$TEST_TMP/glass.stats" || die "no light pass"
caustic=$(sed -n 's/.*of it caustics \([0-9.e+-]*\),.*/\1/p' "$TEST_TMP/glass.stats")
echo "glass O: caustic energy $caustic"
awk -v c="$caustic" 'BEGIN { exit !(c > 0.01) }' || die "the glass letter threw no caustic"
exit 0
