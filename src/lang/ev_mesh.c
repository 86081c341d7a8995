/*
 * ev_mesh.c: the mesh blocks: mesh (triangle blocks, flat and smooth)
 * and mesh2 (vertex_vectors, normal_vectors, texture_list, face_indices,
 * normal_indices, inside_vector), with POV-Ray 3.7's counts and checks.
 * Both forms become one indexed sc_mesh; a mesh's triangles are added
 * while its body runs, and a mesh2 section's entries are read while the
 * section's body runs, so that a long one is never a list of items.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <string.h>

#include "base/hash.h"
#include "base/table.h"
#include "lang/ev.h"

#define CLOSE_EPSILON 1e-10	/* POV-Ray's EPSILON for "same point" */

/* A growable array in the scene arena (old storage is abandoned). */
#define ARENA_PUSH(E, arr, n, cap)                                           \
	do {                                                                  \
		if ((n) == (cap)) {                                           \
			size_t c_ = (cap) ? (cap) * 2 : 16;                   \
			void *v_ = arena_alloc((E)->perm, c_ * sizeof *(arr)); \
			if (n)                                                \
				memcpy(v_, (arr), (n) * sizeof *(arr));       \
			(arr) = v_;                                           \
			(cap) = c_;                                           \
		}                                                             \
		(n)++;                                                        \
	} while (0)

/* The streamed blocks open (E->streamed): meshes being built, and the
 * mesh2 bodies running, whose sections stream. */
struct ev_streamed {
	struct mesh_build *open_meshes;
	struct mesh2_open *mesh2_open;
};

static struct ev_streamed *streamed(struct ev *E)
{
	if (!E->streamed)
		E->streamed = ARENA_NEW(E->perm, struct ev_streamed);
	return E->streamed;
}

/* ------------------------------------------------------------------ mesh */

/* A mesh's vertices, faces and their hash grow on the heap, where
 * realloc moves a big array without copying it, and go to the scene arena
 * at their final size when the mesh is done (heap_done): growing them in
 * the arena would leave every smaller copy behind, three times the mesh.
 * The bytes count in the evaluation's memory budget (E->stream_heap). */
struct mesh_build {
	struct ev *E;
	struct sc_mesh *m;
	size_t vcap, ncap, fcap, tcap, uvcap;
	bool any_smooth, any_texture, any_uv;
	struct table vertex_index;	/* a corner's index in m->vertices */
	struct mesh_build *next_open;	/* open_meshes */
};

static void *heap_grow(struct mesh_build *b, void *arr, size_t cap,
		       size_t new_cap, size_t elem)
{
	b->E->stream_heap += (new_cap - cap) * elem;
	return cs_realloc(arr, new_cap * elem);
}

static uint64_t vertex_hash(struct vec3 v)
{
	uint64_t bits[3];
	memcpy(bits, &v, sizeof bits);
	return hash_mix64(bits[0] ^ hash_mix64(bits[1] ^ hash_mix64(bits[2])));
}

/* A corner looked up in the vertex table: the vertices so far, and it. */
struct vertex_key {
	const struct vec3 *vertices;
	struct vec3 v;
};

static bool same_vertex(const void *key, uint32_t value)
{
	const struct vertex_key *k = key;
	return memcmp(&k->vertices[value], &k->v, sizeof k->v) == 0;
}

/* Corners shared by several triangles are stored once, as POV-Ray does
 * (Mesh_Hash_Vertex); equal means the same bits. */
static uint32_t add_vertex(struct mesh_build *b, struct vec3 v)
{
	struct sc_mesh *m = b->m;
	struct vertex_key key = { m->vertices, v };
	size_t cap = b->vertex_index.cap;
	assert(m->nvertices < TABLE_NONE);
	uint32_t i = table_insert(&b->vertex_index, vertex_hash(v), same_vertex,
				  &key, (uint32_t)m->nvertices);
	b->E->stream_heap += (b->vertex_index.cap - cap) *
			   sizeof *b->vertex_index.slots;
	if (i != TABLE_NONE)
		return i;
	if (m->nvertices == b->vcap) {
		size_t c = b->vcap ? b->vcap * 2 : 16;
		m->vertices = heap_grow(b, m->vertices, b->vcap, c,
					sizeof *m->vertices);
		b->vcap = c;
	}
	m->vertices[m->nvertices++] = v;
	return (uint32_t)(m->nvertices - 1);
}

static uint32_t add_normal(struct mesh_build *b, struct vec3 n)
{
	struct sc_mesh *m = b->m;
	ARENA_PUSH(b->E, m->normals, m->nnormals, b->ncap);
	m->normals[m->nnormals - 1] = n;
	return (uint32_t)(m->nnormals - 1);
}

