/*
 * t_splat: gaussian and tent splat kernels.  Laws checked: the deposited
 * power equals the carried power (any size, shape, position, sign); the
 * gaussian's second moments equal the truncated gaussian's analytic ones;
 * a lattice of kernels at the light pass's spacing sums to a flat field,
 * and tents do so too where the spacing grows from ray to ray, exactly
 * (their texels hold the hat's integral: checked against numeric
 * integration, and their sum against the tent's integral); folded or
 * sub-texel fans are left to gaussians.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "render/imap.h"
#include "render/splat.h"

static uint64_t rng_state = 0x9e3779b97f4a7c15u;

static double rnd(void)
{
	rng_state = rng_state * 6364136223846793005u + 1442695040888963407u;
	return (double)(rng_state >> 11) / 9007199254740992.0;
}

static void reserve(struct imap *m, const struct splat_kernel *k)
{
	imap_reserve(m, k->x0, k->y0, k->x1, k->y1);
}

static void deposit(struct imap *m, const struct splat_kernel *k,
		    const double p[3])
{
	reserve(m, k);
	/* in two parts, as a kernel over two tile rows is deposited */
	struct splat_weights w = { 0 };
	int32_t mid = k->y0 + (k->y1 - k->y0) / 2;
	/* a tent's norm is its integral, as the light pass takes it */
	double norm = k->tent ? splat_tent_integral(k) : splat_weight_sum(k);
	splat_weigh(k, INT32_MIN, mid, &w);
	splat_deposit(&w, norm, p, m);
	splat_weigh(k, mid, INT32_MAX, &w);
	splat_deposit(&w, norm, p, m);
	splat_weights_fini(&w);
}

static void random_cov(double cov[3], double smax)
{
	double a = rnd() * smax, b = rnd() * smax, th = rnd() * 6.283185307;
	double c = cos(th), s = sin(th);
	cov[0] = a * a * c * c + b * b * s * s;
	cov[1] = (a * a - b * b) * c * s;
	cov[2] = a * a * s * s + b * b * c * c;
}

static void t_normalisation_exact(void **state)
{
	(void)state;
	for (int i = 0; i < 300; i++) {
		struct imap *m = imap_new(1);
		struct splat_kernel k;
		double cov[3];
		random_cov(cov, i % 3 ? 6 : 0.2);
		double cx = (rnd() - 0.5) * 200, cy = (rnd() - 0.5) * 200;
		assert_true(splat_kernel_init(&k, cx, cy, cov, 0.5, 16));
		double p[3] = { 1 + rnd(), -rnd(), 1e3 * rnd() };
		deposit(m, &k, p);
		double tot[3];
		imap_total_power(m, tot);
		for (int c = 0; c < 3; c++)
			assert_true(fabs(tot[c] - p[c]) <= 1e-6 * fabs(p[c]) + 1e-30);
		imap_free(m);
	}
}

static void t_tiny_kernel_stays_near_centre(void **state)
{
	(void)state;
	struct imap *m = imap_new(1);
	struct splat_kernel k;
	double cov[3] = { 0, 0, 0 }, p[3] = { 1, 1, 1 };
	assert_true(splat_kernel_init(&k, 10.99, -3.01, cov, 0.5, 16));
	deposit(m, &k, p);
	double near = 0, tot[3];
	for (int y = -5; y <= -2; y++)
		for (int x = 9; x <= 12; x++) {
			const float *t = imap_texel(m, x, y);
			near += t ? (double)t[0] : 0;
		}
	imap_total_power(m, tot);
	assert_true(fabs(tot[0] - 1) < 1e-6);
	assert_true(fabs(near - 1) < 1e-6);
	imap_free(m);
}

/* Per-axis variance, as a fraction of sigma^2, of the kernel
 * e^{-r^2/2} - e^{-c^2/2} on r < c (sigma 1): M2 / (2 M0) with
 * M0 = 2 pi (1 - e0 - e0 c^2/2), M2 = 2 pi (2 - (c^2 + 2) e0 - e0 c^4/4). */
static double truncated_variance_factor(double c)
{
	double e0 = exp(-0.5 * c * c), c2 = c * c;
	double m0 = 1 - e0 - 0.5 * e0 * c2;
	double m2 = 2 - (c2 + 2) * e0 - 0.25 * e0 * c2 * c2;
	return m2 / (2 * m0);
}

static void moments(const struct imap *m, const struct splat_kernel *k,
		    double mom[5])
{
	double s = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
	for (int32_t y = k->y0; y <= k->y1; y++)
		for (int32_t x = k->x0; x <= k->x1; x++) {
			const float *t = imap_texel(m, x, y);
			double w = t[0], dx = x + 0.5, dy = y + 0.5;
			s += w; sx += w * dx; sy += w * dy;
			sxx += w * dx * dx; sxy += w * dx * dy; syy += w * dy * dy;
		}
	mom[0] = sx / s;
	mom[1] = sy / s;
	mom[2] = sxx / s - mom[0] * mom[0];
	mom[3] = sxy / s - mom[0] * mom[1];
	mom[4] = syy / s - mom[1] * mom[1];
}

