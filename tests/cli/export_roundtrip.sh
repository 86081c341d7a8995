# shellcheck shell=bash source-path=SCRIPTDIR
# A scene of the features cscene and POV-Ray share reads back from its own
# export as the same scene: --dump-scene of the export equals --dump-scene
# of the original, numbers within 1e-9 (relative, for large ones).  Glass
# curves, cosine_waves and caustic casters are approximated in the export
# and so are left out here.
. "$(dirname "$0")/lib.sh"
cat >"$TEST_TMP/common.csc" <<'SCENE'
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 7 adc_bailout 0.01 ambient_light rgb 0.8 }
background { rgb <0.1, 0.2, 0.3> }
camera { location <1, 2, -8> look_at <0, 0.5, 0> right x*image_width/image_height angle 50 }
light_source { <-5, 8, -6> color rgb <1, 0.9, 0.8> }
light_source { <5, 8, -6> color rgb 0.5 spotlight point_at 0 radius 20 falloff 30 tightness 5
               fade_distance 8 fade_power 2 }
light_source { <0, 6, 0> color rgb 0.3 cylinder point_at <0, 0, 0.5> }
light_source { <0, 10, -10> color rgb 0.2 parallel point_at 0 shadowless }
light_source { <3, 4, -3> color rgb 0.3 area_light x, z, 3, 3 adaptive 1 jitter circular orient
               looks_like { sphere { 0, 0.2 pigment { rgb 1 } } } }
#declare T = texture { pigment { rgb <0.8, 0.6, 0.4> } finish { phong 0.5 specular 0.2 } }
plane { y, -1 pigment { checker rgb 1, rgb 0.2 scale 0.5 rotate 10*y } normal { bumps 0.3 scale 0.2 } }
sphere { <-3, 0, 0>, 0.5 texture { T } scale <1, 1.5, 1> rotate 20*y }
box { -0.4, 0.4 texture { pigment { gradient y colour_map { [0 rgb 0] [0.5 rgb x] [1 rgbft <1, 1, 1, 0.1, 0.2>] }
                                    frequency 2 phase 0.1 sine_wave scale 0.3 } }
      rotate <10, 30, 0> translate <-2, 0, 0> }
cylinder { 0, y, 0.3 open texture { pigment { marble turbulence 0.6 octaves 4 omega 0.6 lambda 2.5 } }
           translate -x }
cone { 0, 0.4, y, 0.1 pigment { hexagon rgb 1, rgb 0.5, rgb <0, 0, 1> scale 0.1 }
       finish { ambient 0.2 diffuse 0.7 brilliance 1.5 } }
disc { <1, 0.5, 0>, -z, 0.4, 0.1 pigment { brick rgb 0.5, rgb x brick_size 0.1 mortar 0.01 } finish { diffuse 0.6, 0.3 } }
torus { 0.4, 0.1 pigment { wood } normal { wrinkles 0.5 scale 0.1 } rotate 90*x translate <2, 0.5, 0> }
triangle { <3, 0, 0>, <3.5, 0, 0>, <3, 0.5, 0> texture { T } }
smooth_triangle { <3, 1, 0>, <0, 0, -1>, <3.5, 1, 0>, <0.1, 0, -1>, <3, 1.5, 0>, <0, 0.1, -1> texture { T } }
polygon { 5, <0, 0>, <0.5, 0>, <0.5, 0.5>, <0, 0.5>, <0, 0> texture { T } translate <-3, 1.5, 0> }
mesh { triangle { <0, 0, 0>, <0.5, 0, 0>, <0, 0.5, 0> } triangle { <0, 0, 0>, <0, 0.5, 0>, <-0.5, 0, 0> }
       texture { T } translate <-2, 1.5, 0> }
