/*
 * lighttrace: an unbiased light tracer, the independent reference for
 * caustics seen directly (issue 6).  Particles leave the lights that shoot
 * caustics, follow the specular casters (Fresnel by Russian roulette,
 * refraction at the particle's own wavelength when some interior
 * disperses), and where they end on a diffuse receiver they are connected
 * to the camera by a visibility ray and splatted into the pixel they
 * project to.  Nothing of the light pass (itembuf, wavefront, splats,
 * maps) is used: only the scene, the world, the camera, optics, spectrum,
 * patterns and the eye pass's light attenuation.
 *
 * The estimate follows cscene's conventions (src/render/caustics.h):
 * POV-Ray lights without inverse-square falloff (a particle's flux where it
 * first meets a surface is the eye pass's direct irradiance C cos fade
 * profile over its cross-section: C att(D) D^2 dw for point lights and
 * spotlights, C att dA for parallel and cylinder beams), physical from
 * there on; casters and receivers as the light pass picks them; a light's
 * photons {} flags; max_depth specular events.  A receiver shows
 * diffuse * opacity * pigment * E (photons collect on), box-filtered over
 * each pixel as the eye pass's jittered samples, linear RGB as the film.
 * So the image holds the caustic term of the pixels that see a receiver
 * directly; pixels that see it through glass or a mirror get nothing,
 * unless --ppm adds their caustics by progressive photon mapping (its
 * section below), the particles of P passes (--passes, a power of 2, 64)
 * gathered at each pass's camera paths through the casters, within a
 * radius that starts at S pixel footprints (--radius, 0.5) and shrinks.
 * Casters'
 * bounds aim the particles (cones for point lights, discs for beams; a
 * caster without bounds, such as the plane of an intersection, has its
 * object's); every direction that can reach a caster is sampled.
 *
 * Out: OUT.exr (N particles), OUT.n2.exr and OUT.n4.exr (the first N/2
 * and N/4 of the same particles, for the convergence: N/2 against N is an
 * estimate of N's own error); alpha is the share of the pixel (4x4
 * samples) whose camera ray meets a receiver first.  With --base B.exr
 * --fallback F.exr each image is the reference instead: B (cscene with an
 * empty caustic map) plus the caustic term where alpha is 1, F elsewhere;
 * with --ppm and --base, B plus the caustic term everywhere.
 * --direct also splats particles whose first hit is a receiver (then the
 * image is the eye pass's direct light, for validation).  --probe
 * X0,Y0,X1,Y1 prints the mean of the pixels x0 <= x < x1, y0 <= y < y1
 * of the N image, and of image C with --compare C.exr.
 *
 *   lighttrace [-W w] [-H h] [-n particles] [-j threads] [-s seed]
 *              [-I dir]... [-D NAME=VALUE]... [--direct]
 *              [--ppm [--passes P] [--radius S]]
 *              [--probe X0,Y0,X1,Y1 [--compare C.exr]]
 *              [--base B.exr [--fallback F.exr]] -o OUT.exr SCENE
 *
 * Exit status: 0 done, 1 scene error, 2 usage or I/O error.
 */
#include "cscene.h"

#include <getopt.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "accel/world.h"
#include "base/alloc.h"
#include "image/film.h"
#include "lang/eval.h"
#include "render/camera.h"
#include "render/light.h"
#include "render/pattern.h"
#include "render/sampler.h"
#include "render/shade.h"
#include "scene/query.h"
#include "scene/scene.h"
#include "spectral/optics.h"
#include "spectral/spectrum.h"

#define PI 3.14159265358979323846
#define CHUNK 8192		/* particles per job */
#define MAX_THREADS 64
#define MAX_MEDIA 8
#define MAX_PASSES 64		/* no_image surfaces a camera ray may pass */
#define COVER_SIDE 4		/* coverage samples per pixel side */
#define BOUND_MARGIN 1.02	/* casters' bounding sphere, widened */
#define STAGES 3		/* particles [0, N/4), [N/4, N/2), [N/2, N) */

/* ------------------------------------------------------------ numbers */

struct rng {
	uint64_t state;
};

static double rng_next(struct rng *r)
{
	r->state += 0x9e3779b97f4a7c15ULL;
	return (double)(hash_fmix64(r->state) >> 11) * 0x1p-53;
}

/* ------------------------------------------------------------ casters */

struct casters {
	const struct sc_object **obj;	/* sorted by address */
	size_t n, cap;
	struct aabb box;
	bool unbounded;
	bool dispersive;	/* some interior's index varies */
};

/* Caster o, a part of the scene's object top: bounded by its own bounds,
 * or by top's where o has none (the plane of a pool's water, an
 * intersection with a box). */
static void add_caster(struct casters *c, const struct sc_object *o,
		       const struct sc_object *top)
{
	CS_GROW(c->obj, c->cap, c->n + 1);
	c->obj[c->n++] = o;
	struct aabb b = sc_object_bounds(o);
	if (!sc_bounds_finite(b))
		b = sc_object_bounds(top);
	if (sc_bounds_finite(b))
		c->box = aabb_union(c->box, b);
	else
		c->unbounded = true;
}

static void collect_casters(struct casters *c, const struct sc_object *o,
			    const struct sc_object *top, bool targets_only,
			    bool inherited)
{
	bool target = inherited || o->photons.target;
	if (o->interior && optics_is_dispersive(o->interior))
		c->dispersive = true;
	if (sc_is_csg(o)) {
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			collect_casters(c, o->u.csg.children[i], top, targets_only, target);
		return;
	}
	if (targets_only ? target : sc_is_specular(o))
		add_caster(c, o, top);
}

static int compare_ptr(const void *a, const void *b)
{
	uintptr_t x = (uintptr_t)*(const void *const *)a;
	uintptr_t y = (uintptr_t)*(const void *const *)b;
	return (x > y) - (x < y);
}

static void find_casters(const struct sc_scene *s, struct casters *c)
{
	memset(c, 0, sizeof *c);
	c->box = aabb_empty();
	bool targets = false;
	for (size_t i = 0; i < s->nobjects; i++)
		targets |= sc_any_photon_target(s->objects[i]);
	for (size_t i = 0; i < s->nobjects; i++)
		collect_casters(c, s->objects[i], s->objects[i], targets, false);
	if (c->n)
		qsort(c->obj, c->n, sizeof *c->obj, compare_ptr);
}

static bool is_caster(const struct casters *c, const struct sc_object *o)
{
	return c->n && bsearch(&o, c->obj, c->n, sizeof *c->obj, compare_ptr);
}

static const struct sc_texture *texture_of(const struct hit *h)
{
	return h->texture ? h->texture : h->obj->texture;
}

static bool is_receiver(const struct casters *c, const struct hit *h)
{
	const struct sc_texture *t = texture_of(h);
	return !is_caster(c, h->obj) && t && t->finish && t->finish->diffuse > 0;
}

/* ------------------------------------------------------------- lights */

enum sample_kind { SAMPLE_CONE, SAMPLE_DISC };

/* A light that shoots particles, and the region they leave from: a cone
 * of directions (a sphere when cos_max is -1) or a disc of a beam. */
struct lt_light {
	struct light shape;
	enum sample_kind kind;
	struct vec3 axis, u, v;	/* cone or beam axis and its frame */
	struct vec3 centre;	/* disc centre, in the light's plane */
	double cos_max, radius;
	double measure;		/* solid angle or area sampled */
	const struct sc_interior *media[MAX_MEDIA];
	int nmedia;
	bool reflect, refract;
};

static void frame_of(struct vec3 d, struct vec3 *u, struct vec3 *v)
{
	struct vec3 t = fabs(d.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0);
	*u = v3_normalize(v3_cross(d, t));
	*v = v3_cross(d, *u);
}

static void set_cone(struct lt_light *L, struct vec3 axis, double cos_max)
{
	L->kind = SAMPLE_CONE;
	L->axis = axis;
	L->cos_max = cos_max;
	L->measure = 2 * PI * (1 - cos_max);
	frame_of(axis, &L->u, &L->v);
}

/* Point lights and spotlights: the cone around the casters' bounding
 * sphere, or the spotlight's own cone where that is narrower. */
