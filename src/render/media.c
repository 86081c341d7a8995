/*
 * media.c: POV-Ray 3.7's media along a ray segment (media.h).  A sample at
 * a point gives the light added per unit length (emission and the lights
 * scattered towards the ray) and the extinction per unit length, both
 * summed over the media and scaled by each medium's densities.  The
 * segment is cut into `intervals`; within each, method 3 samples the ends
 * of (samples + 1) / 2 sub-intervals and their midpoints recursively
 * while neighbours differ by more than aa_threshold (down to aa_level),
 * and integrates each sub-interval exactly for its mean coefficients:
 * L += C (1 - exp(-tau)) / sigma_t behind the optical depth already
 * crossed, so a constant medium without scattering is exact for any
 * setting.  Methods 1 and 2 take samples at random or stratified points
 * of each interval (method 1 adds samples up to the maximum while their
 * variance exceeds `variance`).  Spotlights and cylinder lights light
 * only where the ray crosses their cone: those stretches get their own
 * intervals, as POV-Ray's lit intervals (with `ratio` of the samples).
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>

#include "render/fog.h"
#include "render/media.h"
#include "render/pattern.h"
#include "spectral/spectrum.h"

/* How far a ray that leaves the scene sees the atmosphere's media */
#define MEDIA_FAR 1e7
/* Intervals a segment is cut into at most */
#define MAX_INTERVALS 256
/* Crossings a shadow ray's media walk remembers */
#define MAX_CROSSINGS 64
/* Lit stretches (spotlight cones) of one segment at most */
#define MAX_LIT 16
/* Below this a coefficient is no coefficient (POV-Ray's EPSILON) */
#define MEDIA_EPSILON 1e-10
/* The lights of a segment's end samples are looked for this far inside
 * it, relative to the size of the numbers (the origin's distance from 0
 * and the depth, this far at most) */
#define SHADOW_NUDGE 1e-9
#define SHADOW_NUDGE_REACH 1e3

/* ------------------------------------------------------------ colours */

static struct col3 in_mode(struct rgbft c, cs_real lambda_nm)
{
	if (lambda_nm == 0)
		return col3(c.r, c.g, c.b);
	cs_real rgb[3] = { c.r, c.g, c.b };
	return col3_splat(spec_rgb_to_value(rgb, lambda_nm));
}

static struct col3 col3_exp_neg(struct col3 a)
{
	return col3(exp(-a.r), exp(-a.g), exp(-a.b));
}

/* (1 - exp(-x)) / x, 1 at 0 */
static cs_real exp_ratio(cs_real x)
{
	return fabs(x) < 1e-9 ? 1 - x / 2 : -expm1(-x) / x;
}

static struct col3 col3_exp_ratio(struct col3 a)
{
	return col3(exp_ratio(a.r), exp_ratio(a.g), exp_ratio(a.b));
}

/* POV-Ray's ColourDistance */
static cs_real colour_distance(struct col3 a, struct col3 b)
{
	return fabs(a.r - b.r) + fabs(a.g - b.g) + fabs(a.b - b.b);
}

/* ------------------------------------------------------------ the scene */

static bool interior_has_media(const struct sc_object *o)
{
	if (o->interior && o->interior->nmedia)
		return true;
	if (o->kind >= OBJ_UNION)
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			if (interior_has_media(o->u.csg.children[i]))
				return true;
	return false;
}

bool media_in_interiors(const struct sc_scene *s)
{
	for (size_t i = 0; i < s->nobjects; i++)
		if (interior_has_media(s->objects[i]))
			return true;
	return false;
}

bool media_in_scene(const struct sc_scene *s)
{
	return s->nmedia || media_in_interiors(s);
}

/* media_gather without the atmosphere's; false: some interior is not
 * hollow (out empty). */
static bool gather_interiors(const struct sc_interior *const *in, int n,
			     struct media_set *out)
{
	out->n = 0;
	for (int k = 0; k < n; k++)
		if (!in[k]->hollow)
			return false;
	for (int k = 0; k < n; k++)
		for (size_t i = 0; i < in[k]->nmedia && out->n < MEDIA_MAX; i++)
			out->m[out->n++] = &in[k]->media[i];
	return true;
}

