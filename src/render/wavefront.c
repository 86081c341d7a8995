/*
 * wavefront.c: tracing one block of a light's ray grid and turning the
 * hits into splats.  A ray's power is fixed where it first meets a
 * surface: there the flux it represents equals the eye pass's direct
 * irradiance (caustics.h states the convention); from there it is carried
 * physically (Fresnel, pigment filter, Beer-Lambert fade) and its spread
 * is measured by the wavefront.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "render/wavefront.h"
#include "render/mesh_atlas.h"
#include "render/pattern.h"
#include "render/splat.h"
#include "scene/kind.h"
#include "spectral/optics.h"

/* Hits of casters skipped by one shadow ray before it gives up. */
#define MAX_SHADOW_SKIPS 64
/* Branches alive at once in one ray tree (max_depth is checked first). */
#define MAX_BRANCHES 256
/* The caster index of the specular surfaces a ray meets past its first
 * caster that are not casters themselves (as POV-Ray's photons, which
 * every surface reflects and refracts once they are shot). */
#define PASSING_ID 0x7fffffff
/* Path events, mixed into signatures. */
enum { EV_REFLECT = 1, EV_REFRACT = 2, EV_RECEIVE = 3, EV_SHADOW = 4 };

struct branch {
	struct ray ray;		/* dir is unit */
	double power[3];
	uint64_t sig;
	double length;		/* unfolded path length from the light */
	int depth;		/* specular events so far */
	int nmedia;
	const struct sc_interior *media[LP_MAX_MEDIA];
};

/* A receiver hit of one ray of the block's region. */
struct rec {
	uint64_t sig;		/* path and receiving chart */
	int32_t cell;		/* wave * region cells + index in the region */
	uint64_t chart;
	struct lp_hitpos pos;
	/* a mesh's chart (mesh_atlas.h), where neighbours on its other
	 * charts are projected; NULL: not a mesh */
	const struct mesh_atlas_frame *frame;
	double power[3];
	double a0;		/* unperturbed footprint */
	bool shadow;		/* of the negative wavefront */
};

struct lp_scratch {
	struct rec *recs;
	size_t nrecs, cap_recs;
	/* recs are appended cell by cell in raster order: those of region
	 * cell c are recs[first[c] .. first[c + 1]) */
	uint32_t *first;
	size_t cap_first;
	/* each region cell's first hit, found on the first wavefront and
	 * kept for the others (it does not depend on the wavelength) */
	struct first_hit {
		struct hit h;
		bool hit;
	} *first_hits;
	size_t cap_first_hits;
	struct branch stack[MAX_BRANCHES];
	struct vg_bins bins;	/* the block's point deposits */
	struct bm_scratch *beams;	/* the block's stretches in media */
};

/* The cell a ray starts from: its geometry and its share of the light. */
struct cell_ray {
	struct ray ray;
	double measure;		/* solid angle (cube) or area (beam) */
	bool beam;
};

/* --------------------------------------------------------------- light */

/* The eye pass's attenuation of the light (spotlight cone, cylinder
 * beam, fade) at p, so that both passes light p alike. */
static double attenuation_at(const struct lp_light *L, struct vec3 p)
{
	struct vec3 dir;
	cs_real dist;
	light_toward(&L->shape, v3(0, 0, 0), p, &dir, &dist);
	return light_attenuation(&L->shape, p, dir, dist);
}

static int grid_width(const struct lp_light *L, int face)
{
	return L->grid ? L->grid->axis[face][0].ncells
		       : L->ib->res_u * L->cells_per_pixel;
}

static int grid_height(const struct lp_light *L, int face)
{
	return L->grid ? L->grid->axis[face][1].ncells
		       : L->ib->res_v * L->cells_per_pixel;
}

/* The item buffer pixel of cell x along axis a of face. */
static int32_t cell_pixel(const struct lp_light *L, int face, int a,
			  int32_t x)
{
	return L->grid ? L->grid->axis[face][a].pixel[x]
		       : x / L->cells_per_pixel;
}

static bool cell_marked(const struct lp_light *L, int face, int32_t x,
			int32_t y)
{
	return itembuf_is_marked(L->ib, face, cell_pixel(L, face, 0, x),
				 cell_pixel(L, face, 1, y));
}

/* Cell (x, y) of a varying grid (raygrid.h): its ray through the cell's
 * centre carries the flux of its dual cell, so that the tents of rays
 * of different spacings add up to one. */
static struct cell_ray make_graded_ray(const struct lp_light *L, int face,
				       int32_t x, int32_t y)
{
	const struct itembuf *ib = L->ib;
	struct cell_ray c = { .beam = ib->beam };
	double lo[2], hi[2], dlo[2], dhi[2];
	rg_cell(L->grid, face, 0, x, &lo[0], &hi[0], &dlo[0], &dhi[0]);
	rg_cell(L->grid, face, 1, y, &lo[1], &hi[1], &dlo[1], &dhi[1]);
	if (c.beam) {
		double px = ib->width / ib->res_u;
		c.ray.org = v3_add(ib->org,
			v3_add(v3_scale(ib->axis_u, 0.5 * (lo[0] + hi[0]) * px),
			       v3_scale(ib->axis_v, 0.5 * (lo[1] + hi[1]) * px)));
		c.ray.dir = ib->dir;
		c.measure = (dhi[0] - dlo[0]) * (dhi[1] - dlo[1]) * px * px;
		return c;
	}
	double d = 2.0 / ib->res_u;
	c.ray.org = L->light->location;
	c.ray.dir = v3_normalize(itembuf_face_dir(face,
		-1 + 0.5 * (lo[0] + hi[0]) * d, -1 + 0.5 * (lo[1] + hi[1]) * d));
	c.measure = itembuf_solid_angle(-1 + dlo[0] * d, -1 + dhi[0] * d,
					-1 + dlo[1] * d, -1 + dhi[1] * d);
	return c;
}

static struct cell_ray make_cell_ray(const struct lp_light *L, int face,
				     int32_t x, int32_t y, cs_real lambda)
{
	struct cell_ray c = { .beam = L->ib->beam };
	if (L->grid)
		c = make_graded_ray(L, face, x, y);
	c.ray.tmin = 0;
	c.ray.tmax = HUGE_VAL;
	c.ray.lambda_nm = lambda;
	if (L->grid)
		return c;
	if (c.beam) {
		const struct itembuf *ib = L->ib;
		c.ray.org = v3_add(ib->org,
			v3_add(v3_scale(ib->axis_u, (x + 0.5) * L->cell),
			       v3_scale(ib->axis_v, (y + 0.5) * L->cell)));
		c.ray.dir = ib->dir;
		c.measure = L->cell * L->cell;
		return c;
	}
	double a0 = -1 + x * L->cell, b0 = -1 + y * L->cell;
	c.ray.org = L->light->location;
	c.ray.dir = v3_normalize(itembuf_face_dir(face, a0 + 0.5 * L->cell,
						  b0 + 0.5 * L->cell));
	c.measure = itembuf_solid_angle(a0, a0 + L->cell, b0, b0 + L->cell);
	return c;
}

/* The power of a cell's ray first meeting a surface at p: the light's
 * colour share times its attenuation there times the cell's
 * cross-section there, so that its flux equals the direct irradiance the
 * eye pass computes at p (caustics.h). */
