# Focal blur against geometric optics (focal_blur.csc): a disc of image
# radius s (a sphere of radius 0.1 at depth 10: s = tan asin 0.01) seen
# through a lens focused at depth 5 spreads over the blur circle of
# radius c = (A / 4) |1/5 - 1/10| = 0.05 for A = 2, so the power within
# rho is the disc's, pi s^2 (radiance 1), times the mean over its points of
# the blur circle's share inside rho (two circles' overlap, integrated
# below); the power is conserved.  Focused at its own depth, the disc
# stays sharp: the same image as without a lens.  Measured: errors
# +0.6 to +0.9 % at rho = 0.02, 0.035, 0.05, 0.07 (400 lens samples a
# pixel); a blur circle 5 % too wide or narrow is off by 10 % at 0.02;
# in focus the image is the sharp one exactly (mrse 0).
. "$(dirname "$0")/common.bash"
encircled=$(dirname "$IMGDIFF")/encircled
size=(-W 200 -H 200 --no-aa)
render sharp.exr "$here/focal_blur.csc" "${size[@]}"
render blur.exr "$here/focal_blur.csc" "${size[@]}" -D A=2
render focus.exr "$here/focal_blur.csc" "${size[@]}" -D A=2 -D F=10
radii="0.02 0.035 0.05 0.07"
want=$(awk -v radii="$radii" '
function overlap(r1, r2, d,   a, b, k) {
	if (d >= r1 + r2) return 0
	if (d <= (r1 > r2 ? r1 - r2 : r2 - r1)) { k = r1 < r2 ? r1 : r2; return pi * k * k }
	a = (d * d + r1 * r1 - r2 * r2) / (2 * d * r1)
	b = (d * d + r2 * r2 - r1 * r1) / (2 * d * r2)
	k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2)
	return r1 * r1 * acos(a) + r2 * r2 * acos(b) - 0.5 * sqrt(k)
}
function acos(x) { return atan2(sqrt(1 - x * x), x) }
BEGIN {
	pi = atan2(0, -1); s = 0.01 / sqrt(1 - 0.0001); c = 0.05; n = 4000
	total = pi * s * s
	m = split(radii, rho, " ")
	for (i = 1; i <= m; i++) {
		sum = 0
		for (j = 0; j < n; j++) {
			q = s * sqrt((j + 0.5) / n)
			sum += overlap(rho[i], c, q) / (pi * c * c)
		}
		printf "%s%.6g", (i > 1 ? "," : ""), total * sum / n
	}
}')
# shellcheck disable=SC2086
"$encircled" --span 1 --want "$want" --tol 0.02 "$TEST_TMP/blur.exr" $radii || {
	echo "the blur circle is not the thin lens's"; exit 1; }
same focus.exr sharp.exr mrse 2e-3
exit 0
