/*
 * pattern: POV-Ray 3.7's pigment and normal patterns.
 *
 * Each pattern follows POV-Ray's definition (source/core/material/
 * pattern.cpp and normal.cpp of POV-Ray 3.7): the same formulas, defaults,
 * default colour maps, wave modifiers and normal perturbations, so a scene
 * looks as it does in POV-Ray.  The noise underneath (render/noise.c) is
 * POV-Ray's own, in the pattern's noise_generator, so noise patterns
 * (bozo, granite, bumps, turbulence...) give POV-Ray's values too.
 *
 * A pattern lives in pattern space; its xf maps pattern space to world.
 * Turbulence warps the pattern-space point first, except for marble, wood
 * and agate, which use it in their own formulas as POV-Ray does (spiral1
 * has both, as in POV-Ray 3.7).  Every
 * function here is pure: the only tables are static const data.
 */
#include "cscene.h"

#include <math.h>

#include "render/noise.h"
#include "render/pattern.h"
#include "render/pattern_kinds.h"

/* POV-Ray's EPSILON: nudges cell boundaries (checker, brick) so that
 * integer coordinates fall into the upper cell */
#define POV_EPSILON	1e-10
/* POV-Ray wraps wave values with this modulus so a value of exactly 1
 * stays at the top of the colour map */
#define WAVE_MODULUS	1.00001
/* POV-Ray's normal sampling for non-normal patterns: four samples on a
 * tetrahedron of radius accuracy (default 0.02) and a fudge factor of -5 */
#define SLOPE_DELTA	0.02
#define SLOPE_GAIN	(-5.0)
/* Octaves of POV-Ray's granite and wrinkles */
#define GRANITE_OCTAVES		6
#define WRINKLES_OCTAVES	10

/* ----------------------------------------------------------- constants */

/* POV-Ray's ten wave sources (global_settings number_of_waves default 10;
 * a smaller number takes the first ones, as POV-Ray's sequence does),
 * shared by waves and ripples: the centres are POV-Ray's normalised
 * DNoise(<i,0,0>) and the frequencies its generator's sequence, both
 * computed from POV-Ray 3.7's noise tables (noise.cpp Initialize_Waves). */
struct wave_source {
	struct vec3 centre;
	cs_real frequency;
};

enum { NWAVE_SOURCES = 10 };

static const struct wave_source wave_sources[NWAVE_SOURCES] = {
	{ { -0.604378213, 0.492048408, -0.626590248 }, 0.919115879 },
	{ { -0.552573104, -0.246075339, -0.796310173 }, 0.960041200 },
	{ { -0.444551085, 0.623328985, 0.643300326 }, 0.433169652 },
	{ { 0.496586067, 0.668948163, 0.553091885 }, 0.709301126 },
	{ { -0.064371814, -0.805951578, -0.588471175 }, 0.689189428 },
	{ { 0.246190214, -0.914556783, -0.320899156 }, 0.991444746 },
	{ { -0.666088952, -0.591878563, -0.453878039 }, 0.782972808 },
	{ { -0.520489202, -0.386027136, -0.761625919 }, 0.400667440 },
	{ { 0.137949447, -0.704642107, -0.696024031 }, 0.229672231 },
	{ { 0.564896731, 0.722040514, -0.399436077 }, 0.168513138 },
};

/* POV-Ray's normal sampling directions: a regular tetrahedron. */
static const struct vec3 pyramid[4] = {
	{ 0.942809041, -0.333333333, 0.0 },
	{ -0.471404521, -0.333333333, 0.816496581 },
	{ -0.471404521, -0.333333333, -0.816496581 },
	{ 0.0, 1.0, 0.0 },
};

