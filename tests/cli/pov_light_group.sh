# light_group against POV-Ray 3.7: a group's lights light only its
# objects, which the scene's lights do not light, unless global_lights
# (a sphere under both a green group light and the scene's blue one);
# objects outside every group see only the scene's light.  Equal to
# POV-Ray's render at 96x72 (mean absolute difference 0).
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/group.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -5> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 5, -3> rgb <0.6, 0.6, 1> }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } }
light_group {
  light_source { <3, 4, -4> rgb <1, 0.5, 0.2> }
  sphere { <-0.8, 0.6, 0>, 0.6 pigment { rgb 1 } }
  box { <0.2, 0, -0.4>, <1.2, 1, 0.4> pigment { rgb <0.5, 1, 0.5> } }
}
light_group {
  light_source { <0, 5, -5> rgb <0.3, 1, 0.3> }
  sphere { <0, 0.3, -1.5>, 0.3 pigment { rgb 1 } }
  global_lights on
}
sphere { <1.8, 0.4, -0.5>, 0.4 pigment { rgb 1 } }
POV
pov_match group 96 72 0.002