static void t_second_moments_match_gaussian(void **state)
{
	(void)state;
	double f = truncated_variance_factor(SPLAT_CUTOFF);
	for (int i = 0; i < 20; i++) {
		struct imap *m = imap_new(0.25);
		struct splat_kernel k;
		double cov[3];
		random_cov(cov, 12);
		cov[0] += 16;	/* sigma >= 4 texels: sampling error small */
		cov[2] += 16;
		double cx = 50 * rnd(), cy = 50 * rnd(), p[3] = { 1, 1, 1 };
		assert_true(splat_kernel_init(&k, cx, cy, cov, 0.5, 64));
		deposit(m, &k, p);
		double mom[5];
		moments(m, &k, mom);
		assert_true(fabs(mom[0] - cx) < 0.01 && fabs(mom[1] - cy) < 0.01);
		double tr = cov[0] + cov[2];
		assert_true(fabs(mom[2] - f * cov[0]) < 0.01 * tr);
		assert_true(fabs(mom[3] - f * cov[1]) < 0.01 * tr);
		assert_true(fabs(mom[4] - f * cov[2]) < 0.01 * tr);
		imap_free(m);
	}
}

static void t_clamped_to_sigma_max(void **state)
{
	(void)state;
	struct splat_kernel k;
	double cov[3] = { 1e6, 0, 4 };
	assert_true(splat_kernel_init(&k, 0, 0, cov, 0.5, 8));
	assert_true(fabs(k.cov[0] - 64) < 1e-9 && fabs(k.cov[2] - 4) < 1e-9);
	assert_true(k.x1 - k.x0 <= 2 * 24 + 1 && k.x1 - k.x0 >= 2 * 23);
	cov[0] = NAN;
	assert_true(splat_kernel_init(&k, 0, 0, cov, 0.5, 8));
	assert_true(isfinite(splat_weight_sum(&k)));
	double far[3] = { 1, 0, 1 };
	assert_false(splat_kernel_init(&k, 3e9, 0, far, 0.5, 8));
}

/* Unit power per cell of a lattice of spacing h, kernels of sigma 0.7 h as
 * the light pass makes them: the sum is flat to 0.5 % (0.35 % measured
 * by brute force for this kernel, against 1 % for a plain truncation). */
static void t_lattice_sums_flat(void **state)
{
	(void)state;
	const double h = 3.3, sig = 0.7 * h;
	struct imap *m = imap_new(1);
	double cov[3] = { sig * sig, 0, sig * sig }, p[3] = { 1, 1, 1 };
	for (int j = 0; j < 30; j++)
		for (int i = 0; i < 30; i++) {
			struct splat_kernel k;
			assert_true(splat_kernel_init(&k, i * h, j * h, cov, 0.5, 16));
			deposit(m, &k, p);
		}
	double lo = 1e9, hi = -1e9;
	for (int y = 30; y < 70; y++)
		for (int x = 30; x < 70; x++) {
			double e = imap_texel(m, x, y)[1];
			lo = fmin(lo, e);
			hi = fmax(hi, e);
		}
	double expect = 1 / (h * h);
	assert_true(fabs(lo - expect) < 0.005 * expect);
	assert_true(fabs(hi - expect) < 0.005 * expect);
	imap_free(m);
}

/* A fan of half-axes lu+, lu-, lv+, lv- texels, turned by angle and
 * sheared a little, as a wavefront's neighbours give it. */
static void make_fan(double f[4][2], const double len[4], double angle,
		     double shear)
{
	double c = cos(angle), s = sin(angle);
	const double dir[4][2] = { { 1, shear }, { -1, shear }, { shear, 1 },
				   { shear, -1 } };
	for (int i = 0; i < 4; i++) {
		double x = dir[i][0] * len[i], y = dir[i][1] * len[i];
		f[i][0] = c * x - s * y;
		f[i][1] = s * x + c * y;
	}
}

static void t_tent_normalisation_exact(void **state)
{
	(void)state;
	for (int i = 0; i < 300; i++) {
		struct imap *m = imap_new(1);
		struct splat_kernel k;
		double f[4][2], len[4];
		for (int j = 0; j < 4; j++)
			len[j] = i % 3 ? 1 + 20 * rnd() : 1.2 + rnd();
		make_fan(f, len, 2 * M_PI * rnd(), 0.3 * (rnd() - 0.5));
		double cx = (rnd() - 0.5) * 200, cy = (rnd() - 0.5) * 200;
		assert_true(splat_tent_init(&k, cx, cy, f));
		assert_true(k.tent);
		double p[3] = { 1 + rnd(), -rnd(), 1e3 * rnd() };
		deposit(m, &k, p);
		double tot[3];
		imap_total_power(m, tot);
		for (int c = 0; c < 3; c++)
			assert_true(fabs(tot[c] - p[c]) <= 1e-6 * fabs(p[c]) + 1e-30);
		imap_free(m);
	}
}

