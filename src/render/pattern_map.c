/*
 * pattern_map: POV-Ray's blend maps at a world point.  A pattern with
 * blend entries (a pigment_map, normal_map or texture_map, a block
 * pattern's pigments, normals or textures, or average) picks the two
 * entries its value falls between, as POV-Ray's BlendMap::Search does,
 * and blends what they give: colours for pigments (Compute_Pigment),
 * perturbed normals for normals (Perturb_Normal), and for textures a list
 * of plain textures with weights that the tracer shades one by one and
 * sums (ComputeLightedTexture).  Entries are evaluated at the world point
 * with their own transforms, which the evaluator has composed.  Also
 * slope_map's heights (Do_Slope_Map).  Pure functions of the point.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>

#include "render/colour.h"
#include "render/pattern.h"
#include "render/pattern_kinds.h"

/* POV-Ray's BlendMap::Search over n entries (values ascending): at or
 * past the last value the last entry; before the first, or exactly at an
 * entry's value, that entry alone; else the entries around v, *w_hi the
 * weight of the upper one. */
static void search(const cs_real *values, size_t stride, size_t n,
		   cs_real v, size_t *lo, size_t *hi, cs_real *w_hi)
{
#define VALUE(i) (*(const cs_real *)((const char *)values + (i) * stride))
	*w_hi = 0;
	if (!(v < VALUE(n - 1))) {
		*lo = *hi = n - 1;
		return;
	}
	size_t i = 0;
	while (v > VALUE(i) && i < n - 1)
		i++;
	*lo = *hi = i;
	if (i > 0 && v != VALUE(i)) {
		*lo = i - 1;
		*w_hi = (v - VALUE(i - 1)) / (VALUE(i) - VALUE(i - 1));
	}
#undef VALUE
}

/* The entries pat's value at world point p falls between. */
static void blend_at(const struct sc_pattern *pat, struct vec3 p,
		     const struct pattern_surface *s, size_t *lo, size_t *hi,
		     cs_real *w_hi)
{
	cs_real v = pattern_value_on(pat, pattern_space_point(pat, p, s), s);
	if (pat->blend_list) {
		/* compared, not cast: a NaN point picks entry 0 */
		size_t i = v >= 2 && pat->nblend > 2 ? 2 : v >= 1 ? 1 : 0;
		*lo = *hi = i;
		*w_hi = 0;
		return;
	}
	search(&pat->blend[0].value, sizeof pat->blend[0], pat->nblend, v,
	       lo, hi, w_hi);
}

/* The world point pat's entries are evaluated at.  POV-Ray hands them
 * the point the pattern's warps moved (Compute_Pigment's TPoint), in the
 * pattern's space; an entry's transforms, which the evaluator composed
 * with all of the pattern's (lang/ev_map.c), start from world points, so
 * the moved point goes back through those transforms, unwarped.  Without warps (and under
 * uv_mapping, whose space is the uv plane) p itself. */
static struct vec3 entry_point(const struct sc_pattern *pat, struct vec3 p,
			       const struct pattern_surface *s)
{
	if (!pattern_is_warped(pat) || pat->uv_mapping)
		return p;
	struct vec3 q = pattern_warped_point(pat, pattern_space_point(pat, p,
								      s));
	for (size_t i = 0; i < pat->nwarps; i++)
		q = xf_point(&pat->warps[i].inner.fwd, q);
	return xf_point(&pat->xf.fwd, q);
}

/* average's weights sum; 0 would leave nothing to average by */
static cs_real total_weight(const struct sc_pattern *pat)
{
	cs_real total = 0;
	for (size_t i = 0; i < pat->nblend; i++)
		total += pat->blend[i].value;
	return total;
}

/* ------------------------------------------------------------- pigments */

static struct rgbft entry_colour(const struct sc_blend_entry *e,
				 struct vec3 p, const struct pattern_surface *s)
{
	return e->pigment ? pattern_pigment_on(e->pigment, p, s)
			  : (struct rgbft){ 0, 0, 0, 0, 0 };
}

static struct rgbft madd(struct rgbft a, struct rgbft b, cs_real w)
{
	return (struct rgbft){ a.r + w * b.r, a.g + w * b.g, a.b + w * b.b,
			       a.f + w * b.f, a.t + w * b.t };
}

static struct rgbft scaled(struct rgbft a, cs_real w)
{
	return madd((struct rgbft){ 0, 0, 0, 0, 0 }, a, w);
}

struct rgbft pattern_blend_pigment(const struct sc_pigment *pig,
				   struct vec3 p,
				   const struct pattern_surface *s)
{
	const struct sc_pattern *pat = &pig->pattern;
	assert(pat->blend && pat->nblend > 0);
	struct vec3 e = entry_point(pat, p, s);
	if (pat->kind == PAT_AVERAGE) {
		struct rgbft sum = { 0, 0, 0, 0, 0 };
		cs_real total = total_weight(pat);
		if (total == 0)
			return sum;
		for (size_t i = 0; i < pat->nblend; i++)
			sum = madd(sum, entry_colour(&pat->blend[i], e, s),
				   pat->blend[i].value / total);
		return sum;
	}
	size_t lo, hi;
	cs_real w;
	blend_at(pat, p, s, &lo, &hi, &w);
	struct rgbft c = entry_colour(&pat->blend[hi], e, s);
	if (lo == hi)
		return c;
	return madd(scaled(c, w), entry_colour(&pat->blend[lo], e, s), 1 - w);
}

/* -------------------------------------------------------------- normals */

