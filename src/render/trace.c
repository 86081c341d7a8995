/*
 * trace: the eye pass's recursive tracer.  One ray is shaded as POV-Ray 3.7's
 * ComputeLightedTexture shades a single-layer texture: ambient and emission,
 * then each light (attenuated, shadowed through filtering surfaces, area
 * lights sampled on POV-Ray's adaptive grid), then the light of the caustic
 * maps, then the transmitted ray (filtered by the pigment's filter and
 * transmit, refracted where an interior's index changes, totally reflected
 * where it cannot leave) and the reflected ray.  What a ray passes through
 * is a stack of interiors, as POV-Ray's ray interior list; a ray fades
 * over each segment it travels inside the innermost interior.
 *
 * In a dispersive scene, a ray that refracts into or out of a dispersive
 * interior is split into ts->nspectral rays of stratified, jittered
 * wavelengths (Collins' first scheme, and POV-Ray's dispersion); from then
 * on colours are spectral values and the branch's results are weighted
 * back to RGB with each stratum's mean colour-matching weight.  Everywhere
 * else the tracer works in plain RGB.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <string.h>

#include "base/alloc.h"
#include "render/fog.h"
#include "render/hollow.h"
#include "render/light_through.h"
#include "render/media.h"
#include "render/pattern.h"
#include "render/rainbow.h"
#include "render/render.h"
#include "render/radiosity.h"
#include "render/shade.h"
#include "render/sky.h"
#include "render/trace.h"
#include "scene/kind.h"
#include "spectral/optics.h"
#include "spectral/spectrum.h"

/* POV-Ray's EPSILON: light weaker than this is no light */
#define LIGHT_EPSILON 1e-10
/* Surfaces one ray may pass unseen (no_image, no_reflection, no_shadow) */
#define MAX_PASSES 64
/* Recursion guard for rays that do not count as a trace level
 * (transmission without refraction): bounds the stack */
#define MAX_DEPTH 512
/* Shadow rays stop this fraction short of the light, so that a surface
 * through the light's own position does not shadow it */
#define SHADOW_SHORTEN (1 - 1e-7)
/* POV-Ray: indices this close count as equal (no refraction) */
#define IOR_EPSILON 1e-10
/* POV-Ray subdivides an area light's grid where corners differ more */
#define AREA_ADAPT_DISTANCE 0.1
/* area-light shadow rays between two looks at the stop flag */
#define AREA_STOP_CHECK 4096
/* Filtered shadows remember this many interiors entered along the way */
#define MAX_OPEN 8
#define MAX_SPECTRAL 64
/* Midpoints per stratum for its mean colour-matching weight; the CIE
 * table underneath is linear over 5 nm */
#define STRATUM_QUADRATURE 256

enum ray_kind { RAY_CAMERA, RAY_REFLECTED, RAY_REFRACTED, RAY_RADIOSITY };

/* The shading point, as the tracer's helpers need it. */
struct surface {
	const struct hit *hit;
	const struct sc_object *obj;
	struct vec3 p, d;	/* point, the ray's unit direction */
	struct vec3 ng;		/* geometric normal on the ray's side */
	struct vec3 raw;	/* shading normal on the ray's side */
	struct vec3 n;		/* raw, perturbed by the normal pattern */
	bool entering;		/* the ray enters the solid it hit */
	const struct sc_finish *fin;
	struct col3 pigment;
	cs_real filter, transmit;
	cs_real opacity;	/* 1 - filter - transmit: POV-Ray 3.7's att */
	struct col3 pass;	/* what passes: filter*pigment + transmit */
};

/* Crossing the surface of an interior: from which medium into which, and
 * the stack after it; the two indices at one wavelength, kept because the
 * Fresnel term and the refraction both need them (a glass's Sellmeier
 * index costs three divisions and a root). */
struct crossing {
	const struct sc_interior *from, *to;	/* NULL: the atmosphere */
	struct trace_media after;
	cs_real lambda_nm;	/* of n_from and n_to; -1: none yet */
	cs_real n_from, n_to;
};

static struct col3 trace_ray(struct tracer *t, const struct ray *r,
			     const struct trace_media *m, cs_real weight,
			     int level, enum ray_kind kind);

static const struct col3 black = { 0, 0, 0 };

/* ------------------------------------------------------------ colours */

/* A scene colour in the ray's mode: RGB, or the value of its spectrum at
 * the ray's wavelength. */
static struct col3 in_mode(const struct ray *r, cs_real red, cs_real green,
			   cs_real blue)
{
	if (r->lambda_nm == 0)
		return col3(red, green, blue);
	cs_real rgb[3] = { red, green, blue };
	return col3_splat(spec_rgb_to_value(rgb, r->lambda_nm));
}

static struct col3 rgbft_in_mode(const struct ray *r, struct rgbft c)
{
	return in_mode(r, c.r, c.g, c.b);
}

static const struct sc_texture *texture_of(const struct hit *h)
{
	return h->texture ? h->texture : h->obj ? h->obj->texture : NULL;
}

/* A ray along dir that meets h's surface from inside sees the object's
 * interior_texture, where it has one (POV-Ray). */
static void see_inside(struct hit *h, struct vec3 dir)
{
	if (h->obj && h->obj->interior_texture && v3_dot(dir, h->ng) > 0)
		h->texture = h->obj->interior_texture;
}

/* ------------------------------------------------------------ surfaces */

static struct vec3 mirror(struct vec3 d, struct vec3 n)
{
	return v3_madd(d, n, -2 * v3_dot(d, n));
}

static void surface_init(const struct tracer *t, const struct ray *r,
			 const struct hit *h, struct surface *s)
{
	s->hit = h;
	s->obj = h->obj;
	s->p = h->p;
	s->d = r->dir;
	s->entering = v3_dot(r->dir, h->ng) < 0;
	s->ng = s->entering ? h->ng : v3_neg(h->ng);
	/* POV-Ray turns the normal to face the ray before anything else */
	s->raw = v3_dot(h->ns, r->dir) > 0 ? v3_neg(h->ns) : h->ns;
	const struct sc_texture *tex = texture_of(h);
	s->fin = tex && tex->finish ? tex->finish : &t->ts->default_finish;
	struct pattern_surface on = { h, r->dir };
	s->n = tex && tex->normal
		? pattern_perturb_normal_on(tex->normal, h->p, s->raw, &on)
		: s->raw;
	struct rgbft pig = { 0, 0, 0, 0, 0 };
	if (tex && tex->pigment)
		pig = pattern_pigment_on(tex->pigment, h->p, &on);
	s->pigment = in_mode(r, pig.r, pig.g, pig.b);
	s->filter = pig.f;
	s->transmit = pig.t;
	s->opacity = 1 - pig.f - pig.t;
	s->pass = col3_add(col3_scale(s->pigment, s->filter),
			   col3_splat(s->transmit));
	if (tex && tex->below) {
		struct col3 lit, pass;
		shade_layers(tex, h->p, t->ts->bailout, &lit, &pass);
		s->pigment = in_mode(r, lit.r, lit.g, lit.b);
		s->pass = in_mode(r, pass.r, pass.g, pass.b);
		s->opacity = 1;
	}
}

