/*
 * height_field.c: POV-Ray's height_field { FORMAT "FILE" [smooth]
 * [water_level F] [hf_gray_16 BOOL] }: the image's pixels as the heights
 * (0..1) of a grid over the unit square of the x-z plane, each cell of
 * the grid two triangles, as in POV-Ray 3.7 (hfield.cpp).  A height is
 * what the file stores, not gamma-decoded: a gray image's gray, a palette
 * image's index (times 256, over 65535), a colour image's red as the high
 * byte and green as the low byte of 16 bits (or its gray with hf_gray_16).
 * The image's top row lies along z = 1, its left column along x = 0.
 * height_fn.c makes the heights of function W, H { F } instead.
 *
 * A ray walks the cells its x-z shadow crosses in order (Amanatides and
 * Woo's grid traversal), first over blocks of HF_BLOCK x HF_BLOCK cells
 * whose height range the ray's must meet, then over the cells of a block;
 * in a cell whose height range it meets, both triangles go through the
 * watertight test (facet.c) on corners shared with the neighbours, so no
 * ray slips between two cells.  The first cell with a hit holds the
 * closest.  smooth interpolates vertex normals of central differences.
 * The solid is everything below the surface over the unit square, as in
 * POV-Ray; water_level drops what lies below it.
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "geom/geom.h"
#include "image/picture.h"
#include "scene/fn.h"

/* Cells on a side of a block of the coarse grid. */
#define HF_BLOCK 8
/* A hair of the unit box's size, against rounding at the box's walls. */
#define HF_PAD 1e-9
/* How near a cell's edge (in the unit square) a ray tries the neighbour. */
#define HF_NEAR 1e-9

struct hf_data {
	const float *h;		/* (nx + 1) * (nz + 1) heights */
	const struct vec3 *vn;	/* smooth: vertex normals, else NULL */
	const float *bmin, *bmax;	/* per block: height range */
	int nx, nz;		/* cells along x and z */
	int bx, bz;		/* blocks along x and z */
	cs_real ymin, ymax, water;
};
_Static_assert(sizeof(struct hf_data) <= SHAPE_DATA_BYTES, "room");

static struct hf_data *data(const struct shape *s)
{
	return shape_data(s);
}

/* ---------------------------------------------------------- language */

static const char *const formats[] = { "png", "exr", "jpeg", "gif", "tga",
				       "ppm", "pgm" };
static const char *const other_formats[] = { "sys", "bmp", "tiff", "iff",
					     "hdr" };

/* The height of pixel i of p (its samples as stored). */
static float pixel_height(const struct picture *p, size_t i, bool gray16)
{
	const float *s = p->rgba + 4 * i;
	if (p->index)
		return (float)(p->index[i] * 256.0 / 65535.0);
	if (p->gray || p->bits > 8 || p->gamma_kind == PIC_GAMMA_LINEAR)
		return s[0];
	if (gray16)
		return (float)(0.297 * (double)s[0] + 0.589 * (double)s[1] +
			       0.114 * (double)s[2]);
	long r = lround((double)s[0] * 255), g = lround((double)s[1] * 255);
	return (float)((r * 256 + g) / 65535.0);
}

/* The heights in grid order: image row 0 (the top) at z = 1. */
static const float *grid_heights(struct sc_reader *r, const struct picture *p,
				 bool gray16)
{
	float *h = r->alloc(r, (size_t)p->width * (size_t)p->height *
			    sizeof *h);
	for (int y = 0; y < p->height; y++)
		for (int x = 0; x < p->width; x++) {
			size_t i = (size_t)y * (size_t)p->width + (size_t)x;
			size_t j = (size_t)(p->height - 1 - y) * (size_t)p->width +
				   (size_t)x;
			h[j] = pixel_height(p, i, gray16);
		}
	return h;
}

/* smooth, water_level and hf_gray_16, in any order. */
static void read_options(struct sc_reader *r, struct sc_object *o)
{
	for (;;) {
		if (r->word(r, "smooth"))
			o->u.height_field.smooth = true;
		else if (r->word(r, "hf_gray_16") || r->word(r, "hf_grey_16"))
			o->u.height_field.gray16 = r->opt_real(r, 1) > 0;
		else if (r->word(r, "water_level"))
			o->u.height_field.water_level =
				r->real(r, "water_level: a float expected");
		else
			break;
	}
}

