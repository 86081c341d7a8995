/*
 * importance.c: the eye's importance map and the specular chains both
 * sides follow.  The map is an open-addressed hash of cells (level, x, y,
 * z), each holding the finest spacing an eye sample inside it asks for;
 * a sample goes to the level whose cells are at least twice the distance
 * to its neighbouring samples, so the eight cells around any point within
 * that distance hold it.
 */
#include "cscene.h"

#include <math.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "render/camera.h"
#include "render/importance.h"
#include "render/pattern.h"
#include "spectral/optics.h"

/* Eye samples along the film's longer side, at most (and no more than
 * its pixels). */
#define IMP_GRID 256
/* Branches alive at once in one chain. */
#define IMP_STACK 64
/* A hit seen more obliquely than this cosine stretches its footprint no
 * further (a floor at the horizon). */
#define IMP_MIN_COS 0.02

struct imp_cell {
	int32_t x, y, z, level;
	float spacing;		/* 0: empty */
};

struct imp_map {
	struct imp_cell *cells;
	size_t cap, n;		/* cap a power of two */
	int level_lo, level_hi;
	double unit;
	/* the sample being added: its film stride in pixels, its ray's
	 * pixel footprint per unit length (or in world units, ortho) */
	double stride, pixel;
	bool ortho;
};

/* ---------------------------------------------------------------- chains */

struct branch {
	struct ray ray;
	double weight, length;
	int depth;
	uint64_t sig;
};

static const struct sc_texture *plain_texture(const struct hit *h)
{
	return h->texture && h->texture->pattern
		? pattern_texture_at(h->texture, h->p) : h->texture;
}

static void push(struct branch *stack, int *n, const struct branch *b,
		 const struct hit *h, struct vec3 dir, double w, int event)
{
	if (b->weight * w < IMP_MIN_WEIGHT || *n == IMP_STACK)
		return;
	struct branch c = *b;
	c.weight *= w;
	c.depth++;
	c.sig = hash_mix64(c.sig ^ hash_mix64((uint64_t)h->prim_id << 8 ^
					      (uint64_t)h->face << 2 ^
					      (uint64_t)event));
	c.ray.org = world_hit_origin(h, dir);
	c.ray.dir = dir;
	c.ray.tmin = 0;
	c.ray.tmax = HUGE_VAL;
	stack[(*n)++] = c;
}

/* The reflected and refracted branches at h, weighed by Fresnel at a
 * dielectric and by the finish's reflection elsewhere, bent about the
 * normal the light pass bends about (wavefront.c interact: the texture's
 * normal pattern, no branch turned into the surface): on the geometric
 * normal a probe under a wave normal lands elsewhere than its light, which
 * is then dropped where it is seen and kept where it is not. */
static void bend(const struct imp_chain *c, struct branch *stack, int *n,
		 const struct branch *b, const struct hit *h,
		 const struct sc_texture *tex)
{
	struct vec3 d = b->ray.dir;
	struct vec3 nrm = tex && tex->normal
		? pattern_perturb_normal(tex->normal, h->p, h->ns) : h->ns;
	double side = v3_dot(d, h->ng);
	bool entering = side < 0;
	if (v3_dot(d, nrm) > 0)
		nrm = v3_neg(nrm);
	double cos_i = fmin(1, -v3_dot(d, nrm));
	double ior = h->interior ? optics_ior_at(h->interior, c->lambda_nm) : 1;
	double eta_i = entering ? 1 : ior, eta_t = entering ? ior : 1;
	struct rgbft pig = tex ? pattern_pigment(tex->pigment, h->p)
			       : (struct rgbft){ 0 };
	double trans = pig.f + pig.t, fres = optics_fresnel(cos_i, eta_i, eta_t);
	double refl = 0;
	if (tex && tex->finish) {	/* wavefront.c's finish_reflectance */
		const struct sc_finish *fi = tex->finish;
		double lo = fmax(fi->reflection_min.r, fmax(fi->reflection_min.g,
							    fi->reflection_min.b));
		double hi = fmax(fi->reflection_max.r, fmax(fi->reflection_max.g,
							    fi->reflection_max.b));
		refl = fi->reflection_fresnel ? lo + (hi - lo) * fres : hi;
	}
	if (trans > 0 && eta_i != eta_t)
		refl = fres;
	struct vec3 r = optics_reflect(d, nrm), t;
	if (c->reflect && refl > 0 && v3_dot(r, h->ng) * side < 0)
		push(stack, n, b, h, r, refl, 1);
	if (c->refract && trans > 0 && optics_refract(d, nrm, eta_i, eta_t, &t) &&
	    v3_dot(t, h->ng) * side > 0)
		push(stack, n, b, h, t, (1 - refl) * fmin(trans, 1), 2);
}

void imp_follow(const struct imp_chain *c, struct ray r, int min_depth)
{
	struct branch stack[IMP_STACK];
	int n = 1;
	stack[0] = (struct branch){ .ray = r, .weight = 1 };
	while (n) {
		struct branch b = stack[--n];
		struct hit h;
		if (!world_intersect_nochart(c->w, &b.ray, &h))
			continue;
		b.length += h.t * v3_length(b.ray.dir);
		const struct sc_texture *tex = plain_texture(&h);
		bool caster = c->is_caster ? c->is_caster(c->ctx, h.obj) : false;
		bool diffuse = tex && tex->finish && tex->finish->diffuse > 0;
		if (!caster && diffuse && b.depth >= min_depth)
			c->receive(c->rctx, &h, b.ray.dir, b.length, b.depth,
				   b.sig);
		if (b.depth >= c->max_depth || (c->is_caster && !caster))
			continue;
		bend(c, stack, &n, &b, &h, tex);
	}
}