static int32_t texture_index(struct mesh_build *b, struct sc_texture *t)
{
	struct sc_mesh *m = b->m;
	for (size_t i = 0; i < m->ntextures; i++)
		if (m->textures[i] == t)
			return (int32_t)i;
	ARENA_PUSH(b->E, m->textures, m->ntextures, b->tcap);
	m->textures[m->ntextures - 1] = t;
	return (int32_t)(m->ntextures - 1);
}

/* A per-face array (elem bytes a face) grown from old_cap to b->fcap
 * faces, or made once a face needs it, the i faces before that getting
 * all bits set (UINT32_MAX normal indices, texture -1): a mesh of flat
 * untextured triangles has neither. */
static void *face_array(struct mesh_build *b, void *arr, size_t elem,
			size_t old_cap, bool need, size_t i)
{
	if (!arr && !need)
		return NULL;
	if (arr)
		return old_cap == b->fcap ? arr
					  : heap_grow(b, arr, old_cap, b->fcap, elem);
	void *v = heap_grow(b, NULL, 0, b->fcap, elem);
	memset(v, 0xff, i * elem);
	return v;
}

/* Appends a face; normal and uv indices and texture may be absent
 * (NULL, NULL, -1). */
static void add_face(struct mesh_build *b, const uint32_t v[3],
		     const uint32_t *n, const uint32_t *uv, int32_t tex)
{
	struct sc_mesh *m = b->m;
	size_t cap = b->fcap, i = m->nfaces++;
	if (i == cap) {
		b->fcap = cap ? cap * 2 : 16;
		m->faces = heap_grow(b, m->faces, cap, b->fcap, sizeof *m->faces);
	}
	m->face_normals = face_array(b, m->face_normals, sizeof *m->face_normals,
				     cap, n != NULL, i);
	m->face_texture = face_array(b, m->face_texture, sizeof *m->face_texture,
				     cap, tex >= 0, i);
	m->face_uvs = face_array(b, m->face_uvs, sizeof *m->face_uvs, cap,
				 uv != NULL, i);
	memcpy(m->faces[i], v, sizeof m->faces[i]);
	if (uv)
		memcpy(m->face_uvs[i], uv, sizeof m->face_uvs[i]);
	else if (m->face_uvs)
		m->face_uvs[i][0] = m->face_uvs[i][1] = m->face_uvs[i][2] =
			UINT32_MAX;
	if (n)
		memcpy(m->face_normals[i], n, sizeof m->face_normals[i]);
	else if (m->face_normals)
		m->face_normals[i][0] = m->face_normals[i][1] =
			m->face_normals[i][2] = UINT32_MAX;
	if (m->face_texture)
		m->face_texture[i] = tex;
	b->any_smooth |= n != NULL;
	b->any_texture |= tex >= 0;
	b->any_uv |= uv != NULL;
}

static size_t heap_bytes(const struct mesh_build *b)
{
	const struct sc_mesh *m = b->m;
	size_t face = sizeof *m->faces +
		      (m->face_normals ? sizeof *m->face_normals : 0) +
		      (m->face_texture ? sizeof *m->face_texture : 0) +
		      (m->face_uvs ? sizeof *m->face_uvs : 0);
	return b->vcap * sizeof *m->vertices +
	       b->vertex_index.cap * sizeof *b->vertex_index.slots +
	       b->fcap * face;
}

/* The heap arrays freed: the mesh is done, or given up (an error, or a
 * block nothing used). */
static void heap_free(struct mesh_build *b)
{
	struct sc_mesh *m = b->m;
	b->E->stream_heap -= heap_bytes(b);
	table_fini(&b->vertex_index);
	cs_free(m->vertices);
	cs_free(m->faces);
	cs_free(m->face_normals);
	cs_free(m->face_texture);
	cs_free(m->face_uvs);
	m->vertices = NULL;
	m->faces = NULL;
	m->face_normals = NULL;
	m->face_texture = NULL;
	m->face_uvs = NULL;
	b->vcap = b->fcap = 0;
}

static void *to_arena(struct mesh_build *b, const void *arr, size_t n,
		      size_t elem)
{
	return arr && n ? arena_memdup(b->E->perm, arr, n * elem) : NULL;
}

/* The arrays moved into the scene arena at their size. */
static void heap_done(struct mesh_build *b)
{
	struct sc_mesh *m = b->m;
	struct sc_mesh kept = *m;
	kept.vertices = to_arena(b, m->vertices, m->nvertices,
				 sizeof *m->vertices);
	kept.faces = to_arena(b, m->faces, m->nfaces, sizeof *m->faces);
	kept.face_normals = to_arena(b, m->face_normals, m->nfaces,
				     sizeof *m->face_normals);
	kept.face_texture = to_arena(b, m->face_texture, m->nfaces,
				     sizeof *m->face_texture);
	kept.face_uvs = to_arena(b, m->face_uvs, m->nfaces,
				 sizeof *m->face_uvs);
	heap_free(b);
	*m = kept;
}

