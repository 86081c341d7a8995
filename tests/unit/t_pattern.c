/*
 * t_pattern: laws of the pattern and noise modules: checker parity and
 * period, gradient and radial against their definitions, colour-map
 * blending, brick and hexagon areas, noise range, continuity and gradient,
 * turbulence, the exact cosine_waves gradient, unit normals and the
 * pattern transform.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "base/xform.h"
#include "render/noise.h"
#include "render/pattern.h"

/* A small deterministic generator for sample points. */
static uint64_t rng_state = 0x9e3779b97f4a7c15u;

static cs_real uniform(cs_real lo, cs_real hi)
{
	rng_state ^= rng_state << 13;
	rng_state ^= rng_state >> 7;
	rng_state ^= rng_state << 17;
	return lo + (hi - lo) * (cs_real)(rng_state >> 11) / 9007199254740992.0;
}

static struct vec3 random_point(cs_real r)
{
	return v3(uniform(-r, r), uniform(-r, r), uniform(-r, r));
}

/* POV-Ray's defaults, as the evaluator sets them. */
static struct sc_pattern pattern_of(enum sc_pattern_kind kind)
{
	struct sc_pattern p;
	memset(&p, 0, sizeof p);
	p.kind = kind;
	p.gradient = v3(1, 0, 0);
	p.brick_size = v3(8, 3, 4.5);
	p.mortar = 0.5;
	p.frequency = 1;
	p.octaves = 6;
	p.omega = 0.5;
	p.lambda = 2;
	p.wave_exponent = 1;
	p.xf = xf_identity();
	return p;
}

static struct rgbft rgb(cs_real r, cs_real g, cs_real b)
{
	return (struct rgbft){ r, g, b, 0, 0 };
}

static void assert_colour(struct rgbft a, struct rgbft b, cs_real tol)
{
	assert_true(fabs(a.r - b.r) <= tol && fabs(a.g - b.g) <= tol &&
		    fabs(a.b - b.b) <= tol && fabs(a.f - b.f) <= tol &&
		    fabs(a.t - b.t) <= tol);
}

/* ----------------------------------------------------------- checker */

static void t_checker_parity(void **state)
{
	(void)state;
	struct sc_pattern c = pattern_of(PAT_CHECKER);
	assert_true(pattern_value(&c, v3(0.5, 0.5, 0.5)) == 0);
	assert_true(pattern_value(&c, v3(1.5, 0.5, 0.5)) == 1);
	assert_true(pattern_value(&c, v3(-0.5, 0.5, 0.5)) == 1);
	assert_true(pattern_value(&c, v3(1.5, 1.5, 0.5)) == 0);
	assert_true(pattern_value(&c, v3(-0.5, -0.5, -0.5)) == 1);
	/* POV-Ray's offset puts integer coordinates in the upper cell */
	assert_true(pattern_value(&c, v3(1, 0.5, 0.5)) == 1);
	assert_true(pattern_value(&c, v3(1 - 1e-12, 0.5, 0.5)) == 1);
}

static void t_checker_period(void **state)
{
	(void)state;
	struct sc_pattern c = pattern_of(PAT_CHECKER);
	for (int i = 0; i < 1000; i++) {
		struct vec3 p = random_point(50);
		cs_real v = pattern_value(&c, p);
		assert_true(v == 0 || v == 1);
		assert_true(pattern_value(&c, v3_add(p, v3(2, 0, 0))) == v);
		assert_true(pattern_value(&c, v3_add(p, v3(0, -2, 0))) == v);
		assert_true(pattern_value(&c, v3_add(p, v3(0, 0, 2))) == v);
		assert_true(pattern_value(&c, v3_add(p, v3(0, 1, 0))) == 1 - v);
	}
}

/* A translated checker is the same checker moved: the xf is honoured. */
static void t_checker_transform(void **state)
{
	(void)state;
	struct sc_pigment plain = { .pattern = pattern_of(PAT_CHECKER) };
	plain.pattern.list[0] = rgb(1, 1, 1);
	plain.pattern.list[1] = rgb(0, 0, 0);
	struct sc_pigment moved = plain;
	moved.pattern.xf = xf_translate(v3(1, 0, 0));
	int differ = 0;
	for (int i = 0; i < 500; i++) {
		struct vec3 p = random_point(10);
		struct rgbft a = pattern_pigment(&moved, p);
		assert_colour(a, pattern_pigment(&plain, v3_sub(p, v3(1, 0, 0))),
			      0);
		differ += a.r != pattern_pigment(&plain, p).r;
	}
	assert_int_equal(differ, 500);
}