static struct vec3 entry_normal(const struct sc_blend_entry *e,
				struct vec3 p, struct vec3 n,
				const struct pattern_surface *s)
{
	return e->normal ? pattern_perturb_normal_on(e->normal, p, n, s) : n;
}

struct vec3 pattern_blend_normal(const struct sc_normal *nrm, struct vec3 p,
				 struct vec3 n, const struct pattern_surface *s)
{
	const struct sc_pattern *pat = &nrm->pattern;
	assert(pat->blend && pat->nblend > 0);
	struct vec3 out, e = entry_point(pat, p, s);
	if (pat->kind == PAT_AVERAGE) {
		out = v3(0, 0, 0);
		for (size_t i = 0; i < pat->nblend; i++)
			out = v3_madd(out, entry_normal(&pat->blend[i], e, n, s),
				      pat->blend[i].value);
	} else {
		size_t lo, hi;
		cs_real w;
		blend_at(pat, p, s, &lo, &hi, &w);
		out = entry_normal(&pat->blend[hi], e, n, s);
		if (lo != hi)
			out = v3_add(v3_scale(out, w),
				     v3_scale(entry_normal(&pat->blend[lo], e,
							   n, s), 1 - w));
	}
	cs_real len = v3_length(out);
	return isfinite(len) && len > 0 ? v3_scale(out, 1 / len) : n;
}

/* ------------------------------------------------------------- textures */

static size_t add_layers(const struct sc_texture *t, struct vec3 p,
			 const struct pattern_surface *s, cs_real weight, struct pattern_layer *out, size_t n,
			 size_t max)
{
	if (weight == 0)
		return n;
	if (!t->pattern) {
		if (n < max)
			out[n++] = (struct pattern_layer){ weight, t };
		return n;
	}
	const struct sc_pattern *pat = t->pattern;
	if (!pat->blend)
		return n;
	if (pat->kind == PAT_AVERAGE) {
		cs_real total = total_weight(pat);
		for (size_t i = 0; total != 0 && i < pat->nblend; i++)
			if (pat->blend[i].texture)
				n = add_layers(pat->blend[i].texture, p, s,
					       weight * pat->blend[i].value /
					       total, out, n, max);
		return n;
	}
	size_t lo, hi;
	cs_real w;
	blend_at(pat, p, s, &lo, &hi, &w);
	if (lo != hi && pat->blend[lo].texture)
		n = add_layers(pat->blend[lo].texture, p, s, weight * (1 - w), out,
			       n, max);
	if (pat->blend[hi].texture)
		n = add_layers(pat->blend[hi].texture, p, s, lo != hi ?
			       weight * w : weight, out, n, max);
	return n;
}

size_t pattern_texture_layers_on(const struct sc_texture *t, struct vec3 p,
				 const struct pattern_surface *s,
				 struct pattern_layer *out, size_t max)
{
	return add_layers(t, p, s, 1, out, 0, max);
}

size_t pattern_texture_layers(const struct sc_texture *t, struct vec3 p,
			      struct pattern_layer *out, size_t max)
{
	return pattern_texture_layers_on(t, p, NULL, out, max);
}

const struct sc_texture *pattern_texture_at(const struct sc_texture *t,
					    struct vec3 p)
{
	struct pattern_layer l[PATTERN_MAX_LAYERS];
	size_t n = pattern_texture_layers(t, p, l, PATTERN_MAX_LAYERS);
	size_t best = 0;
	for (size_t i = 1; i < n; i++)
		if (l[i].weight > l[best].weight)
			best = i;
	return n ? l[best].texture : t;
}

struct rgbft pattern_texture_colour(const struct sc_texture *t,
				    struct vec3 p)
{
	struct pattern_layer l[PATTERN_MAX_LAYERS];
	size_t n = pattern_texture_layers(t, p, l, PATTERN_MAX_LAYERS);
	struct rgbft sum = { 0, 0, 0, 0, 0 };
	for (size_t i = 0; i < n; i++)
		sum = madd(sum, pattern_pigment(l[i].texture->pigment, p),
			   l[i].weight);
	return sum;
}

/* ------------------------------------------------------ pigment_pattern */

/* The pigment's grey at pattern-space p, by POV-Ray's Greyscale weights
 * (its PigmentPattern evaluates the pigment at the pattern's point). */
static cs_real pigment_grey(const struct sc_pattern *pat, struct vec3 p)
{
	assert(pat->pigment_pattern);
	struct rgbft c = pattern_pigment(pat->pigment_pattern, p);
	return col3_grey(col3(c.r, c.g, c.b));
}

const struct pattern_kind pigment_pattern_pattern = { .value = pigment_grey };

/* ----------------------------------------------------------- slope_map */

/* The cubic through (0, h0) and (1, h1) with slopes s0 and s1 (POV-Ray's
 * Hermite_Cubic). */
static cs_real hermite(cs_real t, const struct sc_slope_entry *a,
		       const struct sc_slope_entry *b)
{
	cs_real tt = t * t, ttt = tt * t;
	return ttt * (a->slope + b->slope + 2 * (a->height - b->height)) -
	       tt * (2 * a->slope + b->slope + 3 * (a->height - b->height)) +
	       t * a->slope + a->height;
}

cs_real pattern_slope_height(const struct sc_pattern *pat, cs_real v)
{
	assert(pat->slope && pat->nslope > 0);
	size_t lo, hi;
	cs_real w;
	search(&pat->slope[0].value, sizeof pat->slope[0], pat->nslope, v,
	       &lo, &hi, &w);
	if (lo == hi)
		return pat->slope[hi].height;
	return hermite(w, &pat->slope[lo], &pat->slope[hi]);
}