/* Flat faces of a mesh that also has smooth ones get their geometric
 * normal, so that every face indexes normals. */
static void fill_flat_normals(struct mesh_build *b)
{
	struct sc_mesh *m = b->m;
	for (size_t i = 0; i < m->nfaces; i++) {
		if (m->face_normals[i][0] != UINT32_MAX)
			continue;
		const uint32_t *f = m->faces[i];
		struct vec3 g = v3_normalize(v3_cross(
			v3_sub(m->vertices[f[1]], m->vertices[f[0]]),
			v3_sub(m->vertices[f[2]], m->vertices[f[0]])));
		uint32_t k = add_normal(b, g);
		m->face_normals[i][0] = m->face_normals[i][1] =
			m->face_normals[i][2] = k;
	}
}

/* Without smooth faces the normal indices go away, and so do the texture
 * indices when no face has its own texture. */
static void finish_mesh(struct mesh_build *b)
{
	struct sc_mesh *m = b->m;
	if (b->any_smooth) {
		fill_flat_normals(b);
	} else {
		m->face_normals = NULL;
		m->normals = NULL;
		m->nnormals = 0;
	}
	if (!b->any_texture)
		m->face_texture = NULL;
	if (!b->any_uv)
		m->face_uvs = NULL;
}

/* uv_vectors <u, v>, <u, v>, <u, v> inside a mesh triangle, after its
 * corners (Parse_Three_UVCoords): false if there are none. */
static bool triangle_uvs(struct mesh_build *b, struct cursor *c,
			 uint32_t uv[3])
{
	const struct item *it = cur_peek(c);
	if (!it || it->kind != IT_KEYWORD || it->kw != KW_UV_VECTORS)
		return false;
	c->i++;
	struct sc_mesh *m = b->m;
	for (int k = 0; k < 3; k++) {
		struct vec2 u = cur_uv(c, "uv vector expected");
		ARENA_PUSH(b->E, m->uvs, m->nuvs, b->uvcap);
		m->uvs[m->nuvs - 1] = u;
		uv[k] = (uint32_t)(m->nuvs - 1);
	}
	return true;
}

/* texture { T } inside a mesh triangle. */
static int32_t triangle_texture(struct mesh_build *b, struct cursor *c)
{
	if (cur_done(c))
		return -1;
	const struct item *it = cur_next(c);
	if (it->kind == IT_BLOCK && it->kw == KW_TEXTURE_LIST)
		ev_unsupported(b->E, it->span, it->frame,
			       "texture_list (three textures) in a mesh triangle");
	if (it->kind != IT_BLOCK || it->kw != KW_TEXTURE)
		cur_unexpected(c, it);
	int32_t t = texture_index(b, ev_texture(b->E, it, NULL));
	if (!cur_done(c))
		cur_unexpected(c, cur_peek(c));
	return t;
}

static void mesh_triangle(struct mesh_build *b, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, b->E, blk, kw_name(blk->kw));
	bool smooth = blk->kw == KW_SMOOTH_TRIANGLE;
	static const char *const corner[3] = { "first corner expected",
		"second corner expected", "third corner expected" };
	uint32_t v[3], n[3];
	for (int i = 0; i < 3; i++) {
		v[i] = add_vertex(b, cur_vector(&c, corner[i]));
		if (!smooth)
			continue;
		struct vec3 nv = cur_vector(&c, "normal expected after the corner");
		if (!(v3_length(nv) > 0))
			ev_error_item(b->E, &c.l->v[c.i - 1],
				      "%s: the normal is zero", c.what);
		n[i] = add_normal(b, v3_normalize(nv));
	}
	uint32_t uv[3];
	bool has_uv = triangle_uvs(b, &c, uv);
	add_face(b, v, smooth ? n : NULL, has_uv ? uv : NULL,
		 triangle_texture(b, &c));
}

static void inside_vector(struct cursor *c, struct sc_mesh *m)
{
	struct vec3 v = cur_vector(c, "inside_vector: vector expected");
	m->has_inside_vector = v3_length(v) > CLOSE_EPSILON;
	m->inside_vector = v3_normalize(v);
}

/* A mesh block's triangles are built as its body emits them (ev_stream);
 * the block's list keeps the rest, read by ev_mesh_params: inside_vector
 * and its vector, and everything from the first item that is neither a
 * triangle nor those on (a triangle there is then unexpected, as it is
 * after the modifiers begin). */
struct mesh_stream {
	struct ev_stream s;	/* first: the stream is the mesh_stream */
	struct mesh_build b;
	struct sc_mesh m;
	bool after_inside;	/* the last item kept was inside_vector */
	bool finished;
};

static bool is_triangle(const struct item *it)
{
	return it->kind == IT_BLOCK && (it->kw == KW_TRIANGLE ||
					it->kw == KW_SMOOTH_TRIANGLE);
}