static bool aim_cone(struct lt_light *L, const struct casters *c, bool direct)
{
	const struct sc_light *l = L->shape.sc;
	struct vec3 centre = v3_scale(v3_add(c->box.lo, c->box.hi), 0.5);
	double r = BOUND_MARGIN * 0.5 * v3_length(v3_sub(c->box.hi, c->box.lo));
	struct vec3 to = v3_sub(centre, l->location);
	double d = v3_length(to);
	set_cone(L, v3(0, 1, 0), -1);
	if (!direct && !c->unbounded && d > r)
		set_cone(L, v3_scale(to, 1 / d), sqrt(1 - (r / d) * (r / d)));
	double spot_deg = fmax(l->radius, l->falloff);
	if (l->kind == LIGHT_SPOT && spot_deg < 90) {
		double cos_spot = cos(spot_deg * PI / 180);
		if (2 * PI * (1 - cos_spot) < L->measure)
			set_cone(L, L->shape.axis, cos_spot);
	}
	return true;
}

static void set_disc(struct lt_light *L, struct vec3 centre, double radius)
{
	L->kind = SAMPLE_DISC;
	L->centre = centre;
	L->radius = radius;
	L->measure = PI * radius * radius;
}

/* Beams: the disc in the light's plane under the casters' bounding
 * sphere, or a cylinder's falloff disc where that is smaller. */
static bool aim_disc(struct lt_light *L, const struct casters *c)
{
	const struct sc_light *l = L->shape.sc;
	L->axis = L->shape.axis;
	frame_of(L->axis, &L->u, &L->v);
	L->measure = INFINITY;
	if (!c->unbounded) {
		struct vec3 centre = v3_scale(v3_add(c->box.lo, c->box.hi), 0.5);
		double r = BOUND_MARGIN * 0.5 * v3_length(v3_sub(c->box.hi, c->box.lo));
		struct vec3 rel = v3_sub(centre, l->location);
		set_disc(L, v3_madd(centre, L->axis, -v3_dot(rel, L->axis)), r);
	}
	if (l->kind == LIGHT_CYLINDER && l->falloff > 0 &&
	    PI * l->falloff * l->falloff < L->measure)
		set_disc(L, l->location, l->falloff);
	return isfinite(L->measure);
}

static int prepare_lights(const struct sc_scene *s, const struct world *w,
			  const struct casters *c, bool direct,
			  struct lt_light **out)
{
	struct lt_light *v = cs_calloc(s->nlights ? s->nlights : 1, sizeof *v);
	int n = 0;
	for (size_t i = 0; i < s->nlights; i++) {
		const struct sc_light *l = &s->lights[i];
		if (!l->photons_refraction && !l->photons_reflection && !direct)
			continue;
		struct lt_light *L = &v[n];
		light_prepare(&L->shape, l);
		L->reflect = l->photons_reflection || direct;
		L->refract = l->photons_refraction || direct;
		bool beam = l->kind == LIGHT_PARALLEL || l->kind == LIGHT_CYLINDER;
		if (!(beam ? aim_disc(L, c) : aim_cone(L, c, direct))) {
			fprintf(stderr, "lighttrace: light %zu: no bounds to aim "
				"its beam at (unbounded casters)\n", i + 1);
			continue;
		}
		const struct sc_object *in[MAX_MEDIA];
		size_t k = beam ? 0 : world_solids_containing(w, l->location, in, MAX_MEDIA);
		for (size_t j = 0; j < k && j < MAX_MEDIA; j++)
			if (in[j]->interior)
				L->media[L->nmedia++] = in[j]->interior;
		n++;
	}
	*out = v;
	return n;
}

/* A particle's ray from L and the measure it stands for. */
static void sample_light(const struct lt_light *L, struct rng *g, struct ray *r)
{
	double a = rng_next(g), b = 2 * PI * rng_next(g);
	if (L->kind == SAMPLE_CONE) {
		double cz = 1 - a * (1 - L->cos_max), sz = sqrt(fmax(0, 1 - cz * cz));
		r->org = L->shape.sc->location;
		r->dir = v3_add(v3_scale(L->axis, cz),
				v3_add(v3_scale(L->u, sz * cos(b)),
				       v3_scale(L->v, sz * sin(b))));
	} else {
		double rr = L->radius * sqrt(a);
		r->org = v3_add(L->centre, v3_add(v3_scale(L->u, rr * cos(b)),
						   v3_scale(L->v, rr * sin(b))));
		r->dir = L->axis;
	}
	r->tmin = 0;
	r->tmax = INFINITY;
}

/* ------------------------------------------------------------- camera */

struct eye {
	struct camera cam;
	struct vec3 m;		/* unit normal of the film plane */
	double plane_area;	/* |right x up| */
	int width, height;
};

static void eye_init(struct eye *e, const struct sc_scene *s, int w, int h)
{
	camera_init(&e->cam, &s->camera, w, h);
	struct vec3 n = v3_cross(e->cam.right, e->cam.up);
	e->plane_area = v3_length(n);
	e->m = v3_scale(n, 1 / e->plane_area);
	e->width = w;
	e->height = h;
}

/* The first hit of a camera ray that the eye pass sees (no_image
 * surfaces are passed). */
static bool eye_hit(const struct world *w, struct ray r, struct hit *h)
{
	for (int i = 0; i < MAX_PASSES; i++) {
		if (!world_intersect(w, &r, h))
			return false;
		if (!h->obj->no_image)
			return true;
		r.org = world_offset_origin(h->p, h->ng, r.dir);
		r.tmin = 0;
		r.tmax = INFINITY;
	}
	return false;
}

/* Where the camera sees the receiver point h: the pixel, and the film
 * area (pixels^2) per unit of surface area there; false when h is
 * hidden from the camera or off the film. */
static bool eye_project(const struct eye *e, const struct world *w,
			const struct hit *h, int *px, double *jacobian)
{
	struct vec3 to = v3_sub(h->p, e->cam.location);
	double dist = v3_length(to);
	struct vec3 om = v3_scale(to, 1 / dist);
	double om_m = v3_dot(om, e->m), dir_m = v3_dot(e->cam.direction, e->m);
	if (!(om_m * dir_m > 0))
		return false;
	/* the film plane point along om: direction + sx right + sy up */
	struct vec3 q = v3_sub(v3_scale(om, dir_m / om_m), e->cam.direction);
	struct vec3 rxu = v3_cross(e->cam.right, e->cam.up);
	double sx = v3_dot(v3_cross(q, e->cam.up), rxu) / v3_dot(rxu, rxu);
	double sy = v3_dot(v3_cross(e->cam.right, q), rxu) / v3_dot(rxu, rxu);
	double fx = (sx + 0.5) * e->width, fy = (0.5 - sy) * e->height;
	if (!(fx >= 0 && fx < e->width && fy >= 0 && fy < e->height))
		return false;
	struct ray r = { e->cam.location, om, 0, INFINITY, 0 };
	struct hit s;
	if (!eye_hit(w, r, &s) || s.prim_id != h->prim_id || s.face != h->face ||
	    fabs(s.t - dist) > 1e-6 * dist + 1e-9)
		return false;
	*px = (int)fy * e->width + (int)fx;
	double cos_x = fabs(v3_dot(om, h->ng));
	*jacobian = (double)e->width * e->height * cos_x * dir_m * dir_m /
		    (dist * dist * fabs(om_m * om_m * om_m) * e->plane_area);
	return true;
}

/* ------------------------------------------------------------- tracing */

struct ppm;

struct lt_run {
	const struct sc_scene *scene;
	const struct world *world;
	const struct casters *casters;
	const struct lt_light *lights;
	int nlights;
	struct eye eye;
	bool direct, spectral;
	int max_depth;
	uint64_t seed;
	size_t nchunks, end;	/* all chunks; the end of this pass's */
	atomic_size_t next;
	struct ppm *ppm;	/* NULL: no photon mapping */
	int pass, passes;
};

struct particle {
	struct ray ray;
	double power[3];
	const struct sc_interior *media[MAX_MEDIA];
	int nmedia;
};