/* function W, H { F } (height_fn.c) or [FORMAT] "FILE", then the
 * options. */
static void hf_read(struct sc_reader *r, struct sc_object *o)
{
	memset(&o->u.height_field, 0, sizeof o->u.height_field);
	if (height_fn_read(r, o)) {
		read_options(r, o);
		return;
	}
	size_t at = r->mark(r);
	for (size_t i = 0; i < sizeof other_formats / sizeof *other_formats; i++)
		if (r->word(r, other_formats[i]))
			r->error_at(r, at, "height_field: %s images are not "
				    "supported by cscene", other_formats[i]);
	const char *format = NULL;
	for (size_t i = 0; i < sizeof formats / sizeof *formats && !format; i++)
		if (r->word(r, formats[i]))
			format = formats[i];
	size_t name_at = r->mark(r);
	const char *name = r->string(r, "the image file's name expected");
	enum picture_format f = format ? picture_format_named(format)
				       : picture_format_of_path(name);
	if (f == PIC_UNKNOWN)
		r->error_at(r, name_at, "height_field: cannot tell the format "
			    "of '%s' from its name; write png, exr, jpeg, gif, "
			    "tga, ppm or pgm before it", name);
	const char *path = r->file(r, name, "image");
	read_options(r, o);
	struct picture p;
	char why[PICTURE_WHY_MAX];
	if (!picture_read(path, f, &p, why))
		r->error_at(r, name_at, "height_field: cannot read the image "
			    "'%s': %s", name, why);
	if (p.width < 2 || p.height < 2) {
		picture_free(&p);
		r->error_at(r, name_at, "height_field: the image '%s' has fewer "
			    "than 2 pixels on a side", name);
	}
	/* kept in the scene arena: the string may live in the parse arena */
	char *kept = r->alloc(r, strlen(name) + 1);
	strcpy(kept, name);
	o->u.height_field.name = kept;
	o->u.height_field.format = format ? format : formats[f];
	o->u.height_field.width = p.width;
	o->u.height_field.height = p.height;
	o->u.height_field.heights = grid_heights(r, &p,
						 o->u.height_field.gray16);
	picture_free(&p);
}

static void height_range(const struct sc_object *o, cs_real *lo, cs_real *hi)
{
	size_t n = (size_t)o->u.height_field.width *
		   (size_t)o->u.height_field.height;
	*lo = 1, *hi = 0;
	for (size_t i = 0; i < n; i++) {
		*lo = fmin(*lo, (double)o->u.height_field.heights[i]);
		*hi = fmax(*hi, (double)o->u.height_field.heights[i]);
	}
	*lo = fmax(*lo, o->u.height_field.water_level);
	if (*hi < *lo)
		*hi = *lo;
}

static bool hf_extent(const struct sc_object *o, struct aabb *out)
{
	cs_real lo, hi;
	height_range(o, &lo, &hi);
	*out = (struct aabb){ v3(0, lo, 0), v3(1, hi, 1) };
	return true;
}

static void hf_dump(struct sc_writer *w, const struct sc_object *o)
{
	if (o->u.height_field.fn) {
		sc_write(w, "function %dx%d ", o->u.height_field.width,
			 o->u.height_field.height);
		fn_write(w, o->u.height_field.fn);
	} else {
		sc_write(w, "image \"%s\" %dx%d", o->u.height_field.name,
			 o->u.height_field.width, o->u.height_field.height);
	}
	w->end_line(w);
	w->text(w, "water_level ");
	w->num(w, o->u.height_field.water_level);
	sc_write(w, " smooth %s hf_gray_16 %s",
		 o->u.height_field.smooth ? "on" : "off",
		 o->u.height_field.gray16 ? "on" : "off");
	w->end_line(w);
}

static void hf_export(struct sc_writer *w, const struct sc_object *o)
{
	if (o->u.height_field.fn) {
		sc_write(w, "height_field { function %d, %d { ",
			 o->u.height_field.width, o->u.height_field.height);
		fn_write(w, o->u.height_field.fn);
		w->text(w, " }");
	} else {
		sc_write(w, "height_field { %s \"%s\"",
			 o->u.height_field.format, o->u.height_field.name);
	}
	w->end_line(w);
	w->nest(w, 1);
	if (o->u.height_field.smooth) {
		w->text(w, "smooth");
		w->end_line(w);
	}
	if (o->u.height_field.gray16) {
		w->text(w, "hf_gray_16");
		w->end_line(w);
	}
	if (o->u.height_field.water_level != 0) {
		w->text(w, "water_level ");
		w->num(w, o->u.height_field.water_level);
		w->end_line(w);
	}
}

