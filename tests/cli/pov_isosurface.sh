# isosurface against POV-Ray 3.7: a function calling a declared function
# and internal(61) (f_sphere), cut by a box in a difference (the inside
# test), f_torus in a sphere container, and a wavy floor whose box
# container closes it (not open), 160x120 without anti-aliasing; the
# export renders in POV-Ray as the original does.
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/iso.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 photons { count 2000 } }
camera { location <0, 2.5, -4> look_at <0, -0.2, 0> angle 50 }
light_source { <3, 5, -4> rgb 1 }
#declare f_sphere = function { internal(61) }
#declare f_torus = function { internal(70) }
#declare Blobby = function { f_sphere(x, y, z, 0.8) + sin(x*6)*sin(y*6)*sin(z*6)*0.1 }
difference {
  isosurface { function { Blobby(x, y, z) } contained_by { box { -1, 1 } } max_gradient 1.6 accuracy 0.0005 }
  box { <-1.2, 0.3, -1.2>, <1.2, 1.2, 0> }
  pigment { rgb <0.9, 0.5, 0.2> }
  translate <-1.1, 0, 0.4> }
isosurface { function { f_torus(x, y, z, 0.6, 0.25) } contained_by { sphere { 0, 0.9 } }
  pigment { rgb <0.2, 0.5, 0.9> } rotate x*-50 translate <1.1, 0, 0.4> }
isosurface { function { y - 0.15 * sin(x * 4) * cos(z * 3) } contained_by { box { <-3, -1.6, -1>, <3, -0.6, 3> } }
  threshold -0.8 max_gradient 1.5 pigment { rgb 0.7 } }
POV
pov_match iso 160 120 0.005
(cd "$TEST_TMP" && "$CSCENE" -q -W 160 -H 120 --export-pov back.pov iso.pov) ||
	die "export failed"
grep -q 'isosurface' "$TEST_TMP/back.pov" || die "the export has no isosurface"
(cd "$TEST_TMP" && povray +Iback.pov +W160 +H120 -D -GA +L/usr/share/povray-3.7/include +Oback.png >povray.log 2>&1) ||
	die "povray failed on the export: $(tail -5 "$TEST_TMP/povray.log")"
mae=$(compare -metric MAE "$TEST_TMP/back.png" "$TEST_TMP/iso.pov.png" null: 2>&1 |
	sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.005) }' || die "the export renders differently"
exit 0