/* A kept item that holds no pointer (into scratch or anywhere). */
static bool is_plain(const struct item *it)
{
	return it->kind == IT_KEYWORD ||
	       (it->kind == IT_VALUE && (it->val.type == VT_FLOAT ||
					 it->val.type == VT_VECTOR));
}

static bool mesh_take(struct ev *E, struct ev_stream *s, const struct item *it)
{
	(void)E;
	struct mesh_stream *ms = (struct mesh_stream *)s;
	bool after_inside = ms->after_inside;
	ms->after_inside = false;
	if (s->closed)
		return false;
	if (!after_inside && is_triangle(it)) {
		mesh_triangle(&ms->b, it);
		return true;
	}
	ms->after_inside = !after_inside && it->kind == IT_KEYWORD &&
			   it->kw == KW_INSIDE_VECTOR;
	s->closed = !ms->after_inside && !(after_inside && is_plain(it));
	return false;
}

static struct ev_stream *mesh_stream(struct ev *E, struct arena *keep)
{
	struct mesh_stream *ms = ARENA_NEW(keep, struct mesh_stream);
	struct ev_streamed *st = streamed(E);
	ms->s.take = mesh_take;
	ms->s.keep = keep;
	ms->b.E = E;
	ms->b.m = &ms->m;
	table_init(&ms->b.vertex_index);
	ms->b.next_open = st->open_meshes;
	st->open_meshes = &ms->b;
	return &ms->s;
}

void ev_stream_drop_open(struct ev *E)
{
	struct ev_streamed *st = E->streamed;
	if (!st)
		return;
	st->mesh2_open = NULL;
	for (struct mesh_build *b = st->open_meshes; b; b = b->next_open)
		heap_free(b);
	st->open_meshes = NULL;
}

static void close_mesh(struct mesh_build *b)
{
	struct mesh_build **p = &b->E->streamed->open_meshes;
	while (*p != b)
		p = &(*p)->next_open;
	*p = b->next_open;
	finish_mesh(b);
	heap_done(b);
}

static void ev_mesh_params(struct cursor *c, struct ev_object *o)
{
	struct mesh_stream *ms = (struct mesh_stream *)c->l->stream;
	struct sc_mesh *m = &o->o.u.mesh;
	while (!cur_done(c)) {
		const struct item *it = cur_peek(c);
		if (it->kind != IT_KEYWORD || it->kw != KW_INSIDE_VECTOR)
			break;
		c->i++;
		inside_vector(c, &ms->m);
	}
	if (!ms->m.nfaces)
		cur_missing(c, "no triangles in the mesh");
	if (!ms->finished)
		close_mesh(&ms->b);
	ms->finished = true;
	*m = ms->m;
}

/* ----------------------------------------------------------------- mesh2 */

/* A mesh2 section (vertex_vectors, normal_vectors, uv_vectors,
 * face_indices, normal_indices, uv_indices) is read one item at a time, so that its entries can be
 * used up as its body emits them (a stream on the section's list) and a
 * mesh2 of 10^7 faces is never a list of items.  The stream takes only
 * items that read without an error; from the first other one on it keeps
 * them, and ev_mesh2_params reads those with the same code when the
 * sections are read in order, so every error is the one, and at the place,
 * that reading the whole list would give.  Entries grow in arena (the
 * stream's keep, or scratch) and are copied to the scene arena at their
 * size. */
struct mesh2_section {
	struct ev_stream s;	/* first: the stream is the mesh2_section */
	const struct item *blk;
	struct arena *arena;
	bool have_count, after_face, after_texture;
	size_t n, i;		/* announced, read */
	size_t items;		/* items read after the count */
	size_t ntextures;	/* streamed face_indices: the texture_list's */
	struct vec3 *vec;
	uint32_t (*idx)[3];
	int32_t *tex;
	size_t cap;
};

/* The mesh2 bodies running: a section directly in one (at depth) streams. */
struct mesh2_open {
	int depth;
	size_t ntextures;
	struct mesh2_open *prev;
};

static void *arena_grow(struct arena *a, void *arr, size_t n, size_t cap,
			size_t elem)
{
	void *v = arena_alloc(a, cap * elem);
	if (n)
		memcpy(v, arr, n * elem);
	return v;
}

/* Sections of vectors (uv vectors are kept with z = 0), the others of
 * index triples. */
static bool is_vector_section(enum kw k)
{
	return k == KW_VERTEX_VECTORS || k == KW_NORMAL_VECTORS ||
	       k == KW_UV_VECTORS;
}

