# diffuse A, B against POV-Ray 3.7: B lights the side of a surface away
# from a light (backside illumination), without highlights, here on two
# discs lit from behind through no object; and brilliance applies to it.
# Equal to POV-Ray's render at 96x72 (mean absolute difference 0); with
# the second values dropped the difference is 0.085.
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/back.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> angle 45 }
light_source { <2, 4, 5> rgb 1 }
light_source { <-3, 2, -4> rgb 0.4 }
background { rgb <0.1, 0.1, 0.2> }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
disc { <0, 1.1, 0.3>, z, 1.1 pigment { rgb <1, 0.9, 0.7> } finish { diffuse 0.55, 0.45 specular 0.4 } }
sphere { <-0.6, 0.5, -0.6>, 0.4 pigment { rgb <0.2, 0.6, 1> } finish { diffuse 0.7, 0.2 brilliance 2 phong 0.5 } }
disc { <0.7, 0.6, -0.8>, <0.3, 0.2, 1>, 0.4 pigment { rgb <1, 0.5, 0.3> } finish { diffuse 0.6, 0.6 brilliance 1.5 } }
POV
pov_match back 96 72 0.002
