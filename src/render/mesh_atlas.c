/*
 * mesh_atlas.c: growing a mesh's faces into charts and finding a hit's
 * charts.  Vertices at the same position are one (a mesh written as
 * triangles repeats its corners); faces sharing a vertex are neighbours.
 * Charts grow breadth-first from the first face not yet taken, in face
 * order, so the atlas depends on the mesh alone.  The atlases are found
 * from an object pointer through base/table (hash_mix64 of the pointer,
 * a bijection: the hash is the key).
 */
#include "cscene.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "base/table.h"
#include "geom/mesh.h"
#include "render/mesh_atlas.h"
#include "scene/query.h"

/* A face joins a chart when its normal is within acos(CONE_COS) (53
 * degrees) of the seed's: the projection then shortens no length by
 * more than this factor, and a sphere takes about a dozen charts. */
#define CONE_COS 0.6

/* A chart reads back its spill at a face of another chart only where the
 * face turns less than acos(SPILL_COS) from its axis: there the
 * projection is still one to one and the kernel's shape still holds. */
#define SPILL_COS 0.25

#define NO_CHART UINT32_MAX

struct mesh_atlas_frame {
	struct vec3 o, a1, a2, n;	/* origin, chart axes, projection axis */
};

struct mesh_atlas {
	const struct sc_object *obj;
	uint32_t *chart;	/* of each face */
	uint32_t (*near)[MESH_ATLAS_NEAR];	/* NO_CHART-padded */
	struct mesh_atlas_frame *frames;
	size_t nfaces, ncharts;
};

struct mesh_atlases {
	struct mesh_atlas *list;
	size_t n, cap;
	struct table index;	/* object -> index in list */
};

/* ------------------------------------------------------------ building */

struct keyed_vertex {
	struct vec3 p;
	uint32_t i;
};

static int cmp_vertex(const void *a, const void *b)
{
	const struct keyed_vertex *x = a, *y = b;
	if (x->p.x != y->p.x)
		return x->p.x < y->p.x ? -1 : 1;
	if (x->p.y != y->p.y)
		return x->p.y < y->p.y ? -1 : 1;
	if (x->p.z != y->p.z)
		return x->p.z < y->p.z ? -1 : 1;
	return (x->i > y->i) - (x->i < y->i);
}

/* The first vertex at the same position as each vertex (cs_malloc'ed). */
static uint32_t *weld(const struct sc_mesh *m)
{
	size_t n = m->nvertices;
	struct keyed_vertex *k = cs_malloc((n ? n : 1) * sizeof *k);
	for (size_t i = 0; i < n; i++)
		k[i] = (struct keyed_vertex){ m->vertices[i], (uint32_t)i };
	qsort(k, n, sizeof *k, cmp_vertex);
	uint32_t *canon = cs_malloc((n ? n : 1) * sizeof *canon);
	for (size_t i = 0, first = 0; i < n; i++) {
		struct vec3 a = k[i].p, b = k[first].p;
		if (a.x != b.x || a.y != b.y || a.z != b.z)
			first = i;
		canon[k[i].i] = k[first].i;
	}
	cs_free(k);
	return canon;
}

/* The faces around each (welded) vertex, as offsets start[v] .. start[v
 * + 1] into the returned list (both cs_malloc'ed). */
static uint32_t *vertex_faces(const struct sc_mesh *m, const uint32_t *canon,
			      uint32_t **start_out)
{
	uint32_t *start = cs_calloc(m->nvertices + 1, sizeof *start);
	for (size_t f = 0; f < m->nfaces; f++)
		for (int k = 0; k < 3; k++)
			start[canon[m->faces[f][k]] + 1]++;
	for (size_t v = 0; v < m->nvertices; v++)
		start[v + 1] += start[v];
	uint32_t *fill = cs_malloc((m->nvertices + 1) * sizeof *fill);
	memcpy(fill, start, (m->nvertices + 1) * sizeof *fill);
	uint32_t *list = cs_malloc((3 * m->nfaces + 1) * sizeof *list);
	for (size_t f = 0; f < m->nfaces; f++)
		for (int k = 0; k < 3; k++)
			list[fill[canon[m->faces[f][k]]]++] = (uint32_t)f;
	cs_free(fill);
	*start_out = start;
	return list;
}

