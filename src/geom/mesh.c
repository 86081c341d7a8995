/*
 * mesh.c: POV-Ray's mesh and mesh2 (one indexed form in the scene).  The
 * triangles live as float corners (what a BVH stores; a hit point is
 * rebuilt from those same corners so it lies on the surface that was
 * intersected).  Most meshes are flattened into the world's BVH by
 * accel/world.c; a mesh that is a solid (inside_vector given), a CSG
 * child, or small and far from the origin gets a BVH of its own from
 * accel/mesh_bvh.c, because its inside test and CSG need all of its hits
 * along a ray (see there for far meshes and the inside rule).
 */
#include "cscene.h"

#include <inttypes.h>
#include <math.h>

#include "geom/geom.h"
#include "geom/mesh.h"

/* ------------------------------------------------------------ scene */

/* Its block is read by the evaluator (ev_mesh.c), as its entries
 * stream; these are its words for the block schema. */
static const struct sc_kind_word mesh_words[] = {
	{ "triangle", SC_WORD_BLOCK, "Mesh" },
	{ "smooth_triangle", SC_WORD_BLOCK, "Mesh" },
	{ "inside_vector", SC_WORD_VECTOR, "Solid Mesh" },
};

static const struct sc_kind_word mesh2_words[] = {
	{ "vertex_vectors", SC_WORD_BLOCK, "Mesh2" },
	{ "normal_vectors", SC_WORD_BLOCK, "Mesh2" },
	{ "texture_list", SC_WORD_BLOCK, "Mesh2" },
	{ "face_indices", SC_WORD_BLOCK, "Mesh2" },
	{ "normal_indices", SC_WORD_BLOCK, "Mesh2" },
	{ "uv_vectors", SC_WORD_BLOCK, "Mesh2" },
	{ "uv_indices", SC_WORD_BLOCK, "Mesh2" },
	{ "inside_vector", SC_WORD_VECTOR, "Mesh2" },
};

#define WORDS(a) .words = (a), .nwords = sizeof (a) / sizeof (a)[0]

static bool mesh_extent(const struct sc_object *o, struct aabb *out)
{
	*out = geom_points_box(o->u.mesh.vertices, o->u.mesh.nvertices);
	return true;
}

static void mesh_dump(struct sc_writer *w, const struct sc_object *o)
{
	const struct sc_mesh *m = &o->u.mesh;
	sc_write(w, "vertices %zu normals %zu faces %zu textures %zu",
		 m->nvertices, m->nnormals, m->nfaces, m->ntextures);
	w->end_line(w);
	if (m->has_inside_vector) {
		w->text(w, "inside_vector ");
		w->vec3(w, m->inside_vector);
		w->end_line(w);
	}
	for (size_t i = 0; i < m->nvertices; i++) {
		w->text(w, "v ");
		w->vec3(w, m->vertices[i]);
		w->end_line(w);
	}
	for (size_t i = 0; i < m->nnormals; i++) {
		w->text(w, "n ");
		w->vec3(w, m->normals[i]);
		w->end_line(w);
	}
	for (size_t i = 0; i < m->nuvs; i++) {
		w->text(w, "uv ");
		w->vec2(w, m->uvs[i]);
		w->end_line(w);
	}
	for (size_t i = 0; i < m->nfaces; i++) {
		sc_write(w, "f %u %u %u", m->faces[i][0], m->faces[i][1],
			 m->faces[i][2]);
		if (m->face_normals)
			sc_write(w, " normals %u %u %u", m->face_normals[i][0],
				 m->face_normals[i][1], m->face_normals[i][2]);
		if (m->face_uvs)
			sc_write(w, " uvs %" PRIu32 " %" PRIu32 " %" PRIu32,
				 m->face_uvs[i][0], m->face_uvs[i][1],
				 m->face_uvs[i][2]);
		if (m->face_texture)
			sc_write(w, " texture %d", (int)m->face_texture[i]);
		w->end_line(w);
	}
	for (size_t i = 0; i < m->ntextures; i++) {
		sc_write(w, "face texture %zu", i);
		w->end_line(w);
		w->nest(w, 1);
		w->texture(w, m->textures[i], &o->xf);
		w->nest(w, -1);
	}
}

static void write_vectors(struct sc_writer *w, const char *word,
			  const struct vec3 *v, size_t n)
{
	sc_write(w, "%s {", word);
	w->end_line(w);
	w->nest(w, 1);
	sc_write(w, "%zu,", n);
	w->end_line(w);
	for (size_t i = 0; i < n; i++) {
		w->vec3(w, v[i]);
		w->text(w, i + 1 < n ? "," : "");
		w->end_line(w);
	}
	w->nest(w, -1);
	w->text(w, "}");
	w->end_line(w);
}

/* uv_vectors, with an entry <0, 0> after the given ones for the faces
 * without (write_uv_indices). */