/* POV-Ray's default colour maps (pattern.cpp); the rest use gray. */
#define RGB(r, g, b) { r, g, b, 0, 0 }
static const struct sc_map_entry map_gray[] = {
	{ 0.0, RGB(0, 0, 0) }, { 1.0, RGB(1, 1, 1) },
};
static const struct sc_map_entry map_agate[] = {
	{ 0.0, RGB(1.0, 1.0, 1.0) }, { 0.5, RGB(0.95, 0.75, 0.5) },
	{ 0.5, RGB(0.9, 0.7, 0.5) }, { 0.6, RGB(0.9, 0.7, 0.4) },
	{ 0.6, RGB(1.0, 0.7, 0.4) }, { 1.0, RGB(0.6, 0.3, 0.0) },
};
static const struct sc_map_entry map_bozo[] = {
	{ 0.4, RGB(1, 1, 1) }, { 0.4, RGB(0, 1, 0) }, { 0.6, RGB(0, 1, 0) },
	{ 0.6, RGB(0, 0, 1) }, { 0.8, RGB(0, 0, 1) }, { 0.8, RGB(1, 0, 0) },
};
static const struct sc_map_entry map_marble[] = {
	{ 0.0, RGB(0.9, 0.8, 0.8) }, { 0.9, RGB(0.9, 0.08, 0.08) },
	{ 0.9, RGB(0.0, 0.0, 0.0) },
};
static const struct sc_map_entry map_radial[] = {
	{ 0.0, RGB(0, 1, 1) }, { 0.333, RGB(1, 1, 0) },
	{ 0.666, RGB(1, 0, 1) }, { 1.0, RGB(0, 1, 1) },
};
static const struct sc_map_entry map_wood[] = {
	{ 0.6, RGB(0.666, 0.312, 0.2) }, { 0.6, RGB(0.4, 0.1333, 0.066) },
};
#undef RGB

#define MAP(m) m, sizeof m / sizeof m[0]

/* ------------------------------------------------------------- helpers */

static cs_real cycloidal(cs_real x)
{
	return sin(2 * CS_PI * x);
}

/* 0 -> 1 -> 0 over each unit (POV-Ray's Triangle_Wave). */
static cs_real triangle_wave(cs_real x)
{
	cs_real f = x - floor(x);
	return f >= 0.5 ? 2 * (1 - f) : 2 * f;
}

static cs_real frac(cs_real x)
{
	return x - floor(x);
}

/* Marble, wood and agate read the turbulence themselves. */
static bool has_own_turbulence(enum sc_pattern_kind kind)
{
	return sc_pattern_info(kind)->flags & SC_PATF_OWN_TURBULENCE;
}

static bool has_turbulence(const struct sc_pattern *pat)
{
	return pat->turbulence.x != 0 || pat->turbulence.y != 0 ||
	       pat->turbulence.z != 0;
}

cs_real pattern_turbulence(const struct sc_pattern *pat, struct vec3 p)
{
	return noise_turbulence(p, pat->octaves, pat->omega, pat->lambda,
				pat->noise_generator);
}

/* The turbulence warp: p displaced by vector turbulence, per axis. */
static struct vec3 warp_point(const struct sc_pattern *pat, struct vec3 p)
{
	if (!has_turbulence(pat) || has_own_turbulence(pat->kind))
		return p;
	struct vec3 d = noise_dturbulence(p, pat->octaves, pat->omega,
					  pat->lambda);
	return v3_add(p, v3_mul(d, pat->turbulence));
}

bool pattern_is_warped(const struct sc_pattern *pat)
{
	return pat->nwarps > 0 ||
	       (has_turbulence(pat) && !has_own_turbulence(pat->kind));
}

struct vec3 pattern_warped_point(const struct sc_pattern *pat, struct vec3 p)
{
	return warp_point(pat, pattern_warps(pat, p));
}

/* --------------------------------------------------------- list patterns */

static cs_real checker(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat;
	double sum = floor(p.x + POV_EPSILON) + floor(p.y + POV_EPSILON) +
		     floor(p.z + POV_EPSILON);
	return fmod(fabs(sum), 2);
}

/* Hexagons in the x-z plane, after Ernest MacDougal Campbell III: the
 * plane is folded into a 6 x 6 grid of half-triangle blocks whose colour
 * is known, and the diagonal blocks are split by their slope. */