static void start_power(const struct lp_light *L, const struct cell_ray *c,
			int wave, struct vec3 p, double out[3])
{
	double dist = v3_length(v3_sub(p, c->ray.org));
	double geom = c->measure * (c->beam ? 1 : dist * dist);
	double s = geom * attenuation_at(L, p);
	for (int k = 0; k < 3; k++)
		out[k] = L->wave_rgb[wave][k] * s;
}

/* ----------------------------------------------------------- signatures */

static uint64_t sig_step(uint64_t sig, uint64_t surface, int event)
{
	return hash_mix64(sig ^ hash_mix64(surface * 8 + (uint64_t)event));
}

static uint64_t chart_key(const struct hit *h)
{
	return (uint64_t)h->prim_id << 32 | h->face;
}

uint64_t lp_chart_key(const struct hit *h, struct vec3 dir)
{
	return chart_key(h) | (v3_dot(dir, h->ng) > 0 ? LP_BACK_SIDE : 0);
}

uint64_t lp_atlas_chart_key(const struct hit *h, uint32_t chart,
			    struct vec3 dir)
{
	return (uint64_t)h->prim_id << 32 | chart |
	       (v3_dot(dir, h->ng) > 0 ? LP_BACK_SIDE : 0);
}

/* The identity of the specular surface hit: a smooth mesh is one surface
 * (its triangles continue one wavefront), any other primitive face is its
 * own (a ray through a box's top and its neighbour through a side are not
 * one wavefront). */
static uint64_t caster_surface(const struct hit *h, int id)
{
	const struct sc_object *o = h->obj;
	const struct sc_kind *k = sc_kind_of(o->kind);
	if (k && k->smooth_faces && k->smooth_faces(o))
		return (uint64_t)id << 1;
	return (uint64_t)id << 1 ^ hash_mix64(chart_key(h)) << 1 ^ 1;
}

/* ------------------------------------------------------------ materials */

static double ior_of(const struct sc_interior *in, cs_real lambda)
{
	return in ? optics_ior_at(in, lambda) : 1;
}

static const struct sc_interior *top_medium(const struct branch *b)
{
	return b->nmedia ? b->media[b->nmedia - 1] : NULL;
}

static void leave_medium(struct branch *b, const struct sc_interior *in)
{
	for (int i = b->nmedia - 1; i >= 0; i--)
		if (b->media[i] == in) {
			memmove(&b->media[i], &b->media[i + 1],
				(size_t)(b->nmedia - 1 - i) * sizeof b->media[0]);
			b->nmedia--;
			return;
		}
}

static void enter_medium(struct branch *b, const struct sc_interior *in)
{
	if (b->nmedia == LP_MAX_MEDIA)	/* absurd nesting: keep the inner */
		memmove(&b->media[0], &b->media[1],
			(LP_MAX_MEDIA - 1) * sizeof b->media[0]);
	else
		b->nmedia++;
	b->media[b->nmedia - 1] = in;
}

/* POV-Ray's interior fade over a path of length dist: the colour tends to
 * fade_colour (fade_power 1000 and more: exponential absorption). */
static void apply_fade(const struct sc_interior *in, double dist,
		       double power[3])
{
	if (!in || !(in->fade_distance > 0 && in->fade_power > 0))
		return;
	const double fc[3] = { in->fade_colour.r, in->fade_colour.g,
			       in->fade_colour.b };
	double att = 1 / (1 + pow(dist / in->fade_distance, in->fade_power));
	for (int k = 0; k < 3; k++) {
		if (in->fade_power >= 1000)
			power[k] *= exp(-(1 - fc[k]) * dist / in->fade_distance);
		else
			power[k] *= fc[k] + (1 - fc[k]) * att;
	}
}

/* The finish's reflectance at incidence cos_i: POV-Ray's variable
 * reflection (min to max with falloff, or by Fresnel with fresnel on),
 * metallic tinted by the pigment. */
static void finish_reflectance(const struct sc_finish *f,
			       const struct rgbft *pig, double cos_i,
			       double fresnel, double r[3])
{
	const double lo[3] = { f->reflection_min.r, f->reflection_min.g,
			       f->reflection_min.b };
	const double hi[3] = { f->reflection_max.r, f->reflection_max.g,
			       f->reflection_max.b };
	const double tint[3] = { pig->r, pig->g, pig->b };
	double t = f->reflection_fresnel ? fresnel
		   : pow(1 - cos_i, f->reflection_falloff > 0 ?
				    f->reflection_falloff : 1);
	for (int k = 0; k < 3; k++) {
		r[k] = lo[k] + (hi[k] - lo[k]) * t;
		if (f->reflection_metallic || f->metallic)
			r[k] *= tint[k];
	}
}

static double max_abs3(const double p[3])
{
	return fmax(fabs(p[0]), fmax(fabs(p[1]), fabs(p[2])));
}

/* The plain texture at the hit: a texture_map's heaviest entry. */
static const struct sc_texture *plain_texture(const struct hit *h)
{
	return h->texture && h->texture->pattern
		? pattern_texture_at(h->texture, h->p) : h->texture;
}

static struct vec3 shading_normal(const struct hit *h)
{
	const struct sc_normal *nrm = h->texture ? plain_texture(h)->normal
						 : NULL;
	return nrm ? pattern_perturb_normal(nrm, h->p, h->ns) : h->ns;
}

/* ---------------------------------------------------------------- trace */

struct tracer {
	const struct lp_scene *S;
	const struct lp_light *L;
	struct lp_scratch *s;
	const struct cell_ray *cr;
	int wave;
	int32_t cell, ncells;	/* cell: wave * ncells + region cell */
	double floor_power;	/* branches weaker than this are dropped */
	int nstack;
};

static void push_branch(struct tracer *t, const struct branch *parent,
			const struct hit *h, struct vec3 dir,
			const double factor[3], int event, int id)
{
	struct branch b = *parent;
	for (int k = 0; k < 3; k++)
		b.power[k] *= factor[k];
	if (max_abs3(b.power) < t->floor_power || b.depth >= t->S->max_depth ||
	    t->nstack == MAX_BRANCHES)
		return;
	b.depth++;
	b.sig = sig_step(b.sig, caster_surface(h, id), event);
	b.ray.org = world_hit_origin(h, dir);
	b.ray.dir = dir;
	b.ray.tmin = 0;
	b.ray.tmax = HUGE_VAL;
	t->s->stack[t->nstack++] = b;
}

/* The Fresnel split at a caster (paper 3.1): reflected and transmitted
 * branches with their shares; under total internal reflection all is
 * reflected. */