/* ------------------------------------------------------------ shadows */

/* What a shadow ray from light l keeps crossing the surface at h: the
 * pigment's filter colour f*rgb + t (POV-Ray's rgbTransm), black for
 * opaque surfaces.  The light a caster let through for l arrives by the
 * caustic maps, so the caster is opaque here (caustics.h). */
static struct col3 surface_filter(const struct tracer *t, const struct ray *q,
				  const struct hit *h, const struct sc_light *l)
{
	if (t->ts->maps && caustics_covers(t->ts->maps, l, h->obj))
		return black;
	const struct sc_texture *tex = texture_of(h);
	struct pattern_surface on = { h, q->dir };
	if (tex && tex->pattern) {
		struct pattern_layer layer[PATTERN_MAX_LAYERS];
		size_t n = pattern_texture_layers_on(tex, h->p, &on, layer,
						     PATTERN_MAX_LAYERS);
		struct col3 sum = black;
		for (size_t i = 0; i < n; i++) {
			struct hit hl = *h;
			hl.texture = layer[i].texture;
			sum = col3_madd(sum, surface_filter(t, q, &hl, l),
					col3_splat(layer[i].weight));
		}
		return sum;
	}
	if (!tex || !tex->pigment)
		return black;
	if (tex->below) {
		struct col3 lit, pass;
		shade_layers(tex, h->p, t->ts->bailout, &lit, &pass);
		return in_mode(q, pass.r, pass.g, pass.b);
	}
	struct rgbft c = pattern_pigment_on(tex->pigment, h->p, &on);
	if (fabs(c.f) + fabs(c.t) < t->ts->bailout)
		return black;
	struct col3 pig = in_mode(q, c.r, c.g, c.b);
	return col3_add(col3_scale(pig, c.f), col3_splat(c.t));
}

struct open_medium {
	const struct sc_interior *in;
	cs_real at;		/* distance along the shadow ray where it entered */
};

/* The fade of the segment that ends where the shadow ray leaves h's
 * interior; it began where the ray entered it, or at the ray's start. */
static struct col3 crossing_fade(const struct ray *q, const struct hit *h,
				 struct open_medium *open, int *nopen,
				 cs_real travelled)
{
	const struct sc_interior *in = h->interior;
	if (!in)
		return col3_splat(1);
	if (v3_dot(q->dir, h->ng) < 0) {
		if (*nopen < MAX_OPEN)
			open[(*nopen)++] = (struct open_medium){ in, travelled };
		return col3_splat(1);
	}
	cs_real from = 0;
	for (int k = *nopen - 1; k >= 0; k--) {
		if (open[k].in == in) {
			from = open[k].at;
			memmove(open + k, open + k + 1,
				(size_t)(*nopen - k - 1) * sizeof *open);
			(*nopen)--;
			break;
		}
	}
	return shade_fade(in, rgbft_in_mode(q, in->fade_colour), travelled - from);
}

/* Whether light l's shadow ray goes on through h as if it were not
 * there: no_shadow objects, and casters when the light pass shoots
 * negative power for their shadows of l (paper 3.3). */
static bool shadow_ignores(const struct tracer *t, const struct hit *h,
			   const struct sc_light *l)
{
	return h->obj->no_shadow ||
	       (t->ts->maps && t->ts->negative_shadows && !t->media_shadow &&
		caustics_covers(t->ts->maps, l, h->obj));
}

/* POV-Ray's TracePointLightShadowRay for scenes with see-through
 * surfaces: walk to the light, multiplying by each surface's filter. */
static struct col3 filtered_shadow(const struct tracer *t, struct ray *q,
				   const struct sc_light *l)
{
	struct col3 vis = col3_splat(1);
	struct open_medium open[MAX_OPEN];
	int nopen = 0;
	cs_real travelled = 0;
	for (int i = 0; i < MAX_PASSES && q->tmax > 0; i++) {
		struct hit h;
		if (!world_intersect_nochart(t->ts->world, q, &h))
			return vis;
		travelled += h.t;
		see_inside(&h, q->dir);
		if (!shadow_ignores(t, &h, l)) {
			vis = col3_mul(vis, surface_filter(t, q, &h, l));
			if (col3_is_black(vis, LIGHT_EPSILON))
				return black;
			vis = col3_mul(vis, crossing_fade(q, &h, open, &nopen,
							  travelled));
		}
		q->org = world_hit_origin(&h, q->dir);
		q->tmax -= h.t;
	}
	return vis;
}

/* The part of light l's light from (dir, dist) that reaches org; media
 * dim it for lights with media_attenuation. */
static struct col3 shadow_from(struct tracer *t, struct vec3 org,
			       cs_real lambda_nm, const struct light *l,
			       struct vec3 dir, cs_real dist)
{
	t->count.shadow++;
	if (l->through) {
		dist = light_through_clip(l->through, org, dir, dist);
		if (dist < 0)
			return black;
		if (l->sc->shadowless)
			return col3_splat(1);
	}
	/* in front of a parallel light's plane nothing can be in the way */
	if (!(dist > 0))
		return col3_splat(1);
	struct ray q = { org, dir, 0, dist * SHADOW_SHORTEN, lambda_nm };
	struct col3 vis;
	if (!t->ts->transparent_shadows)
		vis = world_occluded_cached(t->ts->world, &q,
					     &t->occluder[l - t->ts->lights]) ?
			black : col3_splat(1);
	else
		vis = filtered_shadow(t, &q, l->sc);
	/* interiors' media dim every light, the atmosphere's and fog only
	 * a light with media_attenuation (POV-Ray) */
	bool atmosphere = l->sc->media_attenuation;
	if (t->ts->has_media && (atmosphere || t->ts->interior_media) &&
	    !col3_is_black(vis, 0))
		vis = col3_mul(vis, media_shadow(t->ts->world, t->ts->scene, org,
						 dir, dist, lambda_nm, atmosphere));
	return vis;
}

static struct col3 shadow_ray(struct tracer *t, cs_real lambda_nm,
			      const struct surface *s, const struct light *l,
			      struct vec3 dir, cs_real dist)
{
	return shadow_from(t, world_hit_origin(s->hit, dir), lambda_nm, l,
			   dir, dist);
}

