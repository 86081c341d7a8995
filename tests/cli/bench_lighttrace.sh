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
#    same in grey within 2 %;
#  - perturbed normals (issue 21: the pool's water is a plane with a wave
#    normal): a slab n = 1.33 under a vertical beam whose top's normal is
#    tilted 63.4 degrees (slope 2) by one long cosine wave at its steepest
#    (a constant tilt over the image), its bottom flat.  The beam crosses
#    every horizontal plane uniformly, so the floor gets T1 T2 of it
#    (Fresnel at the tilted top and at the flat bottom; the top's mirror
#    image of the vertical beam and the internal round trip, totally
#    reflected at the top, would turn into the surface, which both passes
#    forbid) whatever direction the tilt bends it to: seen from under the
#    slab by the light tracer's camera connection and by cscene's light
#    pass, and from above through the slab (the camera path's T1 T2 too)
#    by the photon map and cscene's eye pass; tracer within 1.2 %, cscene
#    within 0.3 % and, seen through the slab (T varies over the probe),
#    0.8 %.  Ignoring the tilt is 6 and 13 % off; cscene's view fitting
#    (importance.c) followed its probes on the geometric normal and got
#    20 % too much through the slab.
. "$(dirname "$0")/lib.sh"
lt=$(dirname "$CSCENE")/bench/lighttrace	# built by make test-programs
[ -x "$lt" ] || { echo "$lt is not built"; exit 1; }
fail() { echo "$*"; exit 1; }
# within A B TOL: |A/B - 1| <= TOL
within() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a / b - 1; exit !(d <= t && -d <= t) }'; }
probe() {	# PROBE_OUTPUT WHICH: the red mean of "probe WHICH ..."
	awk -v w="$2" '$1 == "probe" && $2 == w { print $5 }' "$1"
}

# In the sanitizer pass the tracer shoots a twentieth of its particles and
# its own tolerances are left to the plain pass (they need its counts);
# cscene's images and their checks are the same in both passes.
if sanitized; then part=20; else part=1; fi
n() { awk -v n="$1" -v p="$part" 'BEGIN { print n / p }'; }
tracer_within() { sanitized || within "$@"; }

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
	"$lt" -W 48 -H 36 -n "$(n 2e6)" --direct --probe "$region" --compare eye.exr \
		-o floor.exr floor.csc >probe.txt 2>"$TEST_TMP/stderr" || die "lighttrace failed on the floor"
	a=$(probe probe.txt image) b=$(probe probe.txt compare)
	tracer_within "$a" "$b" 0.01 || fail "floor, pixels $region: light tracer $a, eye pass $b"
done
noise=$("$IMGDIFF" --metric mse --tol 1e9 floor.n2.exr floor.exr | awk '{ print $4 }')
diff=$("$IMGDIFF" --metric mse --tol 1e9 floor.exr eye.exr | awk '{ print $4 }')
sanitized || awk -v d="$diff" -v n="$noise" 'BEGIN { exit !(d < 2 * n) }' ||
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
"$lt" -W 64 -H 48 -n "$(n 2e6)" --probe 26,22,38,28 -o slab.exr slab.csc >probe.txt \
	2>"$TEST_TMP/stderr" || die "lighttrace failed on the slab"
a=$(probe probe.txt image)
expect=$(awk 'BEGIN { pi = atan2(0, -1); c = cos(pi / 6); n = 1.5; s = 0.5 / n
	ct = sqrt(1 - s * s); rs = (c - n * ct) / (c + n * ct); rp = (n * c - ct) / (n * c + ct)
	r = (rs * rs + rp * rp) / 2; print 0.6 * c * (1 - r) / (1 + r) }')
tracer_within "$a" "$expect" 0.015 || fail "slab: the floor in its shadow $a, expected $expect"
"$lt" -W 64 -H 48 -n "$(n 2e5)" --probe 0,0,64,8 -o lit.exr slab.csc >probe.txt \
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
"$lt" -W 48 -H 36 -n "$(n 4e6)" --ppm --passes 16 --probe 8,6,40,30 -o water.exr water.csc >probe.txt \
	2>"$TEST_TMP/stderr" || die "lighttrace failed on the water"
a=$(probe probe.txt image)
tracer_within "$a" "$expect" 0.015 || fail "water: the floor under it $a, expected $expect"
"$lt" -W 48 -H 36 -n "$(n 4e6)" --ppm --passes 16 -D Dispersive=1 --probe 8,6,40,30 -o water.exr \
	water.csc >probe.txt 2>"$TEST_TMP/stderr" || die "lighttrace failed on the dispersive water"