static void interact(struct tracer *t, const struct branch *b,
		     const struct hit *h, int id)
{
	struct vec3 d = b->ray.dir;
	struct vec3 n = shading_normal(h);
	if (v3_dot(d, n) > 0)
		n = v3_neg(n);
	double cos_i = fmin(1, -v3_dot(d, n));
	bool entering = v3_dot(d, h->ng) < 0;
	cs_real lambda = b->ray.lambda_nm;
	struct branch next = *b;
	double eta_i, eta_t;
	if (entering) {
		eta_i = ior_of(top_medium(b), lambda);
		eta_t = h->interior ? ior_of(h->interior, lambda) : eta_i;
		if (h->interior)
			enter_medium(&next, h->interior);
	} else {
		eta_i = h->interior ? ior_of(h->interior, lambda)
				    : ior_of(top_medium(b), lambda);
		if (h->interior)
			leave_medium(&next, h->interior);
		eta_t = h->interior ? ior_of(top_medium(&next), lambda) : eta_i;
	}
	const struct sc_texture *tex = plain_texture(h);
	struct rgbft pig = pattern_pigment(tex->pigment, h->p);
	double fres = optics_fresnel(cos_i, eta_i, eta_t);
	double refl[3];
	finish_reflectance(tex->finish, &pig, cos_i, fres, refl);
	const double trans[3] = { pig.f * pig.r + pig.t, pig.f * pig.g + pig.t,
				  pig.f * pig.b + pig.t };
	bool transmits = pig.f + pig.t > 0;
	if (transmits && eta_i != eta_t)	/* a dielectric: Fresnel rules */
		refl[0] = refl[1] = refl[2] = fres;
	struct vec3 r = optics_reflect(d, n);
	/* bumps cannot turn a reflection into the surface */
	if (t->L->reflect && v3_dot(r, h->ng) * v3_dot(d, h->ng) < 0)
		push_branch(t, b, h, r, refl, EV_REFLECT, id);
	struct vec3 tdir;
	if (!t->L->refract || !transmits ||
	    !optics_refract(d, n, eta_i, eta_t, &tdir))
		return;
	double f[3];
	for (int k = 0; k < 3; k++)
		f[k] = (1 - refl[k]) * trans[k];
	if (v3_dot(tdir, h->ng) * v3_dot(d, h->ng) > 0)
		push_branch(t, &next, h, tdir, f, EV_REFRACT, id);
}

static struct rec *new_rec(struct lp_scratch *s)
{
	CS_GROW(s->recs, s->cap_recs, s->nrecs + 1);
	return &s->recs[s->nrecs++];
}

static bool is_receiver(const struct hit *h)
{
	return h->texture && plain_texture(h)->finish &&
	       plain_texture(h)->finish->diffuse > 0;
}

static void record(struct tracer *t, const struct hit *h, uint64_t sig,
		   const double power[3], double length, struct vec3 dir)
{
	struct rec *r = new_rec(t->s);
	struct mesh_atlas_pos ap;
	r->chart = lp_chart_key(h, dir);
	r->pos = (struct lp_hitpos){ h->uv.x, h->uv.y, h->p,
				     lp_chart_stretch(h) };
	memcpy(r->power, power, sizeof r->power);
	r->frame = NULL;
	r->sig = sig_step(sig, r->chart, EV_RECEIVE);
	if (mesh_atlas_at(t->S->atlases, h, 0, &ap)) {	/* a mesh's chart */
		r->chart = lp_atlas_chart_key(h, ap.chart, dir);
		r->pos = (struct lp_hitpos){ ap.u, ap.v, h->p, ap.stretch };
		r->frame = ap.frame;
		double shade = mesh_atlas_shading(h, dir) * ap.weight;
		for (int k = 0; k < 3; k++)
			r->power[k] *= shade;
		/* one wavefront over the mesh's charts */
		r->sig = sig_step(sig, lp_atlas_chart_key(h, MESH_ATLAS_WHOLE,
							  dir), EV_RECEIVE);
	}
	r->cell = t->cell;
	double cos_r = fmax(fabs(v3_dot(dir, h->ng)), 1e-6);
	double spread = t->cr->beam ? t->cr->measure
				    : t->cr->measure * length * length;
	r->a0 = spread / cos_r / r->pos.stretch;
	r->shadow = false;
}

/* The stretch of b to len through media (beams.h). */
static void in_media(struct tracer *t, struct branch *b, double len,
		     bool keep)
{
	struct bm_stretch st = { &b->ray, len, b->length, b->media, b->nmedia,
		t->cell, b->sig, t->cr->measure, t->cr->beam,
		t->L->source->media_attenuation };
	bm_segment(t->S->beams, keep ? t->s->beams : NULL, &st, b->power);
}

/* Follows the branches of one ray tree until each ends on a receiver,
 * leaves the scene, dies of weakness or depth, or is absorbed. */
static void follow(struct tracer *t)
{
	while (t->nstack) {
		struct branch b = t->s->stack[--t->nstack];
		struct hit h;
		bool hit = world_intersect(t->S->w, &b.ray, &h);
		if (t->S->beams)
			in_media(t, &b, hit ? h.t : HUGE_VAL, true);
		if (!hit)
			continue;
		apply_fade(top_medium(&b), h.t, b.power);
		b.length += h.t;
		int id = t->S->caster_id(t->S->ctx, h.obj);
		if (id >= 0)
			interact(t, &b, &h, id);
		else if (is_receiver(&h))
			record(t, &h, b.sig, b.power, b.length, b.ray.dir);
		else	/* a mirror or window past the casters passes it on */
			interact(t, &b, &h, PASSING_ID);
	}
}

/* Dims power as the media and fogs around the light dim the direct light
 * over dist along the cell's unbent ray (the casters' media aside). */
static void dim_unbent(struct tracer *t, double dist, double power[3])
{
	struct branch b = { .ray = t->cr->ray, .nmedia = t->L->nmedia };
	memcpy(b.media, t->L->media, sizeof b.media);
	memcpy(b.power, power, sizeof b.power);
	in_media(t, &b, dist, false);
	memcpy(power, b.power, sizeof b.power);
}

/* The paper's shadow wavefront (3.3): from the first caster on, the ray
 * goes on as if casters were not there and takes away, where it lands,
 * the direct light the eye pass gave there, of all wavelengths. */
static void shadow_ray(struct tracer *t, const struct hit *first)
{
	struct ray ray = t->cr->ray;
	struct hit h = *first;
	for (int i = 0; i < MAX_SHADOW_SKIPS; i++) {
		ray.org = world_hit_origin(&h, ray.dir);
		ray.tmin = 0;
		ray.tmax = HUGE_VAL;
		if (!world_intersect(t->S->w, &ray, &h))
			return;
		if (t->S->caster_id(t->S->ctx, h.obj) >= 0)
			continue;
		if (!is_receiver(&h))
			return;
		double dist = v3_dot(v3_sub(h.p, t->cr->ray.org), ray.dir);
		double p[3] = { 0, 0, 0 }, w[3];
		for (int wave = 0; wave < t->L->nwaves; wave++) {
			start_power(t->L, t->cr, wave, h.p, w);
			for (int k = 0; k < 3; k++)
				p[k] -= w[k];
		}
		if (t->S->beams)	/* the media and fogs the direct light crossed */
			dim_unbent(t, dist, p);
		record(t, &h, sig_step(0, 0, EV_SHADOW), p, dist, ray.dir);
		t->s->recs[t->s->nrecs - 1].shadow = true;
		return;
	}
}