/* An area light's grid, shared by the recursion of area_subset. */
struct area_job {
	const struct surface *s;
	const struct light *l;
	struct vec3 axis1, axis2;
	struct col3 light;	/* the centre's attenuated colour */
	cs_real lambda_nm;
};

static struct col3 area_point(struct tracer *t, const struct area_job *job,
			      int u, int v)
{
	int k = u * job->l->sc->area_size2 + v;
	if (t->area_stamp[k] == t->area_generation)
		return t->area_vis[k];
	/* a 2000 x 2000 light's penumbra costs 4 M shadow rays in one pixel:
	 * look for a Ctrl-C now and then, the image will not be written */
	if (++t->area_samples >= AREA_STOP_CHECK) {
		t->area_samples = 0;
		t->area_stopping = render_stop_requested();
	}
	if (t->area_stopping)
		return black;
	cs_real ju = u, jv = v;
	if (job->l->sc->jitter) {
		ju += sampler_next(t->smp) - 0.5;
		jv += sampler_next(t->smp) - 0.5;
	}
	struct vec3 off = light_area_offset(job->l, job->axis1, job->axis2, ju, jv);
	struct vec3 dir;
	cs_real dist;
	light_toward(job->l, off, job->s->p, &dir, &dist);
	struct col3 c = col3_mul(job->light,
				 shadow_ray(t, job->lambda_nm, job->s, job->l,
					    dir, dist));
	t->area_vis[k] = c;
	t->area_stamp[k] = t->area_generation;
	return c;
}

static bool corners_differ(const struct col3 c[4])
{
	return col3_distance(c[0], c[1]) > AREA_ADAPT_DISTANCE ||
	       col3_distance(c[1], c[3]) > AREA_ADAPT_DISTANCE ||
	       col3_distance(c[3], c[2]) > AREA_ADAPT_DISTANCE ||
	       col3_distance(c[2], c[0]) > AREA_ADAPT_DISTANCE;
}

/* POV-Ray's TraceAreaLightSubsetShadowRay: the mean of the rectangle's
 * corners, each replaced by its quarter's mean while the recursion is
 * shallower than adaptive or the corners differ. */
static struct col3 area_subset(struct tracer *t, const struct area_job *job,
			       int u1, int v1, int u2, int v2, int level)
{
	struct col3 c[4] = {
		area_point(t, job, u1, v1), area_point(t, job, u2, v1),
		area_point(t, job, u1, v2), area_point(t, job, u2, v2),
	};
	if ((u2 - u1 > 1 || v2 - v1 > 1) && !t->area_stopping &&
	    (level < job->l->sc->adaptive || corners_differ(c))) {
		int ulo = (u1 + u2) / 2, uhi = (u1 + u2 + 1) / 2;
		int vlo = (v1 + v2) / 2, vhi = (v1 + v2 + 1) / 2;
		c[0] = area_subset(t, job, u1, v1, ulo, vlo, level + 1);
		c[1] = area_subset(t, job, uhi, v1, u2, vlo, level + 1);
		c[2] = area_subset(t, job, u1, vhi, ulo, v2, level + 1);
		c[3] = area_subset(t, job, uhi, vhi, u2, v2, level + 1);
	}
	return col3_scale(col3_add(col3_add(c[0], c[1]), col3_add(c[2], c[3])),
			  0.25);
}

static struct col3 area_shadow(struct tracer *t, const struct ray *r,
			       const struct surface *s, const struct light *l,
			       struct vec3 dir, struct col3 light)
{
	int n1 = l->sc->area_size1, n2 = l->sc->area_size2;
	/* a new generation forgets the last shadow's points without clearing
	 * all n1 x n2 of them at every shading point */
	if (++t->area_generation == 0) {
		memset(t->area_stamp, 0, (size_t)t->ts->max_area_points *
					 sizeof *t->area_stamp);
		t->area_generation = 1;
	}
	struct area_job job = { s, l, v3(0, 0, 0), v3(0, 0, 0), light,
				r->lambda_nm };
	light_area_axes(l, dir, &job.axis1, &job.axis2);
	return area_subset(t, &job, 0, 0, n1 - 1, n2 - 1, 0);
}

/* ------------------------------------------------------ local lighting */

/* One light's diffuse and highlights at s (POV-Ray's
 * ComputeOneDiffuseLight).  Shadowless lights light no highlights, as
 * POV-Ray's fill lights; a light behind the surface lights it by
 * diffuse_back alone. */
static struct col3 one_light(struct tracer *t, const struct ray *r,
			     const struct surface *s, const struct light *l)
{
	struct vec3 dir;
	cs_real dist;
	light_toward(l, v3(0, 0, 0), s->p, &dir, &dist);
	cs_real a = light_attenuation(l, s->p, dir, dist);
	struct col3 lc = col3_scale(rgbft_in_mode(r, l->sc->colour), a);
	/* Relative to the light's own brightness, so a light of colour 1e-30
	 * still lights its scene (the image only scales). */
	const struct rgbft *c = &l->sc->colour;
	cs_real eps = LIGHT_EPSILON * cs_fmax(fabs(c->r),
					      cs_fmax(fabs(c->g), fabs(c->b)));
	if (col3_is_black(lc, eps))
		return black;
	cs_real cos_nl = v3_dot(s->n, dir);
	bool backside = !s->obj->double_illuminate && cos_nl < LIGHT_EPSILON;
	if (backside && s->fin->diffuse_back == 0)
		return black;
	if (!l->sc->shadowless || l->through) {
		/* radiosity rays see area lights as points (POV-Ray 3.7) */
		bool area = l->is_area && t->radiosity_depth == 0;
		lc = area ? area_shadow(t, r, s, l, dir, lc)
				: col3_mul(lc, shadow_ray(t, r->lambda_nm, s, l,
							  dir, dist));
		if (col3_is_black(lc, eps))
			return black;
	}
	cs_real kd = shade_diffuse(s->fin, backside, cos_nl, s->opacity);
	struct col3 out = col3_scale(col3_mul(s->pigment, lc), kd);
	if (s->fin->irid > 0)
		out = col3_mul(out, shade_irid(s->fin,
			t->ts->scene->global.irid_wavelength, dir, s->d, s->n,
			s->p));
	if (l->sc->shadowless || backside)
		return out;
	cs_real kh = shade_phong(s->fin, s->d, s->n, dir) +
		     shade_specular(s->fin, s->d, s->n, dir);
	if (kh > 0)
		out = col3_add(out, col3_scale(shade_highlight_colour(
			s->fin, cos_nl, s->pigment, lc), kh));
	return out;
}

/* POV-Ray's light groups: a group's lights light only its objects, and
 * the scene's other lights them only with global_lights. */