struct worker {
	struct lt_run *run;
	pthread_t thread;
	double *acc[STAGES];	/* width * height * 3 */
	double *phi;		/* per slot: the pass's power (photon mapping) */
	uint32_t *count;	/* per slot: the pass's particles */
	size_t slot_lo, slot_hi;	/* the slots whose camera paths it traces */
	uint64_t shot, to_casters, splats;
};

static const struct sc_interior *top_medium(const struct particle *p)
{
	return p->nmedia ? p->media[p->nmedia - 1] : NULL;
}

static double ior_of(const struct sc_interior *in, cs_real lambda_nm)
{
	return in ? optics_ior_at(in, lambda_nm) : 1;
}

static void leave_medium(struct particle *p, const struct sc_interior *in)
{
	for (int i = p->nmedia - 1; i >= 0; i--)
		if (p->media[i] == in) {
			memmove(&p->media[i], &p->media[i + 1],
				(size_t)(p->nmedia - 1 - i) * sizeof p->media[0]);
			p->nmedia--;
			return;
		}
}

static void enter_medium(struct particle *p, const struct sc_interior *in)
{
	if (p->nmedia == MAX_MEDIA)
		memmove(&p->media[0], &p->media[1], (MAX_MEDIA - 1) * sizeof p->media[0]);
	else
		p->nmedia++;
	p->media[p->nmedia - 1] = in;
}

static void fade(const struct particle *p, double dist, double power[3])
{
	const struct sc_interior *in = top_medium(p);
	if (!shade_has_fade(in))
		return;
	struct col3 fc = col3(in->fade_colour.r, in->fade_colour.g, in->fade_colour.b);
	struct col3 t = shade_fade(in, fc, dist);
	power[0] *= t.r;
	power[1] *= t.g;
	power[2] *= t.b;
}

/* The light's colour carried by a particle of wavelength lambda (0: an
 * RGB particle): its spectrum there, as linear RGB, whose mean over
 * uniform wavelengths is the colour itself. */
static void light_rgb(const struct sc_light *l, cs_real lambda_nm, double out[3])
{
	cs_real c[3] = { l->colour.r, l->colour.g, l->colour.b };
	if (lambda_nm == 0) {
		for (int k = 0; k < 3; k++)
			out[k] = c[k];
		return;
	}
	cs_real w[3];
	spec_rgb_weight(lambda_nm, w);
	double value = spec_rgb_to_value(c, lambda_nm);
	for (int k = 0; k < 3; k++)
		out[k] = w[k] * value;
}

/* The reflectance of the finish at h, the eye pass's (POV-Ray's) rule:
 * a dielectric that lets light through reflects by Fresnel. */
static void reflectance(const struct hit *h, const struct rgbft *pig,
			double cos_i, double fres, bool dielectric, double r[3])
{
	const struct sc_finish *f = texture_of(h)->finish;
	if (dielectric) {
		r[0] = r[1] = r[2] = fres;
		return;
	}
	struct col3 lo = col3(f->reflection_min.r, f->reflection_min.g, f->reflection_min.b);
	struct col3 hi = col3(f->reflection_max.r, f->reflection_max.g, f->reflection_max.b);
	cs_real wf;
	struct col3 c = shade_reflectivity(f, lo, hi, cos_i, fres, &wf);
	if (f->reflection_metallic || f->metallic)
		c = shade_metallic_reflection(c, cos_i, col3(pig->r, pig->g, pig->b));
	r[0] = c.r;
	r[1] = c.g;
	r[2] = c.b;
}

static double mean3(const double v[3])
{
	return (v[0] + v[1] + v[2]) / 3;
}

/* A particle at caster h goes on reflected or transmitted, chosen with
 * probability in proportion to the two shares; false: absorbed. */
static bool scatter(const struct lt_light *L, struct particle *p,
		    const struct hit *h, struct rng *g)
{
	const struct sc_texture *tex = texture_of(h);
	struct vec3 d = p->ray.dir;
	struct vec3 n = tex->normal ? pattern_perturb_normal(tex->normal, h->p, h->ns)
				    : h->ns;
	if (v3_dot(d, n) > 0)
		n = v3_neg(n);
	double cos_i = fmin(1, fmax(0, -v3_dot(d, n)));
	bool entering = v3_dot(d, h->ng) < 0;
	cs_real lambda = p->ray.lambda_nm;
	struct particle next = *p;
	double eta_i = ior_of(top_medium(p), lambda), eta_t = eta_i;
	if (h->interior && entering) {
		eta_t = ior_of(h->interior, lambda);
		enter_medium(&next, h->interior);
	} else if (h->interior) {
		eta_i = ior_of(h->interior, lambda);
		leave_medium(&next, h->interior);
		eta_t = ior_of(top_medium(&next), lambda);
	}
	struct rgbft pig = pattern_pigment(tex->pigment, h->p);
	bool lets_through = pig.f + pig.t > 0;
	double fres = optics_fresnel(cos_i, eta_i, eta_t), refl[3], trans[3];
	reflectance(h, &pig, cos_i, fres, lets_through && eta_i != eta_t, refl);
	const double filt[3] = { pig.f * pig.r + pig.t, pig.f * pig.g + pig.t,
				 pig.f * pig.b + pig.t };
	for (int k = 0; k < 3; k++)
		trans[k] = (1 - refl[k]) * filt[k];
	struct vec3 rdir = optics_reflect(d, n), tdir;
	double side = v3_dot(d, h->ng);
	double pr = L->reflect && v3_dot(rdir, h->ng) * side < 0 ? mean3(refl) : 0;
	double pt = L->refract && lets_through &&
		    optics_refract(d, n, eta_i, eta_t, &tdir) &&
		    v3_dot(tdir, h->ng) * side > 0 ? mean3(trans) : 0;
	if (!(pr + pt > 0))
		return false;
	bool reflect = rng_next(g) * (pr + pt) < pr;
	const double *f = reflect ? refl : trans;
	double prob = (reflect ? pr : pt) / (pr + pt);
	if (!reflect)
		*p = next;
	for (int k = 0; k < 3; k++)
		p->power[k] *= f[k] / prob;
	p->ray.dir = reflect ? rdir : tdir;
	p->ray.org = world_offset_origin(h->p, h->ng, p->ray.dir);
	p->ray.tmin = 0;
	p->ray.tmax = INFINITY;
	return true;
}

/* A particle ending on receiver h: its share of the pixel the camera
 * sees h in, diffuse * opacity * pigment * E as the eye pass adds it. */
static void splat(struct worker *wk, const struct hit *h, const double power[3],
		  double *acc)
{
	if (!h->obj->photons.collect)
		return;
	const struct sc_texture *tex = texture_of(h);
	int px;
	double jac;
	if (!eye_project(&wk->run->eye, wk->run->world, h, &px, &jac))
		return;
	struct rgbft pig = pattern_pigment(tex->pigment, h->p);
	double k = tex->finish->diffuse * (1 - pig.f - pig.t) * jac;
	const double c[3] = { pig.r, pig.g, pig.b };
	for (int i = 0; i < 3; i++)
		acc[3 * px + i] += k * c[i] * power[i];
	wk->splats++;
}

/* ------------------------------------------- photon mapping (SPPM) */

/*
 * Caustics seen through casters (a pool's floor under its water, a table
 * through a glass), where no particle can be connected to the camera:
 * stochastic progressive photon mapping (Hachisuka and Jensen 2009, after
 * Hachisuka, Ogaki and Jensen 2008, "Progressive photon mapping").  Each
 * pixel has PPM_SIDE^2 slots.  Every pass traces each slot's camera
 * sample anew (fresh jitter) through the casters by the eye pass's rules
 * (trace.c shade(): reflection by the finish, Fresnel where it says so,
 * the filter times 1 - reflection under conserve_energy, total internal
 * reflection unfiltered, one wavelength past a dispersive surface, fade,
 * max_trace_level, adc_bailout), choosing by Russian roulette where the
 * eye pass follows both branches, to the first receiver; the pass's
 * particles ending within the slot's radius there, on the side the camera
 * sees, add their power; then the radius shrinks so that a share
 * PPM_ALPHA of the new particles is kept, which makes the estimate
 * consistent.  Camera samples whose first hit is a receiver are the
 * direct connection's: each pixel gets both terms, and the two cover
 * disjoint sets of camera paths.  The radius starts at a share of the
 * pixel's footprint along the camera path.
 */