static void section_grow(struct mesh2_section *st)
{
	if (st->i < st->cap)
		return;
	size_t c = st->cap ? st->cap * 2 : 16;
	if (is_vector_section(st->blk->kw))
		st->vec = arena_grow(st->arena, st->vec, st->i, c, sizeof *st->vec);
	else
		st->idx = arena_grow(st->arena, st->idx, st->i, c, sizeof *st->idx);
	if (st->blk->kw == KW_FACE_INDICES)
		st->tex = arena_grow(st->arena, st->tex, st->i, c, sizeof *st->tex);
	st->cap = c;
}

/* "N, entries...": the count the block announces. */
static void section_count(struct mesh2_section *st, struct cursor *c)
{
	const struct item *it = cur_peek(c);
	int n = cur_int(c, "the number of entries expected");
	if (n < 0)
		ev_error_item(c->E, it, "%s: a negative count", c->what);
	st->n = (size_t)n;
	st->have_count = true;
}

static void index_triple(struct cursor *c, uint32_t out[3])
{
	const struct item *it = cur_peek(c);
	struct vec3 v = cur_vector(c, "<a, b, c> indices expected");
	double f[3] = { v.x, v.y, v.z };
	for (int i = 0; i < 3; i++) {
		if (!(f[i] >= 0 && f[i] < 4294967295.0))
			ev_error_item(c->E, it, f[i] < 0 ? "%s: index %g is "
				      "negative" : "%s: index %g is too large",
				      c->what, f[i]);
		out[i] = (uint32_t)f[i];
	}
}

/* face_indices { N, <a,b,c> [, texture index], ... }: the texture index
 * of the face before, if the item is one. */
static bool face_texture_index(struct mesh2_section *st, struct cursor *c)
{
	if (!(st->after_face || st->after_texture) || !cur_at_float(c))
		return false;
	const struct item *t = cur_peek(c);
	if (st->after_texture)
		ev_unsupported(c->E, t->span, t->frame,
			       "three textures per mesh2 face");
	double f = cur_float(c, "texture index");
	if (!(f >= 0 && f < (double)st->ntextures))
		ev_error_item(c->E, t, "face_indices: texture index %g is "
			      "not in the texture_list", f);
	st->tex[st->i - 1] = (int32_t)f;
	st->after_face = false;
	st->after_texture = true;
	return true;
}

/* Reads the item at c. */
static void section_item(struct mesh2_section *st, struct cursor *c)
{
	if (!st->have_count) {
		section_count(st, c);
		return;
	}
	st->items++;
	enum kw k = st->blk->kw;
	if (k == KW_FACE_INDICES && face_texture_index(st, c))
		return;
	if (st->i == st->n)
		ev_error_item(c->E, cur_peek(c), "%s: more than the %zu entries "
			      "announced", c->what, st->n);
	section_grow(st);
	if (k == KW_UV_VECTORS) {
		struct vec2 uv = cur_uv(c, "uv vector expected");
		st->vec[st->i] = v3(uv.x, uv.y, 0);
	} else if (k == KW_VERTEX_VECTORS || k == KW_NORMAL_VECTORS) {
		struct vec3 v = cur_vector(c, "vector expected");
		if (k == KW_NORMAL_VECTORS)
			v = v3_length(v) > 0 ? v3_normalize(v) : v3(1, 0, 0);
		st->vec[st->i] = v;
	} else {
		index_triple(c, st->idx[st->i]);
	}
	if (k == KW_FACE_INDICES) {
		st->tex[st->i] = -1;
		st->after_face = true;
		st->after_texture = false;
	}
	st->i++;
}

static bool is_index(double f)
{
	return f >= 0 && f < 4294967295.0;
}

/* Whether section_item reads it without an error. */
static bool reads_cleanly(const struct mesh2_section *st, const struct item *it)
{
	if (it->kind != IT_VALUE)
		return false;
	const struct value *v = &it->val;
	bool fl = v->type == VT_FLOAT;
	if (!fl && (v->type != VT_VECTOR || v->n > 3))
		return false;
	if (!st->have_count)
		return fl && v->u.f >= 0 && v->u.f < 2147483648.0;
	enum kw k = st->blk->kw;
	if (k == KW_FACE_INDICES && fl && (st->after_face || st->after_texture))
		return st->after_face && v->u.f >= 0 &&
		       v->u.f < (double)st->ntextures;
	if (st->i == st->n)
		return false;
	if (k == KW_UV_VECTORS)
		return fl || v->n == 2;
	if (k == KW_VERTEX_VECTORS || k == KW_NORMAL_VECTORS)
		return true;
	for (int i = 0; i < 3; i++)
		if (!is_index(fl ? v->u.f : v->u.v[i]))
			return false;
	return true;
}

static bool section_take(struct ev *E, struct ev_stream *s,
			 const struct item *it)
{
	struct mesh2_section *st = (struct mesh2_section *)s;
	if (s->closed || !reads_cleanly(st, it)) {
		s->closed = true;
		return false;
	}
	struct item_list one = { .v = (struct item *)it, .n = 1 };
	struct cursor c = { E, st->blk, &one, 0, kw_name(st->blk->kw) };
	section_item(st, &c);
	return true;
}