static bool lights_object(const struct sc_light *l, const struct sc_object *o)
{
	return l->light_group ? l->light_group == o->light_group
			      : !o->light_group || o->global_lights;
}

/* Light that reached s by specular paths, read from the caustic maps and
 * reflected like a light of that colour at normal incidence (brilliance
 * plays no part: the map has no direction).  How much brighter the foci
 * finer than a pixel are over their view texels than here, times the
 * ray's weight in the image, adds to t->foci_contrast. */
static struct col3 caustic_light(struct tracer *t, const struct ray *r,
				 const struct surface *s, cs_real weight)
{
	struct hit charted = *s->hit;
	world_hit_chart(&charted);
	cs_real e[3], foci[2][3];
	caustics_irradiance_facing(t->ts->maps, &charted, r->dir, e, foci);
	cs_real k = s->fin->diffuse * s->opacity;
	struct col3 here = in_mode(r, foci[0][0], foci[0][1], foci[0][2]);
	struct col3 around = in_mode(r, foci[1][0], foci[1][1], foci[1][2]);
	t->foci_contrast += weight * k *
		col3_grey(col3_mul(s->pigment, col3_add(around, col3_scale(here, -1))));
	struct col3 irradiance = in_mode(r, e[0], e[1], e[2]);
	return col3_scale(col3_mul(s->pigment, irradiance), k);
}

/* What one radiosity ray brings back to the point being shaded. */
struct gather {
	struct tracer *t;
	const struct surface *s;
	const struct trace_media *m;	/* the ray's side of the surface */
	int level;
	cs_real lambda_nm;
};

static struct col3 gather_ray(void *ctx, struct vec3 dir, cs_real weight,
			      cs_real *dist)
{
	const struct gather *g = ctx;
	struct ray q = { world_hit_origin(g->s->hit, dir), dir, 0,
			 (cs_real)INFINITY, g->lambda_nm };
	g->t->hit_dist = (cs_real)INFINITY;	/* if it stops at once */
	struct col3 c = trace_ray(g->t, &q, g->m, weight, g->level,
				  RAY_RADIOSITY);
	*dist = g->t->hit_dist;
	return c;
}

/* POV-Ray 3.7's radiosity term at s: pigment * diffuse * opacity times
 * the light gathered over the hemisphere (radiosity.h), when it weighs
 * enough in the image; back: the hemisphere behind, with diffuse_back. */
static struct col3 radiosity_light(struct tracer *t, const struct ray *r,
				   const struct surface *s,
				   const struct trace_media *m, cs_real weight,
				   int level, bool back)
{
	const struct sc_radiosity *rs = &t->ts->scene->global.radiosity;
	struct col3 albedo = col3_scale(s->pigment, s->opacity *
		(back ? s->fin->diffuse_back : s->fin->diffuse));
	cs_real w = weight * fabs(col3_grey(albedo));
	if (!radiosity_applies(rs, t->radiosity_depth) || !(w > t->ts->bailout))
		return black;
	struct gather g = { t, s, m, level, r->lambda_nm };
	struct radiosity_tracer T = { gather_ray, &g };
	struct radiosity_point pt = { s->p, rs->normal ? s->n : s->raw,
				      t->radiosity_depth, w };
	if (back)
		pt.n = v3_neg(pt.n);
	/* the cache holds RGB: a ray of one wavelength gathers afresh */
	struct radiosity_state *st = r->lambda_nm == 0 ? t->rad : NULL;
	if (st)
		st->slot = trace_terms_slot(t->terms);
	t->radiosity_depth++;
	struct col3 e = radiosity_ambient(rs, st, &pt, t->smp, &T);
	t->radiosity_depth--;
	return col3_mul(albedo, e);
}

/* Everything the surface itself sends back: ambient, emission, direct and
 * caustic light, all scaled by the pigment's opacity as in POV-Ray 3.7;
 * with radiosity the light gathered from other surfaces takes ambient's
 * place (which stays only in scenes older than 3.7, as in POV-Ray). */
static struct col3 local_light(struct tracer *t, const struct ray *r,
			       const struct surface *s,
			       const struct trace_media *m, cs_real weight,
			       int level)
{
	const struct sc_finish *f = s->fin;
	const struct trace_scene *ts = t->ts;
	struct col3 glow = rgbft_in_mode(r, f->emission);
	if (!ts->radiosity || ts->scene->version < 3.7)
		glow = col3_add(glow, col3_mul(rgbft_in_mode(r, f->ambient),
			rgbft_in_mode(r, ts->scene->global.ambient_light)));
	struct col3 out = t->terms & TRACE_TERM_EMISSION
		? col3_scale(col3_mul(s->pigment, glow), s->opacity) : black;
	/* every light is traced whatever is summed: area lights draw random
	 * numbers that later rays of the sample depend on */
	if (f->diffuse != 0 || f->diffuse_back != 0 || f->phong != 0 ||
	    f->specular != 0)
		for (size_t i = 0; i < ts->nlights; i++) {
			if (!lights_object(ts->lights[i].sc, s->obj))
				continue;
			struct col3 d = one_light(t, r, s, &ts->lights[i]);
			if (t->terms & TRACE_TERM_DIRECT)
				out = col3_add(out, d);
		}
	if (ts->maps && f->diffuse > 0 && s->obj->photons.collect &&
	    (t->terms & TRACE_TERM_CAUSTICS))
		out = col3_add(out, caustic_light(t, r, s, weight));
	/* the gathered rays sum t->terms along their own paths */
	if (ts->radiosity && f->diffuse != 0)
		out = col3_add(out, radiosity_light(t, r, s, m, weight, level,
						    false));
	if (ts->radiosity && f->diffuse_back != 0)
		out = col3_add(out, radiosity_light(t, r, s, m, weight, level,
						    true));
	return out;
}

/* ------------------------------------------------------ interfaces */

static cs_real ior_of(const struct sc_interior *in, cs_real lambda_nm)
{
	return in ? optics_ior_at(in, lambda_nm) : 1;
}

static bool is_dispersive(const struct sc_interior *in)
{
	return in && optics_is_dispersive(in);
}

static void media_remove(struct trace_media *m, int k)
{
	memmove(m->in + k, m->in + k + 1, (size_t)(m->n - k - 1) * sizeof *m->in);
	m->n--;
}

/* POV-Ray's rules for which media meet at the surface of in (trace.cpp
 * ComputeRefraction), with entering and leaving told by the geometric
 * normal: nested objects are outside their container; where two overlap,
 * the region belongs to the one entered last, so leaving the other there
 * is no interface at all. */
