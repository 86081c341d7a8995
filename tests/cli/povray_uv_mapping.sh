# shellcheck shell=bash source-path=SCRIPTDIR
# uv_mapping (in a pigment, a normal, a texture and as an object modifier)
# on a sphere, a box, a torus and a plane, with patterns and an image_map,
# renders as POV-Ray 3.7's renders of the same files, made here (the
# image is a render of POV-Ray's too).  Each shape's uv coordinates are
# POV-Ray's UVCoord: a sphere's longitude and latitude, a box unfolded as
# a cross, a torus's two angles, and x and y for the rest.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
head='#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at 0 angle 40 }
light_source { <5, 10, -10> rgb 1 }
background { rgb 0.2 }
#default { finish { ambient 0.3 } }'
cat >"$TEST_TMP/tile.pov" <<SCENE
$head
camera { orthographic location <0.5, 0.5, -1> look_at <0.5, 0.5, 0> right x up y }
plane { z, 0 pigment { checker rgb <1, 0.2, 0> rgb <0, 0.3, 1> scale 0.25 }
	finish { ambient 1 diffuse 0 } }
plane { z, -0.01 pigment { gradient x colour_map { [0.45 rgbt 1] [0.5 rgb 1] [0.55 rgbt 1] } }
	finish { ambient 1 diffuse 0 } }
SCENE
(cd "$TEST_TMP" && povray +Itile.pov +W32 +H32 -D -GA +Otile.png >povray.log 2>&1) ||
	die "povray failed on the image: $(tail -3 "$TEST_TMP/povray.log")"
i=0
for body in \
	'sphere { 0, 1 pigment { uv_mapping checker rgb <1,0,0> rgb 1 scale <0.125, 0.25, 1> } rotate <10, 20, 0> }' \
	'box { -1, 1 uv_mapping pigment { checker rgb <0,0,1> rgb 1 scale 0.05 } rotate <20, 30, 0> }' \
	'torus { 1, 0.4 pigment { uv_mapping gradient x colour_map { [0 rgb <1,0,0>] [1 rgb 1] } } rotate -30*x }' \
	'torus { 1, 0.4 texture { uv_mapping pigment { gradient y colour_map { [0 rgb <0,0,1>] [1 rgb 1] } } } rotate -30*x }' \
	'plane { y, -1 pigment { uv_mapping gradient x colour_map { [0 rgb 0] [1 rgb <0,1,0>] } scale 0.7 } }' \
	'sphere { 0, 1 texture { uv_mapping pigment { image_map { png "tile.png" } } } rotate 30*y }' \
	'sphere { 0, 1 pigment { rgb 1 } normal { uv_mapping bumps 0.8 scale 0.05 } }'; do
	i=$((i + 1))
	printf '%s\n%s\n' "$head" "$body" >"$TEST_TMP/uv$i.pov"
	povray_match "uv$i" 80 60
done
exit 0
