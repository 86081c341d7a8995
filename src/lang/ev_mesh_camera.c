/*
 * ev_mesh_camera.c: camera { mesh_camera { RAYS, DISTRIBUTION [, MAX]
 * mesh { ... } ... [smooth] } }, with POV-Ray 3.7's checks
 * (Parse_Mesh_Camera).  The meshes are kept as objects (their faces in
 * their own space and their transforms); for distribution 3 the faces
 * of the first mesh are indexed by their uv boxes, so that a pixel finds
 * the first face holding its uv without trying every face.  The rays are
 * render/camera_mesh.c's.
 */
#include "cscene.h"

#include <math.h>

#include "lang/ev.h"

/* Cells a side of the uv index: about one face a cell for small meshes,
 * and no more than 256 x 256 cells. */
static int grid_size(size_t nfaces)
{
	int g = (int)ceil(sqrt((double)nfaces));
	return g < 1 ? 1 : g > 256 ? 256 : g;
}

static int cell_of(cs_real t, int grid)
{
	cs_real c = floor(t * grid);
	return c < 0 ? 0 : c >= grid ? grid - 1 : (int)c;
}

/* The uv box of face f of m in cells: lo and hi, inclusive. */
static void face_cells(const struct sc_mesh *m, size_t f, int grid, int lo[2],
		       int hi[2])
{
	cs_real u0 = HUGE_VAL, v0 = HUGE_VAL, u1 = -HUGE_VAL, v1 = -HUGE_VAL;
	for (int k = 0; k < 3; k++) {
		uint32_t i = m->face_uvs ? m->face_uvs[f][k] : UINT32_MAX;
		struct vec2 uv = i < m->nuvs ? m->uvs[i] : (struct vec2){ 0, 0 };
		u0 = fmin(u0, uv.x), u1 = fmax(u1, uv.x);
		v0 = fmin(v0, uv.y), v1 = fmax(v1, uv.y);
	}
	lo[0] = cell_of(u0, grid), hi[0] = cell_of(u1, grid);
	lo[1] = cell_of(v0, grid), hi[1] = cell_of(v1, grid);
}

/* The uv index (sc_mesh_camera's cells) of meshes[0], in two passes:
 * count each cell's faces, then place them in face order. */
static void index_uvs(struct ev *E, struct sc_mesh_camera *mc)
{
	const struct sc_mesh *m = &mc->meshes[0]->u.mesh;
	int g = grid_size(m->nfaces);
	size_t ncells = (size_t)g * (size_t)g, total = 0;
	uint32_t *start = ARENA_ARRAY(E->perm, uint32_t, ncells + 1);
	for (size_t i = 0; i <= ncells; i++)
		start[i] = 0;
	int lo[2], hi[2];
	for (size_t f = 0; f < m->nfaces; f++) {
		face_cells(m, f, g, lo, hi);
		for (int j = lo[1]; j <= hi[1]; j++)
			for (int i = lo[0]; i <= hi[0]; i++)
				start[(size_t)j * g + i + 1]++;
		total += (size_t)(hi[0] - lo[0] + 1) * (size_t)(hi[1] - lo[1] + 1);
	}
	if (total > UINT32_MAX)
		ev_error(E, mc->meshes[0]->span, NULL, "mesh_camera: the mesh's "
			 "uv index is too large");
	for (size_t i = 0; i < ncells; i++)
		start[i + 1] += start[i];
	uint32_t *faces = ARENA_ARRAY(E->perm, uint32_t, total ? total : 1);
	uint32_t *fill = ARENA_ARRAY(E->perm, uint32_t, ncells);
	for (size_t i = 0; i < ncells; i++)
		fill[i] = start[i];
	for (size_t f = 0; f < m->nfaces; f++) {
		face_cells(m, f, g, lo, hi);
		for (int j = lo[1]; j <= hi[1]; j++)
			for (int i = lo[0]; i <= hi[0]; i++)
				faces[fill[(size_t)j * g + i]++] = (uint32_t)f;
	}
	mc->grid = g;
	mc->cell_start = start;
	mc->cell_faces = faces;
}

/* The meshes: mesh { } and mesh2 { } blocks, then an optional smooth. */
static void read_meshes(struct cursor *c, struct sc_mesh_camera *mc)
{
	size_t n = 0, cap = 0;
	const struct sc_object **meshes = NULL;
	const struct item *it;
	while ((it = cur_peek(c)) && it->kind == IT_BLOCK &&
	       (it->kw == KW_MESH || it->kw == KW_MESH2)) {
		c->i++;
		if (n == cap) {
			cap = cap ? 2 * cap : 4;
			const struct sc_object **v = ARENA_ARRAY(
				c->E->perm, const struct sc_object *, cap);
			for (size_t i = 0; i < n; i++)
				v[i] = meshes[i];
			meshes = v;
		}
		meshes[n++] = &ev_object(c->E, it)->o;
	}
	if (!n)
		cur_missing(c, "mesh or mesh2 expected");
	if ((it = cur_peek(c)) && it->kind == IT_KEYWORD && it->kw == KW_SMOOTH) {
		c->i++;
		mc->smooth = true;
	}
	if (!cur_done(c))
		cur_unexpected(c, cur_peek(c));
	mc->meshes = meshes;
	mc->nmeshes = n;
}

const struct sc_mesh_camera *ev_mesh_camera(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "mesh_camera");
	struct sc_mesh_camera *mc = ARENA_NEW(E->perm, struct sc_mesh_camera);
	*mc = (struct sc_mesh_camera){ 0 };
	const struct item *at = cur_peek(&c);
	mc->rays_per_pixel = cur_int(&c, "the rays per pixel expected");
	if (mc->rays_per_pixel < 1)
		ev_error_item(E, at, "mesh_camera: the rays per pixel must be "
			      "at least 1");
	at = cur_peek(&c);
	mc->distribution = cur_int(&c, "the distribution type (0 to 3) "
				   "expected");
	if (mc->distribution < 0 || mc->distribution > 3)
		ev_error_item(E, at, "mesh_camera: the distribution type must "
			      "be 0 to 3, found %d", mc->distribution);
	if (mc->distribution >= 2 && mc->rays_per_pixel != 1)
		ev_error_item(E, at, "mesh_camera: distribution %d takes one "
			      "ray per pixel", mc->distribution);
	mc->max_distance = cur_opt_float(&c, 0);
	read_meshes(&c, mc);
	if (mc->smooth && mc->distribution != 3)
		ev_error_item(E, blk, "mesh_camera: smooth needs distribution 3");
	if (mc->distribution == 0 && (size_t)mc->rays_per_pixel > mc->nmeshes)
		ev_error_item(E, blk, "mesh_camera: distribution 0 takes a mesh "
			      "a ray: %d rays per pixel, %zu meshes",
			      mc->rays_per_pixel, mc->nmeshes);
	size_t *end = ARENA_ARRAY(E->perm, size_t, mc->nmeshes);
	for (size_t i = 0, sum = 0; i < mc->nmeshes; i++)
		end[i] = sum += mc->meshes[i]->u.mesh.nfaces;
	mc->face_end = end;
	if (mc->distribution == 3)
		index_uvs(E, mc);
	return mc;
}
