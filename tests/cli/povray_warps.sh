# shellcheck shell=bash source-path=SCRIPTDIR
# warp { repeat | cylindrical | spherical | toroidal | planar } and a
# turbulence warp after a transform render as POV-Ray 3.7's renders of the
# same files, made here: the warps apply last written first, each after
# the transforms written after it; the entries of a block pattern, a
# pigment_map, average and a normal_map are evaluated at the point the
# warps and transforms moved (those before the map too), as POV-Ray hands
# them its warped point.  All match to the pixel (mae 0 at 80 x 60), the
# turbulence warp too: its noise is POV-Ray's.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
i=0
for pat in \
	'gradient x colour_map { [0 rgb <1,0,0>] [1 rgb 1] } warp { repeat x * 0.5 flip y } scale 2' \
	'checker rgb <1,0,0> rgb 1 scale 0.2 warp { repeat y * 0.7 offset <0.3, 0, 0.1> } rotate 20*z' \
	'checker rgb <0,0,1> rgb 1 scale <0.125, 0.25, 1> warp { cylindrical }' \
	'checker rgb <0,0,1> rgb 1 scale <0.1, 0.1, 1> warp { spherical orientation y dist_exp 1 }' \
	'checker rgb <0,0,1> rgb 1 scale <0.125, 0.125, 1> warp { toroidal major_radius 0.7 }' \
	'gradient x colour_map { [0 rgb 0] [1 rgb <0,1,0>] } warp { planar <0, 1, 0>, 0.3 } scale 0.5' \
	'checker rgb <1,0.5,0> rgb 0 scale 0.3 rotate 30*z warp { turbulence 0.2 octaves 3 } scale 1.5' \
	'checker pigment { checker rgb 1 rgb 0 scale 0.2 } pigment { gradient x } scale 0.5 rotate 20*z warp { turbulence 0.2 }' \
	'gradient x scale 2 pigment_map { [0 checker rgb 1 rgb 0 scale 0.2] [1 rgb <1,0,0>] } warp { repeat x * 0.7 } rotate 10*z' \
	'average pigment_map { [1 gradient x scale 0.3] [2 checker rgb <0,0,1> rgb 1 scale 0.2] } warp { turbulence 0.4 } scale 0.8'; do
	i=$((i + 1))
	cat >"$TEST_TMP/w$i.pov" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 }
#default { finish { ambient 1 diffuse 0 } }
sphere { 0, 1.3 pigment { $pat } rotate <20, 10, 0> }
SCENE
	povray_match "w$i" 80 60 0.001
done
# a normal_map's entries see the warped point too
cat >"$TEST_TMP/n.pov" <<'SCENE'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 }
light_source { <-5, 10, -10> rgb 1 }
plane { z, 0 pigment { rgb 1 } normal { gradient x scale 0.5 normal_map { [0 bumps 1 scale 0.1] [1 checker 0.5 scale 0.3] } rotate 10*z warp { turbulence 0.3 } } }
SCENE
povray_match n 80 60 0.001
exit 0