static cs_real hexagon(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat;
	static const unsigned char plain_outer[6] = { 0, 1, 1, 2, 2, 0 };
	static const unsigned char plain_inner[6] = { 2, 2, 0, 0, 1, 1 };
	static const unsigned char split_below[6] = { 0, 2, 1, 0, 2, 1 };
	static const unsigned char split_above[6] = { 2, 1, 0, 2, 1, 0 };
	const cs_real half_width = 0.5, height = 0.866025404;
	cs_real x = fabs(p.x);
	/* 5.196152424 = 6 * height: z < 0 is shifted, not mirrored */
	cs_real z = p.z < 0 ? 5.196152424 - fabs(p.z) : p.z;
	cs_real xs = x / half_width, zs = z / height;
	xs -= floor(xs / 6) * 6;
	zs -= floor(zs / 6) * 6;
	int xm = ((int)floor(xs) % 6 + 6) % 6, zm = ((int)floor(zs) % 6 + 6) % 6;

	if (xm == 0 || xm == 5)
		return plain_outer[zm];
	if (xm == 2 || xm == 3)
		return plain_inner[zm];
	cs_real xl = xs - xm, zl = zs - zm;
	if ((xm + zm) % 2 == 1)
		xl = 1 - xl;
	if (xl == 0)
		xl = 0.0001;
	return zl / xl < 1 ? split_below[zm] : split_above[zm];
}

/* Running-bond bricks: mortar 0, brick 1 (POV-Ray's brick, Dan Farmer). */
static cs_real brick(const struct sc_pattern *pat, struct vec3 p)
{
	struct vec3 size = pat->brick_size;
	cs_real mortar = pat->mortar, fudge = POV_EPSILON + mortar;
	cs_real x = p.x + fudge, y = p.y + fudge, z = p.z + fudge;

	if (frac(y / size.y) <= mortar / size.y)
		return 0;
	bool course_a = frac(y / size.y * 0.5) <= 0.5;
	cs_real ex = frac(x / size.x + (course_a ? 0 : 0.5));
	cs_real ez = frac(z / size.z + (course_a ? 0.5 : 0));
	return ex <= mortar / size.x || ez <= mortar / size.z ? 0 : 1;
}

/* --------------------------------------------------- continuous patterns */

static cs_real gradient(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real r = v3_dot(p, pat->gradient);
	return r > 1 ? fmod(r, 1) : r;
}

/* The angle about y as POV-Ray measures it, 0.25 + (atan2(x, z) + pi)/2pi:
 * after the wave modifiers' wrap, 0 (or 1) at +x, 0.25 at -z, 0.5 at -x and
 * 0.75 at +z. */
static cs_real radial(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat;
	if (fabs(p.x) < 0.001 && fabs(p.z) < 0.001)
		return 0.25;
	return 0.25 + (atan2(p.x, p.z) + CS_PI) / (2 * CS_PI);
}

static cs_real leopard(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat;
	cs_real s = (sin(p.x) + sin(p.y) + sin(p.z)) / 3;
	return s * s;
}

static cs_real marble(const struct sc_pattern *pat, struct vec3 p)
{
	if (!has_turbulence(pat))
		return p.x;
	return p.x + pat->turbulence.x * pattern_turbulence(pat, p);
}

/* Concentric cylinders about z, their radius wobbled by turbulence. */
static cs_real wood(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real x = p.x, y = p.y;
	if (has_turbulence(pat)) {
		struct vec3 d = noise_dturbulence(p, pat->octaves, pat->omega,
						  pat->lambda);
		x += cycloidal((p.x + d.x) * pat->turbulence.x);
		y += cycloidal((p.y + d.y) * pat->turbulence.y);
	}
	return sqrt(x * x + y * y);
}

/* Bands along z bent by turbulence weighted by agate_turb (which POV-Ray
 * keeps in single precision). */
static cs_real agate(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real turb = (double)(float)pat->agate_turb * pattern_turbulence(pat, p);
	cs_real v = 0.5 * (cycloidal(1.3 * turb + 1.1 * p.z) + 1);
	return v < 0 ? 0 : pow(fmin(v, 1), 0.77);
}

/* 1/f sum of |noise| at 4 p: generator 1's noise about 0.5, the others'
 * stretched to [-1, 1] and cut at 0.5 (POV-Ray's granite). */
