# julia_fractal against POV-Ray 3.7: quaternion sqr cut by a box in a
# difference (the inside test), quaternion cube turned, and hypercomplex
# sqr on a tilted slice, scaled and turned, 160x120 without
# anti-aliasing (measured: mae 0.0018); the export renders in POV-Ray as
# the original does.
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/jul.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 photons { count 2000 } }
camera { location <0, 2.5, -5> look_at <0, 0, 0> angle 50 }
light_source { <3, 5, -4> rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
difference {
  julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 15 }
  box { <-2, 0.2, -2>, <2, 2, 0> }
  pigment { rgb <0.9, 0.6, 0.3> } translate x * -1.6 }
julia_fractal { <-0.03, 0.5, -0.2, -0.5> quaternion cube max_iteration 8 precision 20
  pigment { rgb <0.3, 0.9, 0.4> } rotate y * 60 }
julia_fractal { <0.2, 0.1, 0.59, -0.2> hypercomplex sqr max_iteration 7 precision 20
  slice <0, 0.2, 0, 1>, 0.1
  pigment { rgb <0.6, 0.5, 0.9> } scale 0.6 rotate <80, 0, -70> translate x * 1.7 }
plane { y, -1.2 pigment { checker rgb 1 rgb 0.5 } }
POV
pov_match jul 160 120 0.006
(cd "$TEST_TMP" && "$CSCENE" -q -W 160 -H 120 --export-pov back.pov jul.pov) ||
	die "export failed"
grep -q 'julia_fractal' "$TEST_TMP/back.pov" || die "the export has no julia_fractal"
(cd "$TEST_TMP" && povray +Iback.pov +W160 +H120 -D -GA +Oback.png >povray.log 2>&1) ||
	die "povray failed on the export: $(tail -5 "$TEST_TMP/povray.log")"
mae=$(compare -metric MAE "$TEST_TMP/back.png" "$TEST_TMP/jul.pov.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.002) }' || die "the export renders differently"
"$CSCENE" -q --dump-scene "$TEST_TMP/jul.pov" >"$TEST_TMP/dump" 2>&1 ||
	die "--dump-scene failed"
grep -q 'hypercomplex sqr max_iteration 7 precision 20' "$TEST_TMP/dump" ||
	die "the dump lacks the fractal's words: $(grep -A3 julia "$TEST_TMP/dump")"
exit 0