void media_gather(const struct sc_scene *s, const struct sc_interior *const *in,
		  int n, struct media_set *out)
{
	if (!gather_interiors(in, n, out))
		return;
	for (size_t i = 0; i < s->nmedia && out->n < MEDIA_MAX; i++)
		out->m[out->n++] = &s->media[i];
}

cs_real media_phase(const struct sc_media *m, cs_real cos_angle)
{
	cs_real mu = fmax(-1.0, fmin(1.0, cos_angle));
	cs_real g = m->eccentricity;
	switch (m->scattering_kind) {
	case SCATTER_ISOTROPIC: return 1;
	case SCATTER_MIE_HAZY:
		return 0.576655375 * (1 + 9 * pow(0.5 * (1 + mu), 8));
	case SCATTER_MIE_MURKY:
		return 0.495714547 * (1 + 50 * pow(0.5 * (1 + mu), 32));
	case SCATTER_RAYLEIGH: return 0.799372013 * (1 + mu * mu);
	case SCATTER_HENYEY_GREENSTEIN:
		return (1 - g * g) / pow(1 + g * g - 2 * g * mu, 1.5);
	}
	assert(!"a scattering kind");
	return 1;
}

/* ------------------------------------------------------------ samples */

/* One point's coefficients: light added and extinction, per unit length;
 * kept: the part of c the lights' caller sums (media_lights), which the
 * sampling's decisions, taken on c, do not see. */
struct sample {
	struct col3 c, ext, kept;
};

struct segment {
	const struct media_set *ms;
	struct vec3 org, dir;
	cs_real lambda_nm;
	const struct media_lights *L;	/* NULL: a shadow ray */
	struct sampler *smp;
	bool scatters;			/* some medium scatters */
	cs_real depth;			/* its length (0: a shadow ray's) */
	cs_real nudge;			/* see SHADOW_NUDGE */
};

static struct col3 density_at(const struct sc_media *m, struct vec3 p,
			      cs_real lambda_nm)
{
	struct col3 d = col3_splat(1);
	for (size_t i = 0; i < m->ndensity; i++)
		d = col3_mul(d, in_mode(pattern_pigment(m->density[i], p),
					lambda_nm));
	return d;
}

/* The lights scattered towards the ray at p, given each medium's
 * scattering there (sc). */
static struct col3 in_scattered(const struct segment *g, struct vec3 p,
				const struct col3 *sc)
{
	struct col3 sum = { 0, 0, 0 };
	for (size_t i = 0; i < g->L->nlights; i++) {
		const struct light *l = &g->L->lights[i];
		if (!l->sc->media_interaction)
			continue;
		struct vec3 to;
		struct col3 lc = g->L->reach(g->L->ctx, l, p, g->lambda_nm, &to);
		if (col3_is_black(lc, MEDIA_EPSILON))
			continue;
		cs_real cos_angle = v3_dot(to, g->dir);
		struct col3 k = { 0, 0, 0 };
		for (int j = 0; j < g->ms->n; j++)
			k = col3_madd(k, sc[j], col3_splat(
				media_phase(g->ms->m[j], cos_angle)));
		sum = col3_madd(sum, k, lc);
	}
	return sum;
}

static struct sample sample_at(const struct segment *g, cs_real s)
{
	struct vec3 p = v3_madd(g->org, g->dir, s);
	struct sample r = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
	struct col3 sc[MEDIA_MAX];
	for (int i = 0; i < g->ms->n; i++) {
		const struct sc_media *m = g->ms->m[i];
		struct col3 d = density_at(m, p, g->lambda_nm);
		struct col3 scat = in_mode(m->scattering, g->lambda_nm);
		struct col3 ext = col3_add(in_mode(m->absorption, g->lambda_nm),
					   col3_scale(scat, m->extinction));
		r.ext = col3_madd(r.ext, d, ext);
		sc[i] = col3_mul(d, scat);
		if (g->L)
			r.c = col3_madd(r.c, d, in_mode(m->emission, g->lambda_nm));
	}
	if (g->L && g->L->sum_emission)
		r.kept = r.c;
	if (g->L && g->scatters) {
		/* the lights of a sample at an end are seen from just inside:
		 * there the surface that ends the segment would shadow its
		 * own point (POV-Ray's shadow rays skip what is that near) */
		cs_real lit_at = fmin(fmax(s, g->nudge), g->depth - g->nudge);
		struct col3 in = in_scattered(g, v3_madd(g->org, g->dir, lit_at),
					      sc);
		r.c = col3_add(r.c, in);
		if (g->L->sum_lights)
			r.kept = col3_add(r.kept, in);
	}
	return r;
}