static void cross(const struct trace_media *m, const struct sc_interior *in,
		  bool entering, struct crossing *c)
{
	c->lambda_nm = -1;
	c->after = *m;
	const struct sc_interior *back = m->n ? m->in[m->n - 1] : NULL;
	if (entering) {
		c->from = back;
		c->to = in;
		if (c->after.n < TRACE_MAX_MEDIA)
			c->after.in[c->after.n++] = in;
		return;
	}
	int k = m->n - 1;
	while (k >= 0 && m->in[k] != in)
		k--;
	if (k < 0) {
		/* inside without knowing it (e.g. a camera in a solid the
		 * world could not classify): leave into what we know */
		c->from = in;
		c->to = back;
	} else if (k == m->n - 1) {
		media_remove(&c->after, k);
		c->from = in;
		c->to = c->after.n ? c->after.in[c->after.n - 1] : NULL;
	} else {
		media_remove(&c->after, k);
		c->from = c->to = back;
	}
}

/* The indices on both sides of c at lambda_nm (0: RGB), each computed
 * once per crossing and wavelength. */
static void crossing_iors(struct crossing *c, cs_real lambda_nm, cs_real *n1,
			  cs_real *n2)
{
	if (c->lambda_nm != lambda_nm) {
		c->n_from = ior_of(c->from, lambda_nm);
		c->n_to = ior_of(c->to, lambda_nm);
		c->lambda_nm = lambda_nm;
	}
	*n1 = c->n_from;
	*n2 = c->n_to;
}

/* ------------------------------------------------------ secondary rays */

/* POV-Ray's ComputeReflection direction: mirrored about the perturbed
 * normal, fixed with the raw normal when a bump sends it below the
 * surface, and kept on the hit side of the geometry. */
static struct vec3 reflect_dir(const struct surface *s, struct vec3 n)
{
	struct vec3 r = mirror(s->d, n);
	if (v3_dot(r, s->raw) < 0) {
		if (v3_dot(r, n) < 0)
			r = mirror(s->d, s->raw);
		else
			r = v3_madd(r, s->raw, -2 * v3_dot(r, s->raw));
	}
	if (v3_dot(r, s->ng) <= 0)
		r = mirror(s->d, s->ng);
	return v3_normalize(r);
}

static struct col3 reflect(struct tracer *t, const struct ray *r,
			   const struct surface *s, struct vec3 n,
			   const struct trace_media *m, cs_real weight, int level)
{
	struct vec3 dir = reflect_dir(s, n);
	struct ray q = { world_hit_origin(s->hit, dir), dir, 0,
			 (cs_real)INFINITY, r->lambda_nm };
	t->count.reflected++;
	return trace_ray(t, &q, m, weight, level + 1, RAY_REFLECTED);
}

/* Straight on through s, into media m, at the same trace level (POV-Ray's
 * continued ray). */
static struct col3 pass_through(struct tracer *t, const struct ray *r,
				const struct surface *s,
				const struct trace_media *m, cs_real weight,
				int level, enum ray_kind kind)
{
	struct ray q = { world_hit_origin(s->hit, r->dir), r->dir,
			 0, (cs_real)INFINITY, r->lambda_nm };
	t->count.transmitted++;
	return trace_ray(t, &q, m, weight, level, kind);
}

/* The refracted direction from n1 into n2 at normal n, if it leaves the
 * surface on the far side. */
static bool refract_at(const struct surface *s, struct vec3 n, cs_real n1,
		       cs_real n2, struct vec3 *dir)
{
	if (v3_dot(s->d, n) > 0)
		n = v3_neg(n);
	return optics_refract(s->d, n, n1, n2, dir) && v3_dot(*dir, s->ng) < 0;
}

/* Refraction across crossing c (POV-Ray's TraceRefractionRay); *tir says
 * the light was totally reflected instead. */
static struct col3 refract(struct tracer *t, const struct ray *r,
			   const struct surface *s, const struct trace_media *m,
			   struct crossing *c, cs_real weight, int level,
			   enum ray_kind kind, bool *tir)
{
	cs_real n1, n2;
	crossing_iors(c, r->lambda_nm, &n1, &n2);
	if (fabs(n1 / n2 - 1) < IOR_EPSILON)
		return pass_through(t, r, s, &c->after, weight, level, kind);
	struct vec3 dir;
	bool ok = refract_at(s, s->n, n1, n2, &dir);
	/* a bump may tilt the normal until the ray stays on this side: the
	 * unperturbed normals decide then */
	if (!ok && !(ok = refract_at(s, s->raw, n1, n2, &dir)))
		ok = refract_at(s, s->ng, n1, n2, &dir);
	if (!ok) {
		*tir = true;
		return reflect(t, r, s, s->n, m, weight, level);
	}
	struct ray q = { world_hit_origin(s->hit, dir), dir, 0,
			 (cs_real)INFINITY, r->lambda_nm };
	t->count.refracted++;
	return trace_ray(t, &q, &c->after, weight, level + 1, RAY_REFRACTED);
}

/* The split at a dispersive interface: one refracted ray per stratum, its
 * value weighted back to RGB with its stratum's mean weight (a Riemann
 * sum over jittered points, as the paper's quadrature): a constant
 * spectrum gives exactly its value in every channel, so white stays
 * white, and colour noise comes only from colour. */
static struct col3 split(struct tracer *t, const struct ray *r,
			 const struct surface *s, const struct trace_media *m,
			 struct crossing *c, cs_real weight, int level)
{
	int n = t->ts->nspectral;
	double u[MAX_SPECTRAL];
	cs_real lambda[MAX_SPECTRAL];
	for (int i = 0; i < n; i++)
		u[i] = sampler_next(t->smp);
	spec_stratified_wavelengths(n, u, lambda);
	struct col3 sum = black;
	for (int i = 0; i < n; i++) {
		struct ray ri = *r;
		ri.lambda_nm = lambda[i];
		bool tir = false;
		cs_real v = col3_grey(refract(t, &ri, s, m, c, weight, level,
					      RAY_REFRACTED, &tir));
		sum = col3_add(sum, col3_scale(t->ts->stratum_weight[i], v));
		t->count.spectral++;
	}
	return col3_scale(sum, 1.0 / n);
}

/* The light from behind s: straight through a surface without interior
 * (c NULL), refracted (or split into wavelengths) at an interior's
 * surface. */
static struct col3 transmit(struct tracer *t, const struct ray *r,
			    const struct surface *s, const struct trace_media *m,
			    struct crossing *c, cs_real weight, int level,
			    enum ray_kind kind, bool *tir)
{
	if (!c)
		return pass_through(t, r, s, m, weight, level, kind);
	if (t->ts->spectral && r->lambda_nm == 0 &&
	    (is_dispersive(c->from) || is_dispersive(c->to)))
		return split(t, r, s, m, c, weight, level);
	return refract(t, r, s, m, c, weight, level, kind, tir);
}