/* Face f's unit world normal, on the side its smooth normals give (as
 * geom_facet_fill_hit orients it); zero for a face with no area. */
static struct vec3 face_normal(const struct sc_object *o, size_t f)
{
	const struct sc_mesh *m = &o->u.mesh;
	struct vec3 v[3];
	mesh_face_corners(o, f, v);
	struct vec3 n = v3_cross(v3_sub(v[1], v[0]), v3_sub(v[2], v[0]));
	cs_real len = v3_length(n);
	if (!(len > 0))
		return v3(0, 0, 0);
	n = v3_scale(n, 1 / len);
	if (m->normals && m->face_normals) {
		struct vec3 s = v3(0, 0, 0);
		for (int k = 0; k < 3; k++) {
			struct vec3 c = m->normals[m->face_normals[f][k]];
			s = v3_add(s, o->has_xf ? xf_normal(&o->xf, c) : c);
		}
		if (v3_dot(s, n) < 0)
			n = v3_neg(n);
	}
	return n;
}

/* A chart's frame: the plane through p across axis n. */
static struct mesh_atlas_frame make_frame(struct vec3 p, struct vec3 n)
{
	struct vec3 h = fabs(n.x) < fabs(n.y) ?
			(fabs(n.x) < fabs(n.z) ? v3(1, 0, 0) : v3(0, 0, 1)) :
			(fabs(n.y) < fabs(n.z) ? v3(0, 1, 0) : v3(0, 0, 1));
	struct vec3 a1 = v3_normalize(v3_cross(n, h));
	return (struct mesh_atlas_frame){ p, a1, v3_cross(n, a1), n };
}

/* Grows chart c from face seed over the untaken faces around it whose
 * normals stay in the cone, and returns how many it took, listed in
 * queue (room for every face). */
static size_t grow(struct mesh_atlas *a, const struct sc_mesh *m,
		 const uint32_t *canon, const uint32_t *start,
		 const uint32_t *list, const struct vec3 *normal,
		 uint32_t seed, uint32_t c, uint32_t *queue)
{
	size_t head = 0, tail = 0;
	struct vec3 axis = normal[seed];
	a->chart[seed] = c;
	queue[tail++] = seed;
	while (head < tail) {
		uint32_t f = queue[head++];
		for (int k = 0; k < 3; k++) {
			uint32_t v = canon[m->faces[f][k]];
			for (uint32_t e = start[v]; e < start[v + 1]; e++) {
				uint32_t g = list[e];
				if (a->chart[g] != NO_CHART ||
				    v3_dot(normal[g], axis) < CONE_COS)
					continue;
				a->chart[g] = c;
				queue[tail++] = g;
			}
		}
	}
	return tail;
}

/* The projection axis of the n faces of a chart grown around seed's
 * normal: their mean normal where it is no further from any of them
 * than the seed's is.  A chart grown from a face at its edge then looks
 * at its faces from their middle, so its borders are less oblique: where
 * two charts meet, each one's kernels reach over the other's faces at a
 * scale that differs by the change of obliquity across the border (about
 * tan(tilt) times the angle between neighbouring faces), which shows as
 * a faint line. */
static struct vec3 chart_axis(const struct vec3 *normal, const uint32_t *faces,
			      size_t n, struct vec3 seed)
{
	struct vec3 sum = v3(0, 0, 0);
	for (size_t i = 0; i < n; i++)
		sum = v3_add(sum, normal[faces[i]]);
	cs_real len = v3_length(sum);
	if (!(len > 0))
		return seed;
	struct vec3 mean = v3_scale(sum, 1 / len);
	cs_real worst_seed = 1, worst_mean = 1;
	for (size_t i = 0; i < n; i++) {
		worst_seed = fmin(worst_seed, v3_dot(normal[faces[i]], seed));
		worst_mean = fmin(worst_mean, v3_dot(normal[faces[i]], mean));
	}
	return worst_mean >= worst_seed ? mean : seed;
}

