# shellcheck shell=bash source-path=SCRIPTDIR
# spiral2 (POV-Ray's spiral2_pattern: the triangle waves of the distance
# from z and of spiral1's value, summed, then the spirals' default
# triangle wave) renders as POV-Ray 3.7's renders of the same files, made
# here: a pigment with a colour map, another wave type, and a normal.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
head='#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 angle 60 }
light_source { <-5, 10, -10> rgb 1 }
background { rgb 0.1 }'
i=0
for body in \
	'plane { z, 0 pigment { spiral2 5 colour_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } scale 1.3 } finish { ambient 1 diffuse 0 } }' \
	'sphere { 0, 1.5 pigment { spiral2 3 ramp_wave rotate <30, 20, 0> } }' \
	'plane { z, 0 pigment { rgb 1 } normal { spiral2 4 0.8 scale 0.5 } }'; do
	i=$((i + 1))
	printf '%s\n%s\n' "$head" "$body" >"$TEST_TMP/s$i.pov"
	povray_match "s$i" 80 60 0.005
done
exit 0
