# shellcheck shell=bash source-path=SCRIPTDIR
# The slope pattern (its old form slope <D>, and slope { <D>, lo, hi
# altitude <A>, lo, hi } in a texture_map, as POV-Ray's slopemt examples
# use it) and aoi render as POV-Ray 3.7's renders of the same files, made
# here, at 80 x 60: mae 0, 0.001 for the rotated sphere with altitude (a
# few pixels at its rim), and 0.014 for the texture_map (the bands'
# edges), within 0.002 and 0.03.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
i=0
for body in \
	'sphere { 0, 1.5 pigment { slope y colour_map { [0 rgb <1,0,0>] [1 rgb 1] } } rotate 90*z }' \
	'sphere { 0, 1.3 pigment { slope { <1, 1, 0>, 0.2, 0.9 altitude y*0.5, -1, 1 } colour_map { [0 rgb <0,0,1>] [1 rgb 1] } } rotate 30*z }' \
	'sphere { 0, 1.3 pigment { aoi colour_map { [0.5 rgb <1,0,0>] [1 rgb 1] } } scale <1.5, 1, 1> }' \
	'sphere { 0, 1.3 texture { slope { -y*3, 0, 0.5 altitude y, -1, 1 } texture_map { [0.45 pigment { rgb <0,1,0> }] [0.55 pigment { rgb <0.7,0.6,0.5> }] [0.65 pigment { rgb 0.6 }] } } }'; do
	i=$((i + 1))
	cat >"$TEST_TMP/s$i.pov" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -5> look_at 0 angle 50 }
#default { finish { ambient 1 diffuse 0 } }
plane { y, -1.5 pigment { aoi colour_map { [0 rgb 0] [1 rgb <0,1,0>] } } }
$body
SCENE
	tol=0.002
	case $body in *texture_map*) tol=0.03 ;; esac
	povray_match "s$i" 80 60 $tol
done
exit 0