static cs_real granite(const struct sc_pattern *pat, struct vec3 p)
{
	int gen = pat->noise_generator;
	struct vec3 q = v3_scale(p, 4);
	cs_real sum = 0, freq = 1;
	for (int i = 0; i < GRANITE_OCTAVES; i++, freq *= 2) {
		cs_real n = noise_value(v3_scale(q, freq), gen);
		sum += (gen == NOISE_ORIGINAL ? fabs(0.5 - n)
					      : fmin(fabs(1 - 2 * n), 0.5)) / freq;
	}
	return sum;
}

/* An octave of wrinkles: generators 2 and 3 stretch their noise to
 * 2n - 0.5, clamped to [0, 1]. */
static cs_real wrinkle(struct vec3 p, int gen)
{
	cs_real n = noise_value(p, gen);
	return gen > NOISE_ORIGINAL ? fmin(fmax(2 * n - 0.5, 0), 1) : n;
}

static cs_real wrinkles(const struct sc_pattern *pat, struct vec3 p)
{
	int gen = pat->noise_generator;
	cs_real value = wrinkle(p, gen);
	cs_real lambda = 2, omega = 0.5;
	for (int i = 1; i < WRINKLES_OCTAVES; i++) {
		value += omega * wrinkle(v3_scale(p, lambda), gen);
		lambda *= 2;
		omega *= 0.5;
	}
	return value / 2;
}

/* The wave sources a pattern uses: its number_of_waves, all ten where a
 * pattern was made without one. */
static int nsources(const struct sc_pattern *pat)
{
	int n = pat->number_of_waves;
	return n >= 1 && n <= NWAVE_SOURCES ? n : NWAVE_SOURCES;
}

/* Distance from wave source i, and the unit direction from it in *dir. */
static cs_real source_distance(int i, struct vec3 p, struct vec3 *dir)
{
	struct vec3 d = v3_sub(p, wave_sources[i].centre);
	cs_real len = v3_length(d);
	if (len == 0)
		len = 1;
	*dir = v3_scale(d, 1 / len);
	return len;
}

/* As a pigment POV-Ray applies frequency and phase inside waves and
 * ripples and then again as wave modifiers; so does cscene. */
static cs_real waves(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real sum = 0;
	for (int i = 0; i < nsources(pat); i++) {
		struct vec3 dir;
		cs_real f = wave_sources[i].frequency;
		cs_real len = source_distance(i, p, &dir);
		sum += cycloidal(len * pat->frequency * f + pat->phase) / f;
	}
	return 0.2 * (2.5 + sum / nsources(pat));
}

static cs_real ripples(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real sum = 0;
	for (int i = 0; i < nsources(pat); i++) {
		struct vec3 dir;
		cs_real len = source_distance(i, p, &dir);
		sum += cycloidal(len * pat->frequency + pat->phase);
	}
	return 0.5 * (1 + sum / nsources(pat));
}

static cs_real wave_number(const struct sc_cosine_wave *w)
{
	return w->wavelength != 0 ? 2 * CS_PI / w->wavelength : 0;
}

cs_real pattern_cosine_height(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real h = 0;
	for (size_t i = 0; i < pat->nwaves; i++) {
		const struct sc_cosine_wave *w = &pat->waves[i];
		h += w->amplitude * cos(wave_number(w) * v3_dot(w->direction, p) +
					w->phase_radians);
	}
	return h;
}

struct vec3 pattern_cosine_gradient(const struct sc_pattern *pat,
				    struct vec3 p)
{
	struct vec3 g = v3(0, 0, 0);
	for (size_t i = 0; i < pat->nwaves; i++) {
		const struct sc_cosine_wave *w = &pat->waves[i];
		cs_real k = wave_number(w);
		cs_real s = sin(k * v3_dot(w->direction, p) + w->phase_radians);
		g = v3_madd(g, w->direction, -w->amplitude * k * s);
	}
	return g;
}

/* As a pigment, the height mapped from [-sum |amplitude|, +sum] to [0, 1]. */
static cs_real cosine_value(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real total = 0;
	for (size_t i = 0; i < pat->nwaves; i++)
		total += fabs(pat->waves[i].amplitude);
	if (total == 0)
		return 0.5;
	return 0.5 * (1 + pattern_cosine_height(pat, p) / total);
}