#define PPM_SIDE 4		/* slots per pixel side */
#define PPM_ALPHA 0.7		/* Hachisuka et al.'s alpha */
#define PPM_NORMAL_COS 0.9	/* a particle's surface must face as the slot's */
#define PPM_MAX_EVENTS 64	/* specular events of a camera path */

struct ppm_point {		/* a slot's receiver point in one pass */
	struct vec3 p, ng;	/* ng: the side the camera path meets */
	const struct sc_object *obj;
	double eye[3];		/* RGB throughput up to any split, kd*opacity */
	double after;		/* the throughput past a split (1: none) */
	double pig[3];
	cs_real lambda_nm;	/* 0: RGB */
	double length;		/* of the camera path */
	bool valid;
};

struct ppm_slot {
	double r2, n, tau[3];	/* Hachisuka et al.'s R^2, N, tau */
	double flux[3];		/* tau without the camera's factors */
};

struct ppm {
	size_t nslots;
	struct ppm_slot *slot;
	struct ppm_point *pt;
	double radius_share, pixel_angle;
	double cell;		/* grid cell side: twice the largest radius */
	size_t mask;		/* buckets - 1 */
	uint32_t *start, *items;
	size_t cap_items;
	struct particle camera_media;	/* the media around the camera */
};

struct eye_path {
	struct ray ray;
	struct particle media;	/* the media stack (its power unused) */
	double eye[3], after, weight, length;
	double lambda_u;	/* in [0, 1): the wavelength of a split */
	int level;
};

static void eye_scale(struct eye_path *e, struct col3 c)
{
	if (e->ray.lambda_nm == 0) {
		e->eye[0] *= c.r;
		e->eye[1] *= c.g;
		e->eye[2] *= c.b;
	} else {
		e->after *= c.r;	/* in a wavelength's mode r = g = b */
	}
}

static struct col3 colour_in_mode(cs_real lambda_nm, double r, double g, double b)
{
	if (lambda_nm == 0)
		return col3(r, g, b);
	cs_real rgb[3] = { r, g, b };
	return col3_splat(spec_rgb_to_value(rgb, lambda_nm));
}

static struct vec3 mirror(struct vec3 d, struct vec3 n)
{
	return v3_madd(d, n, -2 * v3_dot(d, n));
}

/* trace.c reflect_dir: mirrored about the perturbed normal, fixed with the
 * raw normal and then the geometric one when a bump sends it under. */
static struct vec3 eye_reflect_dir(struct vec3 d, struct vec3 n, struct vec3 raw,
				   struct vec3 ng)
{
	struct vec3 r = mirror(d, n);
	if (v3_dot(r, raw) < 0)
		r = v3_dot(r, n) < 0 ? mirror(d, raw)
				     : v3_madd(r, raw, -2 * v3_dot(r, raw));
	if (v3_dot(r, ng) <= 0)
		r = mirror(d, ng);
	return v3_normalize(r);
}

static bool eye_refract_at(struct vec3 d, struct vec3 n, struct vec3 ng,
			   double n1, double n2, struct vec3 *dir)
{
	if (v3_dot(d, n) > 0)
		n = v3_neg(n);
	return optics_refract(d, n, n1, n2, dir) && v3_dot(*dir, ng) < 0;
}

/* The eye pass's choice at caster h for camera path e (trace.c shade()),
 * one branch by Russian roulette; false: the path ends (absorbed, or
 * past max_trace_level or adc_bailout). */
static bool eye_scatter(const struct lt_run *run, struct eye_path *e,
			const struct hit *h, struct rng *g)
{
	const struct sc_texture *tex = texture_of(h);
	const struct sc_finish *fin = tex->finish;
	struct vec3 d = e->ray.dir;
	bool entering = v3_dot(d, h->ng) < 0;
	struct vec3 ng = entering ? h->ng : v3_neg(h->ng);
	struct vec3 raw = v3_dot(h->ns, d) > 0 ? v3_neg(h->ns) : h->ns;
	struct vec3 n = tex->normal ? pattern_perturb_normal(tex->normal, h->p, raw) : raw;
	cs_real lambda = e->ray.lambda_nm;
	struct rgbft pig = tex->pigment ? pattern_pigment(tex->pigment, h->p)
					: (struct rgbft){ 0, 0, 0, 0, 0 };
	struct particle next = e->media;
	const struct sc_interior *from = top_medium(&e->media), *to = from;
	if (h->interior && entering) {
		to = h->interior;
		enter_medium(&next, h->interior);
	} else if (h->interior) {
		from = h->interior;
		leave_medium(&next, h->interior);
		to = top_medium(&next);
	}
	/* reflection, trace.c reflectivity() */
	struct col3 rmin = colour_in_mode(lambda, fin->reflection_min.r,
					  fin->reflection_min.g, fin->reflection_min.b);
	struct col3 rmax = colour_in_mode(lambda, fin->reflection_max.r,
					  fin->reflection_max.g, fin->reflection_max.b);
	struct col3 reflec = col3(0, 0, 0);
	cs_real wf = 0, cos_i = -v3_dot(d, n);
	if (!(col3_is_black(rmin, 0) && col3_is_black(rmax, 0))) {
		cs_real fres = fin->reflection_fresnel && h->interior ?
			optics_fresnel(fmax(fabs(cos_i), 1e-9), ior_of(from, lambda),
				       ior_of(to, lambda)) : 0;
		reflec = shade_reflectivity(fin, rmin, rmax, cos_i, fres, &wf);
		if (fin->reflection_metallic)
			reflec = shade_metallic_reflection(reflec, cos_i,
				colour_in_mode(lambda, pig.r, pig.g, pig.b));
	}
	struct col3 fil = col3_add(col3_scale(colour_in_mode(lambda, pig.r, pig.g, pig.b),
					      pig.f), col3_splat(pig.t));
	if (fin->conserve_energy)
		fil = col3_mul(fil, col3(fmin(1, 1 - reflec.r), fmin(1, 1 - reflec.g),
					 fmin(1, 1 - reflec.b)));
	bool can_pass = fmin(1.0, fabs(col3_grey(fil))) > run->scene->global.adc_bailout;
	/* the transmitted direction, at a sampled wavelength past a
	 * dispersive surface seen in RGB (trace.c split) */
	cs_real lambda_t = lambda;
	if (can_pass && h->interior && lambda == 0 && run->spectral &&
	    ((from && optics_is_dispersive(from)) || (to && optics_is_dispersive(to))))
		lambda_t = SPEC_LAMBDA_MIN_NM +
			   (SPEC_LAMBDA_MAX_NM - SPEC_LAMBDA_MIN_NM) * e->lambda_u;
	struct vec3 tdir = d;
	bool bends = false, tir = false;
	if (can_pass && h->interior) {
		double n1 = ior_of(from, lambda_t), n2 = ior_of(to, lambda_t);
		bends = fabs(n1 / n2 - 1) >= 1e-10;
		if (bends && !eye_refract_at(d, n, ng, n1, n2, &tdir) &&
		    !eye_refract_at(d, raw, ng, n1, n2, &tdir) &&
		    !eye_refract_at(d, ng, ng, n1, n2, &tdir))
			tir = true;
	}
	double pr = tir || col3_is_black(reflec, 0) ? 0 : fmax(0, col3_grey(reflec));
	double pt = can_pass ? fmax(0, col3_grey(fil)) : 0;
	bool transmit = !tir && rng_next(g) * (pr + pt) < pt;
	if (!tir && !(pr + pt > 0))
		return false;
	if (tir || !transmit) {
		/* totally reflected light is not filtered, nor re-weighted */
		if (tir) {
			e->weight *= col3_max_abs(fil);
			e->ray.lambda_nm = lambda_t;
		} else {
			eye_scale(e, col3_scale(reflec, (pr + pt) / pr));
			e->weight *= wf;
		}
		e->ray.dir = eye_reflect_dir(d, n, raw, ng);
		e->level++;
	} else {
		eye_scale(e, col3_scale(fil, (pr + pt) / pt));
		e->weight *= col3_max_abs(fil);
		e->ray.lambda_nm = lambda_t;
		e->media = next;
		e->ray.dir = tdir;
		e->level += bends;
	}
	e->ray.org = world_hit_origin(h, e->ray.dir);
	e->ray.tmin = 0;
	e->ray.tmax = HUGE_VAL;
	return e->level < run->scene->global.max_trace_level &&
	       e->weight >= run->scene->global.adc_bailout;
}

