# poly, cubic, quartic and quadric against POV-Ray 3.7: a torus written
# as a quartic, a quadric sphere, a cylinder as poly { 2 } and the cubic
# y = x^3, lit and shadowed, 64x48 without anti-aliasing; the export of
# them renders in POV-Ray as the original does.
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/poly.pov" <<'POV'
#version 3.7;
global_settings { photons { count 2000 } }
camera { location <0, 3, -6> look_at <0, 0, 0> angle 50 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
#declare R = 1.2; #declare r = 0.4; #declare K = R*R - r*r;
quartic { < 1, 0, 0, 0, 2, 0, 0, 2, 0, 2*K - 4*R*R,
  0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
  1, 0, 0, 2, 0, 2*K, 0, 0, 0, 0,
  1, 0, 2*K - 4*R*R, 0, K*K >
  sturm pigment { rgb <1, 0.5, 0.2> } translate x*-1.5 rotate x*-30 }
quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 pigment { rgb <0.3, 1, 0.3> } translate x*1.8 }
poly { 2, <1, 0, 0, 0, 0, 0, 0, 1, 0, -0.25> pigment { rgb <0.3, 0.3, 1> } translate <0, 0, 1> }
cubic { <1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0>
  sturm pigment { rgb <1, 1, 0.3> } scale 0.3 translate <0.3, -0.6, -2> }
plane { y, -1 pigment { checker rgb 1 rgb 0.5 } }
POV
pov_match poly 64 48 0.03
(cd "$TEST_TMP" && "$CSCENE" -q -W 64 -H 48 --export-pov back.pov poly.pov) ||
	die "export failed"
grep -q 'poly { 4,' "$TEST_TMP/back.pov" || die "the export has no quartic"
(cd "$TEST_TMP" && povray +Iback.pov +W64 +H48 -D -GA +Oback.png >povray.log 2>&1) ||
	die "povray failed on the export"
mae=$(compare -metric MAE "$TEST_TMP/back.png" "$TEST_TMP/poly.pov.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.005) }' || die "the export renders differently"
exit 0
