# height_field against POV-Ray 3.7: a 16-bit gray PNG (smooth, with a
# water_level), a 16-colour GIF (a palette image's indices), a plasma TGA
# (red and green as the high and low bytes) cut by a sphere, and a box
# with the gray field taken out of it (the solid below the surface),
# 96x72 without anti-aliasing; the export renders as the original does.
# Height fields made from functions (function W, H { F }): an expression
# with a comparison that calls a declared function, a pigment's gray
# (smooth, water_level), and one taken out of a box, 64x48.
. "$(dirname "$0")/pov_lib.sh"
cd "$TEST_TMP" || exit 1
convert -size 33x33 radial-gradient:white-black hfr.png || exit 77
convert -size 24x16 gradient:gray20-gray80 -colors 16 hfp.gif || exit 77
convert -seed 7 -size 20x20 plasma:fractal -blur 0x2 -depth 8 hfc.tga || exit 77
cat >hf.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 photons { count 2000 } }
camera { location <1.6, 2.6, -2.2> look_at <1.6, 0.2, 0.6> angle 50 }
light_source { <-2, 5, -3> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
height_field { png "hfr.png" smooth water_level 0.2 pigment { rgb <1, 0.7, 0.4> } }
height_field { gif "hfp.gif" pigment { rgb <0.5, 1, 0.5> } translate x * 1.1 }
intersection {
  height_field { tga "hfc.tga" scale <1, 0.5, 1> }
  sphere { <0.5, 0, 0.5>, 0.55 }
  pigment { rgb <0.5, 0.6, 1> } translate x * 2.2 }
difference {
  box { <0, 0, 0>, <1, 0.5, 1> }
  height_field { png "hfr.png" scale <1, 0.4, 1> translate y * 0.15 }
  pigment { rgb <1, 1, 0.5> } translate <1.1, 0, 1.2> }
plane { y, -0.01 pigment { checker rgb 0.3 rgb 0.6 scale 0.25 } }
POV
pov_match hf 96 72 0.004
"$CSCENE" -q -W 96 -H 72 --no-aa --export-pov back.pov hf.pov || die "export failed"
grep -q 'height_field { png "hfr.png"' back.pov || die "the export has no height_field"
povray +Iback.pov +W96 +H72 -D -GA +Oback.png >povray.log 2>&1 ||
	die "povray failed on the export: $(tail -3 povray.log)"
mae=$(compare -metric MAE back.png hf.pov.png null: 2>&1 | sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.002) }' || die "the export renders differently"
cat >hffn.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <1.1, 2.4, -1.2> look_at <1.1, 0, 1> angle 60 }
light_source { <-2, 5, -3> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
#declare Hill = function { 0.6 * exp(-8 * ((x - 0.3) * (x - 0.3) + (y - 0.6) * (y - 0.6))) }
height_field {
  function 33, 25 { Hill(x, y, 0) + 0.2 * (x > 0.7) }
  pigment { rgb <1, 0.7, 0.4> } }
height_field {
  function 30, 30 { pigment { gradient x color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } scale 0.5 } }
  smooth water_level 0.1 scale <1, 0.4, 1>
  pigment { rgb <0.5, 1, 0.5> } translate x * 1.2 }
difference {
  box { <0, 0, 0>, <1, 0.4, 1> }
  height_field { function 20, 20 { 0.5 * x * y } translate y * 0.1 }
  pigment { rgb <0.5, 0.6, 1> } translate <0.6, 0, 1.2> }
POV
pov_match hffn 64 48 0.004
"$CSCENE" -q --export-pov back.pov hffn.pov || die "export failed"
grep -qF 'height_field { function 20, 20 { ((0.5 * x) * y) }' back.pov ||
	die "the export has no function height_field: $(grep height_field back.pov)"
printf 'height_field { function 1, 5 { x } }\n' >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "bad.pov:1:25: error: height_field: a function image needs 2 to 65536 pixels on a side, not 1"
printf 'height_field { png "none.png" }\n' >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "bad.pov:1:20: error: height_field: cannot find image 'none.png'"
head -c 60 hfr.png >cut.png
printf 'height_field { "cut.png" }\n' >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "bad.pov:1:16: error: height_field: cannot read the image 'cut.png'"
exit 0