static struct sample mean2(struct sample a, struct sample b)
{
	return (struct sample){ col3_scale(col3_add(a.c, b.c), 0.5),
				col3_scale(col3_add(a.ext, b.ext), 0.5),
				col3_scale(col3_add(a.kept, b.kept), 0.5) };
}

/* ------------------------------------------------------- method 3 */

struct interval {
	cs_real s0, s1;
	struct col3 te;		/* light it adds at its start */
	struct col3 od;		/* its optical depth */
};

static cs_real jittered(const struct segment *g, const struct sc_media *im,
			cs_real s, cs_real width)
{
	if (im->jitter == 0)
		return s;
	return s + im->jitter * width * (sampler_next(g->smp) - 0.5);
}

/* The mean coefficients over [a, b] from its ends and midpoints, the
 * midpoints taken while neighbours differ (POV-Ray's
 * ComputeOneMediaSampleRecursive, with the trapezoid's weights). */
static struct sample refine(const struct segment *g, const struct sc_media *im,
			    cs_real a, cs_real b, struct sample sa,
			    struct sample sb, int depth, cs_real threshold)
{
	cs_real m = jittered(g, im, 0.5 * (a + b), b - a);
	struct sample sm = sample_at(g, m);
	if (depth <= 0)
		return mean2(mean2(sa, sb), sm);
	struct sample left = colour_distance(sa.c, sm.c) > threshold
		? refine(g, im, a, m, sa, sm, depth - 1, threshold)
		: mean2(sa, sm);
	struct sample right = colour_distance(sm.c, sb.c) > threshold
		? refine(g, im, m, b, sm, sb, depth - 1, threshold)
		: mean2(sm, sb);
	return mean2(left, right);
}

static void adaptive(const struct segment *g, const struct sc_media *im,
		     cs_real aa_threshold, struct interval *iv)
{
	int k = (im->samples_min + 1) / 2;
	if (k < 1)
		k = 1;
	cs_real len = iv->s1 - iv->s0, dd = len / k;
	/* POV-Ray compares samples scaled by the interval's length */
	cs_real threshold = len > 0 ? aa_threshold / len : (cs_real)INFINITY;
	struct sample s0 = sample_at(g, iv->s0);
	for (int j = 1; j <= k; j++) {
		cs_real b = j == k ? iv->s1 : jittered(g, im, iv->s0 + j * dd, dd);
		cs_real a = iv->s0 + (j - 1) * dd;
		struct sample s1 = sample_at(g, b);
		struct sample mean = refine(g, im, a, b, s0, s1, im->aa_level - 1,
					    threshold);
		struct col3 tau = col3_scale(mean.ext, dd);
		struct col3 add = col3_mul(col3_scale(mean.kept, dd),
					   col3_exp_ratio(tau));
		iv->te = col3_madd(iv->te, add, col3_exp_neg(iv->od));
		iv->od = col3_add(iv->od, tau);
		s0 = s1;
	}
}

/* ------------------------------------------------------ methods 1, 2 */

