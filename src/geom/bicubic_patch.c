/*
 * bicubic_patch.c: POV-Ray's bicubic_patch { type 0 | 1 [flatness F]
 * [u_steps N] [v_steps N] P00, P01, ... P33 }, the bicubic Bezier patch of
 * 16 control points, as POV-Ray's type 1 makes it: a grid of 2^u_steps x
 * 2^v_steps cells of two smooth triangles each, their corners on the
 * exact surface and their normals its exact normals there (u_steps and
 * v_steps default to 0: one cell).  Type 0, which POV-Ray subdivides per
 * ray down to flatness but no further than the steps allow, is the same
 * grid.  So a patch is a
 * mesh from here on, as text is a prism: its dump, export, BVH and
 * geometry are the mesh's.
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "geom/geom.h"

/* POV-Ray's most steps; 2^8 = 256 cells on a side. */
#define BP_MAX_STEPS 8

static void bernstein(cs_real t, cs_real b[4], cs_real db[4])
{
	cs_real s = 1 - t;
	b[0] = s * s * s;
	b[1] = 3 * t * s * s;
	b[2] = 3 * t * t * s;
	b[3] = t * t * t;
	db[0] = -3 * s * s;
	db[1] = 3 * s * s - 6 * t * s;
	db[2] = 6 * t * s - 3 * t * t;
	db[3] = 3 * t * t;
}

/* The point and normal at (u, v); p[i][j] is the (i + 1)-th row's
 * (j + 1)-th point as written, u along a row. */
static struct vec3 patch_at(const struct vec3 p[4][4], cs_real u, cs_real v,
			    struct vec3 *normal)
{
	cs_real bu[4], dbu[4], bv[4], dbv[4];
	bernstein(u, bu, dbu);
	bernstein(v, bv, dbv);
	struct vec3 s = v3(0, 0, 0), su = v3(0, 0, 0), sv = v3(0, 0, 0);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			s = v3_madd(s, p[i][j], bv[i] * bu[j]);
			su = v3_madd(su, p[i][j], bv[i] * dbu[j]);
			sv = v3_madd(sv, p[i][j], dbv[i] * bu[j]);
		}
	*normal = v3_cross(su, sv);
	return s;
}

/* An int parameter of 0..BP_MAX_STEPS after word, if the next item is it. */
static bool steps(struct sc_reader *r, const char *word, int *out)
{
	if (!r->word(r, word))
		return false;
	size_t at = r->mark(r);
	cs_real n = r->real(r, "the number of steps expected");
	if (!(n >= 0 && n <= 1e9))
		r->error_at(r, at, "bicubic_patch: %s must not be negative",
			    word);
	*out = n > BP_MAX_STEPS ? BP_MAX_STEPS : (int)n;
	return true;
}

static void tessellate(struct sc_reader *r, struct sc_object *o,
		       const struct vec3 p[4][4], int nu, int nv)
{
	size_t nvert = (size_t)(nu + 1) * (size_t)(nv + 1);
	struct sc_mesh *m = &o->u.mesh;
	memset(m, 0, sizeof *m);
	m->vertices = r->alloc(r, nvert * sizeof *m->vertices);
	m->normals = r->alloc(r, nvert * sizeof *m->normals);
	m->nvertices = m->nnormals = nvert;
	for (int j = 0; j <= nv; j++)
		for (int i = 0; i <= nu; i++) {
			size_t k = (size_t)j * (size_t)(nu + 1) + (size_t)i;
			struct vec3 n;
			m->vertices[k] = patch_at(p, (cs_real)i / nu,
						  (cs_real)j / nv, &n);
			/* a degenerate corner (control points that meet)
			 * takes the normal of its neighbourhood */
			if (!(v3_length(n) > 0))
				patch_at(p, fmin(fmax((cs_real)i / nu, 1e-6),
						 1 - 1e-6),
					 fmin(fmax((cs_real)j / nv, 1e-6), 1 - 1e-6),
					 &n);
			m->normals[k] = v3_length(n) > 0 ? v3_normalize(n)
							 : v3(0, 1, 0);
		}
	size_t nf = 2 * (size_t)nu * (size_t)nv;
	m->faces = r->alloc(r, nf * sizeof *m->faces);
	m->nfaces = 0;
	for (int j = 0; j < nv; j++)
		for (int i = 0; i < nu; i++) {
			uint32_t a = (uint32_t)(j * (nu + 1) + i), b = a + 1;
			uint32_t c = a + (uint32_t)(nu + 1), d = c + 1;
			m->faces[m->nfaces][0] = a;
			m->faces[m->nfaces][1] = b;
			m->faces[m->nfaces++][2] = d;
			m->faces[m->nfaces][0] = a;
			m->faces[m->nfaces][1] = d;
			m->faces[m->nfaces++][2] = c;
		}
	m->face_normals = m->faces;
}

static void bp_read(struct sc_reader *r, struct sc_object *o)
{
	size_t at = r->mark(r);
	int type = -1, us = 0, vs = 0;
	for (;;) {
		if (r->word(r, "type")) {
			size_t t_at = r->mark(r);
			cs_real t = r->real(r, "type: 0 or 1 expected");
			if (t != 0 && t != 1)
				r->error_at(r, t_at, "bicubic_patch: type 0 or 1 "
					    "expected");
			type = (int)t;
		} else if (r->word(r, "flatness")) {
			r->real(r, "flatness: a float expected");
		} else if (!steps(r, "u_steps", &us) &&
			   !steps(r, "v_steps", &vs)) {
			break;
		}
	}
	if (type < 0)
		r->error_at(r, at, "bicubic_patch: 'type 0' or 'type 1' expected");
	struct vec3 p[4][4];
	for (int i = 0; i < 16; i++)
		p[i / 4][i % 4] = r->vector(r, "bicubic_patch: 16 control "
					    "points expected");
	o->kind = OBJ_MESH;
	tessellate(r, o, p, 1 << us, 1 << vs);
}

/* Only the block's keyword and its reading are the patch's: the object it
 * reads is a mesh (sc_kind_of gives the mesh's row). */
static const struct sc_kind_word bp_words[] = {
	{ "type", SC_WORD_VECTOR, "Bicubic Patch" },
	{ "flatness", SC_WORD_VECTOR, "Bicubic Patch" },
	{ "u_steps", SC_WORD_VECTOR, "Bicubic Patch" },
	{ "v_steps", SC_WORD_VECTOR, "Bicubic Patch" },
};

const struct sc_kind bicubic_patch_kind = {
	.name = "bicubic_patch",
	.kind = OBJ_MESH,
	.read = bp_read,
	.words = bp_words,
	.nwords = sizeof bp_words / sizeof bp_words[0],
};