/* -------------------------------------------------------------- values */

/* The pattern's own value at an already warped point, before waves. */
static cs_real raw_value(const struct sc_pattern *pat, struct vec3 p)
{
	return pattern_kind_of(pat->kind)->value(pat, p);
}

/* ------------------------------------------------------------- the rows */

/* No value of their own: a solid colour, image_map's colours, average's
 * entries (pattern_map.c) */
static cs_real no_value(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat, (void)p;
	return 0;
}

static cs_real noise_pattern(const struct sc_pattern *pat, struct vec3 p)
{
	return noise_value(p, pat->noise_generator);
}

static cs_real onion(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat;
	return fmod(v3_length(p), 1);
}

static cs_real dents(const struct sc_pattern *pat, struct vec3 p)
{
	return pow(noise_value(p, pat->noise_generator), 3);
}

#define ROW(name, fn) const struct pattern_kind name##_pattern = { .value = fn }
#define ROW_MAP(name, fn, m) const struct pattern_kind name##_pattern = { \
	.value = fn, .map = m, .nmap = sizeof m / sizeof m[0] }
ROW(solid, no_value);
ROW(checker, checker);
ROW(hexagon, hexagon);
ROW(brick, brick);
ROW(gradient, gradient);
ROW_MAP(radial, radial, map_radial);
ROW(onion, onion);
ROW(leopard, leopard);
ROW_MAP(marble, marble, map_marble);
ROW_MAP(wood, wood, map_wood);
ROW_MAP(agate, agate, map_agate);
ROW_MAP(bozo, noise_pattern, map_bozo);
ROW(granite, granite);
ROW(spotted, noise_pattern);
ROW(waves, waves);
ROW(ripples, ripples);
ROW(bumps, noise_pattern);
ROW(dents, dents);
ROW(wrinkles, wrinkles);
ROW(cosine_waves, cosine_value);
ROW(average, no_value);
ROW(image_map, no_value);
#undef ROW
#undef ROW_MAP

/* frequency, phase and the wave shape (POV-Ray ContinuousPattern). */
static cs_real apply_wave(const struct sc_pattern *pat, cs_real v)
{
	if (pat->frequency != 0)
		v = fmod(v * pat->frequency + pat->phase, WAVE_MODULUS);
	if (v < 0)
		v -= floor(v);
	switch (pat->wave_type) {
	case WAVE_RAMP:		return v;
	case WAVE_SINE:		return 0.5 * (1 + cycloidal(v));
	case WAVE_TRIANGLE:	return triangle_wave(v);
	case WAVE_SCALLOP:	return fabs(cycloidal(0.5 * v));
	case WAVE_CUBIC:	return v * v * (3 - 2 * v);
	case WAVE_POLY:		return pow(v, pat->wave_exponent);
	}
	return v;
}

/* The value at a point the turbulence warp has already moved. */
static cs_real value_at(const struct sc_pattern *pat, struct vec3 p)
{
	cs_real v = raw_value(pat, p);
	return sc_pattern_is_list(pat->kind) || pat->kind == PAT_SOLID ? v
							    : apply_wave(pat, v);
}

cs_real pattern_value(const struct sc_pattern *pat, struct vec3 p)
{
	return value_at(pat, pattern_warped_point(pat, p));
}

cs_real pattern_value_on(const struct sc_pattern *pat, struct vec3 p,
			 const struct pattern_surface *s)
{
	const struct pattern_kind *k = pattern_kind_of(pat->kind);
	if (!k->on_surface)
		return pattern_value(pat, p);
	struct vec3 q = warp_point(pat, pattern_warps(pat, p));
	return apply_wave(pat, s ? k->on_surface(pat, q, s) : 0);
}

/* ------------------------------------------------------------- pigments */

static struct rgbft lerp_colour(struct rgbft a, struct rgbft b, cs_real t)
{
	return (struct rgbft){ a.r + t * (b.r - a.r), a.g + t * (b.g - a.g),
			       a.b + t * (b.b - a.b), a.f + t * (b.f - a.f),
			       a.t + t * (b.t - a.t) };
}

