# The boxed and cylindrical patterns against POV-Ray 3.7 (1 at the centre,
# 0 from distance 1 on: the largest coordinate, the distance from y), each
# through a colour map on a self-lit plane, 80x60 without anti-aliasing.
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/bx.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -3> look_at 0 }
plane { z, 0 pigment { boxed scale 0.8 rotate z * 20 color_map { [0 rgb <0, 0, 1>] [1 rgb <1, 1, 0>] } }
  finish { ambient 1 diffuse 0 } translate -0.9 * x }
plane { z, -0.001 pigment { cylindrical scale 0.8 rotate 90 * x color_map { [0 rgb <0, 0.3, 0>] [1 rgb <1, 0, 0>] } }
  finish { ambient 1 diffuse 0 } clipped_by { box { <0, -2, -1>, <3, 2, 1> } } translate 0.2 * x }
POV
pov_match bx 80 60 0.01
exit 0
