# image_map, bump_map and the image readers against POV-Ray 3.7: one small
# gradient as 16-bit PNG, TGA, PPM, JPEG, GIF (palette, filter all) and
# PGM (once), a palette PNG with transparent entries over everything,
# map_type 1 on a sphere and a PGM bump_map, 96x72 without anti-aliasing;
# the export renders as the original does; cut or broken files are errors
# at the file's name, never a crash.
. "$(dirname "$0")/pov_lib.sh"
cd "$TEST_TMP" || exit 1
convert -size 16x16 gradient:yellow-navy -rotate 90 grad.png || exit 77
for e in tga ppm jpg gif; do convert grad.png "grad.$e" || exit 77; done
convert grad.png -colorspace gray gray.pgm || exit 77
convert -size 16x16 gradient:white-black -alpha copy -fill red -colorize 100 \
	alpha.png || exit 77
cat >img.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 photons { count 2000 } }
camera { orthographic location <1.5, 1, -5> look_at <1.5, 1, 0> right 3.2 * x up 2.4 * y }
light_source { <2, 4, -6> color rgb 1 }
background { rgb <0.1, 0.2, 0.3> }
#declare F = finish { ambient 1 diffuse 0 }
box { 0, <0.9, 0.9, 0.1> pigment { image_map { png "grad.png" } scale 0.9 } finish { F } }
box { 0, <0.9, 0.9, 0.1> pigment { image_map { tga "grad.tga" interpolate 2 } scale 0.9 } finish { F } translate x }
box { 0, <0.9, 0.9, 0.1> pigment { image_map { ppm "grad.ppm" } scale 0.9 } finish { F } translate 2 * x }
box { 0, <0.9, 0.9, 0.1> pigment { image_map { jpeg "grad.jpg" } scale 0.9 } finish { F } translate y }
box { 0, <0.9, 0.9, 0.1> pigment { image_map { gif "grad.gif" filter all 0.3 } scale 0.9 } finish { F } translate <1, 1, 0> }
box { 0, <0.9, 0.9, 0.1> pigment { image_map { pgm "gray.pgm" once } scale 0.45 } finish { F } translate <2, 1, 0> }
plane { z, 0.2 pigment { image_map { png "alpha.png" } scale 3 } finish { F } }
sphere { <2.5, 2, 0>, 0.35 pigment { image_map { png "grad.png" map_type 1 } } finish { F } }
sphere { <0.5, 2, 0>, 0.35 pigment { rgb 1 } normal { bump_map { pgm "gray.pgm" bump_size 3 } scale 0.2 } }
POV
pov_match img 96 72 0.002
"$CSCENE" -q -W 96 -H 72 --no-aa --export-pov back.pov img.pov || die "export failed"
grep -q 'bump_map' back.pov || die "the export has no bump_map"
povray +Iback.pov +W96 +H72 -D -GA +Oback.png >povray.log 2>&1 ||
	die "povray failed on the export: $(tail -3 povray.log)"
mae=$(compare -metric MAE back.png img.pov.png null: 2>&1 | sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.002) }' || die "the export renders differently"

# broken files: an error at the name, status 1
head -c 100 grad.png >cut.png
head -c 200 grad.tga >cut.tga
printf 'P5\n16 16\n255\n' >cut.pgm
head -c 300 grad.jpg >cut.jpg
head -c 30 grad.gif >cut.gif
printf 'not an image' >junk.png
for f in cut.png cut.tga cut.pgm cut.jpg cut.gif junk.png; do
	printf 'plane { z, 0 pigment { image_map { "%s" } } }\n' "$f" >bad.pov
	run --check bad.pov
	expect_status 1
	expect_stderr "bad.pov:1:36: error: image_map: cannot read the image '$f'"
done
printf 'plane { z, 0 pigment { image_map { "grad" } } }\n' >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "cannot tell the format of 'grad'"
printf 'plane { z, 0 pigment { image_map { png "/etc/hostname" } } }\n' >bad.pov
run --check bad.pov
expect_status 1
expect_stderr "outside the scene's directory"
exit 0