static void trace_cell(struct tracer *t, int face, int32_t x, int32_t y,
		       bool own, struct lp_result *out)
{
	struct cell_ray cr = make_cell_ray(t->L, face, x, y,
					   t->L->lambda_nm[t->wave]);
	t->cr = &cr;
	if (attenuation_at(t->L, v3_add(cr.ray.org, cr.ray.dir)) <= 0)
		return;	/* outside a spotlight's cone or a cylinder's beam */
	out->rays_shot += own;
	struct first_hit *fh = &t->s->first_hits[t->cell % t->ncells];
	if (t->wave == 0)
		fh->hit = world_intersect(t->S->w, &cr.ray, &fh->h);
	if (!fh->hit)
		return;
	struct hit h = fh->h;
	int id = t->S->caster_id(t->S->ctx, h.obj);
	if (id < 0 || (t->L->group >= 0 &&
		       t->S->caster_group(t->S->ctx, h.obj) != t->L->group))
		return;	/* another group's wavefront takes this ray */
	struct branch b = { .ray = cr.ray, .length = h.t };
	b.nmedia = t->L->nmedia;
	memcpy(b.media, t->L->media, sizeof b.media);
	start_power(t->L, &cr, t->wave, h.p, b.power);
	apply_fade(top_medium(&b), h.t, b.power);
	if (t->S->beams)	/* the eye pass's direct light: no beam */
		in_media(t, &b, h.t, false);
	if (own) {
		out->rays_to_casters++;
		for (int k = 0; k < 3; k++)
			out->power_sent[k] += b.power[k];
	}
	t->floor_power = t->S->min_power * max_abs3(b.power);
	t->nstack = 0;
	interact(t, &b, &h, id);
	follow(t);
	/* the unbent wavefront is the same for every wavelength: one
	 * achromatic shadow ray, on the first wavefront, takes them all */
	if (t->S->negative_shadows && t->L->refract && t->wave == 0)
		shadow_ray(t, &h);	/* caustics_covers */
}

/* ------------------------------------------------------------ footprint */

/* The stretch (sc_kind.chart_stretch) below which a chart counts as
 * singular (a sphere's poles): a chart area there is at most this small. */
#define MIN_STRETCH 1e-3

double lp_chart_stretch(const struct hit *h)
{
	const struct sc_object *o = h->obj;
	const struct sc_kind *k = o ? sc_kind_of(o->kind) : NULL;
	if (!k || !k->chart_stretch)
		return 1;
	double s = k->chart_stretch(o, h->p);
	return s > MIN_STRETCH ? s : MIN_STRETCH;
}

/* A neighbour is on the same sheet of the chart when its distance in the
 * chart's metric and its world distance agree within a factor 2; a
 * sphere's u seam, where the chart jumps, fails this. */
static bool same_sheet(const struct lp_hitpos *c, const struct lp_hitpos *n)
{
	double du = (n->u - c->u) * c->stretch, dv = n->v - c->v;
	double duv = sqrt(du * du + dv * dv);
	double dp = v3_length(v3_sub(n->p, c->p));
	double eps = 1e-9 * (fabs(c->u) + fabs(c->v) + 1);
	return duv <= 2 * dp + eps && dp <= 2 * duv + eps;
}

/* The chart step per grid cell along one grid axis: a central difference
 * where both neighbours agree, one-sided where one does. */
static bool grid_axis(const struct lp_hitpos *c, const struct lp_hitpos *plus,
		      const struct lp_hitpos *minus, double e[2])
{
	bool p = plus && same_sheet(c, plus), m = minus && same_sheet(c, minus);
	if (p && m) {
		e[0] = 0.5 * (plus->u - minus->u);
		e[1] = 0.5 * (plus->v - minus->v);
	} else if (p) {
		e[0] = plus->u - c->u;
		e[1] = plus->v - c->v;
	} else if (m) {
		e[0] = c->u - minus->u;
		e[1] = c->v - minus->v;
	}
	return p || m;
}

/*
 * Rays at the edge of a wavefront lack neighbours along one grid axis or
 * both.  The footprint then takes what the wavefront says (the known
 * axis) and completes it with the unperturbed footprint a0: the missing
 * axis runs perpendicular to the known one with the length that gives
 * area a0; with no axis known the splat is round with area a0.  This is
 * sound because a splat's footprint only shapes how its power spreads,
 * never how much power it carries, and a0 is what the light's own spread
 * over the path gives when nothing focuses.
 */
double lp_footprint(const struct lp_hitpos *c, const struct lp_hitpos *nb[4],
		    double a0, double cov[3])
{
	double eu[2] = { 0, 0 }, ev[2] = { 0, 0 };
	bool hu = grid_axis(c, nb[0], nb[1], eu);
	bool hv = grid_axis(c, nb[2], nb[3], ev);
	double lu = sqrt(eu[0] * eu[0] + eu[1] * eu[1]);
	double lv = sqrt(ev[0] * ev[0] + ev[1] * ev[1]);
	double tiny = 1e-6 * sqrt(a0);
	if (hu && !hv && lu > tiny) {
		ev[0] = -eu[1] / lu * (a0 / lu);
		ev[1] = eu[0] / lu * (a0 / lu);
	} else if (hv && !hu && lv > tiny) {
		eu[0] = ev[1] / lv * (a0 / lv);
		eu[1] = -ev[0] / lv * (a0 / lv);
	} else if (!(hu && hv)) {
		double s = sqrt(a0);
		eu[0] = s; eu[1] = 0;
		ev[0] = 0; ev[1] = s;
	}
	const double k2 = LP_SIGMA_PER_SPACING * LP_SIGMA_PER_SPACING;
	cov[0] = k2 * (eu[0] * eu[0] + ev[0] * ev[0]);
	cov[1] = k2 * (eu[0] * eu[1] + ev[0] * ev[1]);
	cov[2] = k2 * (eu[1] * eu[1] + ev[1] * ev[1]);
	return fabs(eu[0] * ev[1] - eu[1] * ev[0]);
}

void lp_fan(const struct lp_hitpos *c, const struct lp_hitpos *nb[4],
	    double a0, double fan[4][2])
{
	bool ok[4];
	for (int k = 0; k < 4; k++) {
		ok[k] = nb[k] && same_sheet(c, nb[k]);
		fan[k][0] = ok[k] ? nb[k]->u - c->u : 0;
		fan[k][1] = ok[k] ? nb[k]->v - c->v : 0;
	}
	for (int a = 0; a < 4; a += 2)
		for (int j = 0; j < 2; j++) {
			if (ok[a] && !ok[a + 1])
				fan[a + 1][j] = -fan[a][j];
			if (ok[a + 1] && !ok[a])
				fan[a][j] = -fan[a + 1][j];
		}
	bool hu = ok[0] || ok[1], hv = ok[2] || ok[3];
	if (hu && hv)
		return;
	/* lp_footprint's completion of the missing axis */
	double eu[2] = { 0.5 * (fan[0][0] - fan[1][0]), 0.5 * (fan[0][1] - fan[1][1]) };
	double ev[2] = { 0.5 * (fan[2][0] - fan[3][0]), 0.5 * (fan[2][1] - fan[3][1]) };
	double lu = hypot(eu[0], eu[1]), lv = hypot(ev[0], ev[1]);
	double tiny = 1e-6 * sqrt(a0);
	bool fill_u = true, fill_v = true;
	if (hu && lu > tiny) {
		ev[0] = -eu[1] / lu * (a0 / lu);
		ev[1] = eu[0] / lu * (a0 / lu);
		fill_u = false;
	} else if (hv && lv > tiny) {
		eu[0] = ev[1] / lv * (a0 / lv);
		eu[1] = -ev[0] / lv * (a0 / lv);
		fill_v = false;
	} else {
		double s = sqrt(a0);
		eu[0] = s; eu[1] = 0;
		ev[0] = 0; ev[1] = s;
	}
	for (int j = 0; j < 2; j++) {
		if (fill_u) {
			fan[0][j] = eu[j];
			fan[1][j] = -eu[j];
		}
		if (fill_v) {
			fan[2][j] = ev[j];
			fan[3][j] = -ev[j];
		}
	}
}