static void eye_fade(struct eye_path *e, double dist)
{
	const struct sc_interior *in = top_medium(&e->media);
	if (!shade_has_fade(in))
		return;
	struct col3 fc = colour_in_mode(e->ray.lambda_nm, in->fade_colour.r,
					in->fade_colour.g, in->fade_colour.b);
	eye_scale(e, shade_fade(in, fc, dist));
}

/* Slot pt's camera sample through pixel (fx, fy): true when it meets a
 * receiver after at least one caster. */
static bool eye_trace(const struct lt_run *run, double fx, double fy,
		      double lambda_u, const struct particle *start,
		      struct rng *g, struct ppm_point *pt)
{
	struct eye_path e = { .media = *start, .eye = { 1, 1, 1 }, .after = 1,
			      .weight = 1, .lambda_u = lambda_u };
	if (!camera_ray(&run->eye.cam, fx, fy, &e.ray))
		return false;
	e.ray.dir = v3_normalize(e.ray.dir);
	e.ray.lambda_nm = 0;
	struct hit h;
	if (!eye_hit(run->world, e.ray, &h) || !is_caster(run->casters, h.obj))
		return false;
	for (int i = 0; i < PPM_MAX_EVENTS; i++) {
		e.length += h.t;
		eye_fade(&e, h.t);
		if (!is_caster(run->casters, h.obj)) {
			if (!is_receiver(run->casters, &h) || !h.obj->photons.collect)
				return false;
			const struct sc_texture *tex = texture_of(&h);
			struct rgbft pig = pattern_pigment(tex->pigment, h.p);
			double kd = tex->finish->diffuse * (1 - pig.f - pig.t);
			*pt = (struct ppm_point){ .p = h.p, .obj = h.obj,
				.ng = v3_dot(e.ray.dir, h.ng) < 0 ? h.ng : v3_neg(h.ng),
				.eye = { e.eye[0] * kd, e.eye[1] * kd, e.eye[2] * kd },
				.after = e.after, .pig = { pig.r, pig.g, pig.b },
				.lambda_nm = e.ray.lambda_nm, .length = e.length,
				.valid = true };
			return true;
		}
		if (!eye_scatter(run, &e, &h, g) || !world_intersect(run->world, &e.ray, &h))
			return false;
	}
	return false;
}

/* The slots' points of this pass in a hash grid of cells twice the
 * largest radius: a point is filed under every cell its ball meets (at
 * most 8), a particle looks in its own cell only. */
static uint64_t ppm_cell_hash(int64_t x, int64_t y, int64_t z)
{
	return hash_fmix64((uint64_t)x * 0x9e3779b97f4a7c15ULL ^
			   (uint64_t)y * 0xc2b2ae3d27d4eb4fULL ^ (uint64_t)z);
}

static void ppm_cell_of(const struct ppm *m, struct vec3 p, int64_t c[3])
{
	c[0] = (int64_t)floor(p.x / m->cell);
	c[1] = (int64_t)floor(p.y / m->cell);
	c[2] = (int64_t)floor(p.z / m->cell);
}

/* Counts (fill false) or files (fill true) slot i under the buckets of
 * the cells its ball meets. */
static void ppm_file(struct ppm *m, size_t i, bool fill)
{
	const struct ppm_point *q = &m->pt[i];
	double r = sqrt(m->slot[i].r2);
	int64_t lo[3], hi[3];
	ppm_cell_of(m, v3_sub(q->p, v3(r, r, r)), lo);
	ppm_cell_of(m, v3_add(q->p, v3(r, r, r)), hi);
	for (int64_t x = lo[0]; x <= hi[0]; x++)
		for (int64_t y = lo[1]; y <= hi[1]; y++)
			for (int64_t z = lo[2]; z <= hi[2]; z++) {
				size_t b = ppm_cell_hash(x, y, z) & m->mask;
				if (fill)
					m->items[--m->start[b]] = (uint32_t)i;
				else
					m->start[b]++;
			}
}

static void ppm_build_grid(struct ppm *m)
{
	double rmax = 0;
	size_t nvalid = 0;
	for (size_t i = 0; i < m->nslots; i++)
		if (m->pt[i].valid) {
			rmax = fmax(rmax, m->slot[i].r2);
			nvalid++;
		}
	m->cell = 2 * sqrt(rmax);
	size_t buckets = 1;
	while (buckets < 4 * nvalid)
		buckets *= 2;
	cs_free(m->start);
	m->start = cs_calloc(buckets + 1, sizeof *m->start);
	m->mask = buckets - 1;
	if (!(m->cell > 0))
		return;
	for (size_t i = 0; i < m->nslots; i++)
		if (m->pt[i].valid)
			ppm_file(m, i, false);
	for (size_t b = 0; b < buckets; b++)
		m->start[b + 1] += m->start[b];
	CS_GROW(m->items, m->cap_items, m->start[buckets]);
	for (size_t i = 0; i < m->nslots; i++)
		if (m->pt[i].valid)
			ppm_file(m, i, true);
	/* start[b] is now bucket b's first item, start[b + 1] its end */
}

/* A particle of power ending at receiver h going along dir: its power to
 * the slots whose ball holds it, on the surface side they see. */
static void ppm_gather(const struct ppm *m, const struct hit *h, struct vec3 dir,
		       const double power[3], double *phi, uint32_t *count)
{
	if (!(m->cell > 0))
		return;
	int64_t c[3];
	ppm_cell_of(m, h->p, c);
	size_t b = ppm_cell_hash(c[0], c[1], c[2]) & m->mask;
	for (uint32_t k = m->start[b]; k < m->start[b + 1]; k++) {
		uint32_t i = m->items[k];
		const struct ppm_point *q = &m->pt[i];
		if (q->obj != h->obj || v3_dot(dir, q->ng) >= 0 ||
		    fabs(v3_dot(h->ng, q->ng)) < PPM_NORMAL_COS)
			continue;
		struct vec3 dp = v3_sub(h->p, q->p);
		if (v3_dot(dp, dp) >= m->slot[i].r2)
			continue;
		for (int j = 0; j < 3; j++)
			phi[3 * i + j] += power[j];
		count[i]++;
	}
}

/* Smits' map (spec_rgb_to_value) is linear in the colour only among
 * colours whose channels are in the same order: value = lo (1 - sec) +
 * mid (sec - prim) + hi prim.  The eye pass applies it to the converged
 * irradiance; a pass's few particles (each the colour of its own
 * wavelength) would be ordered at random, so the map is applied to them
 * with the order of the slot's irradiance so far: linear in the
 * particles, and the eye pass's map in the limit. */
static double value_ordered(const double phi[3], const double order[3],
			    cs_real lambda_nm)
{
	int lo = 0, hi = 0;
	for (int c = 1; c < 3; c++) {
		if (order[c] < order[lo])
			lo = c;
		if (order[c] > order[hi])
			hi = c;
	}
	if (lo == hi)
		hi = lo == 2 ? 0 : 2;
	int mid = 3 - lo - hi;
	cs_real unit_hi[3] = { 0, 0, 0 }, but_lo[3] = { 1, 1, 1 };
	unit_hi[hi] = 1;
	but_lo[lo] = 0;
	double prim = spec_rgb_to_value(unit_hi, lambda_nm);
	double sec = spec_rgb_to_value(but_lo, lambda_nm);
	return phi[lo] * (1 - sec) + phi[mid] * (sec - prim) + phi[hi] * prim;
}

/* What the camera sees of the power phi at point q: the eye pass's
 * caustic term diffuse * opacity * pigment * E in q's mode, back to RGB
 * through the wavelength's weights where the path was split; order is
 * the slot's irradiance so far. */
