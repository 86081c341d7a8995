/*
 * t_stress: the renderer at the edges of floating point (issue 6), through
 * the library.  Glass solids (analytic sphere and box, closed icosphere
 * and box meshes) take 10^6 rays aimed at their vertices, edges and faces
 * and followed as the tracers follow them, from offset origins through
 * chains of total internal reflection: none may leak out of the solid or
 * hit the surface it just left.  Grazing rays on spheres, boxes and
 * meshes hit where the geometry says and find their way out.  The light
 * pass, run on small scene texts, keeps a ray through 40 glass surfaces
 * within the power it was sent (the pile-of-plates bounds), gives a
 * light inside glass and a light over a see-through plane the irradiance
 * the units of caustics.h promise, and leaves no NaN or Inf in its maps
 * or its power totals for any of the stress scenes of tests/stress/.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "accel/world.h"
#include "base/alloc.h"
#include "base/diag.h"
#include "base/xform.h"
#include "lang/eval.h"
#include "render/caustics.h"
#include "scene/scene.h"

#define TEST_SEED 0x9e3779b97f4a7c15ull
#include "test_random.h"

/* ------------------------------------------------- hand-made solids */

/* One solid alone in a scene of its own arena. */
struct solid {
	struct sc_scene s;
	struct sc_object *objs[1];
	struct sc_object *o;
	struct sc_texture tex;
	struct sc_interior glass;
	double r_in;		/* a sphere's or icosphere's inscribed radius,
				 * in object space; 0 for boxes */
	struct world *w;
};

static struct sc_object *solid_begin(struct solid *b, enum sc_object_kind kind)
{
	memset(b, 0, sizeof *b);
	arena_init(&b->s.arena);
	b->s.objects = b->objs;
	b->s.nobjects = 1;
	b->glass = sc_interior_default();
	b->glass.ior = 1.5;
	struct sc_object *o = ARENA_NEW(&b->s.arena, struct sc_object);
	o->kind = kind;
	o->xf = xf_identity();
	o->texture = &b->tex;
	o->interior = &b->glass;
	b->objs[0] = b->o = o;
	return o;
}

/* Scales the unit solid by size, turns it unless axis_aligned, and moves
 * its centre to at. */
static void solid_place(struct solid *b, double size, bool axis_aligned,
			struct vec3 at)
{
	struct xform sc;
	assert_true(xf_scale(v3(size, size, size), &sc));
	struct xform turn = axis_aligned ? xf_identity() : xf_rotate(v3(17, 29, 41));
	b->o->xf = xf_then(xf_then(turn, sc), xf_translate(at));
	b->o->has_xf = true;
	b->w = world_build(&b->s, NULL);
}

static void solid_end(struct solid *b)
{
	world_free(b->w);
	arena_fini(&b->s.arena);
}

static const struct vec3 box_corner[8] = {
	{ -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 },
	{ -1, -1, 1 }, { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 },
};
/* The twelve edges and six faces (outward winding) of box_corner. */
static const uint32_t box_edge[12][2] = {
	{ 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 4, 5 }, { 5, 6 },
	{ 6, 7 }, { 7, 4 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 },
};
static const uint32_t box_tri[12][3] = {
	{ 0, 2, 1 }, { 0, 3, 2 }, { 4, 5, 6 }, { 4, 6, 7 },
	{ 0, 1, 5 }, { 0, 5, 4 }, { 3, 7, 6 }, { 3, 6, 2 },
	{ 1, 2, 6 }, { 1, 6, 5 }, { 0, 4, 7 }, { 0, 7, 3 },
};

static void box_mesh(struct solid *b, struct sc_mesh *m)
{
	memset(m, 0, sizeof *m);
	m->vertices = arena_memdup(&b->s.arena, box_corner, sizeof box_corner);
	m->nvertices = 8;
	m->faces = arena_memdup(&b->s.arena, box_tri, sizeof box_tri);
	m->nfaces = 12;
	m->has_inside_vector = true;
	m->inside_vector = v3(0, 0, 1);
}

/* A closed unit icosphere: each level splits every face in four.  A
 * midpoint is computed from its edge's two ends in either order with the
 * same result (IEEE addition commutes), so neighbouring faces share their
 * corners exactly although no vertex is shared by index. */
