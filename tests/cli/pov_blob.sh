# blob against POV-Ray 3.7: sphere components (one with its own pigment,
# scaled to an ellipsoid), cylinders (one of negative strength), the old
# component form, and a blob in a difference, 64x48 without
# anti-aliasing; cscene gives a hit the texture of the component adding
# most there where POV-Ray blends them (a hard edge in place of a blend:
# most of the difference).  The export renders as the original does.
. "$(dirname "$0")/pov_lib.sh"
cd "$TEST_TMP" || exit 1
cat >blob.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 photons { count 2000 } }
camera { location <0, 3, -7> look_at <0, 0.3, 0> angle 50 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
blob {
  threshold 0.5
  sphere { <-0.5, 0, 0>, 1.2, 1 }
  sphere { <0.5, 0.2, 0>, 1, strength 1 pigment { rgb <0.3, 1, 0.3> } scale <1.5, 0.8, 1> }
  cylinder { <-1, 1, 0>, <1, 1, 0.5>, 0.6, 2 }
  cylinder { <0, -1, -1>, <0, 1, -1>, 0.7, -1 }
  component 1, 0.9, <1.2, -0.6, 0.3>
  pigment { rgb <1, 0.5, 0.2> }
  rotate y * 20 translate x * -1.7
}
difference {
  blob { threshold 0.3 sphere { 0, 1.5, 1 } cylinder { -y, y, 0.8, 1 } }
  box { <-2, 0.3, -2>, <2, 3, 0> }
  pigment { rgb <0.4, 0.5, 1> }
  translate x * 1.8
}
plane { y, -1.2 pigment { checker rgb 1 rgb 0.5 } }
POV
pov_match blob 64 48 0.004
"$CSCENE" -q -W 64 -H 48 --no-aa --export-pov back.pov blob.pov || die "export failed"
grep -q 'blob {' back.pov || die "the export has no blob"
povray +Iback.pov +W64 +H48 -D -GA +Oback.png >povray.log 2>&1 ||
	die "povray failed on the export: $(tail -3 povray.log)"
mae=$(compare -metric MAE back.png blob.pov.png null: 2>&1 | sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.001) }' || die "the export renders differently"
printf 'blob { threshold 0.5 pigment { rgb 1 } }\n' >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "error: blob: at least one component"
printf 'blob { sphere { 0, 0, 1 } }\n' >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "bad.pov:1:20: error: blob sphere: the radius must be positive"
exit 0