/* ---------------------------------------------------------- geometry */

static cs_real height_at(const struct hf_data *d, int i, int j)
{
	return (cs_real)d->h[(size_t)j * (size_t)(d->nx + 1) + (size_t)i];
}

static struct vec3 vertex(const struct hf_data *d, int i, int j)
{
	return v3((cs_real)i / d->nx, height_at(d, i, j), (cs_real)j / d->nz);
}

/* Central differences (one-sided at the edges) in unit-square lengths. */
static struct vec3 vertex_normal(const struct hf_data *d, int i, int j)
{
	int i0 = i > 0 ? i - 1 : i, i1 = i < d->nx ? i + 1 : i;
	int j0 = j > 0 ? j - 1 : j, j1 = j < d->nz ? j + 1 : j;
	cs_real sx = (height_at(d, i1, j) - height_at(d, i0, j)) /
		     ((cs_real)(i1 - i0) / d->nx);
	cs_real sz = (height_at(d, i, j1) - height_at(d, i, j0)) /
		     ((cs_real)(j1 - j0) / d->nz);
	return v3_normalize(v3(-sx, 1, -sz));
}

static void block_ranges(struct hf_data *d, struct arena *arena)
{
	d->bx = (d->nx + HF_BLOCK - 1) / HF_BLOCK;
	d->bz = (d->nz + HF_BLOCK - 1) / HF_BLOCK;
	float *lo = ARENA_ARRAY(arena, float, (size_t)d->bx * (size_t)d->bz);
	float *hi = ARENA_ARRAY(arena, float, (size_t)d->bx * (size_t)d->bz);
	for (int b = 0; b < d->bx * d->bz; b++)
		lo[b] = 1, hi[b] = 0;
	for (int j = 0; j <= d->nz; j++)
		for (int i = 0; i <= d->nx; i++) {
			float v = (float)height_at(d, i, j);
			/* a point is a corner of the blocks on either side */
			for (int bj = (j - 1) / HF_BLOCK; bj <= j / HF_BLOCK; bj++)
				for (int bi = (i - 1) / HF_BLOCK;
				     bi <= i / HF_BLOCK; bi++) {
					if (bi < 0 || bj < 0 || bi >= d->bx ||
					    bj >= d->bz || (i == 0 && bi != 0) ||
					    (j == 0 && bj != 0))
						continue;
					size_t k = (size_t)bj * (size_t)d->bx +
						   (size_t)bi;
					lo[k] = fminf(lo[k], v);
					hi[k] = fmaxf(hi[k], v);
				}
		}
	d->bmin = lo;
	d->bmax = hi;
}

static bool hf_init(struct shape *s, const struct sc_object *o,
		    struct arena *arena)
{
	struct hf_data *d = data(s);
	d->h = o->u.height_field.heights;
	d->nx = o->u.height_field.width - 1;
	d->nz = o->u.height_field.height - 1;
	d->water = o->u.height_field.water_level;
	height_range(o, &d->ymin, &d->ymax);
	if (d->nx < 1 || d->nz < 1)
		return false;
	block_ranges(d, arena);
	d->vn = NULL;
	if (o->u.height_field.smooth) {
		size_t n = (size_t)(d->nx + 1) * (size_t)(d->nz + 1);
		struct vec3 *vn = ARENA_ARRAY(arena, struct vec3, n);
		for (int j = 0; j <= d->nz; j++)
			for (int i = 0; i <= d->nx; i++)
				vn[(size_t)j * (size_t)(d->nx + 1) + (size_t)i] =
					vertex_normal(d, i, j);
		d->vn = vn;
	}
	return true;
}

