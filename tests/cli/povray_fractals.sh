# shellcheck shell=bash source-path=SCRIPTDIR
# The fractal patterns render as POV-Ray 3.7's renders of the same files,
# made here: mandel with exponents 3 and 5 (3 by POV-Ray's formula, 5 by
# its binomial sum), julia, the four magnets (formulas 1 and 2, mandel
# and julia forms), and interior and exterior colourings of every kind of
# formula, on a plane seen straight on.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
i=0
for pat in 'mandel 20 exponent 3 interior 1, 0.5 exterior 5, 0.01' \
	'mandel 20 exponent 5 exterior 6, 0.05' \
	'julia <-0.5, 0.5> 10 exponent 4 interior 4, 3' \
	'magnet 2 mandel 30 interior 1, 2000 translate x' \
	'magnet 1 julia <0.2, 0.5>, 30 exterior 2, 1' \
	'magnet 1 mandel 50 interior 1, 200 exterior 5, 1 scale 2' \
	'magnet 2 julia <1.5, 0.5>, 30 interior 6, 2 exterior 3, 0.5'; do
	i=$((i + 1))
	cat >"$TEST_TMP/f$i.pov" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <0, 0, -5> look_at 0 right x*4 up y*3 }
plane { z, 0 pigment { $pat colour_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } }
	finish { ambient 1 diffuse 0 } }
SCENE
	povray_match "f$i" 32 24 0.001
done
exit 0