static void ppm_seen(const struct ppm_point *q, const double phi[3],
		     const double order[3], double out[3])
{
	if (q->lambda_nm == 0) {
		for (int k = 0; k < 3; k++)
			out[k] = q->eye[k] * q->pig[k] * phi[k];
		return;
	}
	cs_real w[3], pig[3] = { q->pig[0], q->pig[1], q->pig[2] };
	spec_rgb_weight(q->lambda_nm, w);
	double v = q->after * spec_rgb_to_value(pig, q->lambda_nm) *
		   value_ordered(phi, order, q->lambda_nm);
	for (int k = 0; k < 3; k++)
		out[k] = q->eye[k] * w[k] * v;
}

/* The end of a pass: each slot that caught M particles of total power
 * phi keeps N + alpha M of them, its radius shrinking to match
 * (Hachisuka et al. 2008, eqs. 7 and 11). */
static void ppm_update(struct ppm *m, const double *phi, const uint32_t *count)
{
	for (size_t i = 0; i < m->nslots; i++) {
		struct ppm_slot *s = &m->slot[i];
		if (!m->pt[i].valid || count[i] == 0)
			continue;
		double seen[3], flux[3];
		for (int k = 0; k < 3; k++)
			flux[k] = s->flux[k] + phi[3 * i + k];
		ppm_seen(&m->pt[i], phi + 3 * i, flux, seen);
		double kept = s->n + PPM_ALPHA * count[i];
		double shrink = kept / (s->n + count[i]);
		s->r2 *= shrink;
		for (int k = 0; k < 3; k++) {
			s->tau[k] = (s->tau[k] + seen[k]) * shrink;
			s->flux[k] = flux[k] * shrink;
		}
		s->n = kept;
	}
}

/* The image of the slots after `particles` particles: tau / (pi R^2
 * particles), averaged over each pixel's slots, added to img. */
static void ppm_image(const struct ppm *m, double particles, double *img)
{
	const int per_pixel = PPM_SIDE * PPM_SIDE;
	for (size_t i = 0; i < m->nslots; i++) {
		const struct ppm_slot *s = &m->slot[i];
		if (!(s->r2 > 0))
			continue;
		size_t px = i / per_pixel;
		for (int k = 0; k < 3; k++)
			img[3 * px + k] += s->tau[k] / (PI * s->r2 * particles * per_pixel);
	}
}

static void trace_particle(struct worker *wk, const struct lt_light *L,
			   double weight, struct rng *g, double *acc)
{
	const struct lt_run *run = wk->run;
	struct particle p;
	sample_light(L, g, &p.ray);
	p.ray.lambda_nm = run->spectral ? SPEC_LAMBDA_MIN_NM +
		(SPEC_LAMBDA_MAX_NM - SPEC_LAMBDA_MIN_NM) * rng_next(g) : 0;
	p.nmedia = L->nmedia;
	memcpy(p.media, L->media, sizeof p.media);
	wk->shot++;
	struct hit h;
	if (!world_intersect(run->world, &p.ray, &h))
		return;
	bool caster = is_caster(run->casters, h.obj);
	if (!caster && !(run->direct && is_receiver(run->casters, &h)))
		return;
	/* the flux that makes the first hit's irradiance the eye pass's */
	struct vec3 dir;
	cs_real dist;
	light_toward(&L->shape, v3(0, 0, 0), h.p, &dir, &dist);
	double geom = L->kind == SAMPLE_DISC ? 1 : h.t * h.t;
	double s = weight * L->measure * geom *
		   light_attenuation(&L->shape, h.p, dir, dist);
	light_rgb(L->shape.sc, p.ray.lambda_nm, p.power);
	for (int k = 0; k < 3; k++)
		p.power[k] *= s;
	fade(&p, h.t, p.power);
	if (!caster) {
		splat(wk, &h, p.power, acc);
		return;
	}
	wk->to_casters++;
	for (int depth = 0; depth < run->max_depth; depth++) {
		if (!scatter(L, &p, &h, g) || !world_intersect(run->world, &p.ray, &h))
			return;
		fade(&p, h.t, p.power);
		if (is_caster(run->casters, h.obj))
			continue;
		if (!is_receiver(run->casters, &h))
			return;
		splat(wk, &h, p.power, acc);
		if (run->ppm && h.obj->photons.collect)
			ppm_gather(run->ppm, &h, p.ray.dir, p.power, wk->phi, wk->count);
		return;
	}
}

static int stage_of(const struct lt_run *run, size_t chunk)
{
	size_t q = 4 * chunk / run->nchunks;
	return q < 2 ? (int)q : 2;
}

static void *worker_main(void *arg)
{
	struct worker *wk = arg;
	struct lt_run *run = wk->run;
	while (run->nlights) {
		size_t c = atomic_fetch_add(&run->next, 1);
		if (c >= run->end)
			return NULL;
		struct rng g = { sampler_hash3(run->seed, c, 0x6c74) };
		double *acc = wk->acc[stage_of(run, c)];
		for (int i = 0; i < CHUNK; i++) {
			int l = (int)(rng_next(&g) * run->nlights);
			l = l < run->nlights ? l : run->nlights - 1;
			trace_particle(wk, &run->lights[l], run->nlights, &g, acc);
		}
	}
	return NULL;
}

/* ------------------------------------------------------------- images */

/* The share of each pixel whose camera samples meet a receiver first. */
static void coverage(const struct lt_run *run, float *cov)
{
	const struct eye *e = &run->eye;
	for (int y = 0; y < e->height; y++)
		for (int x = 0; x < e->width; x++) {
			int n = 0;
			for (int j = 0; j < COVER_SIDE * COVER_SIDE; j++) {
				struct ray r;
				camera_ray(&e->cam, x + (j % COVER_SIDE + 0.5) / COVER_SIDE,
					   y + (j / COVER_SIDE + 0.5) / COVER_SIDE, &r);
				struct hit h;
				n += eye_hit(run->world, r, &h) &&
				     is_receiver(run->casters, &h) && h.obj->photons.collect;
			}
			cov[y * e->width + x] = (float)n / (COVER_SIDE * COVER_SIDE);
		}
}

struct outputs {
	const char *path, *base, *fallback;
	const char *compare;	/* an image whose probe mean is printed too */
	int probe[4];
	bool has_probe;
};

static bool load_same_size(const char *path, int w, int h, struct film *f)
{
	if (!image_read(path, f))
		return false;
	if (f->width == w && f->height == h)
		return true;
	fprintf(stderr, "lighttrace: %s is %dx%d, not %dx%d\n", path, f->width,
		f->height, w, h);
	film_fini(f);
	return false;
}

/* The image of sum over count particles: the caustic term, or with a base
 * and a fallback the composed reference. */
static void fill_film(struct film *f, const double *sum, double count,
		      const double *mapped, const float *cov,
		      const struct film *base, const struct film *fallback)
{
	for (int i = 0; i < f->width * f->height; i++) {
		float *o = f->rgba + 4 * i;
		for (int k = 0; k < 3; k++)
			o[k] = (float)(sum[3 * i + k] / count +
				       (mapped ? mapped[3 * i + k] : 0));
		o[3] = cov[i];
		if (!base)
			continue;
		/* with photon mapping every camera path has its caustic term */
		bool direct = !fallback || cov[i] == 1;
		for (int k = 0; k < 3; k++)
			o[k] = direct ? base->rgba[4 * i + k] + o[k]
				      : fallback->rgba[4 * i + k];
		o[3] = 1;
	}
}

static char *stage_path(const char *path, const char *tag)
{
	size_t n = strlen(path);
	size_t stem = n > 4 && strcmp(path + n - 4, ".exr") == 0 ? n - 4 : n;
	char *s = cs_malloc(stem + strlen(tag) + 5);
	memcpy(s, path, stem);
	strcpy(s + stem, tag);
	strcat(s, ".exr");
	return s;
}

