/*
 * world.c: the compiled scene (world.h).  world_build turns the scene's
 * objects into shapes (geom.h) and puts the bounded ones under one BVH;
 * unbounded ones (planes, inverse objects, CSG that contains them) are kept
 * in a list every ray also tries.
 *
 * Flattening.  A union is only a grouping in POV-Ray: its children are
 * independent surfaces (internal surfaces stay), the evaluator has already
 * pushed its texture and interior down to the children that lack their own
 * and composed its transform into theirs, so a top-level union is replaced
 * by its children and nothing a ray sees changes.  This holds for a glass
 * union too: refraction at an internal surface is POV-Ray's behaviour for
 * union, and the scene asks for merge when it wants those surfaces gone,
 * so interiors never stop flattening.  What does stop it: inverse (an
 * inverse union is the complement of the whole, see csg.c), and being a
 * child of merge, intersection or difference, where the union's inside
 * takes part in the classification.  no_shadow on a union passes to the
 * children it is flattened into.
 *
 * Surfaces made of triangles (the kinds with faces: meshes, triangles)
 * are flattened too: their triangles go straight into the world BVH in its
 * compact form, unless the kind keeps the object an item of its own
 * (sc_kind.own_item): a mesh with inside_vector keeps its own BVH
 * (mesh_bvh.c) because its inside test walks its hits.  So does a mesh far
 * from the origin for its size (geom_box_far): the world BVH holds
 * world-space float corners, which would quantise it (a mesh 1 across at
 * 1e5 to steps of 2^-7), where its own BVH holds them relative to its
 * centre; the one ray of the world BVH cannot be moved for each mesh in
 * it.  A far triangle object stays an analytic item (in double) for the
 * same reason.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "accel/bvh.h"
#include "accel/mesh_bvh.h"
#include "accel/world.h"
#include "base/alloc.h"
#include "base/clock.h"
#include "base/diag.h"
#include "geom/geom.h"

/* world_hit_origin: offset = max(OFFSET_RELATIVE * scale, OFFSET_FLOOR)
 * along the normal, scale the largest of |p_i| and the hit's extent.  See
 * there. */
#define OFFSET_RELATIVE 0x1p-32
#define OFFSET_FLOOR 0x1p-40

/* Owner of a flattened triangle: its mesh (or triangle) shape and face. */
struct tri_ref {
	const struct shape *owner;
	uint32_t face;
};

struct world {
	const struct sc_scene *scene;
	struct arena arena;		/* shapes and their arrays */
	struct bvh *bvh;
	struct tri_ref *tris;		/* BVH ids [0, ntris) */
	size_t ntris, cap_tris;
	struct bvh_tri *tri_items;	/* build input, freed after build */
	struct shape **bounded;		/* BVH_ITEM_OTHER ids index this */
	size_t nbounded, cap_bounded;
	struct shape **unbounded;
	size_t nunbounded, cap_unbounded;
	struct shape **solids;		/* top-level shapes with an interior */
	size_t nsolids, cap_solids;
	struct shape **plain;		/* top-level non-hollow ones without */
	size_t nplain, cap_plain;
	struct shape **own_bvhs;	/* meshes to mesh_bvh_fini */
	size_t nown, cap_own;
	cs_real *extent;		/* by leaf id: see leaf_extent */
	size_t cap_extent;
	uint32_t next_id;
	size_t nleaves;
};

/* The larger of two numbers that are not NaN, without the call that
 * fmax is at -O2. */
static cs_real larger(cs_real a, cs_real b)
{
	return a > b ? a : b;
}

static cs_real largest_abs(struct vec3 a)
{
	return larger(fabs(a.x), larger(fabs(a.y), fabs(a.z)));
}

/* ------------------------------------------------------------- build */

static struct shape *build_shape(struct world *w, const struct sc_object *o,
				 bool no_shadow);

static struct shape *new_shape(struct world *w)
{
	return ARENA_NEW(&w->arena, struct shape);
}

static enum csg_op csg_op_of(enum sc_object_kind k)
{
	switch (k) {
	case OBJ_MERGE: return CSG_MERGE;
	case OBJ_INTERSECTION: return CSG_INTERSECTION;
	case OBJ_DIFFERENCE: return CSG_DIFFERENCE;
	default: return CSG_UNION;
	}
}