/* The ray's span [*t0, *t1] in the box 0..1 x lo..hi x 0..1. */
static bool box_span(const struct geom_ray *r, cs_real lo, cs_real hi,
		     cs_real *t0, cs_real *t1)
{
	const cs_real bmin[3] = { -HF_PAD, lo - HF_PAD, -HF_PAD };
	const cs_real bmax[3] = { 1 + HF_PAD, hi + HF_PAD, 1 + HF_PAD };
	const cs_real o[3] = { r->org.x, r->org.y, r->org.z };
	const cs_real dd[3] = { r->dir.x, r->dir.y, r->dir.z };
	cs_real a = r->tmin, b = r->tmax;
	for (int k = 0; k < 3; k++) {
		if (dd[k] == 0) {
			if (o[k] < bmin[k] || o[k] > bmax[k])
				return false;
			continue;
		}
		cs_real u = (bmin[k] - o[k]) / dd[k], v = (bmax[k] - o[k]) / dd[k];
		a = fmax(a, fmin(u, v));
		b = fmin(b, fmax(u, v));
	}
	*t0 = a, *t1 = b;
	return a <= b;
}

/* A grid walk over n cells of size 1/n along one axis. */
struct walk_axis {
	int cell, step, n;
	cs_real t_next, t_delta;
};

/* The walk along one axis from cell c, held in lo..hi, of a ray there
 * at org + dir t. */
static void walk_start(struct walk_axis *w, cs_real org, cs_real dir,
		       cs_real t, int n, int lo, int hi)
{
	int c = (int)floor((org + dir * t) * n);
	w->n = n;
	w->cell = c < lo ? lo : c > hi ? hi : c;
	if (dir > 0) {
		w->step = 1;
		w->t_delta = 1.0 / (n * dir);
		w->t_next = ((cs_real)(w->cell + 1) / n - org) / dir;
	} else if (dir < 0) {
		w->step = -1;
		w->t_delta = -1.0 / (n * dir);
		w->t_next = ((cs_real)w->cell / n - org) / dir;
	} else {
		w->step = 0;
		w->t_delta = HUGE_VAL;
		w->t_next = HUGE_VAL;
	}
}

/* Which triangle of its cell a hit is on, and where. */
struct cell_hit {
	cs_real t, u, v;
	int i, j, tri;
};

/* The corners of triangle tri (0, 1) of cell (i, j), split by the
 * diagonal from (i, j) to (i + 1, j + 1): 0 is the one along z = j. */
static void triangle(const struct hf_data *d, int i, int j, int tri,
		     struct vec3 c[3])
{
	c[0] = vertex(d, i, j);
	c[1] = tri ? vertex(d, i, j + 1) : vertex(d, i + 1, j + 1);
	c[2] = tri ? vertex(d, i + 1, j + 1) : vertex(d, i + 1, j);
}

/* Both triangles of cell (i, j) against the ray in (tmin, best->t). */
static bool hit_cell(const struct hf_data *d, const struct geom_ray *r,
		     int i, int j, struct cell_hit *best)
{
	bool found = false;
	for (int tri = 0; tri < 2; tri++) {
		struct vec3 c[3];
		triangle(d, i, j, tri, c);
		cs_real t, u, v;
		if (!geom_facet_watertight(r->org, r->dir, c[0], c[1], c[2],
					   r->tmin, best->t, &t, &u, &v))
			continue;
		if (d->water > 0 && r->org.y + t * r->dir.y < d->water)
			continue;
		*best = (struct cell_hit){ t, u, v, i, j, tri };
		found = true;
	}
	return found;
}

/* Whether the ray's heights over [ta, tb] meet the range lo..hi. */
static bool meets(const struct geom_ray *r, cs_real ta, cs_real tb,
		  cs_real lo, cs_real hi)
{
	cs_real ya = r->org.y + ta * r->dir.y, yb = r->org.y + tb * r->dir.y;
	cs_real eps = 1e-9 * (1 + fabs(ya) + fabs(yb));
	return fmin(ya, yb) <= hi + eps && fmax(ya, yb) >= lo - eps;
}

static cs_real cell_min(const struct hf_data *d, int i, int j, cs_real *hi)
{
	cs_real a = height_at(d, i, j), b = height_at(d, i + 1, j);
	cs_real c = height_at(d, i, j + 1), e = height_at(d, i + 1, j + 1);
	*hi = fmax(fmax(a, b), fmax(c, e));
	return fmin(fmin(a, b), fmin(c, e));
}