/*
 * A ray's footprint is the cell between the midpoints to its neighbours;
 * where the wavefront diverges fast (a floor at grazing incidence far
 * from the light) that cell is lopsided about the ray's hit, and kernels
 * centred on the hits would pile the wider, farther rays' power back onto
 * the nearer ones.  The splat is centred on the cell instead: the hit
 * moved by a quarter of the sum of the steps to both neighbours, on each
 * axis where both are on the same wavefront and sheet.
 */
static void footprint_centre(struct lp_hitpos *c, const struct lp_hitpos *nb[4])
{
	struct lp_hitpos at = *c;
	for (int a = 0; a < 2; a++) {
		const struct lp_hitpos *p = nb[2 * a], *m = nb[2 * a + 1];
		if (!p || !m || !same_sheet(&at, p) || !same_sheet(&at, m))
			continue;
		c->u += 0.25 * (p->u + m->u - 2 * at.u);
		c->v += 0.25 * (p->v + m->v - 2 * at.v);
	}
}

/* ---------------------------------------------------------------- block */

struct region {
	int32_t x0, y0, w, h;	/* the block plus its apron, clipped */
};

/* The record of region cell `cell` on the wavefront sig, or NULL: a
 * cell holds a handful of records (one per path of its ray tree). */
static const struct rec *find_rec(const struct lp_scratch *s, uint64_t sig,
				  int32_t cell)
{
	for (uint32_t i = s->first[cell]; i < s->first[cell + 1]; i++)
		if (s->recs[i].sig == sig)
			return &s->recs[i];
	return NULL;
}

static void add_splat(struct lp_result *out, const struct rec *r,
		      const struct lp_hitpos *centre, const double cov[3],
		      const double fan[4][2], int view_level)
{
	CS_GROW(out->splats, out->cap, out->nsplats + 1);
	struct lp_splat *sp = &out->splats[out->nsplats++];
	sp->chart = r->chart;
	sp->view_level = view_level;
	sp->area = (float)sqrt(fmax(0, cov[0] * cov[2] - cov[1] * cov[1]));
	sp->u = centre->u;
	sp->v = centre->v;
	for (int k = 0; k < 4; k++)
		for (int j = 0; j < 2; j++)
			sp->fan[k][j] = fan ? (float)fan[k][j] : 0;
	for (int k = 0; k < 3; k++) {
		sp->cov[k] = (float)cov[k];
		sp->power[k] = (float)r->power[k];
		out->power_carried[k] += r->power[k];
		out->power_shadow[k] += r->shadow ? r->power[k] : 0;
	}
}

/* How far the ray's kernel reaches from its centre, in chart units: the
 * tent's to its farthest neighbour, a gaussian's to its cutoff. */
static double kernel_reach(const double cov[3], const double fan[4][2])
{
	if (!fan)
		return SPLAT_CUTOFF * sqrt(fmax(0, cov[0] + cov[2]));
	double reach = 0;
	for (int k = 0; k < 4; k++)
		reach = fmax(reach, hypot(fan[k][0], fan[k][1]));
	return reach;
}

/* The view texel level of ray r of footprint area: a ray the wavefront
 * has not focused (its footprint at least 1 / VG_FOCUS of the unperturbed
 * one a0) lights no brighter than the direct light does, so finer texels
 * cost the eye pass nothing and keep a shadow's edge sharper. */
static int view_level(const struct vg_view *view, const struct rec *r,
		      double area)
{
	int level = vg_level(view, r->pos.p);
	if (VG_FOCUS * area >= r->a0)
		level = level - VG_UNFOCUSED_FINER > VG_LEVEL_MIN ?
			level - VG_UNFOCUSED_FINER : VG_LEVEL_MIN;
	return level;
}

/* A ray whose kernel lies within half its view texel (side, of level) of
 * its centre goes to the block's bins as a point (viewgrid.h), a focused
 * one to the finest texels that hold its kernel; false: it is a splat. */
static bool add_point(struct lp_scratch *s, struct lp_result *out,
		      const struct rec *r, const struct lp_hitpos *centre,
		      const double cov[3], const double fan[4][2],
		      const struct vg_view *view, int level, double side,
		      bool focused)
{
	double reach = kernel_reach(cov, fan);
	if (!(reach <= 0.5 * side))
		return false;
	int spread = 0;
	int finer = focused ? vg_finer(view, r->pos.p, level, reach, &spread)
			    : 0;
	if (!vg_bins_add(&s->bins, r->chart, level, finer, spread, side,
			 centre->u, centre->v, r->power))
		return false;
	out->points++;
	for (int k = 0; k < 3; k++) {
		out->power_carried[k] += r->power[k];
		out->power_shadow[k] += r->shadow ? r->power[k] : 0;
		out->point_power[k] += (double)(float)r->power[k];
	}
	return true;
}

/* Neighbour n of r in r's chart: n itself, or where n is on another
 * chart of the same mesh, a copy in *room with its hit projected into
 * r's chart. */
static const struct rec *in_chart_of(const struct rec *r, const struct rec *n,
				     struct rec *room)
{
	if (n->chart == r->chart)
		return n;
	assert(r->frame && n->frame);
	*room = *n;
	mesh_atlas_project(r->frame, n->pos.p, &room->pos.u, &room->pos.v);
	return room;
}

/*
 * Through dispersion the wavefronts of neighbouring wavelengths form a
 * third axis of the ray grid: a ray stands for its stratum of
 * wavelengths, and across the stratum its landing point moves toward its
 * spectral neighbours'.  Where a wavelength lands is interpolated
 * linearly in wavelength between the hits of the neighbouring traced
 * wavelengths of the same cell (beyond the first and last traced ones,
 * and toward a neighbour that took another path, the other side's step
 * is mirrored); the stratum's parts (lp_spectral_parts) are laid along
 * that path, each with its own colour, as kernels of the ray's own
 * spatial footprint.  Six traced wavelengths so draw the spectrum of
 * LP_SPECTRAL_PARTS, its width the beam's image swept along the
 * dispersion, instead of six images each widened by a gaussian across
 * the gap to the next (which spilled a third of a six-wavelength
 * spectrum's width past its ends).
 *
 * The ray's power P is shared among its parts as the light's colour is
 * (P = g W for the stratum's share W, up to the path's tint R = P - g W,
 * which is spread evenly), so the parts add up to P exactly.  Parts whose
 * path is shorter than the kernel are merged: a ray whose dispersion
 * moves it less than its footprint is one kernel, as without dispersion.
 */

/* A spectral neighbour: the neighbouring wavelength's record on the same
 * wavefront and sheet (both ways), in r's chart (in *room if moved), or
 * NULL. */
