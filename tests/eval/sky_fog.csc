// sky_sphere and fog as --dump-scene shows them: a later sky_sphere
// replaces an earlier one, every fog is kept, fog's transforms turn its up
// (made unit), octaves are held to 1..10 as in patterns.  POV-Ray 3.7
// renders the same scene with these settings (tests/cli/pov_sky_fog.sh).
sky_sphere { pigment { rgb 1 } }
sky_sphere {
  pigment { gradient y color_map { [0 rgb <1, 0.9, 0.7>] [1 rgb <0, 0, 0.4>] } }
  pigment { rgbt <1, 1, 1, 0.5> }
  emission 0.8
  rotate x * 90
}
fog { distance 10 rgbf <0.5, 0.6, 0.7, 0.2> }
fog { fog_type 2 distance 3 color rgbt <1, 1, 1, 0.1> fog_offset 0.5 fog_alt 2
  up <0, 2, 0> rotate z * 90 turbulence <1, 2, 3> turb_depth 0.3 octaves 20
  omega 0.4 lambda 3 }