static void regular(const struct segment *g, const struct sc_media *im,
		    struct interval *iv)
{
	cs_real len = iv->s1 - iv->s0;
	struct col3 te = { 0, 0, 0 }, te2 = { 0, 0, 0 }, od = { 0, 0, 0 };
	struct col3 kept = { 0, 0, 0 };
	int n = 0;
	for (;;) {
		cs_real d;
		if (im->method == 2 && n < im->samples_min)
			d = (n + 0.5 + im->jitter * (sampler_next(g->smp) - 0.5)) /
			    im->samples_min;
		else
			d = sampler_next(g->smp);
		struct sample s = sample_at(g, iv->s0 + d * len);
		struct col3 fade = col3_exp_neg(col3_scale(s.ext, d * len));
		struct col3 c = col3_mul(col3_scale(s.c, len), fade);
		te = col3_add(te, c);
		kept = col3_add(kept, col3_mul(col3_scale(s.kept, len), fade));
		te2 = col3_add(te2, col3_mul(c, c));
		od = col3_madd(od, s.ext, col3_splat(len));
		n++;
		if (n < im->samples_min)
			continue;
		if (n >= im->samples_max || im->method == 2)
			break;
		/* the variance of the mean, as POV-Ray's Va */
		struct col3 mean = col3_scale(te, 1.0 / n);
		struct col3 va = col3_scale(col3_add(col3_scale(te2, 1.0 / n),
						     col3_scale(col3_mul(mean, mean), -1)),
					    1.0 / n);
		if (col3_max_abs(va) <= im->variance)
			break;
	}
	iv->te = col3_scale(kept, 1.0 / n);
	iv->od = col3_scale(od, 1.0 / n);
}

/* ------------------------------------------------------------ lit parts */

/* Whether the point at s along the ray is in l's cone or cylinder. */
static bool in_beam(const struct segment *g, const struct light *l, cs_real s)
{
	struct vec3 v = v3_sub(v3_madd(g->org, g->dir, s), l->sc->location);
	cs_real along = v3_dot(v, l->axis);
	if (along <= 0)
		return false;
	if (l->sc->kind == LIGHT_CYLINDER)
		return v3_dot(v, v) - along * along <= l->sc->falloff * l->sc->falloff;
	return along >= l->cos_falloff * v3_length(v);
}

/* Where the ray crosses light l's cone or cylinder, [*t1, *t2] (as
 * POV-Ray's ComputeSpotLightInterval and ComputeCylinderLightInterval):
 * the roots of the quadric cut the segment into at most three pieces,
 * and a convex beam meets a line in one stretch of them.  Other lights
 * light the whole segment. */
static bool lit_stretch(const struct segment *g, const struct light *l,
			cs_real depth, cs_real *t1, cs_real *t2)
{
	const struct sc_light *sl = l->sc;
	*t1 = 0;
	*t2 = depth;
	if (sl->kind != LIGHT_SPOT && sl->kind != LIGHT_CYLINDER)
		return true;
	struct vec3 v = v3_sub(g->org, sl->location);
	cs_real k1 = v3_dot(g->dir, l->axis), k2 = v3_dot(v, l->axis);
	cs_real m = sl->kind == LIGHT_SPOT
		? 1 / (l->cos_falloff * l->cos_falloff) : 1;
	cs_real r2 = sl->kind == LIGHT_SPOT ? 0 : sl->falloff * sl->falloff;
	cs_real a = 1 - k1 * k1 * m;
	cs_real b = v3_dot(v, g->dir) - k1 * k2 * m;
	cs_real c = v3_dot(v, v) - k2 * k2 * m - r2;
	cs_real cuts[4] = { 0, depth, depth, depth };
	int n = 1;
	cs_real disc = b * b - a * c;
	if (fabs(a) > MEDIA_EPSILON && disc > 0) {
		cs_real r = sqrt(disc);
		cs_real lo = fmin((-b + r) / a, (-b - r) / a);
		cs_real hi = fmax((-b + r) / a, (-b - r) / a);
		if (lo > 0 && lo < depth)
			cuts[n++] = lo;
		if (hi > 0 && hi < depth)
			cuts[n++] = hi;
	} else if (fabs(a) <= MEDIA_EPSILON && fabs(b) > MEDIA_EPSILON) {
		cs_real t = -c / (2 * b);
		if (t > 0 && t < depth)
			cuts[n++] = t;
	}
	cuts[n] = depth;
	bool any = false;
	for (int i = 0; i < n; i++) {
		cs_real mid = 0.5 * (cuts[i] + cuts[i + 1]);
		if (depth >= MEDIA_FAR && i == n - 1)
			mid = cuts[i] + fmin(1.0, 0.5 * (cuts[i + 1] - cuts[i]));
		if (!in_beam(g, l, mid))
			continue;
		if (!any)
			*t1 = cuts[i];
		*t2 = cuts[i + 1];
		any = true;
	}
	return any && *t2 > *t1;
}

/* ------------------------------------------------------------ a segment */