static void icosphere(struct solid *b, struct sc_mesh *m, int levels)
{
	const double p = (1 + sqrt(5)) / 2;
	const struct vec3 base[12] = {
		{ -1, p, 0 }, { 1, p, 0 }, { -1, -p, 0 }, { 1, -p, 0 },
		{ 0, -1, p }, { 0, 1, p }, { 0, -1, -p }, { 0, 1, -p },
		{ p, 0, -1 }, { p, 0, 1 }, { -p, 0, -1 }, { -p, 0, 1 },
	};
	static const uint32_t ico[20][3] = {
		{ 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
		{ 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
		{ 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 },
		{ 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 },
	};
	size_t n = 20;
	struct vec3 (*tri)[3] = cs_malloc(sizeof *tri * 20);
	for (size_t f = 0; f < 20; f++)
		for (int k = 0; k < 3; k++)
			tri[f][k] = v3_normalize(base[ico[f][k]]);
	for (int l = 0; l < levels; l++) {
		struct vec3 (*next)[3] = cs_malloc(sizeof *next * n * 4);
		for (size_t f = 0; f < n; f++) {
			struct vec3 a = tri[f][0], c = tri[f][1], d = tri[f][2];
			struct vec3 ac = v3_normalize(v3_add(a, c));
			struct vec3 cd = v3_normalize(v3_add(c, d));
			struct vec3 da = v3_normalize(v3_add(d, a));
			struct vec3 q[4][3] = { { a, ac, da }, { c, cd, ac },
						{ d, da, cd }, { ac, cd, da } };
			memcpy(next[4 * f], q, sizeof q);
		}
		cs_free(tri);
		tri = next;
		n *= 4;
	}
	memset(m, 0, sizeof *m);
	m->vertices = arena_memdup(&b->s.arena, tri, sizeof *tri * n);
	m->nvertices = 3 * n;
	m->faces = arena_alloc(&b->s.arena, sizeof *m->faces * n);
	for (size_t f = 0; f < n; f++)
		for (int k = 0; k < 3; k++)
			m->faces[f][k] = (uint32_t)(3 * f + (size_t)k);
	m->nfaces = n;
	m->has_inside_vector = true;
	m->inside_vector = v3(0, 0, 1);
	b->r_in = 1;
	for (size_t f = 0; f < n; f++) {
		struct vec3 nrm = v3_normalize(v3_cross(
			v3_sub(tri[f][1], tri[f][0]), v3_sub(tri[f][2], tri[f][0])));
		b->r_in = fmin(b->r_in, fabs(v3_dot(tri[f][0], nrm)));
	}
	cs_free(tri);
}

/* Where the solid's corners are in the world. */
static struct vec3 world_point(const struct solid *b, struct vec3 p)
{
	return xf_point(&b->o->xf.fwd, p);
}

/* ------------------------------------------------- leaks and self-hits */

struct leak_count {
	long rays, entered, misses, leaks, self_hits, bounces, escapes;
};

/* The part of the ray's line inside the solid, analytically: the chord
 * length through the unit sphere or box in object space (in world units
 * for the uniform scale `size`), 0 when the line passes outside. */
static double chord(const struct solid *b, const struct ray *r, double size)
{
	struct vec3 o = xf_point(&b->o->xf.inv, r->org);
	struct vec3 d = v3_normalize(xf_dir(&b->o->xf.inv, r->dir));
	if (b->r_in > 0) {	/* an icosphere's inscribed sphere stands in */
		double t = -v3_dot(o, d);
		double q = b->r_in * b->r_in - v3_dot(o, o) + t * t;
		return q > 0 ? 2 * sqrt(q) * size : 0;
	}
	double t0 = -INFINITY, t1 = INFINITY;
	for (int a = 0; a < 3; a++) {
		double oa = v3_get(o, a), da = v3_get(d, a);
		double ta = (-1 - oa) / da, tb = (1 - oa) / da;
		t0 = fmax(t0, fmin(ta, tb));
		t1 = fmin(t1, fmax(ta, tb));
	}
	return t1 > t0 ? (t1 - t0) * size : 0;
}

/* Follows a ray that enters the solid as a tracer does: from an origin
 * offset off each surface, straight through, and with `chain` on by
 * reflection for as long as total internal reflection (n = 1.5) keeps it
 * inside.  (A chain is asked only of rays that leave through a face: one
 * reflected exactly on an edge leaves at once through the next face, at
 * t = 0, which no tracer can see from an offset origin.) */
static void follow_inside(const struct solid *b, struct ray r, double size,
			  bool chain, struct leak_count *c)
{
	struct hit h, h2;
	if (!world_intersect(b->w, &r, &h)) {
		c->misses++;
		return;
	}
	if (v3_dot(r.dir, h.ng) >= 0) {
		c->misses++;	/* met the solid from inside */
		return;
	}
	c->entered++;
	struct vec3 d = v3_normalize(r.dir);
	for (int bounce = 0; bounce < 8; bounce++) {
		struct ray in = { world_offset_origin(h.p, h.ng, d), d, 0,
				  INFINITY, 0 };
		if (!world_intersect(b->w, &in, &h2)) {
			c->leaks++;
			return;
		}
		if (v3_dot(d, h2.ng) <= 0 || (h2.prim_id == h.prim_id &&
		    h2.face == h.face &&
		    v3_length(v3_sub(h2.p, h.p)) < 1e-7 * size)) {
			c->self_hits++;
			return;
		}
		h = h2;
		double cos_i = v3_dot(d, h.ng);
		if (!chain || 1.5 * 1.5 * (1 - cos_i * cos_i) <= 1)
			break;	/* leaves here */
		d = v3_normalize(v3_madd(d, h.ng, -2 * cos_i));
		c->bounces++;
	}
	/* out of a convex solid, nothing more of it lies ahead */
	struct ray out = { world_offset_origin(h.p, h.ng, d), d, 0, INFINITY, 0 };
	if (v3_dot(d, h.ng) > 0 && world_intersect(b->w, &out, &h2))
		c->escapes++;
}

/* A point on the solid's surface to aim at: a corner, a point on an edge
 * or in a face, in world space (the corners as the mesh or box holds
 * them). */
static struct vec3 aim(const struct solid *b, int i)
{
	const struct sc_object *o = b->o;
	if (o->kind == OBJ_SPHERE)
		return world_point(b, rnd_unit());
	struct vec3 p[3];
	double s = rnd(), t = rnd();
	if (o->kind == OBJ_BOX) {
		const uint32_t *e = box_edge[i % 12];
		p[0] = box_corner[i % 5 == 4 ? box_tri[i % 12][0] : e[0]];
		p[1] = box_corner[i % 5 == 4 ? box_tri[i % 12][1] : e[1]];
		p[2] = box_corner[box_tri[i % 12][2]];
	} else {
		const uint32_t *f = o->u.mesh.faces[(size_t)i % o->u.mesh.nfaces];
		for (int k = 0; k < 3; k++)
			p[k] = o->u.mesh.vertices[f[k]];
	}
	struct vec3 q;
	switch (i % 5) {
	case 0: q = p[0]; break;	/* a corner */
	case 4: q = v3_add(p[0], v3_add(v3_scale(v3_sub(p[1], p[0]), s * t),
				   v3_scale(v3_sub(p[2], p[0]), (1 - s) * t)));
		break;		/* inside a face (a box's: a triangle of it) */
	default: q = v3_add(p[0], v3_scale(v3_sub(p[1], p[0]), s)); break;
	}
	return world_point(b, q);
}

static void shoot(struct solid *b, double size, struct vec3 centre, int nrays,
		  struct leak_count *c)
{
	for (int i = 0; i < nrays; i++) {
		struct vec3 target = aim(b, i);
		struct vec3 org = v3_add(centre, v3_scale(rnd_unit(), 4 * size));
		struct ray r = { org, v3_sub(target, org), 0, INFINITY, 0 };
		c->rays++;
		/* a line that only touches the solid may miss it */
		if (chord(b, &r, size) > 1e-3 * size)
			follow_inside(b, r, size, i % 5 == 4, c);
	}
}

static void report(const char *what, const struct leak_count *c)
{
	print_message("# %s: %ld rays, %ld entered, %ld misses, %ld leaks, "
		      "%ld self-hits, %ld re-entries, %ld internal reflections\n",
		      what, c->rays, c->entered, c->misses, c->leaks,
		      c->self_hits, c->escapes, c->bounces);
}

/* A unit sphere, box, level-3 icosphere or box mesh (kind 0..3). */
static void make_solid(struct solid *b, int kind)
{
	if (kind == 0) {
		solid_begin(b, OBJ_SPHERE);
		b->o->u.sphere.radius = 1;
		b->r_in = 1;
	} else if (kind == 1) {
		solid_begin(b, OBJ_BOX);
		b->o->u.box.corner1 = v3(-1, -1, -1);
		b->o->u.box.corner2 = v3(1, 1, 1);
	} else {
		struct sc_object *o = solid_begin(b, OBJ_MESH);
		if (kind == 2)
			icosphere(b, &o->u.mesh, 3);
		else
			box_mesh(b, &o->u.mesh);
	}
}

static void t_glass_solids_hold_their_rays(void **state)
{
	(void)state;
	const char *names[4] = { "sphere", "box", "icosphere mesh",
				 "box mesh" };
	struct leak_count all = { 0 };
	for (int kind = 0; kind < 4; kind++) {
		struct leak_count c = { 0 };
		/* scales 1e-4 to 1e5, turned and axis-aligned, four solids:
		 * 10^6 rays in all */
		for (int k = 0; k < 10; k++) {
			const double scales[5] = { 1e-4, 1e-2, 1, 1e3, 1e5 };
			double size = scales[k / 2];
			struct vec3 at = v3_scale(v3(3, -2, 1.5), size);
			struct solid b;
			make_solid(&b, kind);
			solid_place(&b, size, k % 2 == 1, at);
			shoot(&b, size, at, 25000, &c);
			solid_end(&b);
		}
		report(names[kind], &c);
		all.entered += c.entered;
		all.misses += c.misses;
		all.leaks += c.leaks;
		all.self_hits += c.self_hits;
		all.escapes += c.escapes;
		assert_true(c.entered > c.rays / 2);
	}
	assert_int_equal(all.misses, 0);
	assert_int_equal(all.leaks, 0);
	assert_int_equal(all.self_hits, 0);
	assert_int_equal(all.escapes, 0);
}

/* ----------------------------------------------------------- grazing */

struct graze_count {
	long rays, misses, false_hits, leaks, self_hits;
	double worst_radial, worst_chord, worst_point;	/* relative errors */
};

/* From the entry h, an offset origin and on: the exit must be found,
 * from inside, not on the point just left.  Returns the exit's distance
 * from the entry, or -1. */
static double exit_distance(const struct world *w, const struct hit *h,
			    struct vec3 d, double size, struct graze_count *c)
{
	struct ray in = { world_offset_origin(h->p, h->ng, d), d, 0, INFINITY, 0 };
	struct hit h2;
	if (!world_intersect(w, &in, &h2)) {
		c->leaks++;
		return -1;
	}
	double dist = v3_length(v3_sub(h2.p, h->p));
	if (v3_dot(d, h2.ng) <= 0 || (h2.prim_id == h->prim_id &&
				      h2.face == h->face && dist < 1e-9 * size)) {
		c->self_hits++;
		return -1;
	}
	return dist;
}

/* How much the chord of a grazing ray may change when its origin is
 * offset by delta (world_offset_origin's rule) towards the centre: its
 * line comes delta closer, and the chord of a line at R - x is about
 * 2 sqrt(2 R x). */
static double chord_slack(const struct hit *h, double radius)
{
	double delta = fmax(0x1p-32 * v3_max_abs(h->p), 0x1p-40);
	return 2 * sqrt(2 * radius * delta) + 1e-12 * radius;
}

/* Rays passing a sphere's centre at R (1 - eps), eps = 1e-2 .. 1e-14:
 * each enters on the sphere (radially to 1e-12 R) and leaves after the
 * chord 2 R sqrt(2 eps - eps^2), give or take what the offset origin
 * moves it (chord_slack); at R (1 + eps) they must miss. */
static void graze_sphere(double size, struct graze_count *c)
{
	struct solid b;
	make_solid(&b, 0);
	struct vec3 at = v3_scale(v3(3, -2, 1.5), size);
	solid_place(&b, size, false, at);
	for (int e = 2; e <= 14; e += 2) {
		double eps = pow(10, -e);
		for (int i = 0; i < 200; i++) {
			struct vec3 u = rnd_unit();
			struct vec3 w = v3_normalize(v3_cross(u, rnd_unit()));
			for (int side = -1; side <= 1; side += 2) {
				double bpar = size * (1 + side * eps);
				struct ray r = { v3_add(at, v3_add(v3_scale(w, bpar),
						 v3_scale(u, -4 * size))), u, 0,
						 INFINITY, 0 };
				struct hit h;
				c->rays++;
				bool hit = world_intersect(b.w, &r, &h);
				if (side > 0) {
					c->false_hits += hit && eps >= 1e-10;
					continue;
				}
				if (!hit) {
					c->misses++;
					continue;
				}
				double rad = fabs(v3_length(v3_sub(h.p, at)) - size);
				c->worst_radial = fmax(c->worst_radial, rad / size);
				double want = 2 * size * sqrt(2 * eps - eps * eps);
				double got = exit_distance(b.w, &h, u, size, c);
				if (got >= 0)
					c->worst_chord = fmax(c->worst_chord,
						fabs(got - want) / chord_slack(&h, size));
			}
		}
	}
	solid_end(&b);
}

/* Meshes hold their corners in world space as floats. */
static struct vec3 as_float(struct vec3 v)
{
	return v3((float)v.x, (float)v.y, (float)v.z);
}

/* Rays skimming a face of a box or of a box or icosphere mesh at 1e-2
 * .. 1e-12 rad, aimed at a point inside the face: the hit is that point,
 * to what rounding allows a skimming hit (1e-15 |p| / angle for a box;
 * a mesh holds its corners as floats, 2^-22 |p| / angle), and the ray
 * goes on inside to an exit.  Below 1e-4 rad a float mesh's face may lie
 * far enough from the double one for the ray to meet it elsewhere or
 * miss it; a ray that enters must still find its way out. */
static void graze_faces(int kind, double size, bool axis_aligned,
			struct graze_count *c)
{
	struct solid b;
	make_solid(&b, kind == 2 ? 2 : kind);
	struct vec3 at = v3_scale(v3(3, -2, 1.5), size);
	solid_place(&b, size, axis_aligned, at);
	const struct sc_mesh *m = kind >= 2 ? &b.o->u.mesh : NULL;
	for (int e = 2; e <= 12; e += 2) {
		double ang = pow(10, -e);
		for (int i = 0; i < 200; i++) {
			/* a face triangle, in world space */
			struct vec3 v[3];
			for (int k = 0; k < 3; k++)
				v[k] = m ? as_float(world_point(&b, m->vertices[
					m->faces[(size_t)i % m->nfaces][k]])) :
					world_point(&b, box_corner[box_tri[i % 12][k]]);
			struct vec3 n = v3_normalize(v3_cross(v3_sub(v[1], v[0]),
							      v3_sub(v[2], v[0])));
			if (v3_dot(n, v3_sub(v[0], at)) < 0)
				n = v3_neg(n);
			double s = 0.1 + 0.8 * rnd(), t = 0.1 + 0.8 * rnd();
			if (s + t > 1)
				s = 1 - s, t = 1 - t;
			struct vec3 target = v3_add(v[0], v3_add(
				v3_scale(v3_sub(v[1], v[0]), s),
				v3_scale(v3_sub(v[2], v[0]), t)));
			struct vec3 along = v3_normalize(v3_cross(n, rnd_unit()));
			struct vec3 d = v3_sub(v3_scale(along, cos(ang)),
					       v3_scale(n, sin(ang)));
			struct ray r = { v3_madd(target, d, -2 * size), d, 0,
					 INFINITY, 0 };
			struct hit h;
			c->rays++;
			bool exact = !m || ang >= 1e-4;
			if (!world_intersect(b.w, &r, &h)) {
				c->misses += exact;
				continue;
			}
			double off = v3_length(v3_sub(h.p, target));
			double tol = (m ? 0x1p-22 : 1e-15) * v3_max_abs(target) / ang;
			if (exact)
				c->worst_point = fmax(c->worst_point, off / tol);
			if (v3_dot(h.ng, d) < 0)
				exit_distance(b.w, &h, d, size, c);
		}
	}
	solid_end(&b);
}

static void t_grazing_incidence(void **state)
{
	(void)state;
	const double scales[3] = { 1e-4, 1, 1e5 };
	struct graze_count sph = { 0 }, box = { 0 };
	for (int k = 0; k < 3; k++) {
		graze_sphere(scales[k], &sph);
		for (int kind = 1; kind <= 3; kind++) {
			graze_faces(kind, scales[k], false, &box);
			graze_faces(kind, scales[k], true, &box);
		}
	}
	print_message("# grazing spheres: %ld rays, %ld misses, %ld false hits, "
		      "%ld leaks, %ld self-hits, radial error %.2g R, exit "
		      "error %.2g of the offset's slack\n", sph.rays, sph.misses, sph.false_hits,
		      sph.leaks, sph.self_hits, sph.worst_radial, sph.worst_chord);
	print_message("# grazing faces: %ld rays, %ld misses, %ld leaks, "
		      "%ld self-hits, hit point error %.2g of the rounding "
		      "bound\n", box.rays, box.misses, box.leaks, box.self_hits,
		      box.worst_point);
	assert_int_equal(sph.misses + sph.false_hits + sph.leaks + sph.self_hits, 0);
	assert_true(sph.worst_radial < 1e-12);
	assert_true(sph.worst_chord < 1);
	assert_int_equal(box.misses + box.leaks + box.self_hits, 0);
	assert_true(box.worst_point < 1);
}

/* --------------------------------------------------------- light pass */

/* A scene text evaluated as cscene reads a file, with -D name=value
 * definitions (pairs in defs, NULL-terminated).  The scene must be
 * sc_scene_fini'd. */
static void load_text(struct sc_scene *s, const char *text,
		      const char *const *defs)
{
	char path[] = "/tmp/t_stress_XXXXXX";
	int fd = mkstemp(path);
	assert_true(fd >= 0);
	size_t len = strlen(text);
	assert_true(write(fd, text, len) == (ssize_t)len);
	close(fd);
	struct eval_define d[8];
	struct eval_options o;
	memset(&o, 0, sizeof o);
	while (defs && defs[2 * o.ndefines]) {
		assert_true(o.ndefines < 8);
		d[o.ndefines].name = defs[2 * o.ndefines];
		d[o.ndefines].value = defs[2 * o.ndefines + 1];
		o.ndefines++;
	}
	o.defines = d;
	sc_scene_init(s);
	bool ok = eval_scene_file(path, &o, s);
	unlink(path);
	assert_true(ok);
}

struct pass {
	struct sc_scene s;
	struct world *w;
	struct caustic_maps *m;
	struct caustics_stats st;
};

static void run_text(struct pass *p, const char *text, const char *const *defs)
{
	load_text(&p->s, text, defs);
	p->w = world_build(&p->s, NULL);
	memset(&p->st, 0, sizeof p->st);
	p->m = caustics_build(&p->s, p->w, 2, &p->st);
	assert_non_null(p->m);
}

static void pass_free(struct pass *p)
{
	caustics_free(p->m);
	world_free(p->w);
	sc_scene_fini(&p->s);
}

/* The map's irradiance (mean of RGB) where a ray down from above p meets
 * the floor y = 0. */
static double floor_e(const struct pass *p, double x, double z, double above)
{
	struct ray r = { v3(x, above, z), v3(0, -1, 0), 0, INFINITY, 0 };
	struct hit h;
	assert_true(world_intersect(p->w, &r, &h));
	assert_true(fabs(h.p.y) < 1e-9);
	cs_real e[3];
	caustics_irradiance(p->m, &h, e);
	for (int k = 0; k < 3; k++)
		assert_true(isfinite(e[k]));
	return (e[0] + e[1] + e[2]) / 3;
}

static void assert_stats_finite(const struct caustics_stats *st)
{
	assert_true(isfinite(st->power_sent) && isfinite(st->power_deposited));
	assert_true(isfinite(st->power_carried) && isfinite(st->power_shadow));
	assert_true(isfinite(st->energy_error));
}

/* Twenty glass slabs (n = 1.5, 0.05 thick) stacked over a white floor
 * under a parallel light straight down: a ray crosses 40 surfaces, each
 * passing 1 - R = 0.96 at normal incidence.  With min_power above R the
 * reflected branches die at once, so the floor gets exactly 0.96^40 of
 * the power sent; with the branches kept, between that and the
 * pile-of-plates sum (1 - R) / (1 + 39 R) of all interreflections.  With
 * negative shadows the shadow rays take back exactly what was sent (a
 * parallel beam keeps its cross-section). */
static const char slab_stack[] =
	"global_settings { assumed_gamma 1 caustics { density Density\n"
	"  max_depth 200 min_power MinPower negative_shadows Negative } }\n"
	"light_source { <0, 10, 0> color rgb 1 parallel point_at <0, 0, 0> }\n"
	"plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.6 } }\n"
	"#for (I, 0, 19)\n"
	"box { <-1, 0.5 + 0.1 * I, -1>, <1, 0.55 + 0.1 * I, 1>\n"
	"  pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }\n"
	"#end\n";

static void t_slab_stack_energy(void **state)
{
	(void)state;
	const double direct = pow(0.96, 40), plates = 0.96 / (1 + 39 * 0.04);
	struct pass p;
	const char *const one_path[] = { "Density", "20000", "MinPower", "0.05",
					 "Negative", "0", NULL };
	run_text(&p, slab_stack, one_path);
	assert_stats_finite(&p.st);
	double ratio = p.st.power_deposited / p.st.power_sent;
	print_message("# 20 slabs, one path: %llu rays, deposited / sent %.7f "
		      "(0.96^40 = %.7f)\n", (unsigned long long)p.st.rays_to_casters,
		      ratio, direct);
	assert_true(p.st.rays_to_casters > 1000);
	assert_true(fabs(ratio - direct) < 1e-5 * direct);
	for (int i = 0; i < 5; i++) {
		double e = floor_e(&p, -0.6 + 0.3 * i, 0.5 - 0.25 * i, 0.2);
		assert_true(fabs(e - direct) < 5e-3 * direct);
	}
	pass_free(&p);
	const char *const all_paths[] = { "Density", "150", "MinPower", "3e-4",
					  "Negative", "1", NULL };
	run_text(&p, slab_stack, all_paths);
	assert_stats_finite(&p.st);
	double caustic = p.st.power_carried - p.st.power_shadow;
	print_message("# 20 slabs, all paths: %llu rays, caustic / sent %.5f "
		      "(between %.5f and %.5f), shadow / sent %.7f\n",
		      (unsigned long long)p.st.rays_to_casters,
		      caustic / p.st.power_sent, direct, plates,
		      p.st.power_shadow / p.st.power_sent);
	assert_true(caustic >= direct * p.st.power_sent * (1 - 1e-6));
	assert_true(caustic <= plates * p.st.power_sent);
	assert_true(fabs(p.st.power_shadow + p.st.power_sent) <
		    1e-6 * p.st.power_sent);
	assert_true(p.st.energy_error < 1e-4);
	pass_free(&p);
}

/* A light at the centre of a glass sphere (radius R = 0.5, n = 1.5) over
 * a floor 1.2 below it: every ray leaves along its radius unbent, and
 * what the surface reflects crosses the centre and leaves opposite, so
 * each direction carries all its light from the surface on.  Past the
 * surface light spreads as from a real point source (caustics.h), so the
 * map must hold E = cos(theta) (R / d)^2 at distance d; with negative
 * shadows it must also take back the direct light the eye pass gives
 * there, cos(theta): E = cos(theta) ((R / d)^2 - 1). */
static const char light_in_sphere[] =
	"global_settings { assumed_gamma 1 caustics { density 1000\n"
	"  min_power 1e-6 negative_shadows Negative } }\n"
	"light_source { <0, 1.2, 0> color rgb 1 }\n"
	"plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.7 } }\n"
	"sphere { <0, 1.2, 0>, 0.5 pigment { rgbf 1 } interior { ior 1.5 } }\n";

/* The worst relative error (3 % allowed: splats of a coarse wavefront)
 * of the floor's irradiance along z = 0.1 for x = 0 .. 4 against cos (ratio^2 - (negative ? 1 : 0)), ratio = D / d,
 * D the distance from the light at height 1.2 to where its light starts
 * to spread (the caster's surface): D_over_h (D / d is the same along a
 * ray through a plane at that fraction of the height) or R / d. */
static double floor_error(const struct pass *p, bool negative,
			  double sphere_radius, double plane_ratio)
{
	double worst = 0;
	for (double x = 0; x <= 4; x += 0.5) {
		double d = sqrt(x * x + 1.2 * 1.2 + 0.1 * 0.1);
		double cos_t = 1.2 / d;
		double ratio = sphere_radius > 0 ? sphere_radius / d : plane_ratio;
		double want = cos_t * (ratio * ratio - (negative ? 1 : 0));
		double e = floor_e(p, x, 0.1, 0.5);
		worst = fmax(worst, fabs(e - want) / fabs(want));
	}
	return worst;
}

static void t_light_inside_glass(void **state)
{
	(void)state;
	struct pass p;
	const char *const plain[] = { "Negative", "0", NULL };
	run_text(&p, light_in_sphere, plain);
	assert_stats_finite(&p.st);
	double half = p.st.power_deposited / p.st.power_sent;
	double err_plain = floor_error(&p, false, 0.5, 0);
	pass_free(&p);
	const char *const negative[] = { "Negative", "1", NULL };
	run_text(&p, light_in_sphere, negative);
	assert_stats_finite(&p.st);
	double err_negative = floor_error(&p, true, 0.5, 0);
	pass_free(&p);
	print_message("# light inside glass: deposited / sent %.6f (the lower "
		      "half), floor irradiance error %.4f, with negative "
		      "shadows %.4f\n", half, err_plain, err_negative);
	assert_true(fabs(half - 0.5) < 1e-4);
	assert_true(err_plain < 0.03);
	assert_true(err_negative < 0.03);
}

/* A point light 0.5 above a see-through plane (index 1, so a caster that
 * bends nothing; what lies below it is one medium) and 1.2 above a floor:
 * the light spreads from the plane on, so the floor must get cos(theta)
 * (0.5 / 1.2)^2, and with negative shadows that minus cos(theta).  The
 * plane reaches the horizon, so the wavefront does too: each ray's cell
 * there is several times its inner neighbour's, and carries as much more
 * power.  Gaussian splats reaching 2.1 ray spacings laid the last two
 * rows' power (landing 60 to 160 away) over the near field: 24 % too
 * bright under the light, 62 % at x = 4; tents, which end at the
 * neighbours, leave 1.8 %.  The light inside glass has the same horizon
 * in its negative shadow (63 % at x = 4 with gaussians). */
static const char light_over_plane[] =
	"global_settings { assumed_gamma 1 caustics { density 1000\n"
	"  min_power 1e-6 negative_shadows Negative } }\n"
	"light_source { <0, 1.2, 0> color rgb 1 }\n"
	"plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.7 } }\n"
	"plane { y, 0.7 pigment { rgbf 1 } interior { ior 1 }\n"
	"  photons { target } }\n";

static void t_light_over_clear_plane(void **state)
{
	(void)state;
	struct pass p;
	double err[2];
	for (int neg = 0; neg < 2; neg++) {
		const char *const defs[] = { "Negative", neg ? "1" : "0", NULL };
		run_text(&p, light_over_plane, defs);
		assert_stats_finite(&p.st);
		err[neg] = floor_error(&p, neg, 0, 0.5 / 1.2);
		/* the dense comparison (each level dense over its tiles'
		 * bounds) of a floor lit to the horizon stays within a few
		 * times the sparse maps (one finest map over everything
		 * came to 1400 times) */
		print_message("# maps %.2f MiB sparse, %.2f MiB dense\n",
			      (double)p.st.map_bytes / 1048576.0,
			      (double)p.st.dense_map_bytes / 1048576.0);
		assert_true(p.st.dense_map_bytes < 4 * p.st.map_bytes);
		assert_true(2 * p.st.dense_map_bytes > p.st.map_bytes);
		pass_free(&p);
	}
	print_message("# light over a clear plane: floor irradiance error %.4f, "
		      "with negative shadows %.4f\n", err[0], err[1]);
	assert_true(err[0] < 0.03);
	assert_true(err[1] < 0.03);
}

/* Evaluates tests/stress/NAME with -D definitions and runs the light
 * pass. */
static void run_stress_scene(struct pass *p, const char *name,
			     const char *const *defs)
{
	char path[512];
	snprintf(path, sizeof path, "%s/tests/stress/%s", CSCENE_SRCDIR, name);
	struct eval_define d[8];
	struct eval_options o;
	memset(&o, 0, sizeof o);
	while (defs && defs[2 * o.ndefines]) {
		d[o.ndefines].name = defs[2 * o.ndefines];
		d[o.ndefines].value = defs[2 * o.ndefines + 1];
		o.ndefines++;
	}
	o.defines = d;
	sc_scene_init(&p->s);
	assert_true(eval_scene_file(path, &o, &p->s));
	p->w = world_build(&p->s, NULL);
	memset(&p->st, 0, sizeof p->st);
	p->m = caustics_build(&p->s, p->w, 2, &p->st);
	assert_non_null(p->m);
}

/* Every map value the eye pass can read is finite.  caustics.h gives no
 * access to texels, so the maps are read where rays from the camera meet
 * the scene (64 x 48 of them) and on a 100 x 100 grid of the floor y = 0
 * over 10 scene units a side, the irradiance of each texel reaching
 * those points through the bilinear lookup. */
static long nonfinite_irradiance(const struct pass *p, double scale)
{
	long bad = 0;
	const struct sc_camera *c = &p->s.camera;
	for (int i = 0; i < 64 * 48 + 100 * 100; i++) {
		struct ray r = { c->location, c->direction, 0, INFINITY, 0 };
		if (i < 64 * 48) {
			double sx = (i % 64 + 0.5) / 64 - 0.5;
			double sy = 0.5 - (i / 64 + 0.5) / 48;
			r.dir = v3_add(c->direction, v3_add(v3_scale(c->right, sx),
							    v3_scale(c->up, sy)));
		} else {
			int j = i - 64 * 48;
			r.org = v3_scale(v3(-5 + 0.1 * (j % 100), 1e-3,
					    -5 + 0.1 * (j / 100)), scale);
			r.dir = v3(0, -1, 0);
		}
		struct hit h;
		if (!world_intersect(p->w, &r, &h))
			continue;
		cs_real e[3];
		caustics_irradiance(p->m, &h, e);
		bad += !isfinite(e[0]) || !isfinite(e[1]) || !isfinite(e[2]);
	}
	return bad;
}

/* The most extreme of the stress scenes: light colours of 1e30 in a scene
 * 1e5 across and 1e-30 in one 1e-4 across (ray powers near the ends of
 * float's range), and total internal reflection to max_depth 255. */
static void t_maps_stay_finite(void **state)
{
	(void)state;
	static const char *const cases[][7] = {
		{ "light_colour.csc", "C", "1e30", "S", "1e5", NULL },
		{ "light_colour.csc", "C", "1e-30", "S", "1e-4", NULL },
		{ "tir_cube.csc", "Level", "255", NULL },
	};
	const double scale[3] = { 1e5, 1e-4, 1 };
	for (int k = 0; k < 3; k++) {
		struct pass p;
		run_stress_scene(&p, cases[k][0], cases[k] + 1);
		assert_stats_finite(&p.st);
		long bad = nonfinite_irradiance(&p, scale[k]);
		print_message("# %s %s=%s: power sent %g, in maps %g, "
			      "%ld non-finite irradiance lookups\n", cases[k][0],
			      cases[k][1], cases[k][2], p.st.power_sent,
			      p.st.power_deposited, bad);
		assert_int_equal(bad, 0);
		pass_free(&p);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_glass_solids_hold_their_rays),
		cmocka_unit_test(t_grazing_incidence),
		cmocka_unit_test(t_slab_stack_energy),
		cmocka_unit_test(t_light_inside_glass),
		cmocka_unit_test(t_light_over_clear_plane),
		cmocka_unit_test(t_maps_stay_finite),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