/* ---------------------------------------------------- other patterns */

static void t_gradient_period(void **state)
{
	(void)state;
	struct sc_pattern g = pattern_of(PAT_GRADIENT);
	for (int i = 0; i < 1000; i++) {
		struct vec3 p = random_point(20);
		cs_real v = pattern_value(&g, p);
		cs_real next = pattern_value(&g, v3_add(p, v3(1, 0, 0)));
		/* POV-Ray wraps with modulus 1.00001, not 1 */
		assert_true(fabs(v - next) < 1e-3 || fabs(fabs(v - next) - 1) < 1e-3);
		assert_true(fabs(v - (p.x - floor(p.x))) < 1e-3 ||
			    fabs(fabs(v - (p.x - floor(p.x))) - 1) < 1e-3);
		/* y and z do not matter */
		assert_true(pattern_value(&g, v3(p.x, 0, 0)) == v);
	}
}

static void t_radial_angles(void **state)
{
	(void)state;
	struct sc_pattern r = pattern_of(PAT_RADIAL);
	/* the angle from +z towards +x, one turn per unit, 0.75 at +z */
	for (int deg = 0; deg < 360; deg += 15) {
		if (deg == 90)
			continue;	/* the wrap from 1 to 0 */
		cs_real a = deg * 3.14159265358979323846 / 180;
		cs_real expect = fmod(0.75 + deg / 360.0, 1);
		cs_real v = pattern_value(&r, v3(3 * sin(a), 7, 3 * cos(a)));
		assert_true(fabs(v - expect) < 1e-4);
	}
}

static void t_onion_and_leopard(void **state)
{
	(void)state;
	struct sc_pattern o = pattern_of(PAT_ONION);
	struct sc_pattern l = pattern_of(PAT_LEOPARD);
	assert_true(fabs(pattern_value(&o, v3(0, 2.25, 0)) - 0.25) < 1e-4);
	assert_true(fabs(pattern_value(&o, v3(3, 4, 0.0)) - 0.0) < 1e-4);
	cs_real h = 3.14159265358979323846 / 2;
	assert_true(fabs(pattern_value(&l, v3(h, h, h)) - 1) < 1e-4);
	assert_true(fabs(pattern_value(&l, v3(0, 0, 0))) < 1e-12);
}

/* Brick volume: each w x h x d cell has one mortar slab per axis. */
static void t_brick_mortar_fraction(void **state)
{
	(void)state;
	struct sc_pattern b = pattern_of(PAT_BRICK);
	struct vec3 s = b.brick_size;
	cs_real m = b.mortar;
	cs_real expect = (1 - m / s.x) * (1 - m / s.y) * (1 - m / s.z);
	int n = 40000, bricks = 0;
	for (int i = 0; i < n; i++) {
		cs_real v = pattern_value(&b, random_point(100));
		assert_true(v == 0 || v == 1);
		bricks += v == 1;
	}
	assert_true(fabs((cs_real)bricks / n - expect) < 0.01);
	/* a bed joint and a brick middle */
	assert_true(pattern_value(&b, v3(1, -0.25, 1)) == 0);
	assert_true(pattern_value(&b, v3(1, 1.5, 1)) == 1);
	/* running bond: head joints of the next course are half a brick on */
	assert_true(pattern_value(&b, v3(-0.25, 1.5, 1.5)) == 0);
	assert_true(pattern_value(&b, v3(-0.25, 4.5, 1.5)) == 1);
	assert_true(pattern_value(&b, v3(3.75, 4.5, 1.5)) == 0);
	assert_true(pattern_value(&b, v3(3.75, 1.5, 1.5)) == 1);
}

static void t_hexagon_thirds(void **state)
{
	(void)state;
	struct sc_pattern h = pattern_of(PAT_HEXAGON);
	int count[3] = { 0, 0, 0 }, n = 30000;
	for (int i = 0; i < n; i++) {
		struct vec3 p = random_point(30);
		cs_real v = pattern_value(&h, p);
		assert_true(v == 0 || v == 1 || v == 2);
		count[(int)v]++;
		/* periodic in x (3 units) and independent of y */
		struct vec3 q = v3(fabs(p.x) + 3, p.y + 5, p.z);
		assert_true(pattern_value(&h, q) ==
			    pattern_value(&h, v3(fabs(p.x), 0, p.z)));
	}
	for (int c = 0; c < 3; c++)
		assert_true(fabs((cs_real)count[c] / n - 1.0 / 3) < 0.015);
}