static bool is_csg(enum sc_object_kind k)
{
	return k == OBJ_UNION || k == OBJ_MERGE || k == OBJ_INTERSECTION ||
	       k == OBJ_DIFFERENCE;
}

/* A CSG node; NULL when nothing of it is left (an empty union, an
 * intersection with an empty child, a difference of nothing). */
static struct shape *build_csg(struct world *w, const struct sc_object *o,
			       bool no_shadow)
{
	struct shape *s = new_shape(w);
	shape_init_csg(s, csg_op_of(o->kind), o);
	s->no_shadow = no_shadow || o->no_shadow;
	s->u.csg.children = ARENA_ARRAY(&w->arena, struct shape *,
					 o->u.csg.nchildren + 1);
	size_t n = 0;
	for (size_t i = 0; i < o->u.csg.nchildren; i++) {
		struct shape *c = build_shape(w, o->u.csg.children[i],
					      s->no_shadow);
		if (c)
			s->u.csg.children[n++] = c;
		else if (s->u.csg.op == CSG_INTERSECTION ||
			 (s->u.csg.op == CSG_DIFFERENCE && i == 0))
			return NULL;
	}
	s->u.csg.nchildren = n;
	return n > 0 ? s : NULL;
}

/* The magnitude of the numbers a hit point on leaf s is computed from:
 * shape-space points as large as s's shape-space box (or what its kind
 * says: a plane's as its distance from the origin), then M p + T.  A hit's error is
 * relative to this, not to |p|: near the origin on a primitive 1e5
 * across, p is a sum of terms near 1e5 that cancel. */
static cs_real leaf_extent(const struct shape *s)
{
	const struct shape_ops *ops = s->ops;
	cs_real m = 0;
	if (ops->magnitude) {
		m = ops->magnitude(s);
	} else if (ops->bounds) {
		struct aabb b = ops->bounds(s);
		m = larger(largest_abs(b.lo), largest_abs(b.hi));
	}
	if (!s->has_xf)
		return m;
	cs_real e = 0;
	for (int i = 0; i < 3; i++) {
		const cs_real *row = s->xf.fwd.m[i];
		e = fmax(e, fabs(row[3]) +
			    m * (fabs(row[0]) + fabs(row[1]) + fabs(row[2])));
	}
	return e;
}

/* Gives leaf s the next primitive id and records its extent. */
static void add_leaf(struct world *w, struct shape *s)
{
	s->id = w->next_id++;
	CS_GROW(w->extent, w->cap_extent, s->id + 1);
	w->extent[s->id] = leaf_extent(s);
	w->nleaves++;
}

static struct shape *build_unclipped(struct world *w,
				     const struct sc_object *o, bool no_shadow);

/* o's shape, inside a clip node when o is clipped_by something. */
static struct shape *build_shape(struct world *w, const struct sc_object *o,
				 bool no_shadow)
{
	struct shape *s = build_unclipped(w, o, no_shadow);
	if (!s || !o->clip)
		return s;
	struct shape *clip = build_shape(w, o->clip, no_shadow);
	if (!clip)
		return NULL;
	struct shape *node = new_shape(w);
	shape_init_csg(node, CSG_CLIP, o);
	node->no_shadow = s->no_shadow;
	node->u.csg.children = ARENA_ARRAY(&w->arena, struct shape *, 2);
	node->u.csg.children[0] = s;
	node->u.csg.children[1] = clip;
	node->u.csg.nchildren = 2;
	return node;
}

static struct shape *build_unclipped(struct world *w,
				     const struct sc_object *o, bool no_shadow)
{
	if (is_csg(o->kind))
		return build_csg(w, o, no_shadow);
	struct shape *s = new_shape(w);
	const struct sc_kind *k = sc_kind_of(o->kind);
	bool ok;
	if (k && !k->shape->intersect) {
		/* faces with no test of their own: a BVH of its own */
		ok = mesh_bvh_init(s, o, &w->arena);
		if (mesh_bvh_of(s)) {
			CS_GROW(w->own_bvhs, w->cap_own, w->nown + 1);
			w->own_bvhs[w->nown++] = s;
		}
	} else {
		ok = shape_init_primitive(s, o, &w->arena);
	}
	if (!ok)
		return NULL;
	s->no_shadow = no_shadow || o->no_shadow;
	add_leaf(w, s);
	return s;
}

