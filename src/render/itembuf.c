/*
 * itembuf.c: marking the directions (or beam cells) in which a light sees
 * a caustic caster.  Probing is ray casting; the closest hit plays the
 * z-buffer.  Marks are then dilated (across cube face edges too, by going
 * through directions) and small casters are added from their bounds.
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "base/alloc.h"
#include "render/itembuf.h"

/* Probe rays per pixel side. */
#define PROBES_PER_SIDE 2
/* A caster whose bounding sphere subtends less than this many pixels
 * could fall between probes: it is marked from its bound instead. */
#define TINY_PIXELS 3.0

struct vec3 itembuf_face_dir(int face, double a, double b)
{
	double s = face % 2 ? -1 : 1;
	switch (face / 2) {
	case 0: return v3(s, a, b);
	case 1: return v3(b, s, a);
	default: return v3(a, b, s);
	}
}

void itembuf_dir_to_face(struct vec3 d, int *face, double *a, double *b)
{
	double ax = fabs(d.x), ay = fabs(d.y), az = fabs(d.z);
	if (ax >= ay && ax >= az) {
		*face = d.x >= 0 ? 0 : 1;
		*a = d.y / ax;
		*b = d.z / ax;
	} else if (ay >= az) {
		*face = d.y >= 0 ? 2 : 3;
		*a = d.z / ay;
		*b = d.x / ay;
	} else {
		*face = d.z >= 0 ? 4 : 5;
		*a = d.x / az;
		*b = d.y / az;
	}
}

/* Solid angle of [0, a] x [0, b] on the plane at distance 1, signed. */
static double corner_solid_angle(double a, double b)
{
	return atan(a * b / sqrt(1 + a * a + b * b));
}

double itembuf_solid_angle(double a0, double a1, double b0, double b1)
{
	return corner_solid_angle(a1, b1) - corner_solid_angle(a0, b1) -
	       corner_solid_angle(a1, b0) + corner_solid_angle(a0, b0);
}

bool itembuf_is_marked(const struct itembuf *ib, int face, int x, int y)
{
	if (face < 0 || face >= ib->nfaces || x < 0 || y < 0 ||
	    x >= ib->res_u || y >= ib->res_v)
		return false;
	return ib->mark[((size_t)face * ib->res_v + y) * ib->res_u + x] & 1;
}

static uint8_t *mark_at(struct itembuf *ib, int face, int x, int y)
{
	return &ib->mark[((size_t)face * ib->res_v + y) * ib->res_u + x];
}

static struct itembuf *new_buffer(int nfaces, int res_u, int res_v)
{
	struct itembuf *ib = cs_calloc(1, sizeof *ib);
	ib->nfaces = nfaces;
	ib->res_u = res_u;
	ib->res_v = res_v;
	ib->mark = cs_calloc((size_t)nfaces * res_u * res_v, 1);
	return ib;
}

void itembuf_free(struct itembuf *ib)
{
	if (!ib)
		return;
	cs_free(ib->mark);
	cs_free(ib);
}

static void note_probe(struct itembuf *ib, bool hit, double dist,
		       double *dist_sum)
{
	ib->probes++;
	if (hit) {
		ib->probe_hits++;
		*dist_sum += dist;
	}
}

/* ------------------------------------------------------------------ cube */

static double cube_step(const struct itembuf *ib)
{
	return 2.0 / ib->res_u;
}

static void probe_cube_pixel(struct itembuf *ib, const struct itembuf_probe *p,
			     struct vec3 light, int f, int x, int y,
			     double *dist_sum)
{
	double d = cube_step(ib);
	bool seen = false;
	for (int j = 0; j < PROBES_PER_SIDE; j++)
		for (int i = 0; i < PROBES_PER_SIDE; i++) {
			double a = -1 + (x + (i + 0.5) / PROBES_PER_SIDE) * d;
			double b = -1 + (y + (j + 0.5) / PROBES_PER_SIDE) * d;
			struct vec3 dir = v3_normalize(itembuf_face_dir(f, a, b));
			double dist = 0;
			bool hit = p->sees_caster(p->ctx, light, dir, &dist);
			note_probe(ib, hit, dist, dist_sum);
			seen |= hit;
		}
	if (seen)
		*mark_at(ib, f, x, y) = 1;
}

/* Marks (with bit 2, folded in later) the pixel that direction dir falls
 * in. */