/* POV-Ray's BlendMap::Search: below the first entry its colour, above the
 * last the last's, between two entries a linear blend (at a repeated value
 * the later entry wins from above). */
static struct rgbft map_lookup(const struct sc_map_entry *map, size_t n,
			       cs_real v)
{
	if (v >= map[n - 1].value)
		return map[n - 1].colour;
	size_t i = 0;
	while (v > map[i].value)
		i++;
	if (i == 0 || v == map[i].value)
		return map[i].colour;
	cs_real t = (v - map[i - 1].value) / (map[i].value - map[i - 1].value);
	return lerp_colour(map[i - 1].colour, map[i].colour, t);
}

struct rgbft pattern_map_colour(const struct sc_pattern *pat, cs_real value)
{
	if (pat->map && pat->nmap > 0)
		return map_lookup(pat->map, pat->nmap, value);
	const struct pattern_kind *k = pattern_kind_of(pat->kind);
	if (k->map)
		return map_lookup(k->map, k->nmap, value);
	return map_lookup(MAP(map_gray), value);
}

struct vec3 pattern_space_point(const struct sc_pattern *pat, struct vec3 p,
				const struct pattern_surface *s)
{
	if (pat->uv_mapping && s) {
		struct vec2 uv = pattern_surface_uv(s);
		p = v3(uv.x, uv.y, 0);
	}
	return xf_point(&pat->xf.inv, p);
}

struct rgbft pattern_pigment(const struct sc_pigment *pig, struct vec3 p)
{
	return pattern_pigment_on(pig, p, NULL);
}

struct rgbft pattern_pigment_on(const struct sc_pigment *pig, struct vec3 p,
				const struct pattern_surface *s)
{
	const struct sc_pattern *pat = &pig->pattern;
	if (pat->kind == PAT_SOLID)
		return pig->colour;
	if (pat->blend)
		return pattern_blend_pigment(pig, p, s);
	if (pat->kind == PAT_IMAGE_MAP)
		return pattern_image_colour(pat->image, warp_point(pat,
			pattern_warps(pat, pattern_space_point(pat, p, s))));
	cs_real v = pattern_value_on(pat, pattern_space_point(pat, p, s), s);
	if (sc_pattern_is_list(pat->kind)) {
		/* compared, not cast: a NaN point picks entry 0 */
		int i = v >= 2 && pat->kind == PAT_HEXAGON ? 2 : v >= 1 ? 1 : 0;
		return pat->list[i];
	}
	return pattern_map_colour(pat, v);
}

/* -------------------------------------------------------------- normals */

/* POV-Ray's normal for patterns without their own: the value sampled on a
 * small tetrahedron, a difference quotient of its gradient (for smooth
 * patterns -(5 * 4/3 * 0.02) * amount * gradient), and grooves along the
 * edges of patterns with steps, as in POV-Ray. */
static struct vec3 slope_bump(const struct sc_pattern *pat, cs_real amount,
			      struct vec3 p, cs_real accuracy)
{
	struct vec3 d = v3(0, 0, 0);
	/* accuracy moves the samples; POV-Ray scales the gain to match */
	cs_real delta = accuracy > 0 ? accuracy : SLOPE_DELTA;
	cs_real gain = SLOPE_GAIN * SLOPE_DELTA / delta;
	for (int i = 0; i < 4; i++) {
		cs_real v = value_at(pat, v3_madd(p, pyramid[i], delta));
		if (pat->slope)
			v = pattern_slope_height(pat, v);
		d = v3_madd(d, pyramid[i], v * amount * gain);
	}
	return d;
}

static struct vec3 dents_bump(cs_real amount, struct vec3 p, int gen)
{
	cs_real n = noise_value(p, gen);
	return v3_scale(noise_dnoise(p), n * n * n * amount);
}

static struct vec3 wrinkles_bump(cs_real amount, struct vec3 p)
{
	struct vec3 sum = v3(0, 0, 0);
	cs_real scale = 1;
	for (int i = 0; i < WRINKLES_OCTAVES; i++, scale *= 2) {
		struct vec3 d = noise_dnoise(v3_scale(p, scale));
		sum = v3_add(sum, v3_scale(v3(fabs(d.x), fabs(d.y), fabs(d.z)),
					   1 / scale));
	}
	return v3_scale(sum, amount);
}