static bool has_interior(const struct shape *s)
{
	if (s->obj->interior)
		return true;
	if (!s->csg)
		return false;
	for (size_t i = 0; i < s->u.csg.nchildren; i++)
		if (has_interior(s->u.csg.children[i]))
			return true;
	return false;
}

static void add_item(struct world *w, struct shape *s)
{
	struct aabb b;
	bool bounded = shape_bounds(s, &b);
	if (bounded && !(b.lo.x <= b.hi.x && b.lo.y <= b.hi.y && b.lo.z <= b.hi.z))
		return;		/* an intersection of disjoint boxes: empty */
	if (bounded) {
		CS_GROW(w->bounded, w->cap_bounded, w->nbounded + 1);
		w->bounded[w->nbounded++] = s;
	} else {
		CS_GROW(w->unbounded, w->cap_unbounded, w->nunbounded + 1);
		w->unbounded[w->nunbounded++] = s;
	}
	if (has_interior(s)) {
		CS_GROW(w->solids, w->cap_solids, w->nsolids + 1);
		w->solids[w->nsolids++] = s;
	} else if (!s->obj->hollow) {
		CS_GROW(w->plain, w->cap_plain, w->nplain + 1);
		w->plain[w->nplain++] = s;
	}
}

static void add_triangle(struct world *w, const struct shape *owner,
			 uint32_t face, const struct vec3 v[3])
{
	size_t cap = w->cap_tris;
	CS_GROW(w->tris, w->cap_tris, w->ntris + 1);
	if (w->cap_tris != cap)
		w->tri_items = cs_realloc(w->tri_items,
					  sizeof *w->tri_items * w->cap_tris);
	struct bvh_tri *t = &w->tri_items[w->ntris];
	float *dst[3] = { t->v0, t->v1, t->v2 };
	for (int k = 0; k < 3; k++) {
		dst[k][0] = (float)v[k].x;
		dst[k][1] = (float)v[k].y;
		dst[k][2] = (float)v[k].z;
	}
	assert(w->ntris < BVH_ID_MASK);
	t->id = (uint32_t)w->ntris | (owner->no_shadow ? BVH_NO_SHADOW : 0);
	w->tris[w->ntris++] = (struct tri_ref){ owner, face };
}

/* A surface of faces (a mesh without inside_vector, a triangle): its
 * faces join the BVH. */
static void flatten_surface(struct world *w, const struct sc_object *o,
			    bool no_shadow)
{
	struct shape *s = new_shape(w);
	if (!shape_init_primitive(s, o, &w->arena))
		return;
	s->no_shadow = no_shadow || o->no_shadow;
	add_leaf(w, s);
	size_t n = s->ops->nfaces(s);
	for (size_t f = 0; f < n; f++) {
		struct vec3 v[3];
		s->ops->face(s, f, v);
		add_triangle(w, s, (uint32_t)f, v);
	}
}

static void flatten(struct world *w, const struct sc_object *o, bool no_shadow)
{
	no_shadow = no_shadow || o->no_shadow;
	if (o->kind == OBJ_UNION && !o->inverse && !o->clip) {
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			flatten(w, o->u.csg.children[i], no_shadow);
		return;
	}
	const struct sc_kind *k = sc_kind_of(o->kind);
	if (k && k->own_item && !k->own_item(o)) {
		flatten_surface(w, o, no_shadow);
		return;
	}
	struct shape *s = build_shape(w, o, no_shadow);
	if (s)
		add_item(w, s);
}

static void build_bvh(struct world *w)
{
	struct aabb *boxes = cs_malloc(sizeof *boxes * (w->nbounded + 1));
	uint32_t *ids = cs_malloc(sizeof *ids * (w->nbounded + 1));
	struct bvh_sphere *spheres = cs_malloc(sizeof *spheres * (w->nbounded + 1));
	assert(w->nbounded < BVH_ID_MASK);
	for (size_t i = 0; i < w->nbounded; i++) {
		shape_bounds(w->bounded[i], &boxes[i]);
		ids[i] = (uint32_t)i | BVH_ITEM_OTHER |
			 (w->bounded[i]->no_shadow ? BVH_NO_SHADOW : 0);
		if (!shape_world_sphere(w->bounded[i], &spheres[i].centre,
					&spheres[i].radius))
			spheres[i].radius = 0;
	}
	w->bvh = bvh_build_spheres(w->tri_items, w->ntris, boxes, ids, spheres,
				   w->nbounded);
	cs_free(boxes);
	cs_free(ids);
	cs_free(spheres);
	cs_free(w->tri_items);
	w->tri_items = NULL;
}