static bool is_section(enum kw k)
{
	return is_vector_section(k) || k == KW_FACE_INDICES ||
	       k == KW_NORMAL_INDICES || k == KW_UV_INDICES;
}

/* A mesh2 body runs between enter and leave. */
void ev_stream_enter(struct ev *E, enum kw k)
{
	if (k != KW_MESH2)
		return;
	struct ev_streamed *st = streamed(E);
	struct mesh2_open *o = ARENA_NEW(&E->scratch, struct mesh2_open);
	o->depth = E->collecting + 1;	/* run_nested's */
	o->prev = st->mesh2_open;
	st->mesh2_open = o;
}

void ev_stream_leave(struct ev *E, enum kw k)
{
	if (k == KW_MESH2)
		E->streamed->mesh2_open = E->streamed->mesh2_open->prev;
}

/* The mesh2 body whose section this is, or NULL. */
static struct mesh2_open *mesh2_body(const struct ev *E)
{
	struct mesh2_open *o = E->streamed ? E->streamed->mesh2_open : NULL;
	return o && E->collecting == o->depth ? o : NULL;
}

/* A mesh's body, and the sections of a mesh2's. */
bool ev_streams(const struct ev *E, enum kw k)
{
	return k == KW_MESH || ev_csg_streams(E, k) ||
	       (is_section(k) && mesh2_body(E));
}

/* A texture_list's count, when it reads cleanly (if not, reading it
 * later fails before face_indices). */
void ev_stream_block_done(struct ev *E, const struct item *blk)
{
	struct mesh2_open *o = mesh2_body(E);
	if (!o || blk->kind != IT_BLOCK || blk->kw != KW_TEXTURE_LIST)
		return;
	const struct item_list *l = blk->list;
	bool ok = l->n && l->v[0].kind == IT_VALUE &&
		  l->v[0].val.type == VT_FLOAT && l->v[0].val.u.f >= 0 &&
		  l->v[0].val.u.f < 2147483648.0;
	o->ntextures = ok ? (size_t)(int)l->v[0].val.u.f : 0;
}

static struct mesh2_section *section_new(struct arena *a, const struct item *blk)
{
	struct mesh2_section *st = ARENA_NEW(a, struct mesh2_section);
	st->blk = blk;
	st->arena = a;
	return st;
}

static struct ev_stream *section_stream(struct ev *E, const struct item *blk,
					struct arena *keep)
{
	struct mesh2_section *st = section_new(keep, blk);
	st->ntextures = mesh2_body(E)->ntextures;
	st->s.take = section_take;
	st->s.keep = keep;
	return &st->s;
}

struct ev_stream *ev_stream_new(struct ev *E, const struct item *blk,
				struct arena *keep)
{
	if (ev_csg_streams(E, blk->kw))
		return ev_csg_stream_new(E, blk, keep);
	return blk->kw == KW_MESH ? mesh_stream(E, keep)
				  : section_stream(E, blk, keep);
}

struct mesh2_parts {
	struct vec3 *vertices, *normals, *uvs;
	size_t nvertices, nnormals, nuvs;
	struct sc_texture **textures;
	size_t ntextures;
	uint32_t (*faces)[3], (*normal_faces)[3];
	int32_t *face_texture;
	uint32_t (*uv_faces)[3];
	size_t nfaces, nnormal_faces, nuv_faces;
	const struct item *faces_blk, *normals_blk, *uvs_blk;
};

/* The rest of a section read (all of it, if it did not stream), with
 * the checks of the whole: the count against the items there are first. */
static struct mesh2_section *section_finish(struct ev *E, const struct item *blk,
					    size_t ntextures)
{
	struct mesh2_section *st = (struct mesh2_section *)blk->list->stream;
	if (!st) {
		st = section_new(&E->scratch, blk);
		st->ntextures = ntextures;
	}
	struct cursor c;
	cur_init(&c, E, blk, kw_name(blk->kw));
	if (!st->have_count)
		section_item(st, &c);
	if (st->n > st->items + (c.l->n - c.i))
		cur_missing(&c, "fewer entries than announced");
	st->ntextures = ntextures;
	while (!cur_done(&c))
		section_item(st, &c);
	if (st->i < st->n)
		cur_missing(&c, blk->kw == KW_FACE_INDICES
					? "fewer faces than announced"
					: "fewer entries than announced");
	return st;
}

static void *section_copy(struct ev *E, const void *arr, size_t n, size_t elem)
{
	return arena_memdup(E->perm, arr ? arr : "", n ? n * elem : 1);
}

