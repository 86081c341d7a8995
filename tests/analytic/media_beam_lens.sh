# Issue 14: the cone behind a ball lens in haze (media_beam_lens.csc), as
# the light pass's beams light it, against geometric optics traced here
# (awk, with Fresnel) for the disc of light through the hole.  Each row of
# the side view (a plane across the axis) integrates to sigma_s times the
# power through the ball times exp(-0.05), to 4 %; the cone's rms radius
# sqrt(2 <x^2>) in the rows from the ball to y = -1.35 and from -1.65 on
# (within 1.5 times the marginal ray's radius: the light reflected twice
# inside the ball spreads wider) matches the traced rays' sqrt(<r^2>) to
# 8 % (the image's is wider by the pixels and kernels: +1.5 .. +6 %
# when written); and the axis is brightest
# within 2 % of the paraxial focal length 1.5 from the centre.  When
# written: rows within -3.6 .. +0.6 %, radii +6.5 % at most, brightest at
# y = -1.4725 (near the marginal rays' focus, 1.4958; at the paraxial focus
# the cone is narrower than the pixels, whose centres miss it).
. "$(dirname "$0")/common.bash"
pixdump=$(dirname "$IMGDIFF")/pixdump
render lens.exr "$here/media_beam_lens.csc" -W 80 -H 200
"$pixdump" "$TEST_TMP/lens.exr" | awk '
function abs(a) { return a < 0 ? -a : a }
function fresnel(ci, ct, n,   rs, rp) {
	rs = (ci - n * ct) / (ci + n * ct); rp = (ct - n * ci) / (ct + n * ci)
	return (rs * rs + rp * rp) / 2
}
# the radius at axial distance u below the centre of the ray entering at h
function radius(h, u,   i, r, x0, y0, dx, dy, t, x1, y1, dev) {
	i = atan2(h, sqrt(1 - h * h)); r = atan2(h / 1.5, sqrt(1 - h * h / 2.25))
	x0 = -sqrt(1 - h * h); y0 = h; dx = cos(i - r); dy = -sin(i - r)
	t = -2 * (x0 * dx + y0 * dy); x1 = x0 + t * dx; y1 = y0 + t * dy
	dev = 2 * (i - r)
	return y1 - (u - x1) * sin(dev) / cos(dev)
}
{
	v = ($3 + $4 + $5) / 3; x = -0.2 + 0.005 * ($1 + 0.5) + 0.00125
	row[$2] += v * 0.005
	if ($1 == 39 || $1 == 40) mid[$2] += v / 2
	px[$2, $1] = x; pv[$2, $1] = v
}
END {
	N = 2000; phi = 0
	for (k = 0; k < N; k++) {
		h = 0.1 * (k + 0.5) / N; i = atan2(h, sqrt(1 - h * h))
		ct = sqrt(1 - h * h / 2.25); F = fresnel(cos(i), ct, 1.5)
		w[k] = (1 - F) ^ 2 * h; phi += w[k] * 2 * 3.14159265358979 * 0.1 / N
		hh[k] = h
	}
	want = 0.01 * phi * exp(-0.05); bad = 0; lo = 1; hi = 1; rerr = 0
	best = 0
	for (y = 0; y < 200; y++) {
		yc = -1 - 0.005 * (y + 0.5)
		if (mid[y] > best) { best = mid[y]; ybest = yc }
		if (yc > -1.35 || yc < -1.65) {
			q = row[y] / want; lo = q < lo ? q : lo; hi = q > hi ? q : hi
			sw = 0; sr = 0
			for (k = 0; k < N; k++) {
				rr = radius(hh[k], -yc); sw += w[k]; sr += w[k] * rr * rr
			}
			# the cone light: within the marginal ray (and two
			# pixels), not the rays reflected inside the ball twice
			edge = 1.5 * abs(radius(0.1, -yc)) + 0.01; m0 = 0; m2 = 0
			for (c = 0; c < 80; c++)
				if (abs(px[y, c]) <= edge) {
					m0 += pv[y, c]; m2 += pv[y, c] * px[y, c] ^ 2
				}
			e = sqrt(2 * m2 / m0) / sqrt(sr / sw) - 1
			rerr = (e < 0 ? -e : e) > rerr ? (e < 0 ? -e : e) : rerr
		}
	}
	printf "rows / closed form %.4f .. %.4f; rms radius error %.2f %%; brightest at y = %.4f\n", lo, hi, 100 * rerr, ybest
	exit !(lo > 0.96 && hi < 1.04 && rerr < 0.08 && ybest < -1.47 && ybest > -1.53)
}'