/* Secondary rays leave a surface world_hit_origin's offset away, and the
 * offset grows with the coordinates: 2 units at 1e10 from the origin, the
 * floor's 1e-12 at any scale.  Where it is a visible part of an object,
 * shadows and reflections on it go wrong (issue 18): say so, at the first
 * such object. */
#define PRECISION_WARN_FRACTION 1e-2

static void warn_lost_precision(const struct world *w)
{
	size_t n = 0;
	const struct shape *first = NULL;
	cs_real first_size = 0, first_at = 0, first_offset = 0;
	for (size_t i = 0; i < w->nbounded; i++) {
		const struct shape *s = w->bounded[i];
		struct aabb b;
		shape_bounds(s, &b);
		struct vec3 d = v3_sub(b.hi, b.lo);
		cs_real size = larger(d.x, larger(d.y, d.z));
		cs_real at = larger(largest_abs(b.lo), largest_abs(b.hi));
		cs_real offset = larger(at * OFFSET_RELATIVE, OFFSET_FLOOR);
		if (!(size > 0) || !s->obj || offset <= PRECISION_WARN_FRACTION * size)
			continue;
		if (n++ == 0) {
			first = s;
			first_size = size;
			first_at = at;
			first_offset = offset;
		}
	}
	if (n)
		diag_at(DIAG_WARNING, first->obj->span,
			"this object is %.3g units across at %.3g from the origin, "
			"where rays leaving a surface start %.3g units off it: its "
			"shadows and reflections lose precision (%zu object%s so); "
			"scale the scene up or move it nearer the origin",
			first_size, first_at, first_offset, n, n == 1 ? "" : "s");
}

struct world *world_build(const struct sc_scene *scene,
			  struct world_stats *stats)
{
	double start = clock_now();
	struct world *w = cs_calloc(1, sizeof *w);
	w->scene = scene;
	arena_init(&w->arena);
	for (size_t i = 0; i < scene->nobjects; i++)
		flatten(w, scene->objects[i], false);
	build_bvh(w);
	warn_lost_precision(w);
	if (stats) {
		memset(stats, 0, sizeof *stats);
		stats->nprims = w->nleaves;
		stats->nbounded = w->nbounded;
		stats->nunbounded = w->nunbounded;
		stats->ntriangles = w->ntris;
		stats->bvh_nodes = w->bvh->nnodes;
		stats->bvh_bytes = bvh_bytes(w->bvh);
		for (size_t i = 0; i < w->nown; i++) {
			const struct bvh *b = mesh_bvh_of(w->own_bvhs[i]);
			stats->ntriangles += b->nitems;
			stats->bvh_nodes += b->nnodes;
			stats->bvh_bytes += bvh_bytes(b);
		}
		stats->build_seconds = clock_now() - start;
	}
	return w;
}

void world_free(struct world *w)
{
	if (!w)
		return;
	for (size_t i = 0; i < w->nown; i++)
		mesh_bvh_fini(w->own_bvhs[i]);
	bvh_free(w->bvh);
	cs_free(w->tris);
	cs_free(w->tri_items);
	cs_free(w->bounded);
	cs_free(w->unbounded);
	cs_free(w->solids);
	cs_free(w->plain);
	cs_free(w->own_bvhs);
	cs_free(w->extent);
	arena_fini(&w->arena);
	cs_free(w);
}

struct world *world_build_shape(const struct sc_object *o,
				const struct shape **shape)
{
	struct world *w = cs_malloc(sizeof *w);
	memset(w, 0, sizeof *w);
	arena_init(&w->arena);
	*shape = build_shape(w, o, false);
	return w;
}