/*
 * Rays whose spacing grows by a quarter from each to the next (a
 * wavefront running toward the horizon), unit irradiance: each carries
 * its cell's power, the cell reaching halfway to its neighbours.  Tents
 * reach exactly to the neighbours and, integrated over each texel, sum
 * to a flat field to float precision;
 * gaussians of sigma 0.7 spacing (the central spacing, centred on the
 * cell) reach 2.1 spacings, the wider rays' power over their narrower
 * neighbours', and miss by several percent.
 */
static double growing_lattice(bool tents, double *lo, double *hi)
{
	const double h = 4, q = 1.25;
	double x[14];
	x[0] = 0;
	for (int i = 1; i < 14; i++)
		x[i] = x[i - 1] + 4 * pow(q, i - 1);
	struct imap *m = imap_new(1);
	for (int j = 0; j < 30; j++)
		for (int i = 1; i < 13; i++) {
			double cell = 0.5 * (x[i + 1] - x[i - 1]), p[3];
			p[0] = p[1] = p[2] = cell * h;
			struct splat_kernel k;
			if (tents) {
				double f[4][2] = { { x[i + 1] - x[i], 0 },
						   { x[i - 1] - x[i], 0 },
						   { 0, h }, { 0, -h } };
				assert_true(splat_tent_init(&k, x[i], j * h, f));
			} else {
				double s = 0.7 * cell, t = 0.7 * h;
				double cov[3] = { s * s, 0, t * t };
				double c = x[i] + 0.25 * (x[i + 1] + x[i - 1] - 2 * x[i]);
				assert_true(splat_kernel_init(&k, c, j * h, cov, 0.5,
							      64));
			}
			deposit(m, &k, p);
		}
	*lo = 1e9;
	*hi = -1e9;
	for (int y = 40; y < 80; y++)
		for (int xt = (int)x[3]; xt < (int)x[10]; xt++) {
			double e = imap_texel(m, xt, y)[1];
			*lo = fmin(*lo, e);
			*hi = fmax(*hi, e);
		}
	imap_free(m);
	return fmax(fabs(*lo - 1), fabs(*hi - 1));
}

static void t_tents_flat_where_spacing_grows(void **state)
{
	(void)state;
	double lo, hi;
	double tent = growing_lattice(true, &lo, &hi);
	print_message("# spacing growing 25 %% a ray: tents %.4f .. %.4f, ", lo, hi);
	double gauss = growing_lattice(false, &lo, &hi);
	print_message("gaussians %.4f .. %.4f\n", lo, hi);
	assert_true(tent < 1e-6);	/* the maps' float precision */
	assert_true(gauss > 0.01);
}

/* The tent's value at offset (dx, dy) from its centre, from its fan
 * alone: in the quadrant between half-axes a and b where (dx, dy) =
 * s a + t b with s, t >= 0, (1 - s)(1 - t) for s, t < 1. */
static double hat_at(const struct splat_kernel *k, double dx, double dy)
{
	static const int quad[4][2] = { { 0, 2 }, { 2, 1 }, { 1, 3 }, { 3, 0 } };
	for (int q = 0; q < 4; q++) {
		const double *a = k->fan[quad[q][0]], *b = k->fan[quad[q][1]];
		double det = a[0] * b[1] - a[1] * b[0];
		double s = (dx * b[1] - dy * b[0]) / det;
		double t = (a[0] * dy - a[1] * dx) / det;
		if (s >= 0 && t >= 0)
			return s < 1 && t < 1 ? (1 - s) * (1 - t) : 0;
	}
	return 0;
}

/* The midpoint rule over texel (x, y) on an n x n grid. */
static double hat_texel_numeric(const struct splat_kernel *k, int32_t x,
				int32_t y, int n)
{
	double sum = 0, h = 1.0 / n;
	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++)
			sum += hat_at(k, x + (i + 0.5) * h - k->cx,
				      y + (j + 0.5) * h - k->cy);
	return sum * h * h;
}

/* Each texel's weight is the hat's integral over it (midpoint rule on
 * 160 x 160 points: its error on the hat's kinks is about 1e-4 of a
 * texel's weight), for wide, narrow, widened and sheared tents at any
 * position; the weights sum to the tent's integral to rounding, and
 * nothing lies outside the kernel's bounds. */