/* Cell (i, j), and the cells across an edge that the ray's stretch over
 * [ta, tb] comes within HF_NEAR of: where the walk's arithmetic and the
 * triangle test's round differently, the hit may be the neighbour's. */
static bool test_cells(const struct hf_data *d, const struct geom_ray *r,
		       int i, int j, cs_real ta, cs_real tb,
		       struct cell_hit *best)
{
	cs_real xa = r->org.x + ta * r->dir.x, xb = r->org.x + tb * r->dir.x;
	cs_real za = r->org.z + ta * r->dir.z, zb = r->org.z + tb * r->dir.z;
	int i0 = fmin(xa, xb) < (cs_real)i / d->nx + HF_NEAR ? i - 1 : i;
	int i1 = fmax(xa, xb) > (cs_real)(i + 1) / d->nx - HF_NEAR ? i + 1 : i;
	int j0 = fmin(za, zb) < (cs_real)j / d->nz + HF_NEAR ? j - 1 : j;
	int j1 = fmax(za, zb) > (cs_real)(j + 1) / d->nz - HF_NEAR ? j + 1 : j;
	bool found = false;
	for (int cj = j0 < 0 ? 0 : j0; cj <= j1 && cj < d->nz; cj++)
		for (int ci = i0 < 0 ? 0 : i0; ci <= i1 && ci < d->nx; ci++) {
			cs_real hi, lo = cell_min(d, ci, cj, &hi);
			bool own = ci == i && cj == j;
			if ((!own || meets(r, ta, tb, lo, hi)) &&
			    hit_cell(d, r, ci, cj, best))
				found = true;
		}
	return found;
}

/* The cells of block (bi, bj) the ray crosses in [t0, t1], in order,
 * until one holds a hit before the next begins. */
static bool walk_block(const struct hf_data *d, const struct geom_ray *r,
		       int bi, int bj, cs_real t0, cs_real t1,
		       struct cell_hit *best)
{
	int i_lo = bi * HF_BLOCK, j_lo = bj * HF_BLOCK;
	int i_hi = i_lo + HF_BLOCK - 1, j_hi = j_lo + HF_BLOCK - 1;
	if (i_hi >= d->nx)
		i_hi = d->nx - 1;
	if (j_hi >= d->nz)
		j_hi = d->nz - 1;
	/* the walk starts inside the block */
	struct walk_axis wx, wz;
	walk_start(&wx, r->org.x, r->dir.x, t0, d->nx, i_lo, i_hi);
	walk_start(&wz, r->org.z, r->dir.z, t0, d->nz, j_lo, j_hi);
	cs_real t = t0;
	bool found = false;
	for (;;) {
		cs_real t_exit = fmin(fmin(wx.t_next, wz.t_next), t1);
		if (test_cells(d, r, wx.cell, wz.cell, t, t_exit, best))
			found = true;
		if (found && best->t <= t_exit)
			return true;
		if (t_exit >= t1)
			return found;
		t = t_exit;
		struct walk_axis *w = wx.t_next < wz.t_next ? &wx : &wz;
		w->cell += w->step;
		w->t_next += w->t_delta;
		if (wx.cell < i_lo || wx.cell > i_hi || wz.cell < j_lo ||
		    wz.cell > j_hi)
			return found;
	}
}

static bool hf_hit(const struct hf_data *d, const struct geom_ray *r,
		   struct cell_hit *best)
{
	cs_real t0, t1;
	if (!box_span(r, d->ymin, d->ymax, &t0, &t1))
		return false;
	struct walk_axis bx, bz;
	walk_start(&bx, r->org.x * d->nx / (d->bx * HF_BLOCK), r->dir.x *
		   d->nx / (d->bx * HF_BLOCK), t0, d->bx, 0, d->bx - 1);
	walk_start(&bz, r->org.z * d->nz / (d->bz * HF_BLOCK), r->dir.z *
		   d->nz / (d->bz * HF_BLOCK), t0, d->bz, 0, d->bz - 1);
	cs_real t = t0;
	bool found = false;
	best->t = r->tmax;
	for (;;) {
		cs_real t_exit = fmin(fmin(bx.t_next, bz.t_next), t1);
		size_t k = (size_t)bz.cell * (size_t)d->bx + (size_t)bx.cell;
		if (meets(r, t, t_exit, (cs_real)d->bmin[k], (cs_real)d->bmax[k]) &&
		    walk_block(d, r, bx.cell, bz.cell, t, t_exit, best))
			found = true;
		if (found && best->t <= t_exit)
			return true;
		if (t_exit >= t1)
			return found;
		t = t_exit;
		struct walk_axis *w = bx.t_next < bz.t_next ? &bx : &bz;
		w->cell += w->step;
		w->t_next += w->t_delta;
		if (w->cell < 0 || w->cell >= w->n)
			return found;
	}
}