/* --------------------------------------------------------- colour maps */

static void t_colour_map_blend(void **state)
{
	(void)state;
	struct sc_map_entry map[] = {
		{ 0.0, { 0, 0, 0, 0, 0 } }, { 0.5, { 1, 0, 0, 0, 0 } },
		{ 0.5, { 0, 0, 1, 0, 0 } }, { 1.0, { 1, 1, 1, 0.4, 1 } },
	};
	struct sc_pattern p = pattern_of(PAT_GRADIENT);
	p.map = map;
	p.nmap = 4;
	assert_colour(pattern_map_colour(&p, 0.25), rgb(0.5, 0, 0), 1e-12);
	assert_colour(pattern_map_colour(&p, 0.75),
		      (struct rgbft){ 0.5, 0.5, 1, 0.2, 0.5 }, 1e-12);
	assert_colour(pattern_map_colour(&p, 0.5), rgb(1, 0, 0), 0);
	assert_colour(pattern_map_colour(&p, 0.5 + 1e-9), rgb(0, 0, 1), 1e-8);
	assert_colour(pattern_map_colour(&p, -3), rgb(0, 0, 0), 0);
	assert_colour(pattern_map_colour(&p, 7), map[3].colour, 0);

	/* POV-Ray's defaults: gray for gradient, bands for bozo */
	p.map = NULL;
	p.nmap = 0;
	assert_colour(pattern_map_colour(&p, 0.3), rgb(0.3, 0.3, 0.3), 1e-12);
	p.kind = PAT_BOZO;
	assert_colour(pattern_map_colour(&p, 0.5), rgb(0, 1, 0), 0);
	assert_colour(pattern_map_colour(&p, 0.2), rgb(1, 1, 1), 0);
}

static void t_solid_and_lists(void **state)
{
	(void)state;
	struct sc_pigment s = { .pattern = pattern_of(PAT_SOLID),
				.colour = rgb(0.1, 0.2, 0.3) };
	assert_colour(pattern_pigment(&s, v3(5, 6, 7)), s.colour, 0);
	struct sc_pigment h = { .pattern = pattern_of(PAT_HEXAGON) };
	h.pattern.list[0] = rgb(1, 0, 0);
	h.pattern.list[1] = rgb(0, 1, 0);
	h.pattern.list[2] = rgb(0, 0, 1);
	for (int i = 0; i < 200; i++) {
		struct vec3 p = random_point(10);
		int v = (int)pattern_value(&h.pattern, p);
		assert_colour(pattern_pigment(&h, p), h.pattern.list[v], 0);
	}
}

static void t_wave_modifiers(void **state)
{
	(void)state;
	struct sc_pattern g = pattern_of(PAT_GRADIENT);
	struct vec3 quarter = v3(0.25, 0, 0), three = v3(0.75, 0, 0);
	g.wave_type = WAVE_SINE;
	assert_true(fabs(pattern_value(&g, quarter) - 1) < 1e-3);
	assert_true(fabs(pattern_value(&g, three)) < 1e-3);
	g.wave_type = WAVE_TRIANGLE;
	assert_true(fabs(pattern_value(&g, three) - 0.5) < 1e-3);
	g.wave_type = WAVE_CUBIC;
	assert_true(fabs(pattern_value(&g, quarter) - 0.15625) < 1e-3);
	g.wave_type = WAVE_POLY;
	g.wave_exponent = 2;
	assert_true(fabs(pattern_value(&g, three) - 0.5625) < 1e-3);
	g.wave_type = WAVE_SCALLOP;
	assert_true(fabs(pattern_value(&g, quarter) - sqrt(0.5)) < 1e-3);
	assert_true(fabs(pattern_value(&g, v3(0.5, 0, 0)) - 1) < 1e-3);
	/* frequency 2 halves the period; phase shifts it */
	g.wave_type = WAVE_RAMP;
	g.frequency = 2;
	assert_true(fabs(pattern_value(&g, quarter) - 0.5) < 1e-3);
	g.frequency = 1;
	g.phase = 0.5;
	assert_true(fabs(pattern_value(&g, quarter) - 0.75) < 1e-3);
}