a=$(awk '$1 == "probe" && $2 == "image" { print ($5 + $6 + $7) / 3 }' probe.txt)
tracer_within "$a" "$expect" 0.02 || fail "dispersive water: the floor under it $a (grey), expected $expect"
cat >tilt.csc <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1 }
#ifdef (Below) camera { location <0, 0.9, 0> look_at <0, 0, 0> sky <0, 0, 1> angle 90 }
#else camera { location <0, 6, 0> look_at <0, 0, 0> sky <0, 0, 1> angle 16 } #end
light_source { <0, 5, 0> color rgb 1 parallel point_at <0, 0, 0> }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.6 } }
#declare L = 400;	// h = L / pi cos(2 pi x / L + 90): slope 2 at x = 0
#declare Water = texture { pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0 1 fresnel on } conserve_energy } }
intersection {
  box { <-4, 1, -4>, <4, 2, 4> texture { Water } }
  plane { y, 1.2 texture { Water normal { cosine_waves { wave x, L / pi, L, 90 } } } }
  interior { ior 1.33 }
  photons { target refraction on reflection on }
}
EOF
# the floor under the slab, then seen through it (times the camera's T1 T2)
read -r below above <<<"$(awk 'function fres(c, n1, n2,   s, ct, rs, rp) {
		s = sqrt(1 - c * c) * n1 / n2; if (s >= 1) return 1; ct = sqrt(1 - s * s)
		rs = (n1 * c - n2 * ct) / (n1 * c + n2 * ct); rp = (n2 * c - n1 * ct) / (n2 * c + n1 * ct)
		return (rs * rs + rp * rp) / 2 }
	# d refracted (e = n1 / n2) or mirrored (e = 0) at unit normal n into
	# X, Y; returns the cosine of incidence
	function bend(dx, dy, nx, ny, e,   c, k) { c = -(dx * nx + dy * ny)
		if (c < 0) { nx = -nx; ny = -ny; c = -c }
		k = e ? e * c - sqrt(1 - e * e * (1 - c * c)) : 2 * c; e = e ? e : 1
		X = e * dx + k * nx; Y = e * dy + k * ny; return c }
	BEGIN { n = 1.33; tx = 2 / sqrt(5); ty = 1 / sqrt(5)
		t1 = 1 - fres(bend(0, -1, tx, ty, 1 / n), 1, n); ax = X; ay = Y
		t2 = 1 - fres(bend(ax, ay, 0, 1, n), n, 1)
		r2 = fres(bend(ax, ay, 0, 1, 0), n, 1)
		c = bend(X, Y, tx, ty, 0); r3 = Y < 0 ? fres(c, n, 1) : 0	# not up through the top
		t4 = 1 - fres(bend(X, Y, 0, 1, n), n, 1)
		e = 0.6 * (t1 * t2 + t1 * r2 * r3 * t4); print e, e * t1 * t2 }')"
run -q -W 48 -H 36 --no-aa --samples 4 -D Below=1 -o tilt_cs.exr tilt.csc
expect_status 0
"$lt" -W 48 -H 36 -n "$(n 4e6)" -D Below=1 --probe 8,6,40,30 --compare tilt_cs.exr -o tilt.exr tilt.csc \
	>probe.txt 2>"$TEST_TMP/stderr" || die "lighttrace failed under the tilted slab"
a=$(probe probe.txt image) b=$(probe probe.txt compare)
tracer_within "$a" "$below" 0.012 || fail "tilted slab, floor under it: light tracer $a, expected $below"
within "$b" "$below" 0.003 || fail "tilted slab, floor under it: cscene $b, expected $below"
run -q -W 48 -H 36 --no-aa --samples 4 -o tilt_cs.exr tilt.csc
expect_status 0
"$lt" -W 48 -H 36 -n "$(n 4e6)" --ppm --passes 16 --probe 8,6,40,30 --compare tilt_cs.exr -o tilt.exr \
	tilt.csc >probe.txt 2>"$TEST_TMP/stderr" || die "lighttrace failed over the tilted slab"
a=$(probe probe.txt image) b=$(probe probe.txt compare)
tracer_within "$a" "$above" 0.012 || fail "tilted slab, floor through it: photon map $a, expected $above"
within "$b" "$above" 0.008 || fail "tilted slab, floor through it: cscene $b, expected $above"
exit 0