/* The medium whose settings sample: the one with most intervals, as
 * POV-Ray's IMedia */
static const struct sc_media *leading(const struct media_set *ms,
				      cs_real *aa_threshold)
{
	const struct sc_media *im = ms->m[0];
	*aa_threshold = HUGE_VAL;
	for (int i = 0; i < ms->n; i++) {
		if (ms->m[i]->intervals > im->intervals)
			im = ms->m[i];
		*aa_threshold = fmin(*aa_threshold, ms->m[i]->aa_threshold);
	}
	return im;
}

static bool set_scatters(const struct media_set *ms)
{
	for (int i = 0; i < ms->n; i++) {
		struct rgbft s = ms->m[i]->scattering;
		if (s.r != 0 || s.g != 0 || s.b != 0)
			return true;
	}
	return false;
}

static bool set_is_constant(const struct media_set *ms)
{
	for (int i = 0; i < ms->n; i++)
		if (ms->m[i]->ndensity)
			return false;
	return true;
}

/* Cuts [0, depth] into intervals: the lit stretches (merged) get ratio
 * of them, the dark ones the rest, each at least one. */
static int cut(const struct segment *g, const struct sc_media *im,
	       cs_real depth, bool one, struct interval *iv)
{
	cs_real s0[MAX_LIT], s1[MAX_LIT];
	int nlit = 0;
	bool whole = false;
	for (size_t i = 0; g->L && g->scatters && i < g->L->nlights; i++) {
		const struct light *l = &g->L->lights[i];
		cs_real a, b;
		if (!l->sc->media_interaction || !lit_stretch(g, l, depth, &a, &b))
			continue;
		if (a <= 0 && b >= depth)
			whole = true;
		else if (nlit < MAX_LIT)
			s0[nlit] = a, s1[nlit++] = b;
	}
	int want = im->intervals < MAX_INTERVALS ? im->intervals : MAX_INTERVALS;
	if (whole || nlit == 0) {
		int n = one && !whole && nlit == 0 ? 1 : want;
		for (int i = 0; i < n; i++)
			iv[i] = (struct interval){ depth * i / n,
						   depth * (i + 1) / n,
						   { 0, 0, 0 }, { 0, 0, 0 } };
		return n;
	}
	/* sort and merge the lit stretches, then alternate dark and lit */
	for (int i = 1; i < nlit; i++)
		for (int j = i; j > 0 && s0[j] < s0[j - 1]; j--) {
			cs_real t = s0[j]; s0[j] = s0[j - 1]; s0[j - 1] = t;
			t = s1[j]; s1[j] = s1[j - 1]; s1[j - 1] = t;
		}
	int m = 0;
	for (int i = 0; i < nlit; i++) {
		if (m > 0 && s0[i] <= s1[m - 1])
			s1[m - 1] = fmax(s1[m - 1], s1[i]);
		else
			s0[m] = s0[i], s1[m++] = s1[i];
	}
	cs_real bounds[2 * MAX_LIT + 2];
	bool lit[2 * MAX_LIT + 1];
	int nb = 0;
	bounds[nb] = 0;
	for (int i = 0; i < m; i++) {
		if (s0[i] > bounds[nb])
			lit[nb] = false, bounds[++nb] = s0[i];
		lit[nb] = true;
		bounds[++nb] = s1[i];
	}
	if (bounds[nb] < depth)
		lit[nb] = false, bounds[++nb] = depth;
	cs_real sum = 0;
	for (int i = 0; i < nb; i++)
		sum += lit[i] ? im->ratio : 1 - im->ratio;
	int n = 0;
	for (int i = 0; i < nb; i++) {
		cs_real w = lit[i] ? im->ratio : 1 - im->ratio;
		int k = sum > 0 ? (int)(w / sum * want) + 1 : 1;
		if (k > MAX_INTERVALS - n - (nb - i - 1))
			k = MAX_INTERVALS - n - (nb - i - 1);
		if (k < 1)
			k = 1;
		cs_real a = bounds[i], d = (bounds[i + 1] - a) / k;
		for (int j = 0; j < k; j++)
			iv[n++] = (struct interval){ a + j * d, a + (j + 1) * d,
						     { 0, 0, 0 }, { 0, 0, 0 } };
	}
	return n;
}

