# looks_like against POV-Ray 3.7: the object is drawn (it was only kept in
# its light before), moved to the light before the modifiers written
# after it (a declared bulb scaled and moved, a box given a texture and
# turned about the origin), casting no shadow.  POV-Ray's render and
# cscene's are equal at 96x72 (mean absolute difference 0).
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/looks.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -6> look_at <0, 1, 0> angle 50 }
#declare Bulb = sphere { 0, 0.3 pigment { rgb <1, 0.8, 0.3> } finish { ambient 1 diffuse 0 } }
light_source { <-1.5, 1.5, 0> rgb 1 looks_like { Bulb scale <2, 1, 1> translate y * 0.5 } }
light_source { <1.5, 1.5, 0> rgb 0.6 looks_like { box { -0.25, 0.25 } pigment { rgb <0.3, 0.5, 1> } finish { ambient 1 diffuse 0 } rotate y * 45 } }
plane { y, 0 pigment { checker rgb 1 rgb 0.4 } }
sphere { <0, 0.7, 1>, 0.7 pigment { rgb 0.8 } }
POV
pov_match looks 96 72 0.002