static void t_tent_texels_are_integrals(void **state)
{
	(void)state;
	for (int i = 0; i < 40; i++) {
		struct splat_kernel k;
		double f[4][2], len[4];
		for (int j = 0; j < 4; j++)
			len[j] = i % 4 == 0 ? 1 + 0.4 * rnd() :
				 i % 4 == 1 ? 0.05 + 0.3 * rnd() :
				 1 + 6 * rnd();
		if (i % 4 == 1) {	/* thin across v only: widened */
			len[0] = 3 + rnd();
			len[1] = 2 + rnd();
		}
		make_fan(f, len, 2 * M_PI * rnd(), 0.4 * (rnd() - 0.5));
		double cx = 20 * rnd() - 10, cy = 20 * rnd() - 10;
		assert_true(splat_tent_init(&k, cx, cy, f));
		double sum = 0, worst = 0;
		for (int32_t y = k.y0 - 1; y <= k.y1 + 1; y++)
			for (int32_t x = k.x0 - 1; x <= k.x1 + 1; x++) {
				double w = splat_weight(&k, x, y);
				double num = hat_texel_numeric(&k, x, y, 160);
				worst = fmax(worst, fabs(w - num));
				sum += w;
			}
		double total = splat_tent_integral(&k);
		assert_true(worst < 2e-4 * fmax(1, total / 4));
		assert_true(fabs(sum - total) < 1e-12 * total);
		assert_true(fabs(splat_weight_sum(&k) - total) < 1e-12 * total);
	}
}

/* Tents on a sheared, rotated lattice of rays, each carrying its cell's
 * power, sum to a flat field in every texel, to float precision: the
 * hats are a partition of unity and each texel holds their integral (at
 * texel centres only they ripple by a percent). */
static void t_tent_lattice_exactly_flat(void **state)
{
	(void)state;
	const double e1[2] = { 2.3, 0.4 }, e2[2] = { -0.5, 1.9 };
	double cell = e1[0] * e2[1] - e1[1] * e2[0], p[3] = { cell, cell, cell };
	struct imap *m = imap_new(1);
	for (int j = -20; j <= 20; j++)
		for (int i = -20; i <= 20; i++) {
			double f[4][2] = { { e1[0], e1[1] }, { -e1[0], -e1[1] },
					   { e2[0], e2[1] }, { -e2[0], -e2[1] } };
			struct splat_kernel k;
			assert_true(splat_tent_init(&k, 0.37 + i * e1[0] + j * e2[0],
						    0.81 + i * e1[1] + j * e2[1], f));
			deposit(m, &k, p);
		}
	double worst = 0;
	for (int y = -15; y < 15; y++)
		for (int x = -15; x < 15; x++)
			worst = fmax(worst, fabs(imap_texel(m, x, y)[0] - 1));
	print_message("# sheared lattice of tents: flat within %.2g\n", worst);
	assert_true(worst < 1e-6);
	imap_free(m);
}

static void t_tent_refuses_folds_and_points(void **state)
{
	(void)state;
	struct splat_kernel k;
	const double len[4] = { 3, 3, 3, 3 };
	double f[4][2];
	make_fan(f, len, 0.3, 0);
	assert_true(splat_tent_init(&k, 5, 5, f));
	/* the -u neighbour landed on the +u side: the wavefront folds */
	f[1][0] = -0.5 * f[1][0] + f[0][0];
	f[1][1] = -0.5 * f[1][1] + f[0][1];
	assert_false(splat_tent_init(&k, 5, 5, f));
	/* under a texel across both axes: a point, for a gaussian */
	const double tiny[4] = { 0.3, 0.2, 0.4, 0.3 };
	make_fan(f, tiny, 0.3, 0);
	assert_false(splat_tent_init(&k, 5, 5, f));
	/* thin across one axis only: widened to a texel, and it weighs */
	const double thin[4] = { 6, 5, 0.1, 0.1 };
	make_fan(f, thin, 0.7, 0);
	assert_true(splat_tent_init(&k, 5.3, 5.1, f));
	assert_true(splat_weight_sum(&k) > 0);
	double far[4][2];
	make_fan(far, len, 0, 0);
	assert_false(splat_tent_init(&k, 3e9, 0, far));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_normalisation_exact),
		cmocka_unit_test(t_tiny_kernel_stays_near_centre),
		cmocka_unit_test(t_second_moments_match_gaussian),
		cmocka_unit_test(t_clamped_to_sigma_max),
		cmocka_unit_test(t_lattice_sums_flat),
		cmocka_unit_test(t_tent_normalisation_exact),
		cmocka_unit_test(t_tents_flat_where_spacing_grows),
		cmocka_unit_test(t_tent_refuses_folds_and_points),
		cmocka_unit_test(t_tent_texels_are_integrals),
		cmocka_unit_test(t_tent_lattice_exactly_flat),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
