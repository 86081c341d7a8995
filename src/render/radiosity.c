/*
 * radiosity.c: the gathers and the cache policy of radiosity.h, steered by
 * POV-Ray 3.7's parameters as its radiosity.cpp reads them.
 *
 * Gathering: directions are Malley's method (a uniform point of the unit
 * disc lifted onto the hemisphere is cosine-distributed; pbrt 3rd ed.
 * 13.6.3), the disc's radius stratified over the rays and the azimuths
 * stepped by the golden ratio, so the mean of the radiances is the
 * irradiance over pi without weights.  A gather at depth d takes
 * max(5, count / 2^d) rays (POV-Ray: deeper bounces matter less, Ward et
 * al. halve the rays per bounce).  Its record's radius is the harmonic
 * mean distance of the hits, clamped to [minimum_reuse, maximum_reuse]
 * times the distance to the camera, both doubled per depth; its
 * rotational gradient is Ward and Heckbert's (1992), the integral of
 * L (n x w) over the hemisphere, estimated as mean((L_k - mean L)
 * (n x w_k) / cos theta_k) with the mean as a control variate.
 *
 * Reuse: a point accepts records within error_bound (low_error_factor
 * times that in the pretrace; doubled per depth; raised by 0.25 - weight
 * for points that weigh less than 0.25 in the image, as POV-Ray does).
 * Their weights summing to nearest_count / 4 (at depth 1 at most 2 / 4,
 * deeper 1 / 4) are enough; in the final pass, unless always_sample is
 * on, any weight is.  Otherwise the point gathers, and what it found
 * nearby joins the fresh gather with the records' total weight.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>

#include "render/radiosity.h"

/* The golden ratio's fraction, for the azimuths' low-discrepancy steps */
#define GOLDEN_FRACTION 0.6180339887498949
/* POV-Ray: fewer rays than this per gather at any depth are too noisy */
#define MIN_RAYS 5
/* POV-Ray's WEIGHT_ERROR_BOUND_OFFSET: points weighing less in the image
 * than this accept that much more error */
#define WEIGHT_OFFSET 0.25
/* A gather whose nearest hit is closer than this fraction of its largest
 * radius grazed two surfaces at once: it is used but not kept (POV-Ray) */
#define GRAZE_FRACTION 1e-4
/* The rotational gradient's 1 / cos theta stops growing here, near the
 * horizon, where cosine-weighted rays are rare and the term unbounded */
#define GRADIENT_MIN_COS 0.1

void radiosity_state_init(struct radiosity_state *st,
			  const struct rcache *shared, struct vec3 eye,
			  bool final)
{
	*st = (struct radiosity_state){ .shared = shared, .eye = eye,
					.final = final };
	for (int k = 0; k < RADIOSITY_SLOTS; k++)
		rcache_init(&st->own[k]);
}

void radiosity_state_fini(struct radiosity_state *st)
{
	for (int k = 0; k < RADIOSITY_SLOTS; k++)
		rcache_fini(&st->own[k]);
}

void radiosity_begin_tile(struct radiosity_state *st)
{
	for (int k = 0; k < RADIOSITY_SLOTS; k++)
		rcache_clear(&st->own[k]);
}

bool radiosity_applies(const struct sc_radiosity *rs, int depth)
{
	return rs->enabled && depth < rs->recursion_limit &&
	       depth < RCACHE_MAX_DEPTH;
}

static int rays_at(const struct sc_radiosity *rs, int depth)
{
	int n = (int)(rs->count * ldexp(1.0, -depth));
	return n > MIN_RAYS ? n : MIN_RAYS;
}

/* Records a point needs: nearest_count at the top, then 2, then 1. */
static int reuse_count(const struct sc_radiosity *rs, int depth)
{
	int n = rs->nearest_count;
	return depth == 0 ? n : depth == 1 ? (n < 2 ? n : 2) : 1;
}

/* A frame (t, b, n) about unit n (Duff et al. 2017), right-handed */
static void frame(struct vec3 n, struct vec3 *t, struct vec3 *b)
{
	cs_real sign = copysign(1.0, n.z);
	cs_real a = -1 / (sign + n.z);
	cs_real c = n.x * n.y * a;
	*t = v3(1 + sign * n.x * n.x * a, sign * c, -sign * n.x);
	*b = v3(c, sign + n.y * n.y * a, -n.y);
}

static struct col3 clamp_sample(const struct sc_radiosity *rs, struct col3 c)
{
	if (rs->max_sample < 0)
		return c;
	cs_real m = col3_max_abs(c);
	return m > rs->max_sample ? col3_scale(c, rs->max_sample / m) : c;
}

/* A fresh gather of nrays rays at pt into rec (all but its reach);
 * returns whether it is fit to keep. */
