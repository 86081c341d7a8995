# shellcheck shell=bash source-path=SCRIPTDIR
# The object pattern (1 inside its object, 0 outside; its two entries
# inside the block, outside first) renders as POV-Ray 3.7's renders of the
# same files, made here: the default colours, two colours, pigments with
# their own patterns, textures with their finishes and normals, a
# difference, a transformed identifier in a transformed and warped
# pigment, and text (advanced/object_pattern.pov's use).  mae 0 measured
# at 80 x 60 for all but text (0.0065, its outlines); the export of the
# second renders in POV-Ray as the scene does.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
inc=/usr/share/povray-3.7/include
[ -e "$inc/timrom.ttf" ] || exit 77
cp "$inc/timrom.ttf" "$TEST_TMP/"
head='#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 }
light_source { <-5, 10, -10> rgb 1 }
#declare Box = box { -0.6, 0.6 rotate <20, 30, 0> }
#declare Hole = difference { sphere { 0, 1 } cylinder { -2*z, 2*z, 0.4 } }'
i=0
for body in \
	'plane { z, 0 pigment { object { sphere { 0, 1 } } } finish { ambient 1 diffuse 0 } }' \
	'plane { z, 0 pigment { object { Hole rgb <1, 0.5, 0>, rgb 0.2 } scale 1.3 } finish { ambient 1 diffuse 0 } }' \
	'plane { z, 0 pigment { object { Box pigment { checker rgb 1 rgb 0 scale 0.2 } pigment { gradient x } } rotate 20*z warp { turbulence 0.2 } } }' \
	'sphere { 0, 1.4 texture { object { Box texture { pigment { rgb <0.2, 0.4, 1> } finish { phong 1 } } texture { pigment { rgb 1 } normal { bumps 0.8 scale 0.1 } } } } }' \
	'plane { z, 0 pigment { object { text { ttf "timrom.ttf" "Ab" 1, 0 translate -0.5*z scale 1.5 translate <-1, -0.5, 0> } rgb 0, rgb 1 } } finish { ambient 1 diffuse 0 } }'; do
	i=$((i + 1))
	printf '%s\n%s\n' "$head" "$body" >"$TEST_TMP/o$i.pov"
	# text's glyph outlines are not POV-Ray's to the pixel (pov_text)
	tol=0.001
	[ "$i" -eq 5 ] && tol=0.01
	povray_match "o$i" 80 60 "$tol"
done
# the export writes the pattern's object and colours back
(cd "$TEST_TMP" && "$CSCENE" -q --export-pov back.pov o2.pov &&
	povray +Iback.pov +W80 +H60 -D -GA +Oback.png >povray.log 2>&1) ||
	die "the export of o2 failed"
"$IMGDIFF" --metric mae --tol 0.001 "$TEST_TMP/back.png" "$TEST_TMP/o2.pov.png" ||
	die "the export of o2 renders differently in POV-Ray"
exit 0