/* ------------------------------------------------------------ beams */

struct beam_sum {
	const struct segment *g;
	const struct interval *iv;
	const struct col3 *od_at;
	int n;
	struct col3 sum;
};

/* The optical depth from the segment's start to s, from its intervals
 * (linear within each: exact for constant media). */
static struct col3 depth_to(const struct beam_sum *b, cs_real s)
{
	int lo = 0, hi = b->n - 1;
	while (lo < hi) {
		int mid = (lo + hi + 1) / 2;
		if (b->iv[mid].s0 <= s)
			lo = mid;
		else
			hi = mid - 1;
	}
	const struct interval *iv = &b->iv[lo];
	cs_real w = iv->s1 - iv->s0;
	cs_real f = w > 0 ? fmin(1.0, fmax(0.0, (s - iv->s0) / w)) : 0;
	return col3_madd(b->od_at[lo], iv->od, col3_splat(f));
}

/* A beam's light scattered toward the ray where it crosses it: its flux
 * times each medium's scattering and phase there (beams.h), behind the
 * ray's extinction up to there. */
static void add_crossing(void *ctx, const struct bm_crossing *x)
{
	struct beam_sum *b = ctx;
	const struct segment *g = b->g;
	struct vec3 p = v3_madd(g->org, g->dir, x->t);
	cs_real cos_angle = -v3_dot(x->dir, g->dir);
	struct col3 k = { 0, 0, 0 };
	for (int j = 0; j < g->ms->n; j++) {
		const struct sc_media *m = g->ms->m[j];
		if (m->ignore_photons)
			continue;
		struct col3 sc = col3_mul(density_at(m, p, g->lambda_nm),
					  in_mode(m->scattering, g->lambda_nm));
		k = col3_madd(k, sc, col3_splat(media_phase(m, cos_angle)));
	}
	struct rgbft flux = { x->flux[0], x->flux[1], x->flux[2], 0, 0 };
	struct col3 add = col3_mul(k, in_mode(flux, g->lambda_nm));
	b->sum = col3_madd(b->sum, add, col3_exp_neg(depth_to(b, x->t)));
}

static struct col3 from_beams(const struct segment *g, cs_real depth,
			      const struct interval *iv,
			      const struct col3 *od_at, int n)
{
	struct beam_sum b = { g, iv, od_at, n, { 0, 0, 0 } };
	bm_gather(g->L->beams, g->L->chart, g->org, g->dir, depth,
		  add_crossing, &b);
	return b.sum;
}

struct col3 media_along(const struct media_set *ms, struct vec3 org,
			struct vec3 dir, cs_real depth, cs_real lambda_nm,
			const struct media_lights *L, struct sampler *smp,
			struct col3 behind)
{
	if (ms->n == 0)
		return behind;
	if (!isfinite(depth) || depth > MEDIA_FAR)
		depth = MEDIA_FAR;
	if (!(depth > 0))
		return behind;
	cs_real nudge = SHADOW_NUDGE * (v3_length(org) +
					fmin(depth, SHADOW_NUDGE_REACH));
	struct segment g = { ms, org, dir, lambda_nm, L, smp,
			     set_scatters(ms), depth, fmin(nudge, 0.25 * depth) };
	cs_real aa_threshold;
	const struct sc_media *im = leading(ms, &aa_threshold);
	struct interval iv[MAX_INTERVALS];
	int n = cut(&g, im, depth, set_is_constant(ms), iv);
	struct col3 te = { 0, 0, 0 }, od = { 0, 0, 0 };
	struct col3 od_at[MAX_INTERVALS];	/* before interval i */
	for (int i = 0; i < n; i++) {
		if (im->method == 3)
			adaptive(&g, im, aa_threshold, &iv[i]);
		else
			regular(&g, im, &iv[i]);
		te = col3_madd(te, iv[i].te, col3_exp_neg(od));
		od_at[i] = od;
		od = col3_add(od, iv[i].od);
	}
	if (L && L->beams && L->sum_beams && g.scatters)
		te = col3_add(te, from_beams(&g, depth, iv, od_at, n));
	return col3_madd(te, behind, col3_exp_neg(od));
}

