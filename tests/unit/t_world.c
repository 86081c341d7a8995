/*
 * t_world: the world built from hand-made scenes: what world_build
 * flattens and keeps aside, the fields of a hit (object, resolved face
 * texture, interior, primitive, face, chart), shadows that skip no_shadow,
 * the solids around a point, robust secondary-ray origins at scene scales
 * from 1e-4 to 1e5 (a ray leaving a surface never hits it again by mistake
 * and a ray going in always finds the exit), also near the origin on
 * solids 1e5 across, and watertightness: 10^6 rays
 * through the vertices and edges of a closed icosphere, none leaking.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "accel/world.h"
#include "base/alloc.h"
#include "base/xform.h"
#include "geom/geom.h"
#include "scene/scene.h"

#define TEST_SEED 0x2545f4914f6cdd1dull
#include "test_random.h"

#define assert_near(a, b, tol) \
	assert_true(fabs((double)(a) - (double)(b)) <= (tol))


/* A scene filled by hand in its own arena. */
struct scene_builder {
	struct sc_scene s;
	struct sc_object *objs[16];
	struct sc_texture tex;
};

static void scene_begin(struct scene_builder *b)
{
	memset(b, 0, sizeof *b);
	arena_init(&b->s.arena);
	b->s.objects = b->objs;
}

static struct sc_object *add_obj(struct scene_builder *b,
				 enum sc_object_kind kind, bool top)
{
	struct sc_object *o = ARENA_NEW(&b->s.arena, struct sc_object);
	o->kind = kind;
	o->xf = xf_identity();
	o->texture = &b->tex;
	if (top)
		b->objs[b->s.nobjects++] = o;
	return o;
}

static void transform(struct sc_object *o, struct xform t)
{
	o->xf = xf_then(o->xf, t);
	o->has_xf = true;
}

static struct sc_object *add_sphere(struct scene_builder *b, bool top,
				    struct vec3 c, double r)
{
	struct sc_object *o = add_obj(b, OBJ_SPHERE, top);
	o->u.sphere.centre = c;
	o->u.sphere.radius = r;
	return o;
}

static struct sc_object *add_box(struct scene_builder *b, bool top,
				 struct vec3 lo, struct vec3 hi)
{
	struct sc_object *o = add_obj(b, OBJ_BOX, top);
	o->u.box.corner1 = lo;
	o->u.box.corner2 = hi;
	return o;
}

static struct sc_object *make_union(struct scene_builder *b,
				    struct sc_object **children, size_t n)
{
	struct sc_object *o = add_obj(b, OBJ_UNION, true);
	o->u.csg.children = ARENA_ARRAY(&b->s.arena, struct sc_object *, n);
	memcpy(o->u.csg.children, children, n * sizeof *children);
	o->u.csg.nchildren = n;
	return o;
}

/* ----------------------------------------------------------- icosphere */

struct edge_map {
	uint32_t *keys_a, *keys_b, *mid;
	size_t cap;
};

static uint32_t midpoint(struct edge_map *m, struct vec3 *v, uint32_t *nv,
			 uint32_t a, uint32_t b)
{
	uint32_t lo = a < b ? a : b, hi = a < b ? b : a;
	size_t h = ((size_t)lo * 2654435761u + hi) % m->cap;
	while (m->mid[h] != UINT32_MAX) {
		if (m->keys_a[h] == lo && m->keys_b[h] == hi)
			return m->mid[h];
		h = (h + 1) % m->cap;
	}
	m->keys_a[h] = lo, m->keys_b[h] = hi;
	v[*nv] = v3_normalize(v3_scale(v3_add(v[a], v[b]), 0.5));
	m->mid[h] = (*nv)++;
	return m->mid[h];
}

