# bicubic_patch against POV-Ray 3.7: a saddle of type 1 with u_steps and
# v_steps and a bent sheet of type 0, checkered, 64x48 without
# anti-aliasing; the export (the mesh the patch is) renders as the
# original does.
. "$(dirname "$0")/pov_lib.sh"
cd "$TEST_TMP" || exit 1
cat >bp.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 photons { count 2000 } }
camera { location <1.5, 4, -6> look_at <1.5, 1.2, 0> angle 50 }
light_source { <3, 6, -5> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
bicubic_patch { type 1 flatness 0.1 u_steps 4 v_steps 3
  <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
  <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
  <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
  <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
  pigment { checker rgb <1, 0.2, 0.2> rgb 1 scale 0.5 }
  translate x * -1.5 }
bicubic_patch { type 0 flatness 0.01 u_steps 3 v_steps 2
  <0, 0, 0>, <1, 1, 0>, <2, 1, 0>, <3, 0, 0>,
  <0, 0, 1>, <1, 2, 1>, <2, 2, 1>, <3, 0, 1>,
  <0, 0, 2>, <1, 2, 2>, <2, 2, 2>, <3, 0, 2>,
  <0, 0, 3>, <1, 1, 3>, <2, 1, 3>, <3, 0, 3>
  pigment { rgb <0.4, 0.6, 1> }
  scale 0.8 translate <2.2, 0, -0.5> }
plane { y, -0.5 pigment { checker rgb 0.3 rgb 0.6 } }
POV
pov_match bp 64 48 0.004
"$CSCENE" -q -W 64 -H 48 --no-aa --export-pov back.pov bp.pov || die "export failed"
grep -q 'mesh' back.pov || die "the export has no mesh"
povray +Iback.pov +W64 +H48 -D -GA +Oback.png >povray.log 2>&1 ||
	die "povray failed on the export: $(tail -3 povray.log)"
mae=$(compare -metric MAE back.png bp.pov.png null: 2>&1 | sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.004) }' || die "the export renders differently"
printf 'bicubic_patch { <0, 0, 0> }\n' >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "error: bicubic_patch: 'type 0' or 'type 1' expected"
exit 0
