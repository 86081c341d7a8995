#!/bin/sh
# Functions as patterns, held up to POV-Ray's render of the same scene: a
# pigment { function { ... } colour_map } of an expression, one of a
# declared function calling another, and a pattern function rescaled.
. "$(dirname "$0")/pov_lib.sh"

cat >"$TEST_TMP/fnpat.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -3> look_at 0 }
#declare Ring = function(a, b) { sqrt(a*a + b*b) }
#declare Waves = function { abs(sin(Ring(x, y) * 6)) * (y > -0.5) }
#declare Grad = function { pattern { gradient x scale 0.5 } }
plane { z, 0
	pigment { function { Waves(x, y, z) * 0.7 + Grad(x, y, z) * 0.3 }
		  color_map { [0 rgb <1, 0.2, 0>] [0.5 rgb <0, 1, 0.3>] [1 rgb <0, 0, 1>] } }
	finish { ambient 1 diffuse 0 } }
POV
pov_match fnpat 80 60 0.01