/* ------------------------------------------------------ one ray */

/* The reflection colour of s and its weight factor; the Fresnel term sees
 * the same media as the refraction would (c; NULL: s has no interior). */
static struct col3 reflectivity(const struct ray *r, const struct surface *s,
				struct crossing *c, cs_real *weight_factor)
{
	const struct sc_finish *f = s->fin;
	struct col3 rmin = rgbft_in_mode(r, f->reflection_min);
	struct col3 rmax = rgbft_in_mode(r, f->reflection_max);
	if (col3_is_black(rmin, 0) && col3_is_black(rmax, 0)) {
		*weight_factor = 0;
		return black;
	}
	cs_real cos_i = -v3_dot(s->d, s->n);
	cs_real fresnel = 0;
	if (f->reflection_fresnel && c) {
		cs_real n1, n2;
		crossing_iors(c, r->lambda_nm, &n1, &n2);
		fresnel = optics_fresnel(fmax(fabs(cos_i), 1e-9), n1, n2);
	}
	struct col3 reflec = shade_reflectivity(f, rmin, rmax, cos_i, fresnel,
						weight_factor);
	if (f->reflection_metallic)
		reflec = shade_metallic_reflection(reflec, cos_i, s->pigment);
	return reflec;
}

/* The filter colour of the light passing s (POV-Ray's filCol), less what
 * was reflected under conserve_energy. */
static struct col3 filter_colour(const struct surface *s, struct col3 reflec)
{
	struct col3 fil = s->pass;
	if (s->fin->conserve_energy)
		fil = col3_mul(fil, col3(fmin(1.0, 1 - reflec.r),
					 fmin(1.0, 1 - reflec.g),
					 fmin(1.0, 1 - reflec.b)));
	return fil;
}

static struct col3 shade(struct tracer *t, const struct ray *r,
			 const struct hit *h, const struct trace_media *m,
			 cs_real weight, int level, enum ray_kind kind);

/* A texture_map: each plain texture shaded and weighted (POV-Ray's
 * ComputeLightedTexture over its weighted textures). */
static struct col3 shade_blend(struct tracer *t, const struct ray *r,
			       const struct hit *h, const struct trace_media *m,
			       cs_real weight, int level, enum ray_kind kind)
{
	struct pattern_layer l[PATTERN_MAX_LAYERS];
	struct pattern_surface on = { h, r->dir };
	size_t n = pattern_texture_layers_on(texture_of(h), h->p, &on, l,
					     PATTERN_MAX_LAYERS);
	struct col3 out = black;
	for (size_t i = 0; i < n; i++) {
		struct hit hl = *h;
		hl.texture = l[i].texture;
		out = col3_madd(out, shade(t, r, &hl, m, weight * l[i].weight,
					   level, kind), col3_splat(l[i].weight));
	}
	return out;
}

static struct col3 shade(struct tracer *t, const struct ray *r,
			 const struct hit *h, const struct trace_media *m,
			 cs_real weight, int level, enum ray_kind kind)
{
	const struct sc_texture *tex = texture_of(h);
	if (tex && tex->pattern)
		return shade_blend(t, r, h, m, weight, level, kind);
	struct surface s;
	surface_init(t, r, h, &s);
	struct col3 out = local_light(t, r, &s, m, weight, level);
	struct crossing crossing, *c = NULL;
	if (h->interior) {
		cross(m, h->interior, s.entering, &crossing);
		c = &crossing;
	}
	cs_real rweight;
	struct col3 reflec = reflectivity(r, &s, c, &rweight);
	struct col3 fil = filter_colour(&s, reflec);
	bool tir = false;
	if (cs_fmin(1.0, fabs(col3_grey(fil))) > t->ts->bailout) {
		/* past a plain solid's surface, in or out of it (hollow.h) */
		struct trace_media plain;
		const struct trace_media *mt = m;
		if (!c && !h->obj->hollow &&
		    (t->ts->has_media || t->ts->scene->nfogs)) {
			hollow_cross(m, h, s.entering, &plain);
			mt = &plain;
		}
		struct col3 through = transmit(t, r, &s, mt, c,
					       weight * col3_max_abs(fil), level,
					       kind, &tir);
		/* totally reflected light is not filtered (POV-Ray) */
		out = tir ? col3_add(out, through) : col3_madd(out, through, fil);
	}
	if (!tir && !col3_is_black(reflec, 0))
		out = col3_madd(out, reflec, reflect(t, r, &s, s.n, m,
						     weight * rweight, level));
	return out;
}

static bool skips(const struct sc_object *obj, enum ray_kind kind)
{
	return (kind == RAY_CAMERA && obj->no_image) ||
	       (kind == RAY_REFLECTED && obj->no_reflection);
}

/* The closest surface the ray sees, past those hidden from its kind; h->t
 * is the distance from r's origin. */
static inline bool find_hit(const struct tracer *t, const struct ray *r,
		     enum ray_kind kind, struct hit *h)
{
	struct ray q = *r;
	cs_real travelled = 0;
	for (int i = 0; i < MAX_PASSES; i++) {
		if (!world_intersect_nochart(t->ts->world, &q, h))
			return false;
		if (!skips(h->obj, kind)) {
			h->t += travelled;
			return true;
		}
		travelled += h->t;
		q.org = world_hit_origin(h, q.dir);
		q.tmax = r->tmax - travelled;
	}
	return false;
}

/* c seen through an atmospheric effect (fog.h's sum and att). */
static struct col3 seen_through(const struct ray *r, struct col3 c,
				struct fog_effect e, unsigned terms)
{
	struct col3 sum = in_mode(r, e.sum[0], e.sum[1], e.sum[2]);
	struct col3 att = in_mode(r, e.att[0], e.att[1], e.att[2]);
	if (!(terms & TRACE_TERM_EMISSION))
		return col3_mul(att, c);
	return col3_add(sum, col3_mul(att, c));
}

/* What the atmosphere's fogs make of c, seen along r for dist (INFINITY:
 * the sky) when the ray is in no medium (POV-Ray's hollow rays). */
static struct col3 through_fog(const struct sc_scene *s, const struct ray *r,
			       struct col3 c, cs_real dist, unsigned terms)
{
	cs_real len = v3_length(r->dir);
	cs_real depth = isfinite(dist) ? dist * len : FOG_SKY_DEPTH;
	return seen_through(r, c, fog_along(s, r->org, v3_scale(r->dir, 1 / len),
					    depth), terms);
}

