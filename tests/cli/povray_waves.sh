# shellcheck shell=bash source-path=SCRIPTDIR
# global_settings { number_of_waves N }: waves and ripples from POV-Ray's
# first N wave sources render exactly as POV-Ray 3.7's (mae 0 measured for
# N = 10, 3 and 1 at 64 x 48).
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
for nw in 10 3 1; do
	for pat in waves ripples; do
		cat >"$TEST_TMP/w$nw$pat.pov" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1 number_of_waves $nw }
camera { location <0, 0, -4> look_at 0 }
#default { finish { ambient 1 diffuse 0 } }
plane { z, 0 pigment { $pat colour_map { [0 rgb 0] [1 rgb 1] } scale 0.5 } rotate <20, 10, 0> }
SCENE
		povray_match "w$nw$pat" 64 48 0.001
	done
done
exit 0