static const struct rec *spectral_neighbour(const struct lp_scratch *s,
					    const struct rec *r, int32_t cell,
					    struct rec *room)
{
	const struct rec *n = find_rec(s, r->sig, cell);
	if (!n)
		return NULL;
	n = in_chart_of(r, n, room);
	return same_sheet(&r->pos, &n->pos) && same_sheet(&n->pos, &r->pos)
	       ? n : NULL;
}

/* The spatial kernel's standard deviation along unit direction d. */
static double sigma_along(const double cov[3], const double d[2])
{
	return sqrt(fmax(0, cov[0] * d[0] * d[0] + 2 * cov[1] * d[0] * d[1] +
			    cov[2] * d[1] * d[1]));
}

/* One ray's kernel: its spatial covariance and fan, the offset from its
 * hit to its footprint's centre (for kernels that lose their fan), and
 * its view level and texel side. */
struct ray_kernel {
	double cov[3], fan[4][2], shift[2];
	int level;
	double side;
	bool focused;
};

/* Deposits r (at its own position and power) as one kernel: a point in
 * the view's bins or a splat; without the fan a gaussian of covariance
 * cov centred on the footprint. */
static void deposit_kernel(struct lp_scratch *s, struct lp_result *out,
			   const struct vg_view *view, const struct rec *r,
			   const struct ray_kernel *k, const double cov[3],
			   bool tent)
{
	struct lp_hitpos centre = r->pos;
	if (!tent) {
		centre.u += k->shift[0];
		centre.v += k->shift[1];
	}
	const double (*fan)[2] = tent ? k->fan : NULL;
	if (!view || !add_point(s, out, r, &centre, cov, fan, view, k->level,
				k->side, k->focused))
		add_splat(out, r, &centre, cov, fan, k->level);
}

/* The dispersed path of one ray: its hit at lambda, and how fast its
 * landing point moves per nm above and below lambda, in the chart (u, v)
 * and in the world (the points' derivatives toward the next traced
 * wavelengths). */
struct spectral_path {
	struct lp_hitpos at;
	double lambda_nm;
	double up[2], down[2];
	struct vec3 up_p, down_p;
};

/* The derivative from r's hit toward nb's, dlambda nm away (signed). */
static void path_step(const struct rec *r, const struct rec *nb,
		      double dlambda, double step[2], struct vec3 *step_p)
{
	step[0] = (nb->pos.u - r->pos.u) / dlambda;
	step[1] = (nb->pos.v - r->pos.v) / dlambda;
	*step_p = v3_scale(v3_sub(nb->pos.p, r->pos.p), 1 / dlambda);
}

/* Where wavelength lambda of the ray lands (chart and world). */
static struct lp_hitpos path_at(const struct spectral_path *sp,
				double lambda_nm)
{
	double dl = lambda_nm - sp->lambda_nm;
	const double *e = dl >= 0 ? sp->up : sp->down;
	struct vec3 ep = dl >= 0 ? sp->up_p : sp->down_p;
	struct lp_hitpos h = sp->at;
	h.u += dl * e[0];
	h.v += dl * e[1];
	h.p = v3_add(h.p, v3_scale(ep, dl));
	return h;
}

/* Deposits ray r of wavefront `wave`, whose neighbours at the next
 * traced wavelengths above and below are up and down (one at least), as
 * its stratum's parts along its path (see above). */
static void deposit_parts(struct lp_scratch *s, struct lp_result *out,
			  const struct vg_view *view, const struct lp_light *L,
			  int wave, const struct rec *r,
			  const struct ray_kernel *k, const struct rec *up,
			  const struct rec *down)
{
	struct spectral_path sp = { .at = r->pos, .lambda_nm = L->lambda_nm[wave] };
	if (up)
		path_step(r, up, L->lambda_nm[wave + 1] - sp.lambda_nm, sp.up,
			  &sp.up_p);
	if (down)
		path_step(r, down, L->lambda_nm[wave - 1] - sp.lambda_nm,
			  sp.down, &sp.down_p);
	if (!up) {
		memcpy(sp.up, sp.down, sizeof sp.up);
		sp.up_p = sp.down_p;
	}
	if (!down) {
		memcpy(sp.down, sp.up, sizeof sp.down);
		sp.down_p = sp.up_p;
	}
	int m = L->nsub;
	const double (*part)[3] = &L->sub_rgb[wave * m];
	const double (*nm)[2] = &L->sub_nm[wave * m];
	/* P = g W + R, W the stratum's share of the light's colour */
	double W[3] = { 0, 0, 0 }, ww = 0, pw = 0, R[3];
	for (int j = 0; j < m; j++)
		for (int c = 0; c < 3; c++)
			W[c] += part[j][c];
	for (int c = 0; c < 3; c++) {
		ww += W[c] * W[c];
		pw += r->power[c] * W[c];
	}
	double g = ww > 0 ? pw / ww : 0;
	for (int c = 0; c < 3; c++)
		R[c] = r->power[c] - g * W[c];
	/* as many groups of parts as the path is two kernel sigmas long (or
	 * view texels, where kernels are the view's points): no finer colour
	 * than the kernels resolve */
	struct lp_hitpos a = path_at(&sp, nm[0][0]), b = path_at(&sp, nm[m - 1][1]);
	double e[2] = { b.u - a.u, b.v - a.v }, len = hypot(e[0], e[1]);
	double d[2] = { len > 0 ? e[0] / len : 1, len > 0 ? e[1] / len : 0 };
	double sigma = sigma_along(k->cov, d);
	double step = fmax(2 * sigma, k->side);
	/* kernels farther apart than the ray grid's own spacing are widened
	 * along their group's path to keep the band flat (wavefront.h) */
	double flat = fmax(sigma / LP_SIGMA_PER_SPACING, 0.5 * k->side);
	double want = step > 0 ? ceil(len / step) : m;
	int groups = !(want >= 1) ? 1 : want > m ? m : (int)want;
	struct rec sub = *r;
	for (int q = 0; q < groups; q++) {
		int j0 = q * m / groups, j1 = (q + 1) * m / groups;
		double lo = nm[j0][0], hi = nm[j1 - 1][1];
		for (int c = 0; c < 3; c++) {
			sub.power[c] = 0;
			for (int j = j0; j < j1; j++)
				sub.power[c] += g * part[j][c] + R[c] / m;
		}
		/* the group's mean landing point over its wavelengths */
		struct lp_hitpos pa = path_at(&sp, lo), pb = path_at(&sp, hi);
		double mid = fmin(fmax(sp.lambda_nm, lo), hi);
		struct lp_hitpos pm = path_at(&sp, mid);
		double fa = (mid - lo) / (hi - lo), fb = 1 - fa;
		sub.pos.u = 0.5 * (fa * (pa.u + pm.u) + fb * (pm.u + pb.u));
		sub.pos.v = 0.5 * (fa * (pa.v + pm.v) + fb * (pm.v + pb.v));
		sub.pos.p = v3_scale(v3_add(v3_scale(v3_add(pa.p, pm.p), fa),
					    v3_scale(v3_add(pm.p, pb.p), fb)), 0.5);
		double gu = pb.u - pa.u, gv = pb.v - pa.v;
		double cov[3] = { k->cov[0], k->cov[1], k->cov[2] };
		bool tent = hypot(gu, gv) <= flat;
		if (!tent) {
			const double k2 = LP_SIGMA_PER_SPACING * LP_SIGMA_PER_SPACING;
			cov[0] += k2 * gu * gu;
			cov[1] += k2 * gu * gv;
			cov[2] += k2 * gv * gv;
		}
		deposit_kernel(s, out, view, &sub, k, cov, tent);
	}
}