static bool gather(const struct sc_radiosity *rs,
		   const struct radiosity_point *pt, int nrays,
		   struct sampler *smp, const struct radiosity_tracer *T,
		   cs_real max_dist, struct rcache_record *rec)
{
	struct vec3 n = pt->n, t, b;
	frame(n, &t, &b);
	struct col3 sum = { 0, 0, 0 };
	struct vec3 g[3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
	struct vec3 levers = { 0, 0, 0 };
	cs_real inverse_sum = 0, nearest = (cs_real)INFINITY;
	struct vec3 to_nearest = n;
	cs_real phase = sampler_next(smp);
	for (int i = 0; i < nrays; i++) {
		cs_real u = (i + sampler_next(smp)) / nrays;
		cs_real phi = 2 * CS_PI * fmod(phase + i * GOLDEN_FRACTION, 1.0);
		cs_real r = sqrt(u), cos_theta = sqrt(fmax(0.0, 1 - u));
		struct vec3 d = v3_add(v3_add(v3_scale(t, r * cos(phi)),
					      v3_scale(b, r * sin(phi))),
				       v3_scale(n, cos_theta));
		cs_real dist = (cs_real)INFINITY;
		struct col3 L = clamp_sample(rs, T->trace(T->ctx, d, pt->weight,
							  &dist));
		sum = col3_add(sum, L);
		struct vec3 lever = v3_scale(v3_cross(n, d),
					     1 / fmax(cos_theta, GRADIENT_MIN_COS));
		levers = v3_add(levers, lever);
		g[0] = v3_madd(g[0], lever, L.r);
		g[1] = v3_madd(g[1], lever, L.g);
		g[2] = v3_madd(g[2], lever, L.b);
		if (dist > 0 && dist < (cs_real)INFINITY)
			inverse_sum += 1 / dist;
		if (dist < nearest) {
			nearest = dist;
			to_nearest = d;
		}
	}
	cs_real mean_dist = inverse_sum > 0 ? nrays / inverse_sum
					    : (cs_real)INFINITY;
	*rec = (struct rcache_record){
		.p = pt->p, .n = n, .to_nearest = to_nearest,
		.radiance = col3_scale(sum, 1.0 / nrays),
		.mean_dist = mean_dist, .nearest_dist = nearest,
		.depth = pt->depth,
	};
	/* mean((L_k - mean L) lever_k): a uniform surround turns no
	 * gradient, exactly (the mean is a control variate) */
	struct col3 m = rec->radiance;
	rec->grad_r[0] = v3_scale(v3_madd(g[0], levers, -m.r), 1.0 / nrays);
	rec->grad_r[1] = v3_scale(v3_madd(g[1], levers, -m.g), 1.0 / nrays);
	rec->grad_r[2] = v3_scale(v3_madd(g[2], levers, -m.b), 1.0 / nrays);
	return nearest > max_dist * GRAZE_FRACTION;
}

static struct col3 adjusted(const struct sc_radiosity *rs, struct col3 c)
{
	cs_real grey = col3_grey(c);
	struct col3 out = col3_add(col3_scale(c, 1 - rs->gray_threshold),
				   col3_splat(grey * rs->gray_threshold));
	return col3_scale(out, rs->brightness);
}

/* The error bound a lookup at pt accepts. */
static cs_real error_bound_at(const struct sc_radiosity *rs,
			      const struct radiosity_state *st,
			      const struct radiosity_point *pt)
{
	cs_real eb = rs->error_bound * (st->final ? 1 : rs->low_error_factor);
	if (pt->weight < WEIGHT_OFFSET)
		eb += WEIGHT_OFFSET - pt->weight;
	return ldexp(eb, pt->depth);
}

/* A fresh gather, cached in st where fit; returns its mean radiance. */
static struct col3 gather_and_keep(const struct sc_radiosity *rs,
				   struct radiosity_state *st,
				   const struct radiosity_point *pt,
				   struct sampler *smp,
				   const struct radiosity_tracer *T)
{
	cs_real to_eye = v3_length(v3_sub(st->eye, pt->p));
	cs_real scale = ldexp(to_eye, pt->depth);
	cs_real min_dist = scale * rs->minimum_reuse;
	cs_real max_dist = scale * rs->maximum_reuse;
	struct rcache_record rec;
	bool keep = gather(rs, pt, rays_at(rs, pt->depth), smp, T, max_dist,
			   &rec);
	st->gathers++;
	rec.mean_dist = fmin(fmax(rec.mean_dist, min_dist), max_dist);
	rec.nearest_dist = fmin(rec.nearest_dist, rec.mean_dist);
	/* the largest bound any lookup of this depth uses */
	cs_real eb_max = rs->error_bound * fmax(1.0, rs->low_error_factor) +
			 WEIGHT_OFFSET;
	rec.reach = rec.mean_dist * ldexp(eb_max, pt->depth);
	if (keep && rec.reach > 0 && isfinite(rec.reach))
		rcache_add(&st->own[st->slot], &rec);
	return rec.radiance;
}

struct col3 radiosity_ambient(const struct sc_radiosity *rs,
			      struct radiosity_state *st,
			      const struct radiosity_point *pt,
			      struct sampler *smp,
			      const struct radiosity_tracer *T)
{
	assert(radiosity_applies(rs, pt->depth));
	if (!st) {
		/* uncached, the bounces below the first take one ray each, so
		 * that the cost grows with recursion_limit and not as a power
		 * of it */
		struct rcache_record rec;
		gather(rs, pt, pt->depth == 0 ? rays_at(rs, 0) : 1, smp, T, 0,
		       &rec);
		return adjusted(rs, rec.radiance);
	}
	st->lookups++;
	struct rcache_query q = { pt->p, pt->n, pt->depth,
				  error_bound_at(rs, st, pt),
				  st->final && pt->depth == 0 };
	struct rcache_sum s = { { 0, 0, 0 }, 0 };
	assert(st->slot >= 0 && st->slot < RADIOSITY_SLOTS);
	if (st->shared)
		rcache_lookup(&st->shared[st->slot], &q, &s);
	rcache_lookup(&st->own[st->slot], &q, &s);
	bool enough = 4 * s.weight >= reuse_count(rs, pt->depth) ||
		      (st->final && !rs->always_sample && s.weight > 0);
	struct col3 mean;
	if (enough) {
		mean = col3_scale(s.weighted, 1 / s.weight);
	} else {
		struct col3 fresh = gather_and_keep(rs, st, pt, smp, T);
		mean = col3_scale(col3_add(s.weighted, fresh), 1 / (s.weight + 1));
	}
	return adjusted(rs, mean);
}
