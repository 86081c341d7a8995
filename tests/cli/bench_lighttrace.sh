# shellcheck shell=bash source-path=SCRIPTDIR
# bench/lighttrace, the benchmarks' independent caustics reference, against
# closed forms (bench/README.md, "References"):
#  - a diffuse floor under a point light and a fading point light, every
#    particle splatted (--direct), equals the eye pass's direct light: the
#    power convention (no 1/r^2 without fade), the fade, the camera
#    connection and its pixel Jacobian (region means within 1 %, and the
#    difference to cscene no larger than the tracer's own noise);
#  - a glass slab (n = 1.5) under a parallel beam 30 degrees off vertical:
#    the floor in its shadow gets (1 - R)/(1 + R) of the beam (R the
#    unpolarised Fresnel reflectance at 30 degrees, internal reflections
#    summed), i.e. 0.6 cos 30 (1 - R)/(1 + R) in the image, within 1.5 %;
#    the directly lit floor gets no caustic;
#  - the photon map (--ppm) of a floor under flat water (n = 1.33, a box
#    whose top is the surface) under the same beam, seen from above
#    through the water: 0.6 cos 30 (1 - R(30)) (1 - R(c)) in the image
#    (R(c) the camera's Fresnel reflectance, c its angle at the image's
#    centre), within 1.5 %; with the dispersive "water" of glass.inc, the
#    same in grey within 2 %.
. "$(dirname "$0")/lib.sh"
lt=$(dirname "$CSCENE")/bench/lighttrace	# built by make test-programs
[ -x "$lt" ] || { echo "$lt is not built"; exit 1; }
fail() { echo "$*"; exit 1; }
# within A B TOL: |A/B - 1| <= TOL
within() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a / b - 1; exit !(d <= t && -d <= t) }'; }
probe() {	# PROBE_OUTPUT WHICH: the red mean of "probe WHICH ..."
	awk -v w="$2" '$1 == "probe" && $2 == w { print $5 }' "$1"
}

cd "$TEST_TMP" || exit 1
cat >floor.csc <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -4> look_at <0, 0, 0> angle 50 }
light_source { <1, 2, 0> color rgb <1, 0.8, 0.6> }
light_source { <-2, 1.5, 1> color rgb 0.7 fade_distance 1 fade_power 2 }
plane { y, 0 pigment { rgb <0.9, 0.7, 0.5> } finish { ambient 0 diffuse 0.7 } }
EOF
run -q -W 48 -H 36 --no-aa --samples 4 -o eye.exr floor.csc
expect_status 0
for region in 0,15,48,36 0,0,24,18; do
	"$lt" -W 48 -H 36 -n 2e6 --direct --probe "$region" --compare eye.exr \
		-o floor.exr floor.csc >probe.txt 2>"$TEST_TMP/stderr" || die "lighttrace failed on the floor"
	a=$(probe probe.txt image) b=$(probe probe.txt compare)
	within "$a" "$b" 0.01 || fail "floor, pixels $region: light tracer $a, eye pass $b"
done
noise=$("$IMGDIFF" --metric mse --tol 1e9 floor.n2.exr floor.exr | awk '{ print $4 }')
diff=$("$IMGDIFF" --metric mse --tol 1e9 floor.exr eye.exr | awk '{ print $4 }')
awk -v d="$diff" -v n="$noise" 'BEGIN { exit !(d < 2 * n) }' ||
	fail "floor: mse against the eye pass $diff, the tracer's own noise $noise"

cat >slab.csc <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <1.2, 1.2, -3> look_at <1.2, 0, 0> angle 40 }
light_source { <-1.732, 3, 0> color rgb 1 parallel point_at <0, 0, 0> }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.6 } }
box { <-0.6, 2, -0.6>, <0.6, 2.2, 0.6>
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 }
  photons { target refraction on reflection on }
}
EOF
"$lt" -W 64 -H 48 -n 2e6 --probe 26,22,38,28 -o slab.exr slab.csc >probe.txt \
	2>"$TEST_TMP/stderr" || die "lighttrace failed on the slab"
a=$(probe probe.txt image)
expect=$(awk 'BEGIN { pi = atan2(0, -1); c = cos(pi / 6); n = 1.5; s = 0.5 / n
	ct = sqrt(1 - s * s); rs = (c - n * ct) / (c + n * ct); rp = (n * c - ct) / (n * c + ct)
	r = (rs * rs + rp * rp) / 2; print 0.6 * c * (1 - r) / (1 + r) }')
within "$a" "$expect" 0.015 || fail "slab: the floor in its shadow $a, expected $expect"
"$lt" -W 64 -H 48 -n 2e5 --probe 0,0,64,8 -o lit.exr slab.csc >probe.txt \
	2>"$TEST_TMP/stderr" || die "lighttrace failed on the slab"
awk -v a="$(probe probe.txt image)" 'BEGIN { exit !(a == 0) }' ||
	fail "slab: the directly lit floor has caustic light $(probe probe.txt image)"
cat >water.csc <<'EOF'
#version 3.7;
#include "glass.inc"
global_settings { assumed_gamma 1 }
camera { location <0, 4, -0.8> look_at <0, 0, 0> angle 30 }
light_source { <-1.732, 3, 0> color rgb 1 parallel point_at <0, 0, 0> }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.6 } }
box { <-3, -0.5, -3>, <3, 1, 3>
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0 1 fresnel on } conserve_energy }
  #ifdef (Dispersive) interior { glass "water" } #else interior { ior 1.33 } #end
  photons { target refraction on reflection on }
}
EOF
expect=$(awk 'BEGIN { pi = atan2(0, -1); n = 1.33
	for (i = 0; i < 2; i++) { c = cos(i ? atan2(0.8, 4) : pi / 6); s = sqrt(1 - c * c) / n
		ct = sqrt(1 - s * s); rs = (c - n * ct) / (c + n * ct); rp = (n * c - ct) / (n * c + ct)
		t[i] = 1 - (rs * rs + rp * rp) / 2 }
	print 0.6 * cos(pi / 6) * t[0] * t[1] }')
"$lt" -W 48 -H 36 -n 4e6 --ppm --passes 16 --probe 8,6,40,30 -o water.exr water.csc >probe.txt \
	2>"$TEST_TMP/stderr" || die "lighttrace failed on the water"
a=$(probe probe.txt image)
within "$a" "$expect" 0.015 || fail "water: the floor under it $a, expected $expect"
"$lt" -W 48 -H 36 -n 4e6 --ppm --passes 16 -D Dispersive=1 --probe 8,6,40,30 -o water.exr \
	water.csc >probe.txt 2>"$TEST_TMP/stderr" || die "lighttrace failed on the dispersive water"
a=$(awk '$1 == "probe" && $2 == "image" { print ($5 + $6 + $7) / 3 }' probe.txt)
within "$a" "$expect" 0.02 || fail "dispersive water: the floor under it $a (grey), expected $expect"
exit 0