static void splat_own_recs(struct lp_scratch *s, const struct region *g,
			   const struct lp_block *b, const struct lp_light *L,
			   const struct vg_view *view, struct lp_result *out)
{
	int32_t ncells = g->w * g->h;
	for (size_t i = 0; i < s->nrecs; i++) {
		const struct rec *r = &s->recs[i];
		int32_t wave = r->cell / ncells, local = r->cell % ncells;
		int32_t lx = local % g->w, ly = local / g->w;
		int32_t x = g->x0 + lx, y = g->y0 + ly;
		if (x < b->x0 || y < b->y0 || x >= b->x0 + LP_BLOCK ||
		    y >= b->y0 + LP_BLOCK)
			continue;
		const struct rec *nr[4] = {
			lx + 1 < g->w ? find_rec(s, r->sig, r->cell + 1) : NULL,
			lx > 0 ? find_rec(s, r->sig, r->cell - 1) : NULL,
			ly + 1 < g->h ? find_rec(s, r->sig, r->cell + g->w) : NULL,
			ly > 0 ? find_rec(s, r->sig, r->cell - g->w) : NULL,
		};
		const struct lp_hitpos *nb[4];
		struct rec moved[6];
		for (int k = 0; k < 4; k++)
			nb[k] = nr[k] ? &in_chart_of(r, nr[k], &moved[k])->pos
				      : NULL;
		struct ray_kernel k;
		double area = lp_footprint(&r->pos, nb, r->a0, k.cov);
		lp_fan(&r->pos, nb, r->a0, k.fan);
		struct lp_hitpos centre = r->pos;
		footprint_centre(&centre, nb);
		k.shift[0] = centre.u - r->pos.u;
		k.shift[1] = centre.v - r->pos.v;
		k.level = view ? view_level(view, r, area) : 0;
		k.side = view ? vg_texel(view, k.level) : 0;
		k.focused = VG_FOCUS * area < r->a0;
		const struct rec *up = wave + 1 < L->nwaves ?
			spectral_neighbour(s, r, r->cell + ncells, &moved[4]) : NULL;
		const struct rec *down = wave > 0 ?
			spectral_neighbour(s, r, r->cell - ncells, &moved[5]) : NULL;
		if ((up || down) && L->nsub > 0)
			deposit_parts(s, out, view, L, wave, r, &k, up, down);
		else
			deposit_kernel(s, out, view, r, &k, k.cov, true);
	}
}

static void index_cells(struct lp_scratch *s, size_t ncells)
{
	CS_GROW(s->first, s->cap_first, ncells + 1);
	memset(s->first, 0, (ncells + 1) * sizeof *s->first);
	for (size_t i = 0; i < s->nrecs; i++)
		s->first[s->recs[i].cell + 1]++;
	for (size_t c = 0; c < ncells; c++)
		s->first[c + 1] += s->first[c];
}

static struct region block_region(const struct lp_light *L,
				  const struct lp_block *b)
{
	int32_t x0 = b->x0 > 0 ? b->x0 - 1 : 0, y0 = b->y0 > 0 ? b->y0 - 1 : 0;
	int32_t x1 = b->x0 + LP_BLOCK + 1, y1 = b->y0 + LP_BLOCK + 1;
	int32_t gw = grid_width(L, b->face), gh = grid_height(L, b->face);
	x1 = x1 > gw ? gw : x1;
	y1 = y1 > gh ? gh : y1;
	return (struct region){ x0, y0, x1 - x0, y1 - y0 };
}

/* The splats and bins of block b from the records of its region g in s
 * (the block's traced rays): all that the view changes. */
static void splat_block(const struct lp_scene *S, const struct lp_light *L,
			const struct lp_block *b, const struct region *g,
			struct lp_scratch *s, struct lp_result *out)
{
	index_cells(s, (size_t)g->w * (size_t)g->h * (size_t)L->nwaves);
	vg_bins_reset(&s->bins);
	splat_own_recs(s, g, b, L, S->view, out);
	vg_bins_finish(&s->bins);
	struct bm_region bg = { g->w, g->h, b->x0 - g->x0, b->y0 - g->y0,
				b->x0 - g->x0 + LP_BLOCK, b->y0 - g->y0 + LP_BLOCK,
				L->nwaves };
	bm_block(s->beams, &bg, &out->beams);
	if (s->bins.n) {	/* kept at their size: the block's result */
		size_t n = out->nbins + s->bins.n;
		out->bins = cs_realloc(out->bins, n * sizeof *out->bins);
		memcpy(out->bins + out->nbins, s->bins.bins,
		       s->bins.n * sizeof *out->bins);
		out->nbins = n;
	}
}

/* A block's rays as traced, before their splats, and what the tracing
 * read of its light that the view may change: the grid over the block's
 * region (grid_of) and the region's marked cells.  The rest (the scene,
 * the light's waves) the keeper checks. */
struct lp_traced {
	struct lp_block block;
	struct region g;
	int nwaves;
	double *grid;		/* grid_of's */
	size_t ngrid;
	uint8_t *marks;		/* per region cell: 1 marked */
	struct rec *recs;
	size_t nrecs;
	uint64_t rays_shot, rays_to_casters;
	double power_sent[3];
};

/* What make_cell_ray reads of L's grid for the cells of region g of
 * face: a uniform grid's cell; a graded one's cell edges (rg_cell's,
 * one past each neighbour's), their pixels, and whether the region ends
 * the axis (the last cell's dual is its own edge).  *n numbers. */
static double *grid_of(const struct lp_light *L, int face,
		       const struct region *g, size_t *n)
{
	if (!L->grid) {
		double *d = cs_malloc(2 * sizeof *d);
		d[0] = 0;
		d[1] = L->cell;
		*n = 2;
		return d;
	}
	int32_t r0[2] = { g->x0, g->y0 }, rn[2] = { g->w, g->h };
	size_t cap = 1;
	for (int a = 0; a < 2; a++)
		cap += 2 * (size_t)rn[a] + 4;
	double *d = cs_malloc(cap * sizeof *d);
	size_t k = 0;
	d[k++] = 1;
	for (int a = 0; a < 2; a++) {
		const struct rg_axis *ax = &L->grid->axis[face][a];
		int32_t e0 = r0[a] > 0 ? r0[a] - 1 : 0;
		int32_t e1 = r0[a] + rn[a] + 1 < ax->ncells ?
			     r0[a] + rn[a] + 1 : ax->ncells;
		d[k++] = r0[a] + rn[a] == ax->ncells;
		for (int32_t e = e0; e <= e1; e++)
			d[k++] = ax->edge[e];
		for (int32_t c = r0[a]; c < r0[a] + rn[a]; c++)
			d[k++] = ax->pixel[c];
	}
	assert(k <= cap);
	*n = k;
	return d;
}