bool world_object_inside(const struct sc_object *o, struct vec3 p)
{
	const struct shape *s;
	struct world *w = world_build_shape(o, &s);
	bool in = s && shape_inside(s, p);
	world_free(w);
	return in;
}

/* ----------------------------------------------------------- tracing */

struct trace_ctx {
	const struct world *w;
	struct geom_hit gh;	/* the closest shape hit so far, unfinished */
	const struct shape *shape;	/* the shape it is on */
	uint32_t id;		/* its BVH id (spheres the BVH hits itself) */
};

static bool other_closest(void *ctx, uint32_t id, struct bvh_ray *r)
{
	struct trace_ctx *c = ctx;
	const struct shape *s = c->w->bounded[id & BVH_ID_MASK];
	struct geom_ray gr = { r->org, r->dir, r->tmin, r->tmax };
	struct geom_hit h;
	if (!shape_intersect_local(s, &gr, &h))
		return false;
	c->gh = h;
	c->shape = s;
	c->id = id;
	bvh_ray_set_tmax(r, h.t);
	return true;
}

static bool other_any(void *ctx, uint32_t id, struct bvh_ray *r)
{
	struct trace_ctx *c = ctx;
	const struct shape *s = c->w->bounded[id & BVH_ID_MASK];
	struct geom_ray gr = { r->org, r->dir, r->tmin, r->tmax };
	struct geom_hit h;
	return shape_intersect_local(s, &gr, &h);
}

/* The hit the BVH found on sphere item id by itself at t, made as the
 * shape would for the whole of the ray's range: the same root, as both
 * take the nearer one in range and the BVH's range only shrank to it. */
static void sphere_hit(const struct world *w, const struct ray *ray,
		       uint32_t id, cs_real t, struct trace_ctx *c)
{
	const struct shape *s = w->bounded[id & BVH_ID_MASK];
	shape_world_sphere_hit(s, ray->org, ray->dir, t, &c->gh);
	c->shape = s;
	c->id = id;
}

/* A flattened triangle's hit in world space, as shape_intersect gives;
 * returns its extent (world_hit_origin), that of its own corners. */
static cs_real triangle_hit(const struct world *w, const struct bvh_hit *bh,
			    struct geom_hit *g)
{
	const struct tri_ref *ref = &w->tris[bh->id & BVH_ID_MASK];
	const struct shape *s = ref->owner;
	struct vec3 v[3];
	struct bvh_tri t;
	bvh_item(w->bvh, bh->item, &t);
	bvh_tri_corners(&t, v);
	g->t = bh->t;
	s->ops->face_hit(s, ref->face, v, bh->u, bh->v, g);
	g->face = ref->face;
	g->n = v3_normalize(g->n);
	g->ns = g->ns.x == 0 && g->ns.y == 0 && g->ns.z == 0 ?
		g->n : v3_normalize(g->ns);
	if (s->inverse) {
		g->n = v3_neg(g->n);
		g->ns = v3_neg(g->ns);
	}
	g->leaf = s;
	return larger(largest_abs(v[0]),
		      larger(largest_abs(v[1]), largest_abs(v[2])));
}

/* h from g, finished; the chart is left to world_hit_chart unless it was
 * made already (flattened triangles: chart_leaf NULL). */
static void fill_hit(const struct geom_hit *g, cs_real extent,
		     const struct shape *chart_leaf, struct hit *h)
{
	const struct shape *s = g->leaf;
	h->t = g->t;
	h->p = g->p;
	h->ng = g->n;
	h->ns = g->ns;
	h->obj = s->obj;
	h->texture = s->ops->face_texture ? s->ops->face_texture(s, g->face) :
		s->obj->texture;
	h->interior = s->obj->interior;
	h->prim_id = s->id;
	h->face = g->face;
	h->uv = g->uv;
	h->extent = extent;
	h->chart_leaf = chart_leaf;
	h->chart_local = g->local;
	h->leaf = s;
}