/* Adds chart c to near, unless it is own or there already. */
static void add_near(uint32_t near[MESH_ATLAS_NEAR], uint32_t own, uint32_t c)
{
	if (c == own || c == NO_CHART)
		return;
	for (int i = 0; i < MESH_ATLAS_NEAR; i++) {
		if (near[i] == c)
			return;
		if (near[i] == NO_CHART) {
			near[i] = c;
			return;
		}
	}
}

/* The charts near each face: those of the faces sharing a vertex with
 * it, and then theirs (two rings of faces, which a kernel seldom passes
 * on a mesh coarser than the rays). */
static void find_near(struct mesh_atlas *a, const struct sc_mesh *m,
		      const uint32_t *canon, const uint32_t *start,
		      const uint32_t *list)
{
	size_t nf = m->nfaces;
	a->near = cs_malloc((nf ? nf : 1) * sizeof *a->near);
	memset(a->near, 0xff, (nf ? nf : 1) * sizeof *a->near);
	uint32_t (*ring)[MESH_ATLAS_NEAR] = cs_malloc((nf ? nf : 1) *
						      sizeof *ring);
	for (int pass = 0; pass < 2; pass++) {
		memcpy(ring, a->near, (nf ? nf : 1) * sizeof *ring);
		for (size_t f = 0; f < nf; f++)
			for (int k = 0; k < 3; k++) {
				uint32_t v = canon[m->faces[f][k]];
				for (uint32_t e = start[v]; e < start[v + 1]; e++) {
					uint32_t g = list[e];
					add_near(a->near[f], a->chart[f], a->chart[g]);
					for (int i = 0; pass && i < MESH_ATLAS_NEAR; i++)
						add_near(a->near[f], a->chart[f],
							 ring[g][i]);
				}
			}
	}
	cs_free(ring);
}

static void build_atlas(struct mesh_atlas *a, const struct sc_object *o)
{
	const struct sc_mesh *m = &o->u.mesh;
	size_t nf = m->nfaces;
	a->obj = o;
	a->nfaces = nf;
	a->chart = cs_malloc((nf ? nf : 1) * sizeof *a->chart);
	memset(a->chart, 0xff, (nf ? nf : 1) * sizeof *a->chart);
	uint32_t *canon = weld(m), *start;
	uint32_t *list = vertex_faces(m, canon, &start);
	struct vec3 *normal = cs_malloc((nf ? nf : 1) * sizeof *normal);
	for (size_t f = 0; f < nf; f++)
		normal[f] = face_normal(o, f);
	uint32_t *queue = cs_malloc((nf ? nf : 1) * sizeof *queue);
	size_t cap = 0;
	for (size_t f = 0; f < nf; f++) {
		if (a->chart[f] != NO_CHART)
			continue;
		struct vec3 n = normal[f];
		if (n.x == 0 && n.y == 0 && n.z == 0)
			n = v3(0, 0, 1);	/* no area: never hit */
		struct vec3 v[3];
		mesh_face_corners(o, f, v);
		CS_GROW(a->frames, cap, a->ncharts + 1);
		size_t nq = grow(a, m, canon, start, list, normal,
				 (uint32_t)f, (uint32_t)a->ncharts, queue);
		a->frames[a->ncharts] = make_frame(v[0],
						   chart_axis(normal, queue, nq, n));
		a->ncharts++;
	}
	find_near(a, m, canon, start, list);
	cs_free(queue);
	cs_free(normal);
	cs_free(list);
	cs_free(start);
	cs_free(canon);
}

static uint64_t object_hash(const struct sc_object *o)
{
	return hash_mix64((uint64_t)(uintptr_t)o);
}

static void collect(struct mesh_atlases *A, const struct sc_object *o,
		    bool (*skip)(const void *, const struct sc_object *),
		    const void *ctx)
{
	if (sc_is_csg(o)) {
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			collect(A, o->u.csg.children[i], skip, ctx);
		return;
	}
	if (o->kind != OBJ_MESH || !o->u.mesh.nfaces || skip(ctx, o) ||
	    table_insert(&A->index, object_hash(o), NULL, NULL,
			 (uint32_t)A->n) != TABLE_NONE)
		return;
	CS_GROW(A->list, A->cap, A->n + 1);
	memset(&A->list[A->n], 0, sizeof A->list[0]);
	build_atlas(&A->list[A->n++], o);
}