/* The rainbows over c, seen along r as fogs are (POV-Ray: before them). */
static struct col3 through_rainbows(struct tracer *t, const struct ray *r,
				    struct col3 c, cs_real dist)
{
	cs_real len = v3_length(r->dir);
	cs_real depth = isfinite(dist) ? dist * len : FOG_SKY_DEPTH;
	struct fog_effect e;
	if (!rainbow_along(t->ts->scene, v3_scale(r->dir, 1 / len), depth,
			   t->smp, &e))
		return c;
	return seen_through(r, c, e, t->terms);
}

/* media.h's light at p in a medium: the light's centre, attenuated and
 * shadowed as for a surface. */
static struct col3 media_light(void *ctx, const struct light *l, struct vec3 p,
			       cs_real lambda_nm, struct vec3 *to_light)
{
	struct tracer *t = ctx;
	cs_real dist;
	light_toward(l, v3(0, 0, 0), p, to_light, &dist);
	struct ray mode = { p, *to_light, 0, 0, lambda_nm };
	struct col3 lc = col3_scale(rgbft_in_mode(&mode, l->sc->colour),
				    light_attenuation(l, p, *to_light, dist));
	if (col3_is_black(lc, LIGHT_EPSILON) || l->sc->shadowless)
		return lc;
	t->media_shadow = bm_store_of(t->ts->maps) != NULL;
	struct col3 vis = shadow_from(t, p, lambda_nm, l, *to_light, dist);
	t->media_shadow = false;
	return col3_mul(lc, vis);
}

/* The media of the ray's interiors (or the atmosphere's) between its
 * origin and dist along it, over c. */
static struct col3 through_media(struct tracer *t, const struct ray *r,
				 const struct trace_media *m, struct col3 c,
				 cs_real dist)
{
	struct media_set ms;
	media_gather(t->ts->scene, m->in, m->n, &ms);
	if (ms.n == 0 || m->nplain > 0)
		return c;
	cs_real len = v3_length(r->dir);
	struct media_lights L = { media_light, t, t->ts->lights,
				  t->ts->nlights,
				  (t->terms & TRACE_TERM_EMISSION) != 0,
				  (t->terms & TRACE_TERM_DIRECT) != 0,
				  bm_store_of(t->ts->maps),
				  m->n ? m->in[m->n - 1] : NULL,
				  (t->terms & TRACE_TERM_CAUSTICS) != 0 };
	return media_along(&ms, r->org, v3_scale(r->dir, 1 / len), dist * len,
			   r->lambda_nm, &L, t->smp, c);
}

/* POV-Ray's TraceRay: black past max_trace_level or below adc_bailout,
 * the background where nothing is hit; the segment fades inside the
 * innermost medium. */
static struct col3 trace_ray(struct tracer *t, const struct ray *r,
			     const struct trace_media *m, cs_real weight,
			     int level, enum ray_kind kind)
{
	const struct trace_scene *ts = t->ts;
	if (level >= ts->max_level || weight < ts->bailout || t->depth >= MAX_DEPTH)
		return black;
	t->depth++;
	struct hit h;
	struct col3 c;
	cs_real dist = (cs_real)INFINITY;
	if (find_hit(t, r, kind, &h)) {
		see_inside(&h, r->dir);
		c = shade(t, r, &h, m, weight, level, kind);
		dist = h.t;
	} else if (t->terms & TRACE_TERM_BACKGROUND) {
		c = rgbft_in_mode(r, sky_colour(ts->scene,
						v3_normalize(r->dir)));
	} else {
		c = black;
	}
	if (m->n == 0 && ts->scene->nrainbows > 0)
		c = through_rainbows(t, r, c, dist);
	/* radiosity rays see media only under media on (POV-Ray) */
	if (ts->has_media && (t->radiosity_depth == 0 ||
			      ts->scene->global.radiosity.media))
		c = through_media(t, r, m, c, dist);
	if (m->n == 0 && m->nplain == 0 && ts->scene->nfogs > 0)
		c = through_fog(ts->scene, r, c, dist, t->terms);
	if (m->n > 0 && shade_has_fade(m->in[m->n - 1])) {
		const struct sc_interior *in = m->in[m->n - 1];
		c = col3_mul(c, shade_fade(in, rgbft_in_mode(r, in->fade_colour),
					   dist));
	}
	t->depth--;
	t->hit_dist = dist;
	return c;
}

bool trace_first_hit(const struct trace_scene *ts, const struct ray *r,
		     struct hit *h)
{
	struct tracer t = { .ts = ts, .terms = TRACE_TERM_ALL };
	return find_hit(&t, r, RAY_CAMERA, h);
}

struct col3 trace_camera_ray(struct tracer *t, const struct ray *r,
			     const struct trace_media *m, struct sampler *smp)
{
	t->smp = smp;
	t->count.camera++;
	struct col3 c = trace_ray(t, r, m, 1, 0, RAY_CAMERA);
	if (!col3_is_finite(c)) {
		t->count.nonfinite++;
		return black;
	}
	return c;
}

/* ------------------------------------------------------ setup */

static bool rgbft_passes(struct rgbft c)
{
	return c.f != 0 || c.t != 0;
}

/* Whether some point of the pigment may let light through. */
static bool pigment_may_pass(const struct sc_pigment *pig)
{
	if (!pig)
		return false;
	if (rgbft_passes(pig->colour))
		return true;
	if (pig->pattern.kind == PAT_SOLID)
		return false;
	if (pig->pattern.blend)
		return true;	/* maps: may, as far as this looks */
	for (int i = 0; i < 3; i++)
		if (rgbft_passes(pig->pattern.list[i]))
			return true;
	for (size_t i = 0; i < pig->pattern.nmap; i++)
		if (rgbft_passes(pig->pattern.map[i].colour))
			return true;
	return false;
}

static bool texture_may_pass(const struct sc_texture *tex)
{
	return tex && (tex->pattern || pigment_may_pass(tex->pigment));
}

struct scan {
	bool dispersive, transparent, interior;
};

static void scan_object(const struct sc_object *o, struct scan *sc)
{
	if (o->interior)
		sc->interior = true;
	if (o->interior && optics_is_dispersive(o->interior))
		sc->dispersive = true;
	if (!o->no_shadow && texture_may_pass(o->texture))
		sc->transparent = true;
	const struct sc_kind *k = sc_kind_of(o->kind);
	if (k && k->face_textures && !o->no_shadow) {
		struct sc_texture *const *faces;
		size_t n = k->face_textures(o, &faces);
		for (size_t i = 0; i < n; i++)
			if (texture_may_pass(faces[i]))
				sc->transparent = true;
	}
	if (o->kind >= OBJ_UNION)
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			scan_object(o->u.csg.children[i], sc);
}

/* Each stratum's mean RGB weight, by the midpoint rule, normalised so that
 * the strata sum to n exactly (the spectrum module makes the weights'
 * mean over the range 1; this removes the quadrature's error). */