bool world_intersect_nochart(const struct world *w, const struct ray *ray,
			     struct hit *h)
{
	struct trace_ctx c;	/* gh and shape are set with the first hit */
	c.w = w;
	c.id = BVH_EMPTY;
	struct bvh_ray br;
	struct bvh_hit bh;
	bvh_ray_init(&br, ray->org, ray->dir, ray->tmin, ray->tmax);
	bool found = bvh_intersect(w->bvh, &br, &bh, other_closest, &c);
	bool on_triangle = found && !(bh.id & BVH_ITEM_OTHER);
	if (found && !on_triangle && bh.id != c.id)
		sphere_hit(w, ray, bh.id, bh.t, &c);
	cs_real extent = on_triangle ? triangle_hit(w, &bh, &c.gh) : 0;
	struct geom_ray gr = { ray->org, ray->dir, ray->tmin,
			       found ? bh.t : ray->tmax };
	for (size_t i = 0; i < w->nunbounded; i++) {
		struct geom_hit g;
		if (shape_intersect_local(w->unbounded[i], &gr, &g)) {
			c.gh = g;
			c.shape = w->unbounded[i];
			gr.tmax = g.t;
			found = true;
			on_triangle = false;
		}
	}
	if (!found)
		return false;
	if (on_triangle) {
		fill_hit(&c.gh, extent, NULL, h);
		return true;
	}
	shape_hit_finish(c.shape, &c.gh);
	fill_hit(&c.gh, w->extent[c.gh.leaf->id], c.gh.leaf, h);
	return true;
}

void world_hit_chart(struct hit *h)
{
	if (!h->chart_leaf)
		return;
	struct geom_hit g;
	memset(&g, 0, sizeof g);
	g.uv = h->uv;
	g.local = h->chart_local;
	g.face = h->face;
	g.leaf = h->chart_leaf;
	shape_hit_chart(&g);
	h->uv = g.uv;
	h->chart_leaf = NULL;
}

struct vec2 world_hit_uv(const struct hit *h)
{
	struct geom_hit g;
	memset(&g, 0, sizeof g);
	g.p = h->p;
	g.local = h->chart_local;
	g.face = h->face;
	g.leaf = h->leaf;
	return h->leaf ? shape_uv(&g) : (struct vec2){ h->p.x, h->p.y };
}

bool world_intersect(const struct world *w, const struct ray *ray,
		     struct hit *h)
{
	if (!world_intersect_nochart(w, ray, h))
		return false;
	world_hit_chart(h);
	return true;
}

bool world_occluded(const struct world *w, const struct ray *ray)
{
	uint32_t none = WORLD_NO_OCCLUDER;
	return world_occluded_cached(w, ray, &none);
}

bool world_occluded_cached(const struct world *w, const struct ray *ray,
			   uint32_t *cache)
{
	_Static_assert(WORLD_NO_OCCLUDER == BVH_EMPTY, "one 'none'");
	struct trace_ctx c;
	c.w = w;
	struct bvh_ray br;
	bvh_ray_init(&br, ray->org, ray->dir, ray->tmin, ray->tmax);
	if (bvh_occluded_cached(w->bvh, &br, other_any, &c, cache))
		return true;
	struct geom_ray gr = { ray->org, ray->dir, ray->tmin, ray->tmax };
	for (size_t i = 0; i < w->nunbounded; i++) {
		struct geom_hit g;
		if (!w->unbounded[i]->no_shadow &&
		    shape_intersect_local(w->unbounded[i], &gr, &g))
			return true;
	}
	return false;
}

/* ------------------------------------------------- solids around a point */

/* The leaf object whose interior applies at p inside s (s contains p). */
static const struct sc_object *interior_at(const struct shape *s,
					   struct vec3 p)
{
	if (!s->csg)
		return s->obj->interior ? s->obj : NULL;
	if (s->inverse)
		return s->obj->interior ? s->obj : NULL;
	for (size_t i = 0; i < s->u.csg.nchildren; i++) {
		const struct shape *c = s->u.csg.children[i];
		/* a difference's inside is its first child's */
		if (s->u.csg.op == CSG_DIFFERENCE && i > 0)
			break;
		if (shape_inside(c, p)) {
			const struct sc_object *o = interior_at(c, p);
			if (o)
				return o;
		}
	}
	return s->obj->interior ? s->obj : NULL;
}

struct containing {
	const struct sc_object *obj;
	cs_real volume;
};

static int by_volume_desc(const void *a, const void *b)
{
	cs_real va = ((const struct containing *)a)->volume;
	cs_real vb = ((const struct containing *)b)->volume;
	return va < vb ? 1 : va > vb ? -1 : 0;
}