static bool hf_intersect(const struct shape *s, const struct geom_ray *r,
			 struct geom_hit *h)
{
	const struct hf_data *d = data(s);
	struct cell_hit c = { 0, 0, 0, 0, 0, 0 };
	if (!hf_hit(d, r, &c))
		return false;
	struct vec3 v[3];
	triangle(d, c.i, c.j, c.tri, v);
	struct vec3 e1 = v3_sub(v[1], v[0]), e2 = v3_sub(v[2], v[0]);
	h->t = c.t;
	h->p = v3_add(v[0], v3_add(v3_scale(e1, c.u), v3_scale(e2, c.v)));
	h->n = v3_cross(e1, e2);
	if (h->n.y < 0)
		h->n = v3_scale(h->n, -1);
	h->ns = v3(0, 0, 0);
	if (d->vn) {
		size_t w = (size_t)(d->nx + 1);
		size_t i0 = (size_t)c.j * w + (size_t)c.i;
		size_t i1 = c.tri ? i0 + w : i0 + w + 1;
		size_t i2 = c.tri ? i0 + w + 1 : i0 + 1;
		h->ns = v3_add(v3_scale(d->vn[i0], 1 - c.u - c.v),
			       v3_add(v3_scale(d->vn[i1], c.u),
				      v3_scale(d->vn[i2], c.v)));
	}
	h->uv = (struct vec2){ h->p.x, h->p.z };
	h->local = h->p;
	h->face = 0;
	return true;
}

/* The surface's height at (x, z) of the unit square. */
static cs_real surface_at(const struct hf_data *d, cs_real x, cs_real z)
{
	cs_real fx = x * d->nx, fz = z * d->nz;
	int i = (int)floor(fx), j = (int)floor(fz);
	i = i < 0 ? 0 : i >= d->nx ? d->nx - 1 : i;
	j = j < 0 ? 0 : j >= d->nz ? d->nz - 1 : j;
	cs_real u = fx - i, w = fz - j;
	cs_real h00 = height_at(d, i, j), h11 = height_at(d, i + 1, j + 1);
	/* the diagonal from (i, j) to (i + 1, j + 1) splits the cell */
	if (u >= w)
		return h00 + u * (height_at(d, i + 1, j) - h00) +
		       w * (h11 - height_at(d, i + 1, j));
	return h00 + w * (height_at(d, i, j + 1) - h00) +
	       u * (h11 - height_at(d, i, j + 1));
}

static bool hf_inside(const struct shape *s, struct vec3 p)
{
	const struct hf_data *d = data(s);
	if (!(p.x >= 0 && p.x <= 1 && p.z >= 0 && p.z <= 1))
		return false;
	return p.y < surface_at(d, p.x, p.z);
}

static struct aabb hf_bounds(const struct shape *s)
{
	const struct hf_data *d = data(s);
	return (struct aabb){ v3(0, d->ymin, 0), v3(1, d->ymax, 1) };
}

static const struct shape_ops hf_shape = {
	.init = hf_init,
	.intersect = hf_intersect,
	.inside = hf_inside,
	.bounds = hf_bounds,
};

static const struct sc_kind_word hf_words[] = {
	{ "smooth", SC_WORD_FLAG, "Height Field" },
	{ "water_level", SC_WORD_VECTOR, "Height Field" },
	{ "hf_gray_16", SC_WORD_BOOL, "Height Field" },
	{ "hf_grey_16", SC_WORD_BOOL, "Height Field" },
};

const struct sc_kind height_field_kind = {
	.name = "height_field",
	.kind = OBJ_HEIGHT_FIELD,
	.read = hf_read,
	.hierarchy = true,
	.extent = hf_extent,
	.dump = hf_dump,
	.export_pov = hf_export,
	.shape = &hf_shape,
	.words = hf_words,
	.nwords = sizeof hf_words / sizeof hf_words[0],
};
