# Focal blur against POV-Ray 3.7: three spheres at depths 3, 6 and 12 on
# a checkered floor, focused on the middle one, aperture 1.2 and 200
# blur samples (cscene takes them all; POV-Ray stops early by confidence
# and variance, and jitters its samples), 160x120 without anti-aliasing
# (measured: mae 0.0064; without the blur 0.085); the export keeps it.
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/fb.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.5, -6> look_at <0, 0.5, 0> angle 50
  aperture 1.2 focal_point <0, 0.5, 0> blur_samples 200 confidence 0.99 variance 1/10000 }
light_source { <3, 6, -5> rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
sphere { <-1.2, 0.5, -3>, 0.5 pigment { rgb <1, 0.4, 0.2> } }
sphere { <0, 0.5, 0>, 0.5 pigment { rgb <0.3, 0.9, 0.3> } }
sphere { <1.8, 0.5, 6>, 0.5 pigment { rgb <0.3, 0.4, 1> } }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 scale 0.5 } }
POV
pov_match fb 160 120 0.01
(cd "$TEST_TMP" && "$CSCENE" -q -W 80 -H 60 --export-pov back.pov fb.pov) ||
	die "export failed"
grep -q 'aperture 1.2' "$TEST_TMP/back.pov" || die "the export has no aperture"
exit 0