static cs_real bounds_volume(const struct shape *s)
{
	struct aabb b;
	if (!shape_bounds(s, &b))
		return HUGE_VAL;
	struct vec3 e = v3_sub(b.hi, b.lo);
	return e.x * e.y * e.z;
}

size_t world_solids_containing(const struct world *w, struct vec3 p,
			       const struct sc_object **out, size_t max)
{
	/* called per eye ray: the heap only for scenes with many solids */
	struct containing local[32];
	struct containing *found = w->nsolids <= 32 ? local :
		cs_malloc(sizeof *found * w->nsolids);
	size_t n = 0;
	for (size_t i = 0; i < w->nsolids; i++) {
		const struct shape *s = w->solids[i];
		if (!shape_inside(s, p))
			continue;
		const struct sc_object *o = interior_at(s, p);
		if (o)
			found[n++] = (struct containing){ o, bounds_volume(s) };
	}
	/* bigger boxes first: the innermost is last as far as boxes tell */
	qsort(found, n, sizeof *found, by_volume_desc);
	for (size_t i = 0; i < n && i < max; i++)
		out[i] = found[i].obj;
	if (found != local)
		cs_free(found);
	return n;
}

size_t world_plain_solids_containing(const struct world *w, struct vec3 p,
				     const struct sc_object **out, size_t max)
{
	size_t n = 0;
	for (size_t i = 0; i < w->nplain; i++) {
		const struct shape *s = w->plain[i];
		struct aabb b;
		/* POV-Ray asks only objects whose bounds hold p (a disc's
		 * inside is a half-space, its box is flat) */
		if (shape_bounds(s, &b) &&
		    !(p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y &&
		      p.y <= b.hi.y && p.z >= b.lo.z && p.z <= b.hi.z))
			continue;
		if (shape_inside(s, p) && n++ < max)
			out[n - 1] = s->obj;
	}
	return n;
}

/* ------------------------------------------------------ ray origins */

/*
 * Waechter and Binder (A Fast and Robust Method for Avoiding
 * Self-Intersection, Ray Tracing Gems ch. 6) move the point along the
 * normal by a fixed number of ulps of each coordinate, with a small fixed
 * offset near zero where ulps vanish.  Adapted to double: the hit points
 * given here are rebuilt on their surfaces, so their error is a few ulps of
 * the largest number they were computed from: the largest coordinate (not
 * each coordinate: a small coordinate of a point on a rotated plane carries
 * the rounding of the large ones), or the hit's extent where that is
 * larger (a point near the origin on a triangle or a transformed shape
 * 1e5 across is a sum of terms near 1e5 that cancel, and carries their
 * error, some 1e-11, though |p| is tiny).  The offset is 2^20 ulps of that
 * scale (OFFSET_RELATIVE = 2^-32), which leaves a margin of about 10^4
 * over the error and is still far below anything visible.  OFFSET_FLOOR
 * (about 1e-12) only matters for points exact near the origin (on planes
 * through it); it is 1e-8 of a 1e-4-unit scene.  The point also moves as
 * far along the ray: at an edge or corner the normal of one face does
 * nothing for its neighbour (a box's faces meet at right angles), and a
 * point rounded a hair outside that neighbour would meet it again at once,
 * as though the ray entered the solid twice.
 */
static struct vec3 offset_origin(struct vec3 p, struct vec3 ng,
				 struct vec3 dir, cs_real scale)
{
	struct vec3 n = v3_dot(ng, dir) < 0 ? v3_neg(ng) : ng;
	cs_real delta = larger(OFFSET_RELATIVE * scale, OFFSET_FLOOR);
	cs_real len = v3_length(dir);
	return v3_madd(v3_madd(p, n, delta), dir, len > 0 ? delta / len : 0);
}

struct vec3 world_hit_origin(const struct hit *h, struct vec3 dir)
{
	return offset_origin(h->p, h->ng, dir,
			     larger(largest_abs(h->p), h->extent));
}

struct vec3 world_offset_origin(struct vec3 p, struct vec3 ng, struct vec3 dir)
{
	return offset_origin(p, ng, dir, largest_abs(p));
}