mesh2 {
	vertex_vectors { 4, <0, 0, 0>, <0.5, 0, 0>, <0, 0.5, 0>, <0, 0, 0.5> }
	normal_vectors { 4, <0, 0, -1>, <1, 0, -1>, <0, 1, -1>, <1, 1, 1> }
	texture_list { 2, texture { pigment { rgb x } }, texture { pigment { bozo scale 0.2 } } }
	face_indices { 4, <0, 1, 2>, 0, <0, 1, 3>, <0, 2, 3>, 1, <1, 2, 3> }
	normal_indices { 4, <0, 1, 2>, <0, 1, 3>, <0, 2, 3>, <1, 2, 3> }
	inside_vector z
	texture { T }
	matrix <1, 0, 0, 0, 1, 0, 0.2, 0, 1, -1, 1.5, 0>
}
prism { linear_spline linear_sweep 0, 0.5, 4, <0, 0>, <0.5, 0>, <0.25, 0.4>, <0, 0>
        texture { T } translate <0, 1.5, 0> }
prism { quadratic_spline conic_sweep 0.2, 1, 6, <-0.3, 0>, <0, 0.3>, <0.3, 0>, <0, -0.3>, <-0.3, 0>, <0, 0.3>
        open texture { T } translate <1, 1.5, 0> }
lathe { cubic_spline 5, <0.1, 0>, <0.4, 0.2>, <0.3, 0.5>, <0.35, 0.8>, <0.1, 1> texture { T } translate <-1, 3, 0> }
sor { 5, <0.1, 0>, <0.4, 0.2>, <0.3, 0.5>, <0.35, 0.8>, <0.1, 1> open texture { T } translate <1, 3, 0> }
union { sphere { 0, 0.3 } box { -0.2, 0.2 translate x*0.3 pigment { rgb y } } texture { T } translate <2, 3, 0> }
merge { sphere { 0, 0.3 } sphere { x*0.3, 0.2 } pigment { rgb <1, 1, 0.5> } interior { ior 1.3 dispersion 1.01 fade_distance 1 fade_power 2 fade_colour rgb <0.5, 0.8, 1> } translate <3, 3, 0> }
intersection { sphere { 0, 0.3 } box { -0.2, 0.2 } inverse texture { T } translate <-3, 4, 0> }
difference { box { -0.3, 0.3 } sphere { 0, 0.35 texture { pigment { rgb y } } } texture { T } rotate 45*y translate <-2, 4, 0> }
union { difference { sphere { 0, 0.3 } cylinder { -z, z, 0.1 } }
        intersection { sphere { x*0.4, 0.3 } sphere { x*0.6, 0.3 } }
        texture { T } scale 1.2 translate <0, 4, 0> no_shadow }
sphere { 0, 0.2 translate x texture { T scale 3 } transform { scale 2 translate <2, 4, 0> } hollow no_reflection double_illuminate }
sphere { 0, 0.2 texture { T } translate <3, 4, 0> no_image }
SCENE

run --dump-scene -W 64 -H 48 "$TEST_TMP/common.csc"
expect_status 0
mv "$TEST_TMP/stdout" "$TEST_TMP/original.dump"
run -q -W 64 -H 48 --export-pov "$TEST_TMP/common.pov" "$TEST_TMP/common.csc"
expect_status 0
run --dump-scene -W 64 -H 48 "$TEST_TMP/common.pov"
expect_status 0
mv "$TEST_TMP/stdout" "$TEST_TMP/export.dump"

# Token by token; numbers (the dump prints %.6g) may differ by 1e-9.
awk -v tol=1e-9 '
function tokens(line, arr) { gsub(/[<>,()"]/, " ", line); return split(line, arr) }
function isnum(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
NR == FNR { a[FNR] = $0; na = FNR; next }
{
	nb = FNR
	if (FNR > na) { print "export has more lines, from line " FNR ": " $0; bad = 1; exit }
	n = tokens(a[FNR], x); m = tokens($0, y)
	same = n == m
	for (i = 1; same && i <= n; i++) {
		if (isnum(x[i]) && isnum(y[i])) {
			d = x[i] - y[i]; d = d < 0 ? -d : d
			s = x[i] < 0 ? -x[i] : x[i]
			if (d > tol * (s > 1 ? s : 1)) same = 0
		} else if (x[i] != y[i]) same = 0
	}
	if (!same) { print "line " FNR " differs:\n  original: " a[FNR] "\n  export:   " $0; bad = 1 }
}
END { if (!bad && nb != na) { print "export has fewer lines"; bad = 1 } exit bad }
' "$TEST_TMP/original.dump" "$TEST_TMP/export.dump" || exit 1
exit 0