/* ------------------------------------------------------------ shadows */

/* One sample when the media are constant, else the midpoints of
 * intervals * samples pieces. */
struct col3 media_depth(const struct media_set *ms, struct vec3 org,
				 struct vec3 dir, cs_real a, cs_real b,
				 cs_real lambda_nm)
{
	if (ms->n == 0 || !(b > a))
		return col3_splat(0);
	struct segment g = { ms, org, dir, lambda_nm, NULL, NULL, false, 0, 0 };
	cs_real aa;
	const struct sc_media *im = leading(ms, &aa);
	int n = set_is_constant(ms) ? 1 : im->intervals * im->samples_min;
	if (n > MAX_INTERVALS)
		n = MAX_INTERVALS;
	struct col3 od = { 0, 0, 0 };
	cs_real d = (b - a) / n;
	for (int i = 0; i < n; i++)
		od = col3_madd(od, sample_at(&g, a + (i + 0.5) * d).ext,
			       col3_splat(d));
	return od;
}

struct col3 media_fog_depth(const struct sc_scene *s, struct vec3 org,
			     struct vec3 dir, cs_real len, cs_real lambda_nm)
{
	struct fog_effect e = fog_along(s, org, dir, len);
	struct col3 att = in_mode((struct rgbft){ e.att[0], e.att[1], e.att[2],
						  0, 0 }, lambda_nm);
	return col3(-log(fmax(att.r, 1e-300)), -log(fmax(att.g, 1e-300)),
		    -log(fmax(att.b, 1e-300)));
}

struct crossing_rec {
	const struct sc_interior *in;
	cs_real t;
	bool entering;
};

/* The interiors the walk was in at its start: those it leaves before
 * entering them. */
static int start_set(const struct crossing_rec *x, int nx,
		     const struct sc_interior **open)
{
	int n = 0;
	for (int i = 0; i < nx; i++) {
		if (x[i].entering)
			continue;
		bool entered = false;
		for (int j = 0; j < i && !entered; j++)
			entered = x[j].entering && x[j].in == x[i].in;
		if (!entered && n < MEDIA_MAX)
			open[n++] = x[i].in;
	}
	return n;
}

static void toggle(const struct sc_interior **open, int *n,
		   const struct crossing_rec *x)
{
	if (x->entering) {
		if (*n < MEDIA_MAX)
			open[(*n)++] = x->in;
		return;
	}
	for (int k = *n - 1; k >= 0; k--)
		if (open[k] == x->in) {
			open[k] = open[--*n];
			return;
		}
}

struct col3 media_shadow(const struct world *w, const struct sc_scene *s,
			 struct vec3 org, struct vec3 dir, cs_real dist,
			 cs_real lambda_nm, bool atmosphere)
{
	struct crossing_rec x[MAX_CROSSINGS];
	int nx = 0;
	struct ray q = { org, dir, 0, dist, lambda_nm };
	cs_real travelled = 0;
	struct hit h;
	while (nx < MAX_CROSSINGS && q.tmax > 0 &&
	       world_intersect_nochart(w, &q, &h)) {
		travelled += h.t;
		if (h.interior)
			x[nx++] = (struct crossing_rec){
				h.interior, travelled, v3_dot(dir, h.ng) < 0 };
		q.org = world_hit_origin(&h, dir);
		q.tmax -= h.t;
	}
	const struct sc_interior *open[MEDIA_MAX];
	int nopen = start_set(x, nx, open);
	struct col3 od = { 0, 0, 0 };
	cs_real from = 0;
	for (int i = 0; i <= nx; i++) {
		cs_real to = i < nx ? x[i].t : dist;
		struct media_set ms;
		if (atmosphere)
			media_gather(s, open, nopen, &ms);
		else
			gather_interiors(open, nopen, &ms);
		od = col3_add(od, media_depth(&ms, org, dir, from, to,
						lambda_nm));
		if (atmosphere && nopen == 0 && s->nfogs && to > from)
			od = col3_add(od, media_fog_depth(s, v3_madd(org, dir, from),
						    dir, to - from, lambda_nm));
		if (i < nx)
			toggle(open, &nopen, &x[i]);
		from = to;
	}
	return col3_exp_neg(od);
}