static void mark_dir(struct itembuf *ib, struct vec3 dir, uint8_t bit)
{
	int f;
	double a, b;
	itembuf_dir_to_face(dir, &f, &a, &b);
	double d = cube_step(ib);
	int x = (int)floor((a + 1) / d), y = (int)floor((b + 1) / d);
	x = x < 0 ? 0 : x >= ib->res_u ? ib->res_u - 1 : x;
	y = y < 0 ? 0 : y >= ib->res_v ? ib->res_v - 1 : y;
	*mark_at(ib, f, x, y) |= bit;
}

/* Each marked pixel marks its 8 neighbours, found through the directions
 * of their centres so that neighbours across a face edge count. */
static void dilate_cube(struct itembuf *ib)
{
	double d = cube_step(ib);
	for (int f = 0; f < 6; f++)
		for (int y = 0; y < ib->res_v; y++)
			for (int x = 0; x < ib->res_u; x++) {
				if (!(*mark_at(ib, f, x, y) & 1))
					continue;
				for (int k = 0; k < 9; k++) {
					double a = -1 + (x + 0.5 + k % 3 - 1) * d;
					double b = -1 + (y + 0.5 + k / 3 - 1) * d;
					mark_dir(ib, itembuf_face_dir(f, a, b), 2);
				}
			}
}

/* A small caster: mark the pixels of its centre and of eight points on
 * its silhouette cone (dilation then closes the gaps). */
static void mark_small_bound(struct itembuf *ib, struct vec3 light,
			     const struct itembuf_bound *bd)
{
	struct vec3 to = v3_sub(bd->centre, light);
	double dist = v3_length(to);
	if (!(dist > 0))
		return;
	struct vec3 w = v3_scale(to, 1 / dist);
	struct vec3 t = fabs(w.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0);
	struct vec3 u = v3_normalize(v3_cross(w, t)), v = v3_cross(w, u);
	double r = bd->radius / dist;	/* tangent of the cone, about */
	mark_dir(ib, w, 1);
	for (int k = 0; k < 8; k++) {
		double phi = k * (CS_PI / 4);
		struct vec3 dir = v3_add(w, v3_add(v3_scale(u, r * cos(phi)),
						   v3_scale(v, r * sin(phi))));
		mark_dir(ib, dir, 1);
	}
}

static void mark_bounds_cube(struct itembuf *ib, struct vec3 light,
			     const struct itembuf_bound *bounds, size_t n)
{
	double pixel = cube_step(ib);	/* radians, near a face centre */
	for (size_t i = 0; i < n; i++) {
		double dist = v3_length(v3_sub(bounds[i].centre, light));
		if (!isfinite(bounds[i].radius))
			continue;	/* unbounded: the probes find it */
		if (dist <= bounds[i].radius) {
			/* the light is inside the bound: anything may be
			 * seen, so keep every pixel the probes found plus
			 * all others; rare (a lamp in a glass shade) */
			memset(ib->mark, 1, (size_t)6 * ib->res_u * ib->res_v);
			return;
		}
		if (bounds[i].radius / dist < TINY_PIXELS * pixel)
			mark_small_bound(ib, light, &bounds[i]);
	}
}

static void finish_marks(struct itembuf *ib)
{
	size_t n = (size_t)ib->nfaces * ib->res_u * ib->res_v;
	ib->nmarked = 0;
	for (size_t i = 0; i < n; i++) {
		ib->mark[i] = ib->mark[i] ? 1 : 0;
		ib->nmarked += ib->mark[i];
	}
}

static double cube_marked_solid_angle(const struct itembuf *ib)
{
	double d = cube_step(ib), sum = 0;
	for (int f = 0; f < 6; f++)
		for (int y = 0; y < ib->res_v; y++)
			for (int x = 0; x < ib->res_u; x++)
				if (itembuf_is_marked(ib, f, x, y))
					sum += itembuf_solid_angle(
						-1 + x * d, -1 + (x + 1) * d,
						-1 + y * d, -1 + (y + 1) * d);
	return sum;
}

struct itembuf *itembuf_cube(const struct itembuf_probe *probe,
			     struct vec3 light, int res,
			     const struct itembuf_bound *bounds, size_t nbounds)
{
	struct itembuf *ib = new_buffer(6, res, res);
	double dist_sum = 0;
	for (int f = 0; f < 6; f++)
		for (int y = 0; y < res; y++)
			for (int x = 0; x < res; x++)
				probe_cube_pixel(ib, probe, light, f, x, y,
						 &dist_sum);
	mark_bounds_cube(ib, light, bounds, nbounds);
	dilate_cube(ib);
	finish_marks(ib);
	ib->total_measure = 4 * CS_PI;
	ib->marked_measure = cube_marked_solid_angle(ib);
	ib->caster_distance = ib->probe_hits ? dist_sum / ib->probe_hits : 0;
	return ib;
}

/* ------------------------------------------------------------------ beam */