static void write_uv_vectors(struct sc_writer *w, const struct sc_mesh *m)
{
	sc_write(w, "uv_vectors {");
	w->end_line(w);
	w->nest(w, 1);
	sc_write(w, "%zu,", m->nuvs + 1);
	w->end_line(w);
	for (size_t i = 0; i < m->nuvs; i++) {
		w->vec2(w, m->uvs[i]);
		w->text(w, ",");
		w->end_line(w);
	}
	w->vec2(w, (struct vec2){ 0, 0 });
	w->end_line(w);
	w->nest(w, -1);
	w->text(w, "}");
	w->end_line(w);
}

/* uv_indices, one entry a face (which POV-Ray reads after face_indices). */
static void write_uv_indices(struct sc_writer *w, const struct sc_mesh *m)
{
	sc_write(w, "uv_indices {");
	w->end_line(w);
	w->nest(w, 1);
	sc_write(w, "%zu,", m->nfaces);
	w->end_line(w);
	for (size_t i = 0; i < m->nfaces; i++) {
		uint32_t k[3];
		for (int c = 0; c < 3; c++)
			k[c] = m->face_uvs[i][c] < m->nuvs ? m->face_uvs[i][c]
							   : (uint32_t)m->nuvs;
		sc_write(w, "<%" PRIu32 ", %" PRIu32 ", %" PRIu32 ">%s", k[0],
			 k[1], k[2], i + 1 < m->nfaces ? "," : "");
		w->end_line(w);
	}
	w->nest(w, -1);
	w->text(w, "}");
	w->end_line(w);
}

static void write_indices(struct sc_writer *w, const char *word,
			  const uint32_t (*idx)[3], size_t n,
			  const int32_t *tex)
{
	sc_write(w, "%s {", word);
	w->end_line(w);
	w->nest(w, 1);
	sc_write(w, "%zu,", n);
	w->end_line(w);
	for (size_t i = 0; i < n; i++) {
		sc_write(w, "<%" PRIu32 ", %" PRIu32 ", %" PRIu32 ">",
			 idx[i][0], idx[i][1], idx[i][2]);
		if (tex && tex[i] >= 0)
			sc_write(w, ", %" PRId32, tex[i]);
		w->text(w, i + 1 < n ? "," : "");
		w->end_line(w);
	}
	w->nest(w, -1);
	w->text(w, "}");
	w->end_line(w);
}

/* mesh2's blocks.  Without normal indices, normals given per vertex go
 * with the face indices, as in POV-Ray. */
static void mesh_export(struct sc_writer *w, const struct sc_object *o)
{
	const struct sc_mesh *m = &o->u.mesh;
	bool smooth = m->normals && (m->face_normals || m->nnormals == m->nvertices);
	w->text(w, "mesh2 {");
	w->end_line(w);
	w->nest(w, 1);
	write_vectors(w, "vertex_vectors", m->vertices, m->nvertices);
	if (smooth)
		write_vectors(w, "normal_vectors", m->normals, m->nnormals);
	if (m->face_uvs)
		write_uv_vectors(w, m);
	if (m->ntextures > 0) {
		w->text(w, "texture_list {");
		w->end_line(w);
		w->nest(w, 1);
		sc_write(w, "%zu,", m->ntextures);
		w->end_line(w);
		for (size_t i = 0; i < m->ntextures; i++)
			w->texture(w, m->textures[i], &o->xf);
		w->nest(w, -1);
		w->text(w, "}");
		w->end_line(w);
	}
	write_indices(w, "face_indices", (const uint32_t(*)[3])m->faces,
		      m->nfaces, m->ntextures > 0 ? m->face_texture : NULL);
	if (m->face_uvs)
		write_uv_indices(w, m);
	if (smooth)
		write_indices(w, "normal_indices",
			      (const uint32_t(*)[3])(m->face_normals ?
						     m->face_normals : m->faces),
			      m->nfaces, NULL);
	if (m->has_inside_vector) {
		w->text(w, "inside_vector ");
		w->vec3(w, m->inside_vector);
		w->end_line(w);
	}
}

/* ---------------------------------------------------------- geometry */

void mesh_face_corners(const struct sc_object *o, size_t f, struct vec3 v[3])
{
	const struct sc_mesh *m = &o->u.mesh;
	for (int k = 0; k < 3; k++) {
		struct vec3 p = m->vertices[m->faces[f][k]];
		v[k] = o->has_xf ? xf_point(&o->xf.fwd, p) : p;
	}
}

/* The box of the world-space corners. */
static struct aabb corner_box(const struct sc_object *o)
{
	struct aabb b = aabb_empty();
	struct vec3 v[3];
	for (size_t f = 0; f < o->u.mesh.nfaces; f++) {
		mesh_face_corners(o, f, v);
		for (int k = 0; k < 3; k++)
			b = aabb_add_point(b, v[k]);
	}
	return b;
}

