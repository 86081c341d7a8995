# shellcheck shell=bash source-path=SCRIPTDIR
# The noise patterns render as POV-Ray 3.7's renders of the same files,
# made here, to the pixel: cscene's noise is POV-Ray's (render/noise.c).
# Each of noise_generator 1, 2 and 3 (in the pattern and in
# global_settings), turbulence with octaves, omega and lambda, marble,
# wood, agate, granite, wrinkles, dents, the bumps, dents and wrinkles
# normals, a turbulence warp, spiral1's turbulence (added to its value
# and, as POV-Ray 3.7 does, also warping its point) and f_noise3d as a
# function pattern: five scenes of four spheres.  mae 0 measured for all
# at 96 x 72 but the spirals' scene (1.5e-6).
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
i=0
while IFS='|' read -r global a b c d; do
	[ -n "$d" ] || continue
	i=$((i + 1))
	cat >"$TEST_TMP/n$i.pov" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1 $global }
camera { location <0, 0, -6> look_at 0 }
light_source { <3, 5, -6> rgb 1 }
#default { finish { ambient 0.4 diffuse 0.6 } }
#declare Noise3d = function { internal(76) }  // functions.inc's f_noise3d
sphere { <-1, 1, 0>, 0.95 texture { $a } rotate <20, 10, 0> }
sphere { <1, 1, 0>, 0.95 texture { $b } rotate <20, 10, 0> }
sphere { <-1, -1, 0>, 0.95 texture { $c } rotate <20, 10, 0> }
sphere { <1, -1, 0>, 0.95 texture { $d } rotate <20, 10, 0> }
SCENE
	povray_match "n$i" 96 72 0.001
done <<'LIST'
|pigment { bozo scale 0.3 }|pigment { bozo noise_generator 1 turbulence 0.6 octaves 3 omega 0.7 lambda 2.5 scale 0.4 }|pigment { granite noise_generator 1 scale 2 }|pigment { marble turbulence 0.8 octaves 4 noise_generator 3 scale 0.5 }
noise_generator 3|pigment { bozo turbulence 0.3 scale 0.4 }|pigment { granite scale 2 }|pigment { wrinkles noise_generator 2 scale 0.5 }|pigment { function { Noise3d(x * 3, y * 3, z * 3) } }
noise_generator 1|pigment { wood turbulence <0.1, 0.2, 0> scale 0.2 rotate 30*x }|pigment { agate agate_turb 0.6 scale 0.5 }|pigment { dents scale 0.4 }|pigment { function { Noise3d(x * 3, y * 3, z * 3) } }
|pigment { spiral1 3 turbulence 0.5 scale 0.5 }|pigment { spiral1 2 turbulence 0.3 octaves 3 noise_generator 3 }|pigment { granite noise_generator 3 scale 2 }|pigment { bozo turbulence 0.5 lambda 3 omega 0.4 octaves 8 scale 0.5 }
|pigment { checker rgb 1 rgb <1, 0, 0> scale 0.3 warp { turbulence 0.4 octaves 5 lambda 2.2 omega 0.6 } }|pigment { rgb 1 } normal { bumps 0.8 scale 0.2 }|pigment { rgb 1 } normal { dents 1.5 noise_generator 1 scale 0.3 }|pigment { rgb 1 } normal { wrinkles 0.7 scale 0.4 turbulence 0.3 }
LIST
[ "$i" -eq 5 ] || die "ran $i scenes, not 5"
exit 0