static struct lp_traced *keep_traced(const struct lp_light *L,
				     const struct lp_block *b,
				     const struct region *g,
				     const struct lp_scratch *s,
				     const struct lp_result *before,
				     const struct lp_result *out)
{
	struct lp_traced *t = cs_calloc(1, sizeof *t);
	t->block = *b;
	t->g = *g;
	t->nwaves = L->nwaves;
	t->grid = grid_of(L, b->face, g, &t->ngrid);
	size_t n = (size_t)g->w * (size_t)g->h;
	t->marks = cs_malloc(n ? n : 1);
	for (size_t i = 0; i < n; i++)
		t->marks[i] = cell_marked(L, b->face, g->x0 + (int32_t)i % g->w,
					  g->y0 + (int32_t)i / g->w);
	t->nrecs = s->nrecs;
	t->recs = cs_malloc((s->nrecs ? s->nrecs : 1) * sizeof *t->recs);
	if (s->nrecs)	/* s->recs is NULL before a block's first record */
		memcpy(t->recs, s->recs, s->nrecs * sizeof *t->recs);
	t->rays_shot = out->rays_shot - before->rays_shot;
	t->rays_to_casters = out->rays_to_casters - before->rays_to_casters;
	for (int k = 0; k < 3; k++)
		t->power_sent[k] = out->power_sent[k] - before->power_sent[k];
	return t;
}

void lp_trace_block_kept(const struct lp_scene *S, const struct lp_light *L,
			 const struct lp_block *b, struct lp_scratch *s,
			 struct lp_result *out, struct lp_traced **kept)
{
	struct region g = block_region(L, b);
	int32_t ncells = g.w * g.h;
	struct tracer t = { .S = S, .L = L, .s = s, .ncells = ncells };
	struct lp_result before = *out;
	s->nrecs = 0;
	bm_scratch_reset(s->beams);
	CS_GROW(s->first_hits, s->cap_first_hits, (size_t)ncells);
	for (t.wave = 0; t.wave < L->nwaves; t.wave++)
		for (int32_t ly = 0; ly < g.h; ly++)
			for (int32_t lx = 0; lx < g.w; lx++) {
				int32_t x = g.x0 + lx, y = g.y0 + ly;
				if (!cell_marked(L, b->face, x, y))
					continue;
				bool own = x >= b->x0 && y >= b->y0 &&
					   x < b->x0 + LP_BLOCK &&
					   y < b->y0 + LP_BLOCK;
				t.cell = t.wave * ncells + ly * g.w + lx;
				trace_cell(&t, b->face, x, y, own, out);
			}
	/* beams name the frame's media, and a mesh's records its atlas of
	 * this pass (rec.frame): they are not kept */
	if (kept)
		*kept = S->beams || mesh_atlases_ncharts(S->atlases)
			? NULL : keep_traced(L, b, &g, s, &before, out);
	splat_block(S, L, b, &g, s, out);
}

void lp_trace_block(const struct lp_scene *S, const struct lp_light *L,
		    const struct lp_block *b, struct lp_scratch *s,
		    struct lp_result *out)
{
	lp_trace_block_kept(S, L, b, s, out, NULL);
}

bool lp_traced_fits(const struct lp_traced *t, const struct lp_light *L,
		    const struct lp_block *b)
{
	if (t->block.face != b->face || t->block.x0 != b->x0 ||
	    t->block.y0 != b->y0 || t->nwaves != L->nwaves)
		return false;
	struct region g = block_region(L, b);
	if (g.x0 != t->g.x0 || g.y0 != t->g.y0 || g.w != t->g.w ||
	    g.h != t->g.h)
		return false;
	size_t ngrid;
	double *grid = grid_of(L, b->face, &g, &ngrid);
	bool same = ngrid == t->ngrid &&
		    !memcmp(grid, t->grid, ngrid * sizeof *grid);
	cs_free(grid);
	if (!same)
		return false;
	size_t n = (size_t)g.w * (size_t)g.h;
	for (size_t i = 0; i < n; i++)
		if (t->marks[i] != cell_marked(L, b->face,
					       g.x0 + (int32_t)i % g.w,
					       g.y0 + (int32_t)i / g.w))
			return false;
	return true;
}

void lp_splat_traced(const struct lp_scene *S, const struct lp_light *L,
		     const struct lp_block *b, struct lp_scratch *s,
		     const struct lp_traced *t, struct lp_result *out)
{
	assert(t->block.face == b->face && t->block.x0 == b->x0 &&
	       t->block.y0 == b->y0 && t->nwaves == L->nwaves && !S->beams);
	if (t->nrecs) {
		CS_GROW(s->recs, s->cap_recs, t->nrecs);
		memcpy(s->recs, t->recs, t->nrecs * sizeof *t->recs);
	}
	s->nrecs = t->nrecs;
	bm_scratch_reset(s->beams);
	out->rays_shot += t->rays_shot;
	out->rays_to_casters += t->rays_to_casters;
	for (int k = 0; k < 3; k++)
		out->power_sent[k] += t->power_sent[k];
	splat_block(S, L, b, &t->g, s, out);
}

size_t lp_traced_bytes(const struct lp_traced *t)
{
	return sizeof *t + (size_t)t->g.w * (size_t)t->g.h +
	       t->ngrid * sizeof *t->grid + t->nrecs * sizeof *t->recs;
}

void lp_traced_free(struct lp_traced *t)
{
	if (!t)
		return;
	cs_free(t->marks);
	cs_free(t->grid);
	cs_free(t->recs);
	cs_free(t);
}

size_t lp_blocks(const struct lp_light *L, struct lp_block **out)
{
	size_t n = 0, cap = 0;
	struct lp_block *v = NULL;
	for (int f = 0; f < L->ib->nfaces; f++) {
		int32_t gw = grid_width(L, f), gh = grid_height(L, f);
		for (int32_t y0 = 0; y0 < gh; y0 += LP_BLOCK)
			for (int32_t x0 = 0; x0 < gw; x0 += LP_BLOCK) {
				int32_t x1 = (x0 + LP_BLOCK < gw ? x0 + LP_BLOCK : gw) - 1;
				int32_t y1 = (y0 + LP_BLOCK < gh ? y0 + LP_BLOCK : gh) - 1;
				int32_t px1 = cell_pixel(L, f, 0, x1);
				int32_t py1 = cell_pixel(L, f, 1, y1);
				bool any = false;
				for (int32_t py = cell_pixel(L, f, 1, y0); py <= py1 && !any; py++)
					for (int32_t px = cell_pixel(L, f, 0, x0); px <= px1 && !any; px++)
						any = itembuf_is_marked(L->ib, f, px, py);
				if (!any)
					continue;
				CS_GROW(v, cap, n + 1);
				v[n++] = (struct lp_block){ f, x0, y0 };
			}
	}
	*out = v;
	return n;
}

struct lp_scratch *lp_scratch_new(void)
{
	struct lp_scratch *s = cs_calloc(1, sizeof(struct lp_scratch));
	s->beams = bm_scratch_new();
	return s;
}

void lp_scratch_free(struct lp_scratch *s)
{
	if (!s)
		return;
	cs_free(s->recs);
	cs_free(s->first);
	cs_free(s->first_hits);
	vg_bins_fini(&s->bins);
	bm_scratch_free(s->beams);
	cs_free(s);
}

void lp_result_fini(struct lp_result *r)
{
	cs_free(r->splats);
	cs_free(r->bins);
	bm_list_fini(&r->beams);
	memset(r, 0, sizeof *r);
}