/* ------------------------------------------------------------------ map */

static uint64_t cell_hash(int32_t x, int32_t y, int32_t z, int32_t level)
{
	return hash_mix64(((uint64_t)(uint32_t)x * HASH_GOLDEN64) ^
			  hash_mix64((uint64_t)(uint32_t)y << 32 |
				     (uint32_t)z) ^ (uint64_t)(uint32_t)level);
}

static struct imp_cell *find_cell(const struct imp_map *m, int32_t x,
				  int32_t y, int32_t z, int32_t level)
{
	size_t mask = m->cap - 1;
	for (size_t i = cell_hash(x, y, z, level) & mask;; i = (i + 1) & mask) {
		struct imp_cell *e = &m->cells[i];
		if (!(e->spacing > 0) || (e->x == x && e->y == y && e->z == z &&
					  e->level == level))
			return e;
	}
}

static void grow(struct imp_map *m)
{
	struct imp_cell *old = m->cells;
	size_t cap = m->cap;
	m->cap = cap ? 2 * cap : 1024;
	m->cells = cs_calloc(m->cap, sizeof *m->cells);
	for (size_t i = 0; i < cap; i++)
		if (old[i].spacing > 0)
			*find_cell(m, old[i].x, old[i].y, old[i].z,
				   old[i].level) = old[i];
	cs_free(old);
}

/* Coordinates of p's cells at a level: false where they leave int32. */
static bool cell_coords(const struct imp_map *m, struct vec3 p, int level,
			double shift, int32_t out[3])
{
	double side = ldexp(m->unit, level), c[3] = { p.x, p.y, p.z };
	for (int k = 0; k < 3; k++) {
		double q = floor(c[k] / side - shift);
		if (!(fabs(q) < 2e9))
			return false;
		out[k] = (int32_t)q;
	}
	return true;
}

static void insert(struct imp_map *m, struct vec3 p, double reach,
		   double spacing)
{
	double r = reach / m->unit;
	if (!(r > 0) || !isfinite(r) || !(spacing > 0))
		return;
	int level = ilogb(2 * r) + 1;	/* side 2^level > 2 reach */
	int32_t q[3];
	if (!cell_coords(m, p, level, 0, q))
		return;
	if (2 * (m->n + 1) > m->cap)
		grow(m);
	struct imp_cell *e = find_cell(m, q[0], q[1], q[2], level);
	if (!(e->spacing > 0)) {
		*e = (struct imp_cell){ q[0], q[1], q[2], level, (float)spacing };
		m->n++;
	} else if (spacing < (double)e->spacing) {
		e->spacing = (float)spacing;
	}
	if (m->n == 1 || level < m->level_lo)
		m->level_lo = level;
	if (m->n == 1 || level > m->level_hi)
		m->level_hi = level;
}

double imp_spacing_at(const struct imp_map *m, struct vec3 p)
{
	double best = 0;
	for (int level = m->level_lo; level <= m->level_hi; level++) {
		int32_t q[3];
		if (!cell_coords(m, p, level, 0.5, q))
			continue;
		for (int k = 0; k < 8; k++) {
			const struct imp_cell *e = find_cell(m, q[0] + (k & 1),
				q[1] + (k >> 1 & 1), q[2] + (k >> 2), level);
			if (e->spacing > 0 && (!(best > 0) || (double)e->spacing < best))
				best = (double)e->spacing;
		}
	}
	return best;
}

/* An eye chain's receiver hit: its pixel footprint, stretched by the
 * obliquity for the reach to the next sample. */
static void eye_receive(void *ctx, const struct hit *h, struct vec3 dir,
			double length, int depth, uint64_t sig)
{
	(void)depth, (void)sig;
	struct imp_map *m = ctx;
	double foot = m->ortho ? m->pixel : m->pixel * length;
	double cos_r = fabs(v3_dot(v3_normalize(dir), h->ng));
	insert(m, h->p, m->stride * foot / fmax(cos_r, IMP_MIN_COS),
	       foot / IMP_RAYS_PER_PIXEL);
}

struct imp_map *imp_build(const struct sc_scene *scene, const struct world *w,
			  const struct vg_view *view, int max_depth)
{
	const struct sc_camera *sc = &scene->camera;
	double rl = v3_length(sc->right), ul = v3_length(sc->up);
	double d = view->ortho ? 1 : v3_length(sc->direction);
	double film_px = view->pixel * d;	/* a pixel's side on the film */
	if (!(rl > 0 && ul > 0 && film_px > 0))
		return NULL;
	double wpx = rl / film_px, hpx = ul / film_px;	/* film in pixels */
	double scale = fmin(1, IMP_GRID / fmax(wpx, hpx));
	int gw = (int)ceil(wpx * scale), gh = (int)ceil(hpx * scale);
	struct imp_map *m = cs_calloc(1, sizeof *m);
	m->unit = view->unit;
	m->stride = 1 / scale;
	m->pixel = view->pixel;
	m->ortho = view->ortho;
	struct camera cam;
	camera_init(&cam, sc, gw, gh);
	struct imp_chain chain = { .w = w, .max_depth = max_depth,
				   .reflect = true, .refract = true,
				   .receive = eye_receive, .rctx = m };
	for (int y = 0; y < gh; y++)
		for (int x = 0; x < gw; x++) {
			struct ray r;
			if (camera_ray(&cam, x + 0.5, y + 0.5, &r))
				imp_follow(&chain, r, 0);
		}
	if (!m->n) {
		imp_free(m);
		return NULL;
	}
	return m;
}

void imp_free(struct imp_map *m)
{
	if (!m)
		return;
	cs_free(m->cells);
	cs_free(m);
}