struct mesh_atlases *mesh_atlases_build(const struct sc_scene *scene,
					bool (*skip)(const void *ctx,
						     const struct sc_object *o),
					const void *ctx)
{
	struct mesh_atlases *A = cs_calloc(1, sizeof *A);
	table_init(&A->index);
	for (size_t i = 0; i < scene->nobjects; i++)
		collect(A, scene->objects[i], skip, ctx);
	if (A->n)
		return A;
	mesh_atlases_free(A);
	return NULL;
}

void mesh_atlases_free(struct mesh_atlases *A)
{
	if (!A)
		return;
	for (size_t i = 0; i < A->n; i++) {
		cs_free(A->list[i].chart);
		cs_free(A->list[i].near);
		cs_free(A->list[i].frames);
	}
	cs_free(A->list);
	table_fini(&A->index);
	cs_free(A);
}

/* ------------------------------------------------------------- lookups */

bool mesh_atlas_at(const struct mesh_atlases *A, const struct hit *h, int i,
		   struct mesh_atlas_pos *out)
{
	if (!A || !h->obj || h->obj->kind != OBJ_MESH)
		return false;
	uint32_t k = table_find(&A->index, object_hash(h->obj), NULL, NULL);
	if (k == TABLE_NONE)
		return false;
	const struct mesh_atlas *a = &A->list[k];
	if (h->face >= a->nfaces || i > MESH_ATLAS_NEAR)
		return false;
	uint32_t c = i ? a->near[h->face][i - 1] : a->chart[h->face];
	if (c == NO_CHART)
		return false;
	const struct mesh_atlas_frame *fr = &a->frames[c];
	double cos_g = fabs(v3_dot(h->ng, fr->n));
	if (i && cos_g < SPILL_COS)
		return false;
	/* the chart area per world area jumps at the edges between faces;
	 * the maps hold instead their power per the smooth normal's
	 * projected area, which does not, so that kernels over an edge
	 * blur no step */
	double cos_s = fmax(fabs(v3_dot(h->ns, fr->n)), SPILL_COS);
	out->chart = c;
	out->frame = fr;
	mesh_atlas_project(fr, h->p, &out->u, &out->v);
	out->stretch = 1 / cos_s;
	out->weight = fmax(cos_g, SPILL_COS) / cos_s;
	return true;
}

void mesh_atlas_project(const struct mesh_atlas_frame *fr, struct vec3 p,
			double *u, double *v)
{
	struct vec3 q = v3_sub(p, fr->o);
	*u = v3_dot(q, fr->a1);
	*v = v3_dot(q, fr->a2);
}

/* The shading factor's bound: the faces' normals of a mesh that
 * approximates a smooth surface are near its interpolated ones, and a
 * ray grazing a face must not carry more than a few times its power. */
#define SHADING_MAX 4.0

double mesh_atlas_shading(const struct hit *h, struct vec3 dir)
{
	cs_real cg = v3_dot(dir, h->ng), cs = v3_dot(dir, h->ns);
	if (cs == cg)
		return 1;
	double f = cg != 0 ? cs / cg : 0;	/* 0: the same sides */
	return f > 0 ? fmin(f, SHADING_MAX) : 0;
}

size_t mesh_atlases_ncharts(const struct mesh_atlases *A)
{
	size_t n = 0;
	for (size_t i = 0; A && i < A->n; i++)
		n += A->list[i].ncharts;
	return n;
}

size_t mesh_atlases_bytes(const struct mesh_atlases *A)
{
	if (!A)
		return 0;
	size_t b = sizeof *A + A->cap * sizeof *A->list +
		   A->index.cap * sizeof *A->index.slots;
	for (size_t i = 0; i < A->n; i++)
		b += A->list[i].nfaces * (sizeof *A->list[i].chart +
					  sizeof *A->list[i].near) +
		     A->list[i].ncharts * sizeof *A->list[i].frames;
	return b;
}