static double beam_pixel(const struct itembuf *ib)
{
	return ib->width / ib->res_u;
}

static void probe_beam_pixel(struct itembuf *ib, const struct itembuf_probe *p,
			     int x, int y, double *dist_sum)
{
	double px = beam_pixel(ib);
	bool seen = false;
	for (int j = 0; j < PROBES_PER_SIDE; j++)
		for (int i = 0; i < PROBES_PER_SIDE; i++) {
			double s = (x + (i + 0.5) / PROBES_PER_SIDE) * px;
			double t = (y + (j + 0.5) / PROBES_PER_SIDE) * px;
			struct vec3 org = v3_add(ib->org,
				v3_add(v3_scale(ib->axis_u, s),
				       v3_scale(ib->axis_v, t)));
			double dist = 0;
			bool hit = p->sees_caster(p->ctx, org, ib->dir, &dist);
			note_probe(ib, hit, dist, dist_sum);
			seen |= hit;
		}
	if (seen)
		*mark_at(ib, 0, x, y) = 1;
}

static void mark_rect(struct itembuf *ib, int x0, int y0, int x1, int y1,
		      uint8_t bit)
{
	x0 = x0 < 0 ? 0 : x0;
	y0 = y0 < 0 ? 0 : y0;
	x1 = x1 >= ib->res_u ? ib->res_u - 1 : x1;
	y1 = y1 >= ib->res_v ? ib->res_v - 1 : y1;
	for (int y = y0; y <= y1; y++)
		for (int x = x0; x <= x1; x++)
			*mark_at(ib, 0, x, y) |= bit;
}

static void dilate_beam(struct itembuf *ib)
{
	for (int y = 0; y < ib->res_v; y++)
		for (int x = 0; x < ib->res_u; x++)
			if (*mark_at(ib, 0, x, y) & 1)
				mark_rect(ib, x - 1, y - 1, x + 1, y + 1, 2);
}

static void mark_bounds_beam(struct itembuf *ib,
			     const struct itembuf_bound *bounds, size_t n)
{
	double px = beam_pixel(ib);
	for (size_t i = 0; i < n; i++) {
		double r = bounds[i].radius;
		if (!isfinite(r) || r >= TINY_PIXELS * px)
			continue;
		struct vec3 rel = v3_sub(bounds[i].centre, ib->org);
		double s = v3_dot(rel, ib->axis_u), t = v3_dot(rel, ib->axis_v);
		mark_rect(ib, (int)floor((s - r) / px), (int)floor((t - r) / px),
			  (int)floor((s + r) / px), (int)floor((t + r) / px), 1);
	}
}

struct itembuf *itembuf_beam(const struct itembuf_probe *probe,
			     struct vec3 org, struct vec3 axis_u,
			     struct vec3 axis_v, double width, double height,
			     struct vec3 dir, int res,
			     const struct itembuf_bound *bounds, size_t nbounds)
{
	/* square pixels, the longer side with res of them */
	if (height > width) {
		struct vec3 ta = axis_u;
		axis_u = axis_v;
		axis_v = ta;
		double tw = width;
		width = height;
		height = tw;
	}
	int res_v = (int)ceil(res * height / width);
	struct itembuf *ib = new_buffer(1, res, res_v < 1 ? 1 : res_v);
	ib->beam = true;
	ib->org = org;
	ib->axis_u = axis_u;
	ib->axis_v = axis_v;
	ib->dir = dir;
	ib->width = width;
	ib->height = ib->res_v * (width / res);
	double dist_sum = 0;
	for (int y = 0; y < ib->res_v; y++)
		for (int x = 0; x < ib->res_u; x++)
			probe_beam_pixel(ib, probe, x, y, &dist_sum);
	mark_bounds_beam(ib, bounds, nbounds);
	dilate_beam(ib);
	finish_marks(ib);
	double px = beam_pixel(ib);
	ib->total_measure = ib->width * ib->height;
	ib->marked_measure = ib->nmarked * px * px;
	ib->caster_distance = ib->probe_hits ? dist_sum / ib->probe_hits : 0;
	return ib;
}

/* ------------------------------------------------------------------ keep */

void itembuf_keep(struct itembuf *ib, const uint8_t *keep)
{
	size_t n = (size_t)ib->nfaces * ib->res_u * ib->res_v;
	for (size_t i = 0; i < n; i++)
		ib->mark[i] = keep[i] ? ib->mark[i] : 0;
	finish_marks(ib);
	double px = beam_pixel(ib);
	ib->marked_measure = ib->beam ? ib->nmarked * px * px
				      : cube_marked_solid_angle(ib);
}