static void init_stratum_weights(struct trace_scene *ts)
{
	int n = ts->nspectral;
	ts->stratum_weight = cs_calloc((size_t)n, sizeof *ts->stratum_weight);
	cs_real width = (SPEC_LAMBDA_MAX_NM - SPEC_LAMBDA_MIN_NM) / n;
	cs_real total[3] = { 0, 0, 0 };
	for (int i = 0; i < n; i++) {
		cs_real mean[3] = { 0, 0, 0 };
		for (int q = 0; q < STRATUM_QUADRATURE; q++) {
			cs_real w[3];
			spec_rgb_weight(SPEC_LAMBDA_MIN_NM +
					(i + (q + 0.5) / STRATUM_QUADRATURE) * width, w);
			for (int c = 0; c < 3; c++)
				mean[c] += w[c] / STRATUM_QUADRATURE;
		}
		ts->stratum_weight[i] = col3(mean[0], mean[1], mean[2]);
		for (int c = 0; c < 3; c++)
			total[c] += mean[c];
	}
	for (int i = 0; i < n; i++) {
		struct col3 *w = &ts->stratum_weight[i];
		*w = col3(w->r * n / total[0], w->g * n / total[1], w->b * n / total[2]);
	}
}

void trace_scene_init(struct trace_scene *ts, const struct sc_scene *scene,
		      const struct world *w, const struct caustic_maps *maps)
{
	memset(ts, 0, sizeof *ts);
	ts->scene = scene;
	ts->world = w;
	ts->maps = maps;
	ts->nlights = scene->nlights;
	ts->lights = cs_calloc(scene->nlights ? scene->nlights : 1,
			       sizeof *ts->lights);
	for (size_t i = 0; i < scene->nlights; i++) {
		light_prepare(&ts->lights[i], &scene->lights[i]);
		if (scene->lights[i].projected_through)
			ts->lights[i].through = light_through_build(
				scene->lights[i].projected_through);
		if (ts->lights[i].is_area) {
			int npoints = scene->lights[i].area_size1 *
				      scene->lights[i].area_size2;
			if (npoints > ts->max_area_points)
				ts->max_area_points = npoints;
		}
	}
	ts->max_level = scene->global.max_trace_level;
	ts->bailout = scene->global.adc_bailout;
	struct scan sc = { false, false, false };
	for (size_t i = 0; i < scene->nobjects; i++)
		scan_object(scene->objects[i], &sc);
	ts->spectral = sc.dispersive;
	ts->any_interior = sc.interior;
	/* a light with media_attenuation is dimmed by fog too */
	ts->has_media = media_in_scene(scene);
	ts->interior_media = media_in_interiors(scene);
	ts->radiosity = scene->global.radiosity.enabled;
	if (ts->radiosity) {
		ts->rad_cache = cs_malloc(RADIOSITY_SLOTS * sizeof *ts->rad_cache);
		for (int k = 0; k < RADIOSITY_SLOTS; k++)
			rcache_init(&ts->rad_cache[k]);
	}
	for (size_t i = 0; i < scene->nlights && scene->nfogs; i++)
		ts->has_media |= scene->lights[i].media_attenuation;
	ts->negative_shadows = maps && caustics_negative_shadows(maps);
	/* casters must be walked through, not merely hit, for negative
	 * shadows */
	ts->transparent_shadows = sc.transparent || ts->negative_shadows;
	int n = scene->global.spectral_samples;
	ts->nspectral = n < 1 ? 1 : n > MAX_SPECTRAL ? MAX_SPECTRAL : n;
	if (ts->spectral)
		init_stratum_weights(ts);
	ts->default_finish = sc_finish_default();
}

void trace_scene_fini(struct trace_scene *ts)
{
	for (size_t i = 0; i < ts->nlights; i++)
		light_through_free(ts->lights[i].through);
	cs_free(ts->lights);
	cs_free(ts->stratum_weight);
	for (int k = 0; ts->rad_cache && k < RADIOSITY_SLOTS; k++)
		rcache_fini(&ts->rad_cache[k]);
	cs_free(ts->rad_cache);
	ts->rad_cache = NULL;
	ts->lights = NULL;
	ts->stratum_weight = NULL;
}

void tracer_init(struct tracer *t, const struct trace_scene *ts)
{
	memset(t, 0, sizeof *t);
	t->ts = ts;
	t->terms = TRACE_TERM_ALL;
	size_t n = ts->max_area_points > 0 ? (size_t)ts->max_area_points : 1;
	t->area_vis = cs_calloc(n, sizeof *t->area_vis);
	t->area_stamp = cs_calloc(n, sizeof *t->area_stamp);
	t->occluder = cs_malloc((ts->nlights + 1) * sizeof *t->occluder);
	for (size_t i = 0; i <= ts->nlights; i++)
		t->occluder[i] = WORLD_NO_OCCLUDER;
	if (ts->rad_cache) {
		t->rad = cs_malloc(sizeof *t->rad);
		radiosity_state_init(t->rad, ts->rad_cache,
				     ts->scene->camera.location, true);
	}
}

int trace_terms_slot(unsigned terms)
{
	assert(terms == TRACE_TERM_ALL || (terms && !(terms & (terms - 1))));
	_Static_assert(TRACE_TERM_ALL == 15 && RADIOSITY_SLOTS == 5,
		       "four single terms and their sum");
	return terms == TRACE_TERM_ALL ? 0 : 1 + __builtin_ctz(terms);
}

void tracer_begin_tile(struct tracer *t)
{
	if (t->rad)
		radiosity_begin_tile(t->rad);
}

void tracer_fini(struct tracer *t)
{
	cs_free(t->area_vis);
	cs_free(t->area_stamp);
	cs_free(t->occluder);
	if (t->rad)
		radiosity_state_fini(t->rad);
	cs_free(t->rad);
	t->rad = NULL;
	t->area_vis = NULL;
	t->area_stamp = NULL;
	t->occluder = NULL;
}

void trace_media_at(const struct trace_scene *ts, struct vec3 p,
		    struct trace_media *m)
{
	const struct sc_object *objs[TRACE_MAX_MEDIA];
	size_t n = world_solids_containing(ts->world, p, objs, TRACE_MAX_MEDIA);
	if (n > TRACE_MAX_MEDIA)
		n = TRACE_MAX_MEDIA;
	m->n = 0;
	for (size_t i = 0; i < n; i++)
		if (objs[i]->interior)
			m->in[m->n++] = objs[i]->interior;
	m->nplain = 0;
	if (ts->has_media || ts->scene->nfogs)
		hollow_start(ts->world, p, m);
}