static void print_probe(const char *what, const struct film *f, const int r[4])
{
	double sum[3] = { 0, 0, 0 };
	int n = 0;
	for (int y = r[1]; y < r[3] && y < f->height; y++)
		for (int x = r[0]; x < r[2] && x < f->width; x++, n++)
			for (int k = 0; k < 3; k++)
				sum[k] += (double)f->rgba[4 * (y * f->width + x) + k];
	n = n ? n : 1;
	printf("probe %s %d,%d,%d,%d mean %.6g %.6g %.6g\n", what, r[0], r[1],
	       r[2], r[3], sum[0] / n, sum[1] / n, sum[2] / n);
}

static bool write_images(const struct lt_run *run, double *const *stage,
			 double *const *mapped, const float *cov,
			 const struct outputs *o)
{
	struct film base, fallback, f;
	bool compose = o->base != NULL, ok = true;
	bool has_fallback = compose && o->fallback;
	int w = run->eye.width, h = run->eye.height;
	if (compose && !load_same_size(o->base, w, h, &base))
		return false;
	if (has_fallback && !load_same_size(o->fallback, w, h, &fallback)) {
		film_fini(&base);
		return false;
	}
	film_init(&f, w, h);
	size_t npx = (size_t)w * h * 3;
	double *sum = cs_calloc(npx, sizeof *sum);
	double per_stage = (double)run->nchunks / 4 * CHUNK;
	static const char *const tags[STAGES] = { ".n4", ".n2", "" };
	for (int s = 0; s < STAGES; s++) {
		for (size_t i = 0; i < npx; i++)
			sum[i] += stage[s][i];
		fill_film(&f, sum, per_stage * (s == 2 ? 4 : s + 1),
			  mapped ? mapped[s] : NULL, cov, compose ? &base : NULL,
			  has_fallback ? &fallback : NULL);
		char *path = stage_path(o->path, tags[s]);
		struct image_write_options wo = { 8, false, IMG_REC2020 };
		ok &= image_write(&f, path, &wo);
		cs_free(path);
	}
	if (o->has_probe)
		print_probe("image", &f, o->probe);
	struct film cmp;
	if (o->has_probe && o->compare && load_same_size(o->compare, w, h, &cmp)) {
		print_probe("compare", &cmp, o->probe);
		film_fini(&cmp);
	}
	cs_free(sum);
	film_fini(&f);
	if (compose)
		film_fini(&base);
	if (has_fallback)
		film_fini(&fallback);
	return ok;
}

/* ---------------------------------------------------------------- main */

struct args {
	int width, height, threads;
	double particles;
	uint64_t seed;
	bool direct, ppm;
	int passes;
	double radius_share;
	const char *scene;
	const char *include[32];
	size_t ninclude;
	struct eval_define defines[64];
	size_t ndefines;
	struct outputs out;
};

static void usage(void)
{
	fputs("usage: lighttrace [-W w] [-H h] [-n particles] [-j threads] [-s seed]\n"
	      "                  [-I dir]... [-D NAME=VALUE]... [--direct]\n"
	      "                  [--ppm [--passes P] [--radius S]]\n"
	      "                  [--probe X0,Y0,X1,Y1 [--compare C.exr]]\n"
	      "                  [--base B.exr [--fallback F.exr]] -o OUT.exr SCENE\n",
	      stderr);
	exit(2);
}

static void parse_args(int argc, char **argv, struct args *a)
{
	static const struct option longs[] = {
		{ "direct", no_argument, NULL, 'd' },
		{ "probe", required_argument, NULL, 'p' },
		{ "base", required_argument, NULL, 'b' },
		{ "fallback", required_argument, NULL, 'f' },
		{ "compare", required_argument, NULL, 'c' },
		{ "ppm", no_argument, NULL, 'm' },
		{ "passes", required_argument, NULL, 'P' },
		{ "radius", required_argument, NULL, 'r' },
		{ NULL, 0, NULL, 0 },
	};
	*a = (struct args){ .width = 96, .height = 72, .threads = 2,
			    .particles = 1e6, .passes = 64, .radius_share = 0.5 };
	int c;
	while ((c = getopt_long(argc, argv, "W:H:n:j:s:I:D:o:", longs, NULL)) != -1) {
		switch (c) {
		case 'W': a->width = atoi(optarg); break;
		case 'H': a->height = atoi(optarg); break;
		case 'n': a->particles = atof(optarg); break;
		case 'j': a->threads = atoi(optarg); break;
		case 's': a->seed = strtoull(optarg, NULL, 10); break;
		case 'o': a->out.path = optarg; break;
		case 'd': a->direct = true; break;
		case 'b': a->out.base = optarg; break;
		case 'f': a->out.fallback = optarg; break;
		case 'c': a->out.compare = optarg; break;
		case 'm': a->ppm = true; break;
		case 'P': a->passes = atoi(optarg); break;
		case 'r': a->radius_share = atof(optarg); break;
		case 'p':
			a->out.has_probe = sscanf(optarg, "%d,%d,%d,%d", &a->out.probe[0],
				&a->out.probe[1], &a->out.probe[2], &a->out.probe[3]) == 4;
			if (!a->out.has_probe)
				usage();
			break;
		case 'I':
			if (a->ninclude == 31)
				usage();
			a->include[a->ninclude++] = optarg;
			break;
		case 'D': {
			char *eq = strchr(optarg, '=');
			if (!eq || a->ndefines == 64)
				usage();
			*eq = '\0';
			a->defines[a->ndefines++] = (struct eval_define){ optarg, eq + 1 };
			break;
		}
		default: usage();
		}
	}
	if (optind != argc - 1 || !a->out.path || a->width < 1 || a->height < 1 ||
	    a->threads < 1 || a->threads > MAX_THREADS || !(a->particles >= 1) ||
	    (a->out.fallback && !a->out.base) || (a->out.base && !a->out.fallback && !a->ppm) ||
	    a->passes < 4 || (a->passes & (a->passes - 1)) || !(a->radius_share > 0))
		usage();
	if (!a->ppm)
		a->passes = 4;	/* the stages N/4, N/2, N */
	a->scene = argv[optind];
#ifdef CSCENE_SRCDIR
	a->include[a->ninclude++] = CSCENE_SRCDIR "/stdlib";
#endif
}

static bool load_scene(const struct args *a, struct sc_scene *s)
{
	struct eval_options eo = { .include_dirs = a->include,
				   .ninclude_dirs = a->ninclude,
				   .defines = a->defines, .ndefines = a->ndefines,
				   .image_width = a->width,
				   .image_height = a->height };
	sc_scene_init(s);
	if (!eval_scene_file(a->scene, &eo, s))
		return false;
	if (s->camera.kind != CAM_PERSPECTIVE || s->global.assumed_gamma != 1) {
		fprintf(stderr, "lighttrace: only perspective cameras and "
			"assumed_gamma 1\n");
		return false;
	}
	return true;
}

static double now_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Runs fn on every worker, wk[0] on this thread. */
static void in_parallel(struct worker *wk, int threads, void *(*fn)(void *))
{
	for (int t = 1; t < threads; t++)
		if (pthread_create(&wk[t].thread, NULL, fn, &wk[t]) != 0) {
			wk[t].thread = 0;
			fn(&wk[t]);
		}
	fn(&wk[0]);
	for (int t = 1; t < threads; t++)
		if (wk[t].thread)
			pthread_join(wk[t].thread, NULL);
}

/* Van der Corput's radical inverse of k in base 2, in [0, 1). */
static double radical_inverse(int k)
{
	double x = 0, digit = 0.5;
	for (; k > 0; k >>= 1, digit *= 0.5)
		if (k & 1)
			x += digit;
	return x;
}