/* -------------------------------------------------------------- noise */

static void t_noise_range_and_mean(void **state)
{
	(void)state;
	for (int gen = 1; gen <= 3; gen++) {
		cs_real sum = 0;
		int n = 20000;
		for (int i = 0; i < n; i++) {
			struct vec3 p = random_point(1000);
			cs_real v = noise_value(p, gen);
			assert_true(v >= 0 && v <= 1);
			assert_true(v == noise_value(p, gen));
			sum += v;
		}
		assert_true(fabs(sum / n - 0.5) < 0.03);
		/* far out, at NaN and at lattice points it stays defined */
		assert_true(noise_value(v3(1e18, -1e18, 3), gen) >= 0);
		assert_true(noise_value(v3(NAN, INFINITY, 3), gen) >= 0);
		assert_true(noise_value(v3(2, 3, 4), gen) <= 1);
		struct vec3 d = noise_dnoise(v3(1e300, -1e18, NAN));
		assert_true(isfinite(d.x) && isfinite(d.y) && isfinite(d.z));
	}
}

/* POV-Ray 3.7's values, printed by its f_noise_generator(x, y, z, g) and
 * vturbulence(2, 0.5, 6, p) with #debug str(..., 0, 6). */
static void t_noise_is_povrays(void **state)
{
	(void)state;
	static const struct {
		struct vec3 p;
		double n[3], turb[3];
	} pov[] = {
		{ { 0.3, 0.7, -0.4 }, { 0.348452, 0.441297, 0.639419 },
		  { -0.009305, -0.155748, -0.104333 } },
		{ { -7.3, 0.01, 12.9 }, { 0.112285, 0.325610, 0.567431 },
		  { -0.552313, -0.395392, 0.482818 } },
		{ { -0.5, -1, -1.5 }, { 0.791703, 0.658426, 0.523309 },
		  { 0.452773, -0.000932, -0.142490 } },
	};
	for (size_t i = 0; i < sizeof pov / sizeof pov[0]; i++) {
		for (int gen = 1; gen <= 3; gen++)
			assert_true(fabs(noise_value(pov[i].p, gen) -
					 pov[i].n[gen - 1]) < 6e-7);
		struct vec3 t = noise_dturbulence(pov[i].p, 6, 0.5, 2);
		assert_true(fabs(t.x - pov[i].turb[0]) < 6e-7);
		assert_true(fabs(t.y - pov[i].turb[1]) < 6e-7);
		assert_true(fabs(t.z - pov[i].turb[2]) < 6e-7);
	}
	/* POV-Ray's wave sources are its DNoise at <i, 0, 0>, normalised */
	struct vec3 c = v3_normalize(noise_dnoise(v3(1, 0, 0)));
	assert_true(v3_length(v3_sub(c, v3(-0.552573104, -0.246075339,
					      -0.796310173))) < 1e-8);
}

/* Small steps make small changes, also across lattice planes, and the
 * lattice repeats every 4096 units (POV-Ray's 12-bit hash). */
static void t_noise_continuous(void **state)
{
	(void)state;
	const cs_real h = 1e-6;
	for (int gen = 1; gen <= 3; gen++) {
		for (int i = 0; i < 2000; i++) {
			struct vec3 p = random_point(20);
			assert_true(fabs(noise_value(v3_add(p, v3(h, h, h)), gen) -
					 noise_value(p, gen)) < 1e-4);
			struct vec3 q = v3(floor(p.x), p.y, p.z);
			assert_true(fabs(noise_value(v3(q.x - h, q.y, q.z), gen) -
					 noise_value(v3(q.x + h, q.y, q.z), gen))
				    < 1e-4);
		}
	}
	for (int i = 0; i < 200; i++) {
		struct vec3 p = v3_scale(random_point(20), 0.25);
		struct vec3 far = v3_add(p, v3(4096, -8192, 4096));
		assert_true(fabs(noise_value(p, 2) - noise_value(far, 2)) < 1e-9);
	}
}