/* Concentric sine waves about each source: the slope of waves of height
 * proportional to cos, as POV-Ray's waves and ripples normals. */
static struct vec3 source_bump(const struct sc_pattern *pat, cs_real amount,
			       struct vec3 p, bool own_frequencies)
{
	struct vec3 d = v3(0, 0, 0);
	for (int i = 0; i < nsources(pat); i++) {
		struct vec3 dir;
		cs_real f = own_frequencies ? wave_sources[i].frequency : 1;
		cs_real len = source_distance(i, p, &dir);
		cs_real s = cycloidal(len * pat->frequency * f + pat->phase);
		d = v3_madd(d, dir, s * amount / (f * nsources(pat)));
	}
	return d;
}

/* The displacement POV-Ray adds to the pattern-space unit normal. */
static struct vec3 pattern_bump(const struct sc_normal *nrm, struct vec3 p)
{
	const struct sc_pattern *pat = &nrm->pattern;
	cs_real amount = nrm->amount * nrm->bump_size;
	struct vec3 q = warp_point(pat, pattern_warps(pat, p));

	switch (pat->kind) {
	case PAT_BUMPS:		return v3_scale(noise_dnoise(q), amount);
	case PAT_DENTS:		return dents_bump(amount, q,
						  pat->noise_generator);
	case PAT_WRINKLES:	return wrinkles_bump(amount, q);
	case PAT_WAVES:		return source_bump(pat, amount, q, true);
	case PAT_RIPPLES:	return source_bump(pat, amount, q, false);
	default:		return slope_bump(pat, amount, q, nrm->accuracy);
	}
}

/* cosine_waves: n tilted by the world gradient of the height field (a
 * gradient maps to world as a normal does), so a flat surface with this
 * normal bends light as the wavy surface p + h(p) n would. */
static struct vec3 cosine_normal(const struct sc_normal *nrm, struct vec3 p,
				 struct vec3 n)
{
	const struct sc_pattern *pat = &nrm->pattern;
	struct vec3 g = xf_normal(&pat->xf, pattern_cosine_gradient(pat, p));
	struct vec3 tangential = v3_madd(g, n, -v3_dot(g, n));
	return v3_madd(n, tangential, -nrm->bump_size);
}

static bool is_usable(struct vec3 v)
{
	cs_real len = v3_length(v);
	return isfinite(len) && len > 0;
}

struct vec3 pattern_perturb_normal(const struct sc_normal *nrm, struct vec3 p,
				   struct vec3 n)
{
	return pattern_perturb_normal_on(nrm, p, n, NULL);
}

struct vec3 pattern_perturb_normal_on(const struct sc_normal *nrm,
				      struct vec3 p, struct vec3 n,
				      const struct pattern_surface *s)
{
	const struct sc_pattern *pat = &nrm->pattern;
	struct vec3 pp = pattern_space_point(pat, p, s), out;

	if (pat->kind == PAT_SOLID)
		return n;
	if (pat->blend)
		return pattern_blend_normal(nrm, p, n, s);
	if (pat->kind == PAT_COSINE_WAVES) {
		out = cosine_normal(nrm, pp, n);
	} else {
		/* as POV-Ray: perturb the unit normal in pattern space (its
		 * Warp_Normal: through the transforms, not the warps) */
		struct xform to_world = pat->xf;
		for (size_t i = pat->nwarps; i-- > 0;)
			to_world = xf_then(pat->warps[i].inner, to_world);
		struct xform to_pattern = xf_inverse(to_world);
		struct vec3 np = v3_normalize(xf_normal(&to_pattern, n));
		if (pat->kind == PAT_IMAGE_MAP)
			np = pattern_image_bump(pat->image, nrm->amount *
						nrm->bump_size, pp, np);
		else
			np = v3_add(np, pattern_bump(nrm, pp));
		out = xf_normal(&to_world, np);
	}
	return is_usable(out) ? v3_normalize(out) : n;
}
