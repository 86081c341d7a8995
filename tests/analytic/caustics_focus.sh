# Issue 19: a focus smaller than a pixel must keep its power in its pixel.
# The ball lens of caustics_lens.csc at 31 x 31 (a pixel 3/31 wide) has
# its paraxial focus at a pixel's centre; from geometric optics with
# Fresnel (rays at height h land at radius rho(h), each ring's power
# T(h) 2 pi h dh, the share of its circle inside the pixel's square) that
# pixel's value is 0.8398 / (3/31)^2 = 89.7.  With 16 jittered samples
# the pixel must be within 6 % of it at S and S/2, no worse at S/2.
# Before the view grid's finer points (viewgrid.h) it was 31.6 at every
# density: each point went bilinearly into the view texels around it and
# was read back bilinearly, spreading the focus over 3 x 3 pixels.  Under
# adaptive anti-aliasing (the default) the pixel's four corners see the
# focus's tent alike, by its foot only, and were not split: 21.2 (-76 %);
# a corner that sees a sub-pixel focus that matters now splits its
# squares (render.c focus_matters), and the pixel must be within 7 %.
. "$(dirname "$0")/common.bash"
pixdump=$(dirname "$IMGDIFF")/pixdump
want=$(awk 'function asin(x) { return atan2(x, sqrt(1 - x * x)) }
	function acos(x) { return atan2(sqrt(1 - x * x), x) }
	function refl(ci, n,   st, ct, rs, rp) {	# unpolarised, 1 to n
		st = sqrt(1 - ci * ci) / n; ct = sqrt(1 - st * st)
		rs = (ci - n * ct) / (ci + n * ct); rp = (n * ci - ct) / (n * ci + ct)
		return (rs * rs + rp * rp) / 2 }
	BEGIN { pi = atan2(0, -1); n = 1.5; a = 1.5 / 31; N = 20000
		for (i = 0; i < N; i++) {
			h = (i + 0.5) / N; ti = asin(h); tt = asin(h / n)
			t = (1 - refl(sqrt(1 - h * h), n)) ^ 2
			p2 = ti + pi - 2 * tt; d = 2 * (ti - tt)	# exit point, deviation
			rho = sin(p2) - sin(d) / cos(d) * (1.5 + cos(p2))
			rho = rho < 0 ? -rho : rho
			f = rho <= a ? 1 : rho >= a * sqrt(2) ? 0 : 1 - 4 / pi * acos(a / rho)
			sum += 2 * pi * h * t * f / N }
		printf "%.4f", sum / (4 * a * a) }')
# sweep NAME TOLERANCE [cscene options...]
sweep() {
	local name=$1 tol=$2 prev= s got err
	shift 2
	for s in 0.008 0.004; do
		render "$name$s.exr" "$here/caustics_lens.csc" -W 31 -H 31 -j 2 \
			-D Spacing=$s "$@"
		got=$("$pixdump" "$TEST_TMP/$name$s.exr" | awk '$1 == 15 && $2 == 15 { print $3 }')
		err=$(awk -v g="$got" -v w="$want" 'BEGIN { printf "%.2f", 100 * (g - w) / w }')
		echo "$name, S = $s: focus pixel $got, geometric optics $want ($err %)"
		awk -v e="$err" -v p="$prev" -v t="$tol" 'BEGIN {
			a = e < 0 ? -e : e; b = p < 0 ? -p : p
			if (a > t) { print "more than " t " % off"; exit 1 }
			if (p != "" && a > b + 0.5) { print "worse at S/2"; exit 1 } }' || exit 1
		prev=$err
	done
}
sweep jittered 6 --no-aa --samples 16
sweep adaptive 7