/* Features are about a unit across: near points agree, far ones don't. */
static void t_noise_feature_size(void **state)
{
	(void)state;
	cs_real near = 0, far = 0, var = 0;
	int n = 20000;
	for (int i = 0; i < n; i++) {
		struct vec3 p = random_point(500);
		cs_real a = noise_value(p, NOISE_DEFAULT) - 0.5;
		near += a * (noise_value(v3_add(p, v3(0.1, 0, 0)),
					 NOISE_DEFAULT) - 0.5);
		far += a * (noise_value(v3_add(p, v3(0, 3.5, 0)),
					NOISE_DEFAULT) - 0.5);
		var += a * a;
	}
	assert_true(near / var > 0.8);
	assert_true(fabs(far / var) < 0.1);
}

static void t_turbulence(void **state)
{
	(void)state;
	struct sc_pattern calm = pattern_of(PAT_BOZO);
	struct sc_pattern wild = calm;
	wild.turbulence = v3(0.8, 0.8, 0.8);
	struct sc_pattern marble = pattern_of(PAT_MARBLE);
	struct sc_pattern marble_t = marble;
	marble_t.turbulence = v3(0.5, 0.5, 0.5);
	int changed = 0, marble_changed = 0;
	for (int i = 0; i < 1000; i++) {
		struct vec3 p = random_point(20);
		cs_real v = pattern_value(&wild, p);
		assert_true(v >= 0 && v <= 1);
		changed += fabs(v - pattern_value(&calm, p)) > 1e-6;
		cs_real m = pattern_value(&marble_t, p);
		assert_true(m >= 0 && m <= 1);
		marble_changed += fabs(m - pattern_value(&marble, p)) > 1e-6;
		cs_real t = noise_turbulence(p, 6, 0.5, 2, NOISE_DEFAULT);
		assert_true(isfinite(t) && t > -1 && t < 3);
	}
	assert_true(changed > 950);
	assert_true(marble_changed > 950);
}

/* ------------------------------------------------------------ normals */

static struct sc_cosine_wave pool_waves[] = {
	{ { 1, 0, 0 }, 0.02, 1.7, 0.3 },
	{ { 0.6, 0, 0.8 }, 0.015, 0.9, 1.1 },
	{ { -0.28, 0, 0.96 }, 0.01, 0.43, 2.5 },
	{ { 0.48, 0.6, 0.64 }, 0.005, 0.31, 4.0 },
};

static struct sc_normal cosine_normal_of(void)
{
	struct sc_normal n = { .pattern = pattern_of(PAT_COSINE_WAVES),
			       .amount = 0.5, .bump_size = 1 };
	n.pattern.waves = pool_waves;
	n.pattern.nwaves = sizeof pool_waves / sizeof pool_waves[0];
	return n;
}

static void t_cosine_gradient_exact(void **state)
{
	(void)state;
	struct sc_normal n = cosine_normal_of();
	const cs_real h = 1e-5;
	for (int i = 0; i < 1000; i++) {
		struct vec3 p = random_point(10);
		struct vec3 g = pattern_cosine_gradient(&n.pattern, p);
		struct vec3 axes[3] = { v3(h, 0, 0), v3(0, h, 0), v3(0, 0, h) };
		for (int a = 0; a < 3; a++) {
			cs_real fd = (pattern_cosine_height(&n.pattern,
							    v3_add(p, axes[a])) -
				      pattern_cosine_height(&n.pattern,
							    v3_sub(p, axes[a]))) /
				     (2 * h);
			assert_true(fabs(fd - v3_get(g, a)) < 1e-6);
		}
	}
}

/* On the plane y = 0 the perturbed normal is the true normal of the
 * surface y = h(x, z), here h measured through a scaled, moved xf. */
static void t_cosine_normal_is_surface_normal(void **state)
{
	(void)state;
	struct sc_normal n = cosine_normal_of();
	struct xform s;
	assert_true(xf_scale(v3(2, 1, 3), &s));
	n.pattern.xf = xf_then(s, xf_translate(v3(0.3, 0, -2)));
	const cs_real h = 1e-5;
	for (int i = 0; i < 500; i++) {
		struct vec3 p = v3(uniform(-10, 10), 0, uniform(-10, 10));
		struct vec3 q = xf_point(&n.pattern.xf.inv, p);
		struct vec3 qx = xf_point(&n.pattern.xf.inv, v3_add(p, v3(h, 0, 0)));
		struct vec3 qz = xf_point(&n.pattern.xf.inv, v3_add(p, v3(0, 0, h)));
		cs_real h0 = pattern_cosine_height(&n.pattern, q);
		cs_real hx = (pattern_cosine_height(&n.pattern, qx) - h0) / h;
		cs_real hz = (pattern_cosine_height(&n.pattern, qz) - h0) / h;
		struct vec3 expect = v3_normalize(v3(-hx, 1, -hz));
		struct vec3 got = pattern_perturb_normal(&n, p, v3(0, 1, 0));
		assert_true(v3_length(v3_sub(got, expect)) < 1e-4);
	}
}