static bool mesh_smooth_faces(const struct sc_object *o)
{
	return o->u.mesh.normals != NULL;
}

static size_t mesh_face_textures(const struct sc_object *o,
				 struct sc_texture *const **out)
{
	*out = o->u.mesh.textures;
	return o->u.mesh.ntextures;
}

static void mesh_set_face_textures(struct sc_object *o,
				   struct sc_texture **t)
{
	o->u.mesh.textures = t;
}

static bool mesh_own_item(const struct sc_object *o)
{
	if (o->u.mesh.has_inside_vector)
		return true;
	struct aabb b = corner_box(o);
	return b.lo.x <= b.hi.x && geom_box_far(b);
}

struct vec3 mesh_centre(const struct sc_object *o)
{
	struct aabb b = corner_box(o);
	return geom_box_far(b) ? v3_scale(v3_add(b.lo, b.hi), 0.5) : v3(0, 0, 0);
}

/* The mesh as its faces: world space, no BVH of its own. */
static bool mesh_init(struct shape *s, const struct sc_object *o,
		      struct arena *arena)
{
	(void)arena;
	s->has_xf = false;
	s->xf = xf_identity();
	s->uv_scale = 1;
	mesh_data(s)->mesh = &o->u.mesh;
	mesh_data(s)->centre = v3(0, 0, 0);
	return true;
}

void mesh_face_hit(const struct shape *s, size_t f, const struct vec3 v[3],
		   cs_real u, cs_real w, struct geom_hit *h)
{
	const struct sc_mesh *m = mesh_data(s)->mesh;
	const struct sc_object *o = s->obj;
	struct vec3 normals[3];
	bool smooth = m->normals && m->face_normals;
	if (smooth) {
		for (int k = 0; k < 3; k++) {
			struct vec3 n = m->normals[m->face_normals[f][k]];
			normals[k] = o->has_xf ? xf_normal(&o->xf, n) : n;
		}
	}
	geom_facet_fill_hit(v, smooth ? normals : NULL, u, w, h);
	h->p = v3_add(h->p, mesh_data(s)->centre);
	h->face = (uint32_t)f;
	if (!mesh_data(s)->solid)
		return;
	struct vec3 ng = v3_normalize(v3_cross(v3_sub(v[1], v[0]),
					       v3_sub(v[2], v[0])));
	h->n = mesh_data(s)->flip[f] ? v3_neg(ng) : ng;
	if (smooth && v3_dot(h->ns, h->n) < 0)
		h->ns = v3_neg(h->ns);
}

const struct sc_texture *mesh_face_texture(const struct shape *s, size_t f)
{
	const struct sc_mesh *m = mesh_data(s)->mesh;
	if (m->face_texture && m->face_texture[f] >= 0 &&
	    (size_t)m->face_texture[f] < m->ntextures &&
	    m->textures[m->face_texture[f]])
		return m->textures[m->face_texture[f]];
	return s->obj->texture;
}


static size_t mesh_nfaces(const struct shape *s)
{
	return mesh_data(s)->mesh->nfaces;
}

static void mesh_face(const struct shape *s, size_t f, struct vec3 v[3])
{
	mesh_face_corners(s->obj, f, v);
}

struct aabb mesh_bounds(const struct shape *s)
{
	struct aabb b = aabb_empty();
	struct vec3 v[3];
	for (size_t f = 0; f < mesh_data(s)->mesh->nfaces; f++) {
		mesh_face_corners(s->obj, f, v);
		for (int k = 0; k < 3; k++)
			b = aabb_add_point(b, v[k]);
	}
	return b;
}

/* no intersect: its faces are traced in a BVH (the world's or its own) */
const struct shape_ops mesh_faces_shape = {
	.init = mesh_init,
	.bounds = mesh_bounds,
	.nfaces = mesh_nfaces,
	.face = mesh_face,
	.face_hit = mesh_face_hit,
	.face_texture = mesh_face_texture,
	.uv = mesh_uv,
};

/* mesh and mesh2 are one kind of object spelt two ways: the rows differ
 * only in the keyword and the sections each block takes. */
#define MESH_ROW(NAME, SECTIONS) { \
	.name = NAME, \
	.kind = OBJ_MESH, \
	.hierarchy = true, \
	.extent = mesh_extent, \
	.dump = mesh_dump, \
	.export_pov = mesh_export, \
	.own_item = mesh_own_item, \
	.smooth_faces = mesh_smooth_faces, \
	.face_textures = mesh_face_textures, \
	.set_face_textures = mesh_set_face_textures, \
	.shape = &mesh_faces_shape, \
	WORDS(SECTIONS), \
}

const struct sc_kind mesh_kind = MESH_ROW("mesh", mesh_words);
const struct sc_kind mesh2_kind = MESH_ROW("mesh2", mesh2_words);