/* A pass's camera paths of the worker's slots, each with its own jitter. */
static void *eye_main(void *arg)
{
	struct worker *wk = arg;
	const struct lt_run *run = wk->run;
	struct ppm *m = run->ppm;
	const int per_pixel = PPM_SIDE * PPM_SIDE;
	for (size_t i = wk->slot_lo; i < wk->slot_hi; i++) {
		struct rng g = { sampler_hash3(run->seed, i, 0x70706d00u + (uint64_t)run->pass) };
		size_t px = i / per_pixel;
		int sub = (int)(i % per_pixel);
		double fx = (double)(px % (size_t)run->eye.width) +
			    (sub % PPM_SIDE + rng_next(&g)) / PPM_SIDE;
		double fy = (double)(px / (size_t)run->eye.width) +
			    (sub / PPM_SIDE + rng_next(&g)) / PPM_SIDE;
		/* a split's wavelength stratified over the passes in
		 * radical-inverse order (so that the first N/4 and N/2 are
		 * stratified too), each slot at its own offset */
		struct rng slot_rng = { sampler_hash3(run->seed, i, 0x6c616d62u) };
		double u = rng_next(&slot_rng) + radical_inverse(run->pass) +
			   rng_next(&g) / run->passes;
		struct ppm_point *q = &m->pt[i];
		q->valid = eye_trace(run, fx, fy, u - floor(u), &m->camera_media, &g, q);
		if (q->valid && m->slot[i].r2 == 0) {
			double r = m->radius_share * q->length * m->pixel_angle;
			m->slot[i].r2 = r * r;
		}
	}
	return NULL;
}

/* The photon map's end of a pass: the workers' catches summed into
 * wk[0]'s, the slots updated, the catches cleared. */
static void end_pass(struct lt_run *run, struct worker *wk, int threads)
{
	size_t n = run->ppm->nslots;
	for (int t = 1; t < threads; t++) {
		for (size_t i = 0; i < 3 * n; i++)
			wk[0].phi[i] += wk[t].phi[i];
		for (size_t i = 0; i < n; i++)
			wk[0].count[i] += wk[t].count[i];
		memset(wk[t].phi, 0, 3 * n * sizeof *wk[t].phi);
		memset(wk[t].count, 0, n * sizeof *wk[t].count);
	}
	ppm_update(run->ppm, wk[0].phi, wk[0].count);
	memset(wk[0].phi, 0, 3 * n * sizeof *wk[0].phi);
	memset(wk[0].count, 0, n * sizeof *wk[0].count);
}

/* The particles in `passes` passes (the photon map's slots traced and
 * updated around each); mapped[s] gets the photon map's image after
 * the stage s (N/4, N/2, N). */
static void run_workers(struct lt_run *run, struct worker *wk, int threads,
			int passes, double *const *mapped)
{
	size_t npx = (size_t)run->eye.width * run->eye.height * 3;
	size_t nslots = run->ppm ? run->ppm->nslots : 0;
	for (int t = 0; t < threads; t++) {
		wk[t] = (struct worker){ .run = run, .slot_lo = nslots * t / threads,
					 .slot_hi = nslots * (t + 1) / threads };
		for (int s = 0; s < STAGES; s++)
			wk[t].acc[s] = cs_calloc(npx, sizeof(double));
		if (run->ppm) {
			wk[t].phi = cs_calloc(3 * nslots, sizeof *wk[t].phi);
			wk[t].count = cs_calloc(nslots, sizeof *wk[t].count);
		}
	}
	size_t per_pass = run->nchunks / (size_t)passes;
	run->passes = passes;
	for (int k = 0, stage = 0; k < passes; k++) {
		run->pass = k;
		if (run->ppm) {
			in_parallel(wk, threads, eye_main);
			ppm_build_grid(run->ppm);
		}
		atomic_store(&run->next, (size_t)k * per_pass);
		run->end = (size_t)(k + 1) * per_pass;
		in_parallel(wk, threads, worker_main);
		if (!run->ppm)
			continue;
		end_pass(run, wk, threads);
		if (4 * (k + 1) == passes || 2 * (k + 1) == passes || k + 1 == passes)
			ppm_image(run->ppm, (double)run->end * CHUNK, mapped[stage++]);
	}
	for (int t = 1; t < threads; t++) {
		for (int s = 0; s < STAGES; s++) {
			for (size_t i = 0; i < npx; i++)
				wk[0].acc[s][i] += wk[t].acc[s][i];
			cs_free(wk[t].acc[s]);
		}
		wk[0].shot += wk[t].shot;
		wk[0].to_casters += wk[t].to_casters;
		wk[0].splats += wk[t].splats;
	}
	for (int t = 0; t < threads; t++) {
		cs_free(wk[t].phi);
		cs_free(wk[t].count);
	}
}

/* The photon map's slots, and the media the camera's paths start in. */
static void ppm_init(struct ppm *m, const struct lt_run *run, double radius_share)
{
	const struct eye *e = &run->eye;
	*m = (struct ppm){ .nslots = (size_t)e->width * e->height * PPM_SIDE * PPM_SIDE,
			   .radius_share = radius_share };
	m->slot = cs_calloc(m->nslots, sizeof *m->slot);
	m->pt = cs_calloc(m->nslots, sizeof *m->pt);
	/* a pixel's angle at the film's centre */
	m->pixel_angle = v3_length(e->cam.right) / e->width / v3_length(e->cam.direction);
	const struct sc_object *in[MAX_MEDIA];
	size_t k = world_solids_containing(run->world, e->cam.location, in, MAX_MEDIA);
	for (size_t j = 0; j < k && j < MAX_MEDIA; j++)
		if (in[j]->interior)
			m->camera_media.media[m->camera_media.nmedia++] = in[j]->interior;
}

static void ppm_fini(struct ppm *m)
{
	cs_free(m->slot);
	cs_free(m->pt);
	cs_free(m->start);
	cs_free(m->items);
}

/* The mean radius (world units) of the slots that have one. */
static double ppm_mean_radius(const struct ppm *m)
{
	double sum = 0;
	size_t n = 0;
	for (size_t i = 0; i < m->nslots; i++)
		if (m->slot[i].r2 > 0) {
			sum += sqrt(m->slot[i].r2);
			n++;
		}
	return n ? sum / (double)n : 0;
}

int main(int argc, char **argv)
{
	struct args a;
	parse_args(argc, argv, &a);
	struct sc_scene scene;
	if (!load_scene(&a, &scene))
		return 1;
	double t0 = now_seconds();
	struct world_stats ws;
	struct world *w = world_build(&scene, &ws);
	struct casters cast;
	find_casters(&scene, &cast);
	struct lt_run run = { .scene = &scene, .world = w, .casters = &cast,
			      .direct = a.direct, .spectral = cast.dispersive,
			      .max_depth = scene.global.caustics.max_depth,
			      .seed = a.seed };
	run.nlights = prepare_lights(&scene, w, &cast, a.direct,
				     (struct lt_light **)&run.lights);
	eye_init(&run.eye, &scene, a.width, a.height);
	run.nchunks = (size_t)a.passes * (size_t)ceil(a.particles / (a.passes * (double)CHUNK));
	atomic_init(&run.next, 0);
	struct ppm ppm;
	double *mapped[STAGES] = { NULL, NULL, NULL };
	if (a.ppm) {
		ppm_init(&ppm, &run, a.radius_share);
		run.ppm = &ppm;
		for (int s = 0; s < STAGES; s++)
			mapped[s] = cs_calloc((size_t)a.width * a.height * 3, sizeof(double));
	}
	struct worker wk[MAX_THREADS];
	run_workers(&run, wk, a.threads, a.passes, mapped);
	float *cov = cs_malloc((size_t)a.width * a.height * sizeof *cov);
	coverage(&run, cov);
	printf("lighttrace: %zu particles from %d lights, %llu to casters, "
	       "%llu splats, %s, %.2f s\n",
	       run.nchunks * CHUNK, run.nlights, (unsigned long long)wk[0].to_casters,
	       (unsigned long long)wk[0].splats, run.spectral ? "spectral" : "RGB",
	       now_seconds() - t0);
	if (a.ppm)
		printf("lighttrace: photon map of %zu slots, %d passes, mean radius "
		       "%.3g\n", ppm.nslots, a.passes, ppm_mean_radius(&ppm));
	bool ok = write_images(&run, wk[0].acc, a.ppm ? mapped : NULL, cov, &a.out);
	for (int s = 0; s < STAGES; s++)
		cs_free(mapped[s]);
	if (a.ppm)
		ppm_fini(&ppm);
	for (int s = 0; s < STAGES; s++)
		cs_free(wk[0].acc[s]);
	cs_free(cov);
	cs_free((void *)run.lights);
	cs_free(cast.obj);
	world_free(w);
	sc_scene_fini(&scene);
	return ok ? 0 : 2;
}