static void t_normals_unit(void **state)
{
	(void)state;
	static const enum sc_pattern_kind kinds[] = {
		PAT_BUMPS, PAT_DENTS, PAT_WRINKLES, PAT_WAVES, PAT_RIPPLES,
		PAT_CHECKER, PAT_HEXAGON, PAT_BRICK, PAT_GRADIENT, PAT_RADIAL,
		PAT_ONION, PAT_LEOPARD, PAT_MARBLE, PAT_WOOD, PAT_AGATE,
		PAT_BOZO, PAT_GRANITE, PAT_SPOTTED, PAT_COSINE_WAVES, PAT_SOLID,
	};
	struct xform squash;
	assert_true(xf_scale(v3(0.1, 3, 0.5), &squash));
	for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
		struct sc_normal nrm = cosine_normal_of();
		nrm.pattern.kind = kinds[k];
		nrm.pattern.xf = xf_then(squash, xf_rotate(v3(10, 20, 30)));
		nrm.pattern.turbulence = v3(0.3, 0.3, 0.3);
		nrm.amount = 2;
		int moved = 0;
		for (int i = 0; i < 300; i++) {
			struct vec3 p = random_point(5);
			struct vec3 n = v3_normalize(random_point(1));
			struct vec3 out = pattern_perturb_normal(&nrm, p, n);
			assert_true(fabs(v3_length(out) - 1) < 1e-12);
			moved += v3_length(v3_sub(out, n)) > 1e-9;
		}
		/* every pattern but solid moves some normals */
		assert_true(kinds[k] == PAT_SOLID ? moved == 0 : moved > 0);
	}
	/* at the wave sources' degenerate points and far away: no NaN */
	struct sc_normal w = { .pattern = pattern_of(PAT_WAVES), .amount = 1,
			       .bump_size = 1 };
	struct vec3 out = pattern_perturb_normal(&w, v3(1e300, 0, 0), v3(0, 1, 0));
	assert_true(fabs(v3_length(out) - 1) < 1e-12);
}

/* No amount, no bump; more amount, more bump. */
static void t_normal_amount(void **state)
{
	(void)state;
	struct sc_normal b = { .pattern = pattern_of(PAT_BUMPS), .amount = 0,
			       .bump_size = 1 };
	struct vec3 n = v3(0, 1, 0);
	cs_real small = 0, large = 0;
	for (int i = 0; i < 200; i++) {
		struct vec3 p = random_point(5);
		b.amount = 0;
		assert_true(v3_length(v3_sub(pattern_perturb_normal(&b, p, n), n)) <
			    1e-15);
		b.amount = 0.1;
		small += acos(fmin(1, pattern_perturb_normal(&b, p, n).y));
		b.amount = 1;
		large += acos(fmin(1, pattern_perturb_normal(&b, p, n).y));
	}
	assert_true(large > 3 * small && small > 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_checker_parity),
		cmocka_unit_test(t_checker_period),
		cmocka_unit_test(t_checker_transform),
		cmocka_unit_test(t_gradient_period),
		cmocka_unit_test(t_radial_angles),
		cmocka_unit_test(t_onion_and_leopard),
		cmocka_unit_test(t_brick_mortar_fraction),
		cmocka_unit_test(t_hexagon_thirds),
		cmocka_unit_test(t_colour_map_blend),
		cmocka_unit_test(t_solid_and_lists),
		cmocka_unit_test(t_wave_modifiers),
		cmocka_unit_test(t_noise_range_and_mean),
		cmocka_unit_test(t_noise_is_povrays),
		cmocka_unit_test(t_noise_continuous),
		cmocka_unit_test(t_noise_feature_size),
		cmocka_unit_test(t_turbulence),
		cmocka_unit_test(t_cosine_gradient_exact),
		cmocka_unit_test(t_cosine_normal_is_surface_normal),
		cmocka_unit_test(t_normals_unit),
		cmocka_unit_test(t_normal_amount),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