/* A closed unit icosphere, shared vertices, in the scene arena. */
static void icosphere(struct scene_builder *b, struct sc_mesh *mesh,
		      int levels)
{
	size_t nf = 20, nv_cap = 12;
	for (int i = 0; i < levels; i++)
		nf *= 4;
	nv_cap = nf / 2 + 2;
	struct vec3 *v = ARENA_ARRAY(&b->s.arena, struct vec3, nv_cap);
	uint32_t (*f)[3] = arena_alloc(&b->s.arena, sizeof *f * nf);
	uint32_t (*g)[3] = cs_malloc(sizeof *g * nf);
	double p = (1 + sqrt(5)) / 2;
	struct vec3 base[12] = {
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
	uint32_t nv = 12;
	for (int i = 0; i < 12; i++)
		v[i] = v3_normalize(base[i]);
	memcpy(f, ico, sizeof ico);
	size_t n = 20;
	struct edge_map m;
	m.cap = 4 * nf + 7;
	m.keys_a = cs_malloc(sizeof *m.keys_a * m.cap);
	m.keys_b = cs_malloc(sizeof *m.keys_b * m.cap);
	m.mid = cs_malloc(sizeof *m.mid * m.cap);
	for (int l = 0; l < levels; l++) {
		memset(m.mid, 0xff, sizeof *m.mid * m.cap);
		size_t k = 0;
		for (size_t i = 0; i < n; i++) {
			uint32_t a = f[i][0], bb = f[i][1], c = f[i][2];
			uint32_t ab = midpoint(&m, v, &nv, a, bb);
			uint32_t bc = midpoint(&m, v, &nv, bb, c);
			uint32_t ca = midpoint(&m, v, &nv, c, a);
			uint32_t q[4][3] = { { a, ab, ca }, { bb, bc, ab },
					     { c, ca, bc }, { ab, bc, ca } };
			memcpy(g[k], q, sizeof q);
			k += 4;
		}
		n = k;
		memcpy(f, g, sizeof *g * n);
	}
	cs_free(m.keys_a);
	cs_free(m.keys_b);
	cs_free(m.mid);
	cs_free(g);
	memset(mesh, 0, sizeof *mesh);
	mesh->vertices = v;
	mesh->nvertices = nv;
	mesh->faces = f;
	mesh->nfaces = n;
}

/* -------------------------------------------------------------- tests */

static void t_flatten_and_stats(void **state)
{
	(void)state;
	struct scene_builder b;
	scene_begin(&b);
	struct sc_object *kids[3] = {
		add_sphere(&b, false, v3(0, 0, 0), 1),
		add_sphere(&b, false, v3(3, 0, 0), 1),
		add_obj(&b, OBJ_PLANE, false),
	};
	kids[2]->u.plane.normal = v3(0, 1, 0);
	kids[2]->u.plane.distance = -1;
	make_union(&b, kids, 3);
	struct sc_object *mesh = add_obj(&b, OBJ_MESH, true);
	icosphere(&b, &mesh->u.mesh, 1);
	transform(mesh, xf_translate(v3(0, 0, 5)));
	struct sc_object *inv = add_sphere(&b, true, v3(0, 0, -5), 1);
	inv->inverse = true;
	struct world_stats st;
	struct world *w = world_build(&b.s, &st);
	assert_int_equal(st.nbounded, 2);	/* the union's two spheres */
	assert_int_equal(st.nunbounded, 2);	/* its plane, the inverse sphere */
	assert_int_equal(st.ntriangles, 80);
	assert_int_equal(st.nprims, 5);
	assert_true(st.bvh_nodes > 0 && st.bvh_bytes > 0);
	assert_true(st.build_seconds >= 0);
	world_free(w);
	arena_fini(&b.s.arena);
}

static void t_hit_fields(void **state)
{
	(void)state;
	struct scene_builder b;
	scene_begin(&b);
	struct sc_interior glass = { .ior = 1.5 };
	struct sc_object *s = add_sphere(&b, true, v3(0, 0, 0), 1);
	s->interior = &glass;
	struct sc_object *bx = add_box(&b, true, v3(5, -1, -1), v3(7, 1, 1));
	/* a two-face mesh whose second face has its own texture */
	struct sc_object *m = add_obj(&b, OBJ_MESH, true);
	static struct vec3 verts[4] = { { -1, -1, 10 }, { 1, -1, 10 },
					{ 1, 1, 10 }, { -1, 1, 10 } };
	static uint32_t faces[2][3] = { { 0, 1, 2 }, { 0, 2, 3 } };
	static int32_t face_tex[2] = { -1, 0 };
	static struct sc_texture red;
	static struct sc_texture *texs[1] = { &red };
	m->u.mesh.vertices = verts;
	m->u.mesh.nvertices = 4;
	m->u.mesh.faces = faces;
	m->u.mesh.nfaces = 2;
	m->u.mesh.textures = texs;
	m->u.mesh.ntextures = 1;
	m->u.mesh.face_texture = face_tex;
	struct world *w = world_build(&b.s, NULL);
	struct ray r = { v3(0, 0, -5), v3(0, 0, 2), 0, INFINITY, 0 };
	struct hit h;
	assert_true(world_intersect(w, &r, &h));
	assert_near(h.t, 2, 1e-14);
	assert_true(h.obj == s && h.interior == &glass && h.texture == &b.tex);
	assert_near(h.ng.z, -1, 1e-14);
	uint32_t sphere_id = h.prim_id;
	r = (struct ray){ v3(0, 0, 0), v3(1, 0, 0), 0, INFINITY, 0 };
	assert_true(world_intersect(w, &r, &h));
	assert_true(h.obj == s);	/* from inside: the sphere's far side */
	assert_true(v3_dot(r.dir, h.ng) > 0);
	r.org = v3(2, 0, 0);
	assert_true(world_intersect(w, &r, &h));
	assert_true(h.obj == bx && h.face == 0 && h.prim_id != sphere_id);
	assert_true(h.interior == NULL);
	r = (struct ray){ v3(0.5, -0.5, 20), v3(0, 0, -1), 0, INFINITY, 0 };
	assert_true(world_intersect(w, &r, &h));
	assert_true(h.obj == m && h.face == 0 && h.texture == &b.tex);
	r.org = v3(-0.5, 0.5, 20);
	assert_true(world_intersect(w, &r, &h));
	assert_true(h.obj == m && h.face == 1 && h.texture == &red);
	assert_near(h.p.z, 10, 0);
	/* planar chart: isometric in the plane */
	struct hit h2;
	r.org = v3(-0.25, 0.75, 20);
	assert_true(world_intersect(w, &r, &h2));
	assert_near(hypot(h2.uv.x - h.uv.x, h2.uv.y - h.uv.y), sqrt(0.125), 1e-6);
	/* tmax stops short of everything */
	r = (struct ray){ v3(0, 0, -5), v3(0, 0, 1), 0, 3.9, 0 };
	assert_false(world_intersect(w, &r, &h));
	world_free(w);
	arena_fini(&b.s.arena);
}

static void t_occluded_skips_no_shadow(void **state)
{
	(void)state;
	struct scene_builder b;
	scene_begin(&b);
	struct sc_object *kids[1] = { add_sphere(&b, false, v3(2, 0, 0), 0.5) };
	struct sc_object *u = make_union(&b, kids, 1);
	u->no_shadow = true;
	struct sc_object *pl = add_obj(&b, OBJ_PLANE, true);
	pl->u.plane.normal = v3(0, 1, 0);
	pl->u.plane.distance = -1;
	struct world *w = world_build(&b.s, NULL);
	struct ray r = { v3(0, 0, 0), v3(1, 0, 0), 0, 10, 0 };
	assert_false(world_occluded(w, &r));
	struct hit h;
	assert_true(world_intersect(w, &r, &h));	/* still visible */
	r.dir = v3(0, -1, 0);
	assert_true(world_occluded(w, &r));	/* the plane casts shadows */
	r.tmax = 0.5;
	assert_false(world_occluded(w, &r));
	world_free(w);
	arena_fini(&b.s.arena);
}

static void t_solids_containing(void **state)
{
	(void)state;
	struct scene_builder b;
	scene_begin(&b);
	struct sc_interior water = { .ior = 1.33 }, glass = { .ior = 1.5 };
	struct sc_object *pool = add_box(&b, true, v3(-10, -10, -10), v3(10, 0, 10));
	pool->interior = &water;
	struct sc_object *ball = add_sphere(&b, true, v3(0, -5, 0), 1);
	ball->interior = &glass;
	add_sphere(&b, true, v3(0, -5, 0), 2);	/* no interior: not counted */
	struct world *w = world_build(&b.s, NULL);
	const struct sc_object *out[4];
	assert_int_equal(world_solids_containing(w, v3(0, -5, 0.5), out, 4), 2);
	assert_true(out[0] == pool && out[1] == ball);
	assert_int_equal(world_solids_containing(w, v3(0, -1, 0), out, 4), 1);
	assert_int_equal(world_solids_containing(w, v3(0, 1, 0), out, 4), 0);
	world_free(w);
	arena_fini(&b.s.arena);
}

/* The hit's normal turned away from the centre of a convex solid (a mesh
 * without inside_vector may be wound either way). */
static struct vec3 outward(const struct hit *h, struct vec3 centre)
{
	return v3_dot(h->ng, v3_sub(h->p, centre)) < 0 ? v3_neg(h->ng) : h->ng;
}

/* Secondary rays at every scale.  For a convex solid alone in the scene a
 * ray leaving its surface outwards must hit nothing, and a ray going in
 * must hit it again (the exit) well away from where it started. */
static void check_offsets(const struct world *w, struct vec3 centre,
			  double size, int rays)
{
	int entered = 0;
	for (int i = 0; i < rays; i++) {
		struct vec3 org = v3_add(centre, v3_scale(rnd_unit(), 5 * size));
		struct vec3 target = v3_add(centre, v3_scale(rnd_unit(), 0.5 * size));
		struct ray r = { org, v3_sub(target, org), 0, INFINITY, 0 };
		struct hit h;
		if (!world_intersect(w, &r, &h))
			continue;
		entered++;
		struct vec3 n = outward(&h, centre);
		/* leave outwards in a random direction */
		struct vec3 d = rnd_unit();
		if (v3_dot(d, n) < 0)
			d = v3_neg(d);
		struct ray out = { world_offset_origin(h.p, h.ng, d), d, 0,
				   INFINITY, 0 };
		struct hit h2;
		assert_false(world_intersect(w, &out, &h2));
		assert_false(world_occluded(w, &out));
		/* go in: the exit is found, on the far side */
		struct vec3 din = v3_neg(d);
		struct ray in = { world_offset_origin(h.p, h.ng, din), din, 0,
				  INFINITY, 0 };
		assert_true(world_intersect(w, &in, &h2));
		assert_true(v3_dot(din, outward(&h2, centre)) >= 0);
		assert_true(v3_length(v3_sub(h2.p, h.p)) > 1e-9 * size ||
			    fabs(v3_dot(din, n)) < 1e-6);
		/* and from the exit out again: nothing */
		struct ray out2 = { world_offset_origin(h2.p, h2.ng, din), din, 0,
				    INFINITY, 0 };
		assert_false(world_intersect(w, &out2, &h2));
	}
	assert_true(entered > rays / 4);
}

static void t_offsets_at_all_scales(void **state)
{
	(void)state;
	double scales[] = { 1e-4, 1e-2, 1, 1e2, 1e4, 1e5 };
	for (size_t k = 0; k < sizeof scales / sizeof scales[0]; k++) {
		double s = scales[k];
		struct vec3 c = v3(3 * s, -2 * s, 1.5 * s);
		for (int kind = 0; kind < 4; kind++) {
			struct scene_builder b;
			scene_begin(&b);
			struct sc_object *o;
			struct xform sc;
			assert_true(xf_scale(v3(s, s, s), &sc));
			if (kind == 0) {
				o = add_sphere(&b, true, v3(0, 0, 0), 1);
			} else if (kind == 1) {
				o = add_box(&b, true, v3(-1, -0.7, -0.5), v3(1, 0.7, 0.5));
			} else {
				o = add_obj(&b, OBJ_MESH, true);
				icosphere(&b, &o->u.mesh, 3);
				o->u.mesh.has_inside_vector = kind == 3;
				o->u.mesh.inside_vector = v3(0, 0, 1);
			}
			transform(o, xf_rotate(v3(17, 29, 41)));
			transform(o, sc);
			transform(o, xf_translate(c));
			struct world *w = world_build(&b.s, NULL);
			check_offsets(w, c, s, 400);
			world_free(w);
			arena_fini(&b.s.arena);
		}
	}
}

/* A closed cube [-1, 1]^3 of 12 triangles, in the scene arena. */
static void cube_mesh(struct scene_builder *b, struct sc_mesh *mesh)
{
	static const uint32_t quads[6][4] = {
		{ 0, 1, 3, 2 }, { 4, 6, 7, 5 }, { 0, 4, 5, 1 },
		{ 2, 3, 7, 6 }, { 0, 2, 6, 4 }, { 1, 5, 7, 3 },
	};
	struct vec3 *v = ARENA_ARRAY(&b->s.arena, struct vec3, 8);
	uint32_t (*f)[3] = arena_alloc(&b->s.arena, sizeof *f * 12);
	for (int i = 0; i < 8; i++)
		v[i] = v3(i & 4 ? 1 : -1, i & 2 ? 1 : -1, i & 1 ? 1 : -1);
	for (int q = 0; q < 6; q++) {
		const uint32_t *c = quads[q];
		uint32_t tri[2][3] = { { c[0], c[1], c[2] }, { c[0], c[2], c[3] } };
		memcpy(f[2 * q], tri, sizeof tri);
	}
	memset(mesh, 0, sizeof *mesh);
	mesh->vertices = v;
	mesh->nvertices = 8;
	mesh->faces = f;
	mesh->nfaces = 12;
}

/* Rays at points within 1e-3 of the origin on a solid 2e5 across whose
 * surface passes through the origin: the hit point is a sum of terms near
 * 1e5 that cancel, so its error is some 1e-11 though |p| is 1e-3 (more
 * than 2^-32 |p|, more than the floor 2^-40).  Leaving outwards must hit
 * nothing, going in (refracted: any inward direction) must find the far
 * side, not the same face again.  Returns the number of rays that broke
 * either rule. */
static long near_origin_failures(const struct world *w, struct vec3 centre,
				 struct vec3 out_n, double size, int rays)
{
	long bad = 0;
	for (int i = 0; i < rays; i++) {
		/* a point of the surface near the origin (normal out_n there),
		 * from outside */
		struct vec3 e1, e2;
		e1 = v3_normalize(v3_cross(out_n, v3(0.3, 0.5, 0.7)));
		e2 = v3_cross(out_n, e1);
		struct vec3 target = v3_add(v3_scale(e1, 1e-3 * (2 * rnd() - 1)),
					    v3_scale(e2, 1e-3 * (2 * rnd() - 1)));
		struct vec3 a = rnd_unit();
		if (v3_dot(a, out_n) < 0.2)
			a = v3_add(v3_scale(out_n, 2), a);
		struct vec3 org = v3_add(target, v3_scale(v3_normalize(a), 3));
		struct ray r = { org, v3_sub(target, org), 0, INFINITY, 0 };
		struct hit h;
		if (!world_intersect(w, &r, &h) || v3_length(h.p) > 1e-2) {
			bad++;
			continue;
		}
		struct vec3 n = outward(&h, centre);
		struct vec3 d = rnd_unit();
		if (v3_dot(d, n) < 0)
			d = v3_neg(d);
		struct ray out = { world_hit_origin(&h, d), d, 0, INFINITY, 0 };
		struct hit h2;
		if (world_intersect(w, &out, &h2) || world_occluded(w, &out))
			bad++;
		struct vec3 din = v3_neg(d);
		struct ray in = { world_hit_origin(&h, din), din, 0, INFINITY, 0 };
		if (!world_intersect(w, &in, &h2) ||
		    (v3_length(v3_sub(h2.p, h.p)) < 1e-6 * size &&
		     fabs(v3_dot(din, n)) > 1e-6))
			bad++;
	}
	return bad;
}

/* Issue 3: a flattened mesh, a mesh with its own BVH, a turned box and a
 * sphere, each 2e5 across with its surface through the origin. */
static void t_offsets_near_origin_of_huge_solids(void **state)
{
	(void)state;
	const double size = 1e5;
	for (int kind = 0; kind < 4; kind++) {
		struct scene_builder b;
		scene_begin(&b);
		struct sc_object *o;
		struct xform sc, rot = xf_rotate(v3(17, 29, 41));
		assert_true(xf_scale(v3(size, size, size), &sc));
		if (kind == 3) {
			o = add_sphere(&b, true, v3(0, 0, 0), 1);
		} else if (kind == 2) {
			o = add_box(&b, true, v3(-1, -1, -1), v3(1, 1, 1));
		} else {
			o = add_obj(&b, OBJ_MESH, true);
			cube_mesh(&b, &o->u.mesh);
			o->u.mesh.has_inside_vector = kind == 1;
			o->u.mesh.inside_vector = v3(0, 0, 1);
		}
		/* the point (1, 0.3, 0.2) of the +x face, or (1, 0, 0) of the
		 * sphere, goes to the origin */
		struct vec3 on = kind == 3 ? v3(1, 0, 0) : v3(1, 0.3, 0.2);
		struct xform fwd = xf_then(sc, rot);
		struct vec3 centre = v3_neg(xf_point(&fwd.fwd, on));
		transform(o, fwd);
		transform(o, xf_translate(centre));
		struct world *w = world_build(&b.s, NULL);
		/* before the hit's extent was used: 300 to 900 of 2000 */
		assert_int_equal(near_origin_failures(
			w, centre, xf_dir(&rot.fwd, v3(1, 0, 0)), size, 2000), 0);
		world_free(w);
		arena_fini(&b.s.arena);
	}
}

static struct vec3 as_float(struct vec3 v)
{
	return v3((float)v.x, (float)v.y, (float)v.z);
}

/* 10^6 rays aimed exactly at vertices and at points on edges of a closed
 * icosphere: each one hits it, and each one whose line passes inside the
 * inscribed sphere (so it surely enters) finds the exit, asked from the
 * entry's t with no offset at all. */
static void t_watertight_icosphere(void **state)
{
	(void)state;
	struct scene_builder b;
	scene_begin(&b);
	struct sc_object *o = add_obj(&b, OBJ_MESH, true);
	icosphere(&b, &o->u.mesh, 3);
	struct vec3 cen = v3(0.3, -0.2, 0.1);
	transform(o, xf_rotate(v3(11, 23, 37)));
	transform(o, xf_translate(cen));
	struct world *w = world_build(&b.s, NULL);
	const struct sc_mesh *m = &o->u.mesh;
	double r_in = INFINITY;
	for (size_t f = 0; f < m->nfaces; f++) {
		struct vec3 v[3];
		for (int k = 0; k < 3; k++)
			v[k] = xf_point(&o->xf.fwd, m->vertices[m->faces[f][k]]);
		struct vec3 n = v3_normalize(v3_cross(v3_sub(v[1], v[0]),
						      v3_sub(v[2], v[0])));
		r_in = fmin(r_in, fabs(v3_dot(v3_sub(v[0], cen), n)));
	}
	long leaks = 0, misses = 0, entering = 0;
	for (int i = 0; i < 1000000; i++) {
		const uint32_t *f = m->faces[(size_t)i % m->nfaces];
		/* the corners as the mesh holds them: floats */
		struct vec3 a = as_float(xf_point(&o->xf.fwd, m->vertices[f[i % 3]]));
		struct vec3 c = as_float(xf_point(&o->xf.fwd,
						  m->vertices[f[(i + 1) % 3]]));
		/* a vertex, or a point along an edge */
		double s = i % 5 == 0 ? 0 : rnd();
		struct vec3 p = v3_add(v3_scale(a, 1 - s), v3_scale(c, s));
		struct vec3 org = v3_add(cen, v3_scale(rnd_unit(), 3));
		struct ray r = { org, v3_sub(p, org), 0, INFINITY, 0 };
		struct vec3 u = v3_normalize(r.dir);
		double dist = v3_length(v3_cross(v3_sub(cen, org), u));
		if (dist > 0.999 * r_in)
			continue;	/* near a silhouette: may only touch */
		entering++;
		struct hit h;
		if (!world_intersect(w, &r, &h)) {
			misses++;
			continue;
		}
		r.tmin = h.t;
		if (!world_intersect(w, &r, &h))
			leaks++;
	}
	assert_int_equal(misses, 0);
	assert_int_equal(leaks, 0);
	assert_true(entering > 800000);
	world_free(w);
	arena_fini(&b.s.arena);
}

/* The hits of rays on a closed glass icosphere (radius 1, corners that are
 * floats) at the origin, and of the same rays moved with it to
 * (1e5, 1e5, 1e5): entry and exit at the same t, on the same face, with
 * the same normal and point, to 1e-9 of its size; the same points inside.
 * Before corners were stored relative to the mesh's centre, the far one
 * was quantised to float steps of 2^-7.  kind 0: a solid (its own BVH),
 * 1: a surface (flattened into the world BVH when near the origin).  Rays
 * leaving the far one from world_hit_origin outwards meet nothing, inwards
 * the far side. */
static void t_far_mesh_hits_as_at_origin(void **state)
{
	(void)state;
	const struct vec3 far = v3(1e5, 1e5, 1e5);
	static struct sc_interior glass = { .ior = 1.5 };
	for (int kind = 0; kind < 2; kind++) {
		struct scene_builder b[2];
		struct world *w[2];
		for (int k = 0; k < 2; k++) {
			scene_begin(&b[k]);
			struct sc_object *o = add_obj(&b[k], OBJ_MESH, true);
			icosphere(&b[k], &o->u.mesh, 2);
			struct vec3 *v = o->u.mesh.vertices;
			for (size_t i = 0; i < o->u.mesh.nvertices; i++)
				v[i] = as_float(v[i]);
			o->u.mesh.has_inside_vector = kind == 0;
			o->u.mesh.inside_vector = v3(0, 0, 1);
			o->interior = kind == 0 ? &glass : NULL;
			if (k == 1)
				transform(o, xf_translate(far));
			w[k] = world_build(&b[k].s, NULL);
		}
		double worst = 0;
		for (int i = 0; i < 2000; i++) {
			struct vec3 org = v3_scale(rnd_unit(), 3);
			struct vec3 aim = v3_scale(rnd_unit(), 0.9 * rnd());
			struct ray r[2] = {
				{ org, v3_sub(aim, org), 0, INFINITY, 0 },
				{ v3_add(org, far), v3_sub(aim, org), 0, INFINITY, 0 },
			};
			double len = v3_length(r[0].dir);
			for (int pass = 0; pass < 2; pass++) {
				struct hit h[2];
				for (int k = 0; k < 2; k++)
					assert_true(world_intersect(w[k], &r[k], &h[k]));
				assert_int_equal(h[0].face, h[1].face);
				struct vec3 dp = v3_sub(v3_sub(h[1].p, far), h[0].p);
				worst = fmax(worst, fabs(h[1].t - h[0].t) * len);
				worst = fmax(worst, v3_length(dp));
				worst = fmax(worst, v3_length(v3_sub(h[1].ng, h[0].ng)));
				/* the exit: the next hit along the same line */
				r[0].tmin = r[1].tmin = h[0].t + 1e-6 / len;
				/* the far one's secondary origins: leaving
				 * outwards meets nothing, going in meets the
				 * far side */
				struct vec3 n = outward(&h[1], far), d = rnd_unit();
				if (v3_dot(d, n) < 0)
					d = v3_neg(d);
				struct ray out = { world_hit_origin(&h[1], d), d, 0,
						   INFINITY, 0 };
				struct ray in = { world_hit_origin(&h[1], v3_neg(d)),
						  v3_neg(d), 0, INFINITY, 0 };
				struct hit h2;
				assert_false(world_intersect(w[1], &out, &h2));
				assert_true(world_intersect(w[1], &in, &h2));
				assert_true(v3_length(v3_sub(h2.p, h[1].p)) > 1e-6 ||
					    fabs(v3_dot(in.dir, n)) < 1e-6);
			}
			if (kind == 0) {
				struct vec3 q = v3_scale(rnd_unit(), 2 * rnd());
				const struct sc_object *in[2][2];
				assert_int_equal(
					world_solids_containing(w[0], q, in[0], 2),
					world_solids_containing(w[1], v3_add(q, far),
								in[1], 2));
			}
		}
		assert_true(worst <= 1e-9);
		for (int k = 0; k < 2; k++) {
			world_free(w[k]);
			arena_fini(&b[k].s.arena);
		}
	}
}

/* A triangle object far from the origin for its size is hit as the same
 * triangle at the origin (not through world-space float corners). */
static void t_far_triangle_hits_as_at_origin(void **state)
{
	(void)state;
	const struct vec3 far = v3(1e5, -1e5, 1e5);
	struct scene_builder b[2];
	struct world *w[2];
	for (int k = 0; k < 2; k++) {
		scene_begin(&b[k]);
		struct sc_object *o = add_obj(&b[k], OBJ_TRIANGLE, true);
		/* floats: as the one at the origin holds them */
		o->u.triangle.v[0] = as_float(v3(-0.7, -0.4, 0.1));
		o->u.triangle.v[1] = as_float(v3(0.6, -0.5, -0.2));
		o->u.triangle.v[2] = as_float(v3(0.1, 0.8, 0.05));
		if (k == 1)
			transform(o, xf_translate(far));
		w[k] = world_build(&b[k].s, NULL);
	}
	double worst = 0;
	int hits = 0;
	for (int i = 0; i < 1000; i++) {
		struct vec3 org = v3_scale(rnd_unit(), 3);
		struct vec3 dir = v3_sub(v3_scale(rnd_unit(), 0.6 * rnd()), org);
		struct ray r0 = { org, dir, 0, INFINITY, 0 };
		struct ray r1 = { v3_add(org, far), dir, 0, INFINITY, 0 };
		struct hit h0, h1;
		bool hit0 = world_intersect(w[0], &r0, &h0);
		assert_true(hit0 == world_intersect(w[1], &r1, &h1));
		if (!hit0)
			continue;
		hits++;
		worst = fmax(worst, v3_length(v3_sub(v3_sub(h1.p, far), h0.p)));
		worst = fmax(worst, v3_length(v3_sub(v3_sub(h1.p, far), h0.p)));
	}
	assert_true(hits > 200);
	assert_true(worst <= 1e-9);
	for (int k = 0; k < 2; k++) {
		world_free(w[k]);
		arena_fini(&b[k].s.arena);
	}
}

/* Spheres the world BVH intersects itself give the hits the shape gives
 * (geom's shape_intersect, the closest over all of them by brute force),
 * to the bit: t, point, normals and object, for rays from outside and
 * from inside the spheres. */
static void t_bvh_spheres_hit_as_shapes(void **state)
{
	(void)state;
	enum { NSPHERES = 300, NRAYS = 20000 };
	struct scene_builder b;
	scene_begin(&b);
	struct sc_object *kids[NSPHERES];
	struct shape *shapes = ARENA_ARRAY(&b.s.arena, struct shape, NSPHERES);
	for (int i = 0; i < NSPHERES; i++)
		kids[i] = add_sphere(&b, false, v3(rnd_in(-3, 3), rnd_in(-3, 3),
						   rnd_in(-3, 3)),
				     rnd_in(0.05, 0.5));
	make_union(&b, kids, NSPHERES);
	for (int i = 0; i < NSPHERES; i++)
		assert_true(shape_init_primitive(&shapes[i], kids[i], &b.s.arena));
	struct world *w = world_build(&b.s, NULL);
	int hits = 0;
	for (int k = 0; k < NRAYS; k++) {
		struct ray r = { v3(rnd_in(-4, 4), rnd_in(-4, 4), rnd_in(-4, 4)),
				 v3_scale(rnd_unit(), rnd_in(0.5, 2)), 0, INFINITY,
				 0 };
		struct geom_ray gr = { r.org, r.dir, r.tmin, r.tmax };
		struct geom_hit best, g;
		int at = -1;
		for (int i = 0; i < NSPHERES; i++)
			if (shape_intersect(&shapes[i], &gr, &g)) {
				best = g;
				gr.tmax = g.t;
				at = i;
			}
		struct hit h;
		bool found = world_intersect(w, &r, &h);
		assert_int_equal(found, at >= 0);
		if (!found)
			continue;
		hits++;
		assert_true(h.obj == kids[at]);
		assert_memory_equal(&h.t, &best.t, sizeof h.t);
		assert_memory_equal(&h.p, &best.p, sizeof h.p);
		assert_memory_equal(&h.ng, &best.n, sizeof h.ng);
		assert_memory_equal(&h.ns, &best.ns, sizeof h.ns);
	}
	assert_true(hits > NRAYS / 4);
	world_free(w);
	arena_fini(&b.s.arena);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_flatten_and_stats),
		cmocka_unit_test(t_hit_fields),
		cmocka_unit_test(t_occluded_skips_no_shadow),
		cmocka_unit_test(t_solids_containing),
		cmocka_unit_test(t_offsets_at_all_scales),
		cmocka_unit_test(t_offsets_near_origin_of_huge_solids),
		cmocka_unit_test(t_watertight_icosphere),
		cmocka_unit_test(t_far_mesh_hits_as_at_origin),
		cmocka_unit_test(t_far_triangle_hits_as_at_origin),
		cmocka_unit_test(t_bvh_spheres_hit_as_shapes),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