static struct vec3 *vector_section(struct ev *E, const struct item *blk,
				   size_t *count)
{
	struct mesh2_section *st = section_finish(E, blk, 0);
	*count = st->n;
	return section_copy(E, st->vec, st->n, sizeof *st->vec);
}

static struct sc_texture **texture_section(struct ev *E, const struct item *blk,
					   size_t *count)
{
	struct cursor c;
	cur_init(&c, E, blk, "texture_list");
	struct mesh2_section st = { .blk = blk };
	section_count(&st, &c);
	size_t n = st.n;
	/* the entries are all items by now: no count may allocate beyond them */
	if (n > c.l->n - c.i)
		cur_missing(&c, "fewer entries than announced");
	struct sc_texture **t = ARENA_ARRAY(E->perm, struct sc_texture *,
					    n ? n : 1);
	for (size_t i = 0; i < n; i++)
		t[i] = ev_texture(E, cur_block(&c, KW_TEXTURE,
					       "texture { } expected"), NULL);
	if (!cur_done(&c))
		ev_error_item(E, cur_peek(&c), "%s: more than the %zu entries "
			      "announced", c.what, n);
	*count = n;
	return t;
}

static void face_section(struct ev *E, const struct item *blk,
			 struct mesh2_parts *p)
{
	struct mesh2_section *st = section_finish(E, blk, p->ntextures);
	p->faces = section_copy(E, st->idx, st->n, sizeof *st->idx);
	p->face_texture = section_copy(E, st->tex, st->n, sizeof *st->tex);
	p->nfaces = st->n;
	p->faces_blk = blk;
}

static void normal_index_section(struct ev *E, const struct item *blk,
				 struct mesh2_parts *p)
{
	struct mesh2_section *st = section_finish(E, blk, 0);
	p->normal_faces = section_copy(E, st->idx, st->n, sizeof *st->idx);
	p->nnormal_faces = st->n;
	p->normals_blk = blk;
}

static void uv_index_section(struct ev *E, const struct item *blk,
			     struct mesh2_parts *p)
{
	struct mesh2_section *st = section_finish(E, blk, 0);
	p->uv_faces = section_copy(E, st->idx, st->n, sizeof *st->idx);
	p->nuv_faces = st->n;
	p->uvs_blk = blk;
}

/* One section of a mesh2, consumed from c; false when the next item is
 * not one (the object's modifiers begin). */
static bool mesh2_section(struct cursor *c, struct mesh2_parts *p,
			  struct sc_mesh *m)
{
	struct ev *E = c->E;
	const struct item *it = cur_peek(c);
	if (it->kind == IT_KEYWORD && it->kw == KW_INSIDE_VECTOR) {
		c->i++;
		inside_vector(c, m);
		return true;
	}
	if (it->kind != IT_BLOCK)
		return false;
	switch (it->kw) {
	case KW_VERTEX_VECTORS:
		p->vertices = vector_section(E, it, &p->nvertices);
		break;
	case KW_NORMAL_VECTORS:
		p->normals = vector_section(E, it, &p->nnormals);
		break;
	case KW_TEXTURE_LIST:
		p->textures = texture_section(E, it, &p->ntextures);
		break;
	case KW_FACE_INDICES:
		face_section(E, it, p);
		break;
	case KW_NORMAL_INDICES:
		normal_index_section(E, it, p);
		break;
	case KW_UV_VECTORS:
		p->uvs = vector_section(E, it, &p->nuvs);
		break;
	case KW_UV_INDICES:
		uv_index_section(E, it, p);
		break;
	default:
		return false;
	}
	c->i++;
	return true;
}

static void check_indices(struct ev *E, const struct item *blk,
			  uint32_t (*f)[3], size_t n, size_t limit,
			  const char *what)
{
	for (size_t i = 0; i < n; i++)
		for (int k = 0; k < 3; k++)
			if (f[i][k] >= limit)
				ev_error_item(E, blk, "%s: index %u of entry %zu is "
					      "out of range (%zu %s)",
					      kw_name(blk->kw), f[i][k], i,
					      limit, what);
}

/* mesh2 normals: normal_indices for the first faces (the rest flat), or
 * the face indices themselves when there are as many normals as
 * vertices (POV-Ray's rule). */
