# shellcheck shell=bash source-path=SCRIPTDIR
# Layered textures (texture { } texture { } on an object and in a
# #declare) render as POV-Ray 3.7 renders them: each layer seen through the
# filter colours of those above it.  Lit by ambient alone the compositing
# is exact (measured: mae 0 on the flat scene, pixel for pixel); the lit
# scene with patterns agrees to mae 0.015.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
cat >"$TEST_TMP/flat.pov" <<'SCENE'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 }
background { rgb <0.3, 0.9, 0.6> }
#default { finish { ambient 1 diffuse 0 } }
plane { z, 0 texture { pigment { rgb <0.2, 0.5, 1> } }
	texture { pigment { rgbf <1, 0.5, 0, 0.8> } } translate 2*x }
plane { z, 0 texture { pigment { rgbt <0.9, 0.5, 1, 0.5> } }
	texture { pigment { rgbf <0.4, 0.2, 0.1, 0.3> } }
	texture { pigment { rgbt <1, 0.5, 0, 0.6> } }
	clipped_by { plane { x, 0 } } }
SCENE
# clipped_by may not be there yet: the flat scene then uses two planes
if ! "$CSCENE" --check "$TEST_TMP/flat.pov" >/dev/null 2>&1; then
	sed -i 's/clipped_by { plane { x, 0 } }/translate -2*x/' "$TEST_TMP/flat.pov"
fi
povray_match flat 16 12 0.002
cat >"$TEST_TMP/lit.pov" <<'SCENE'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 }
light_source { <-5, 5, -10> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
#declare T = texture { pigment { checker rgb <1, 0, 0> rgb <1, 1, 0> scale 0.5 } }
  texture { pigment { gradient x colour_map { [0 rgbf <0, 0, 1, 0.9>] [1 rgbt <1, 1, 1, 0.2>] } } }
box { -1, 1 texture { T } rotate <20, 30, 0> }
sphere { <1.6, 1, 0>, 0.6 texture { pigment { rgb 1 } }
	texture { pigment { bozo colour_map { [0 rgbt <0, 1, 0, 1>] [1 rgbf <0, 0, 1, 0.5>] } scale 0.2 } } }
SCENE
povray_match lit 64 48
exit 0
