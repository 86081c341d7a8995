# shellcheck shell=bash source-path=SCRIPTDIR
# planar, spherical, quilted (with and without control0/control1) and
# spiral1 (its default triangle_wave, and ramp_wave), mandel and cells
# (with and without turbulence) render as POV-Ray 3.7's renders of the same
# files, made here: mae 0 for the first four, mandel and cells, 5e-5 for
# the spirals (measured at 64 x 48).
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
i=0
for pat in "planar scale 2" "spherical scale 2" "quilted scale 0.7" \
	"quilted control0 0.2 control1 0.9 scale 0.7" "spiral1 3" \
	"spiral1 5 ramp_wave rotate 30*x" "mandel 25 translate 0.5*x scale 0.8" \
	"cells scale 0.3" "cells turbulence 0.4 scale 0.5 translate -0.2*y"; do
	i=$((i + 1))
	cat >"$TEST_TMP/p$i.pov" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 }
#default { finish { ambient 1 diffuse 0 } }
plane { z, 0 pigment { $pat colour_map { [0 rgb 0] [1 rgb 1] } } rotate <20, 10, 0> }
SCENE
	povray_match "p$i" 64 48 0.001
done
exit 0