static void mesh2_normals(struct ev *E, struct cursor *c, struct mesh2_parts *p,
			  struct sc_mesh *m)
{
	if (!p->normal_faces && p->nnormals) {
		if (p->nnormals != p->nvertices)
			cur_missing(c, "normal_indices expected (there are not "
				    "as many normals as vertices)");
		p->normal_faces = p->faces;
		p->nnormal_faces = p->nfaces;
	}
	if (p->nnormal_faces > p->nfaces)
		ev_error_item(E, p->normals_blk, "normal_indices: more entries "
			      "than faces");
	if (!p->nnormal_faces)
		return;
	check_indices(E, p->normals_blk ? p->normals_blk : p->faces_blk,
		      p->normal_faces, p->nnormal_faces, p->nnormals, "normals");
	struct mesh_build b = { .E = E, .m = m };
	m->normals = ARENA_ARRAY(E->perm, struct vec3, p->nnormals);
	memcpy(m->normals, p->normals, p->nnormals * sizeof *m->normals);
	m->nnormals = b.ncap = p->nnormals;
	m->face_normals = arena_alloc(E->perm, (p->nfaces) * sizeof(uint32_t[3]));
	for (size_t i = 0; i < p->nfaces; i++)
		for (int k = 0; k < 3; k++)
			m->face_normals[i][k] = i < p->nnormal_faces
							? p->normal_faces[i][k]
							: UINT32_MAX;
	fill_flat_normals(&b);
}

/* mesh2 uv coordinates: uv_indices, one entry a face, or the face
 * indices themselves when there are as many uv vectors as vertices, or
 * <0, 0> everywhere when there are none or one (POV-Ray's rules). */
static void mesh2_uvs(struct ev *E, struct cursor *c, struct mesh2_parts *p,
		      struct sc_mesh *m)
{
	if (p->uv_faces) {
		if (p->nuv_faces != p->nfaces)
			ev_error_item(E, p->uvs_blk, "uv_indices: one entry a "
				      "face expected (%zu faces, %zu entries)",
				      p->nfaces, p->nuv_faces);
		check_indices(E, p->uvs_blk, p->uv_faces, p->nuv_faces,
			      p->nuvs, "uv vectors");
	} else if (p->nuvs == p->nvertices) {
		p->uv_faces = p->faces;
	} else if (p->nuvs > 1) {
		cur_missing(c, "uv_indices expected (there are not as many "
			    "uv vectors as vertices)");
	}
	if (!p->uv_faces)
		return;
	m->uvs = ARENA_ARRAY(E->perm, struct vec2, p->nuvs);
	for (size_t i = 0; i < p->nuvs; i++)
		m->uvs[i] = (struct vec2){ p->uvs[i].x, p->uvs[i].y };
	m->nuvs = p->nuvs;
	m->face_uvs = p->uv_faces;
}

static void ev_mesh2_params(struct cursor *c, struct ev_object *o)
{
	struct mesh2_parts p;
	memset(&p, 0, sizeof p);
	struct sc_mesh *m = &o->o.u.mesh;
	while (!cur_done(c) && mesh2_section(c, &p, m))
		;
	if (!p.vertices)
		cur_missing(c, "vertex_vectors expected");
	if (!p.faces)
		cur_missing(c, "face_indices expected");
	check_indices(c->E, p.faces_blk, p.faces, p.nfaces, p.nvertices,
		      "vertices");
	m->vertices = p.vertices;
	m->nvertices = p.nvertices;
	m->faces = p.faces;
	m->nfaces = p.nfaces;
	m->textures = p.textures;
	m->ntextures = p.ntextures;
	m->face_texture = p.face_texture;
	bool textured = false;
	for (size_t i = 0; i < p.nfaces; i++)
		textured |= p.face_texture[i] >= 0;
	if (!textured)
		m->face_texture = NULL;
	mesh2_normals(c->E, c, &p, m);
	mesh2_uvs(c->E, c, &p, m);
}

/* mesh { MESH_IDENT modifiers } and mesh2 { ... } (POV-Ray's
 * Parse_Object_Id): a copy of the declared mesh, whose modifiers follow;
 * false when the block does not start with an object identifier.  A mesh
 * block's stream, which built nothing, is given up. */
static bool mesh_from_identifier(struct cursor *c, struct ev_object *o,
				 enum kw k)
{
	const struct item *it = cur_peek(c);
	if (!it || it->kind != IT_VALUE || it->val.type != VT_OBJECT)
		return false;
	const struct ev_object *src = it->val.u.p;
	if (src->o.kind != OBJ_MESH)
		ev_error_item(c->E, it, "%s: a mesh identifier or the mesh's "
			      "entries expected, found %s", c->what,
			      ev_describe(c->E, it));
	c->i++;
	struct mesh_stream *ms = (struct mesh_stream *)c->l->stream;
	if (k == KW_MESH && ms && !ms->finished) {
		close_mesh(&ms->b);
		ms->finished = true;
	}
	struct cs_span span = o->o.span;
	*o = *src;
	o->o.span = span;
	return true;
}

void ev_stream_kind_params(struct cursor *c, struct ev_object *o, enum kw k)
{
	assert(k == KW_MESH || k == KW_MESH2 || k == KW_BLOB);
	if (k == KW_BLOB)
		ev_blob_params(c, o);
	else if (mesh_from_identifier(c, o, k))
		return;
	else if (k == KW_MESH)
		ev_mesh_params(c, o);
	else
		ev_mesh2_params(c, o);
}
