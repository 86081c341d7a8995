# parametric against POV-Ray 3.7: a Moebius strip in a box container
# (max_gradient 2, turned and scaled), a sphere in a sphere container with
# precompute and a uv_mapping checker (the hit's u and v), and a wavy
# sheet in an intersection with a box (a surface with no inside, clipped),
# 64x48 without anti-aliasing; the export renders as the original does;
# bad corners and a bad precompute are errors at their place.
. "$(dirname "$0")/pov_lib.sh"
cd "$TEST_TMP" || exit 1
cat >par.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.5, -6> look_at <0, 0, 0> angle 50 }
light_source { <3, 6, -5> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
parametric {
  function { cos(u) + v * cos(u / 2) * cos(u) }
  function { sin(u) + v * cos(u / 2) * sin(u) }
  function { v * sin(u / 2) }
  <0, -0.3>, <2 * pi, 0.3>
  contained_by { box { -2, 2 } }
  max_gradient 2 accuracy 0.003
  pigment { rgb <1, 0.7, 0.3> }
  rotate <-60, 20, 0> scale 0.8 translate <-1.6, 0.6, 0> }
parametric {
  function { sin(v) * cos(u) }
  function { cos(v) }
  function { sin(v) * sin(u) }
  <0, 0>, <2 * pi, pi>
  contained_by { sphere { 0, 1.05 } }
  precompute 10, x, y, z
  accuracy 0.003
  texture { uv_mapping pigment { checker rgb 1 rgb <0.2, 0.4, 1> scale <pi / 4, pi / 4, 1> } }
  translate <1.6, 0.6, 0> }
intersection {
  parametric {
    function { u } function { 0.3 * sin(3 * u) * cos(2 * v) } function { v }
    <-3, -1>, <3, 2>
    contained_by { box { <-3, -1, -1>, <3, 1, 2> } }
    max_gradient 1.5 accuracy 0.003 }
  box { <-2.5, -1, -1>, <2.5, 1, 1.5> }
  pigment { rgb 0.8 }
  translate -y * 1.2 }
POV
pov_match par 64 48 0.004
"$CSCENE" -q -W 64 -H 48 --no-aa --export-pov back.pov par.pov || die "export failed"
grep -q 'precompute 10, x, y, z' back.pov || die "the export has no precompute"
povray +Iback.pov +W64 +H48 -D -GA +Oback.png >povray.log 2>&1 ||
	die "povray failed on the export: $(tail -3 povray.log)"
mae=$(compare -metric MAE back.png par.pov.png null: 2>&1 | sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.002) }' || die "the export renders differently"
f='function { u } function { v } function { 0 }'
printf 'parametric { %s <1, 0>, <0, 1> }\n' "$f" >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "bad.pov:1:59: error: parametric: the corners <u1, v1>, <u2, v2> must have u1 < u2 and v1 < v2"
printf 'parametric { %s <0, 0>, <1, 1>\n  precompute 30 x }\n' "$f" >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "bad.pov:2:14: error: parametric: the precompute depth must be 1 to 20"
printf 'parametric { %s <0, 0>, <1, 1>\n  precompute 5 x, <1, 1, 0> }\n' "$f" >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "bad.pov:2:19: error: precompute: x, y or z expected"
exit 0
