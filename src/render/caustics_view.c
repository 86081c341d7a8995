/*
 * caustics_view.c: fitting a light's ray grid to what the camera sees
 * (issue 22).  Every marked pixel of the light's item buffer is probed
 * with VIEW_PROBES^2 rays through the casters' specular chains
 * (importance.h) and, with negative shadows, along the unbent path; each
 * landing asks the eye's importance map for the spacing the image needs
 * there.  A pixel none of whose landings is seen is unmarked, but for a
 * one-pixel ring around the seen ones, whose rays are their edge rays'
 * grid neighbours (the adaptive kernel needs them).  A seen pixel asks
 * for the cells per side that the length its landing spans on the
 * receiver along each grid axis needs at the spacing asked there; where a
 * probe's neighbours took other paths, the span is the one the light's
 * own spread gives, unfocused.  Each column and row of pixels then gets
 * the most its seen pixels ask (a tensor grid, raygrid.h), so the rays
 * are dense only where the image needs them.  A dispersed light's one
 * grid serves all its wavefronts: its probes follow its extreme
 * wavelengths too, and the pixel asks what the most demanding needs.
 */
#include "cscene.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "render/casters.h"
#include "render/caustics_pass.h"
#include "render/importance.h"
#include "render/itembuf.h"
#include "render/light.h"
#include "render/pattern.h"
#include "render/raygrid.h"

/* Probe rays per item buffer pixel side. */
#define VIEW_PROBES 2
/* Wavelengths a dispersed light's probes follow: the nominal index and
 * the light's shortest and longest wavelengths, whose landings bound the
 * others' (the grid is shared by all its wavefronts, so it is graded by
 * the most demanding). */
#define VIEW_WAVES 3
/* Receiver landings kept per probe (one per path of its chain and
 * wavelength). */
#define MAX_LANDINGS (8 * VIEW_WAVES)
/* Hits of casters an unbent shadow path skips before it gives up. */
#define MAX_SKIPS 64
/* An oblique landing stretches the unfocused span no further. */
#define MIN_COS 0.02
/* Pixels kept around the seen ones: their rays are the edge rays' grid
 * neighbours. */
#define RING 1
/* A landing's span counts as no more than SPREAD_MAX times the light's
 * own unfocused one: rays diverging faster (along a fold, leaving a facet
 * near grazing) light the receiver at most 1/SPREAD_MAX as brightly as
 * the direct light along that axis, and the adaptive kernel widens their
 * splats to fill it; resolving them to the pixel asked up to thousands of
 * cells a side (the stdlib crystal: 1611 at 80x60). */
#define SPREAD_MAX 8.0
/* An edge of the light's own is as sharp on the receiver as the cells: a
 * seen pixel holding one asks for cells EDGE_SHARPER times finer than its
 * unfocused span needs at the spacing asked there, a fraction of the
 * pixel (it asked for all the density before, so a light's full ask was
 * unbounded).  At 2 the stdlib diamond under one wavelength shot 37 %
 * fewer rays at twice the error, worse than a uniform grid of as many;
 * at 8 its rays and error, and the prism's, are those of all the density. */
#define EDGE_SHARPER 8.0
/* A dispersed wavefront's splats are gaussians (wavefront.c: a tent has
 * no wavelength axis), which resolve less than the tents the asks are
 * made for: such a light's landings ask DISPERSED_FINER times the cells.
 * The stdlib prism at medium against a uniform render at 4 times its
 * density: mae 1.35e-4 for its uniform grid, graded at 1, 2 and 3 times
 * 2.33e-4, 1.56e-4, 1.20e-4 (its slit beam's streak needs them). */
#define DISPERSED_FINER 3.0

struct landing {
	uint64_t sig;
	struct vec3 p;
	double need;		/* spacing asked there; 0: unseen */
	double span0;		/* the unfocused span of a pixel side */
};

struct probe {
	struct landing l[MAX_LANDINGS];
	int n;
};

struct walk {
	const struct imp_map *im;
	struct probe *pr;
	uint64_t wave;		/* the wavelength's index, in the signatures */
	double side;		/* pixel side: angle (cube) or length (beam) */
	bool beam;
};

static bool is_caster(const void *ctx, const struct sc_object *o)
{
	return casters_id(ctx, o) >= 0;
}

static void add_landing(struct walk *wk, const struct hit *h, struct vec3 dir,
			double length, uint64_t sig)
{
	if (wk->pr->n == MAX_LANDINGS)
		return;
	struct landing *l = &wk->pr->l[wk->pr->n++];
	double cos_r = fabs(v3_dot(v3_normalize(dir), h->ng));
	l->sig = sig ^ ((uint64_t)h->prim_id << 32 | h->face) ^
		 wk->wave * HASH_GOLDEN64;
	l->p = h->p;
	l->need = imp_spacing_at(wk->im, h->p);
	l->span0 = wk->side * (wk->beam ? 1 : length) /
		   sqrt(fmax(cos_r, MIN_COS));
}

static void land(void *ctx, const struct hit *h, struct vec3 dir,
		 double length, int depth, uint64_t sig)
{
	(void)depth;
	add_landing(ctx, h, dir, length, sig);
}

/* The shadow ray's landing (wavefront.c's shadow_ray): past the casters
 * along the unbent ray, on the first receiver. */
static void shadow_landing(const struct pass *P, struct walk *wk,
			   struct ray r)
{
	struct hit h;
	bool first = true;
	for (int i = 0; i < MAX_SKIPS; i++) {
		if (!world_intersect_nochart(P->w, &r, &h))
			return;
		bool caster = casters_id(P->casters, h.obj) >= 0;
		if (first && !caster)
			return;	/* no caster in the way: no shadow */
		first = false;
		if (!caster) {
			const struct sc_texture *t = h.texture && h.texture->pattern ?
				pattern_texture_at(h.texture, h.p) : h.texture;
			if (t && t->finish && t->finish->diffuse > 0)
				add_landing(wk, &h, r.dir, h.t, 1);
			return;
		}
		r.org = world_hit_origin(&h, r.dir);
		r.tmin = 0;
		r.tmax = HUGE_VAL;
	}
}

static struct ray probe_ray(const struct lp_light *L, int f, double x,
			    double y)
{
	const struct itembuf *ib = L->ib;
	struct ray r = { .tmin = 0, .tmax = HUGE_VAL };
	if (ib->beam) {
		double px = ib->width / ib->res_u;
		r.org = v3_add(ib->org, v3_add(v3_scale(ib->axis_u, x * px),
					       v3_scale(ib->axis_v, y * px)));
		r.dir = ib->dir;
	} else {
		double d = 2.0 / ib->res_u;
		r.org = L->light->location;
		r.dir = v3_normalize(itembuf_face_dir(f, -1 + x * d,
						      -1 + y * d));
	}
	return r;
}

/* What a probe ray meets first, and whether the light reaches it there
 * (a spotlight's cone, a cylinder's radius). */
struct first {
	const struct sc_object *obj;
	bool lit;
};

static struct first first_of(const struct pass *P, const struct lp_light *L,
			     struct ray r)
{
	struct hit h;
	struct first f = { NULL, false };
	if (!world_intersect_nochart(P->w, &r, &h))
		return f;
	struct vec3 dir;
	cs_real dist;
	light_toward(&L->shape, v3(0, 0, 0), h.p, &dir, &dist);
	f.obj = h.obj;
	f.lit = light_attenuation(&L->shape, h.p, dir, dist) > 0;
	return f;
}

/* The cells per side pixel (f, x, y) asks for along u and v (cells[0],
 * cells[1]); false: nothing of it is seen.  A pixel whose probes meet
 * different objects first or leave the light's beam holds an edge of the
 * light's own (a caster's silhouette, a slit, a spotlight's cone) that
 * only the cells resolve: seen, it asks for EDGE_SHARPER times its
 * unfocused span's cells. */
static bool pixel_cells(const struct pass *P, const struct lp_light *L,
			const struct imp_map *im, int f, int x, int y,
			double cells[2])
{
	const struct itembuf *ib = L->ib;
	double d = 2.0 / ib->res_u, a = -1 + x * d, b = -1 + y * d;
	struct probe pr[VIEW_PROBES][VIEW_PROBES];
	struct walk wk = { .im = im, .beam = ib->beam,
		.side = ib->beam ? ib->width / ib->res_u :
			sqrt(itembuf_solid_angle(a, a + d, b, b + d)) };
	struct imp_chain chain = { .w = P->w,
		.max_depth = P->scene->global.caustics.max_depth,
		.reflect = L->reflect, .refract = L->refract,
		.is_caster = is_caster, .ctx = P->casters,
		.receive = land, .rctx = &wk };
	double finer = L->nwaves > 1 ? DISPERSED_FINER : 1;
	bool shadows = P->scene->global.caustics.shadow_rays_negative &&
		       L->refract, edge = false, seen = false;
	const cs_real waves[VIEW_WAVES] = { 0, L->lambda_nm[0],
					    L->lambda_nm[L->nwaves - 1] };
	int nwaves = L->nwaves > 1 ? VIEW_WAVES : 1;
	struct first first0 = { NULL, false };
	for (int j = 0; j < VIEW_PROBES; j++)
		for (int i = 0; i < VIEW_PROBES; i++) {
			struct ray r = probe_ray(L, f, x + (i + 0.5) / VIEW_PROBES,
						 y + (j + 0.5) / VIEW_PROBES);
			struct first fi = first_of(P, L, r);
			if (i + j == 0)
				first0 = fi;
			edge |= fi.obj != first0.obj || fi.lit != first0.lit;
			wk.pr = &pr[j][i];
			wk.pr->n = 0;
			for (int k = 0; k < nwaves; k++) {
				chain.lambda_nm = waves[k];
				wk.wave = (uint64_t)k;
				imp_follow(&chain, r, 1);
			}
			wk.wave = 0;
			if (shadows)
				shadow_landing(P, &wk, r);
		}
	cells[0] = cells[1] = 0;
	double edge_cells = 0;
	for (int j = 0; j < VIEW_PROBES; j++)
		for (int i = 0; i < VIEW_PROBES; i++)
			for (int k = 0; k < pr[j][i].n; k++) {
				const struct landing *l = &pr[j][i].l[k];
				if (!(l->need > 0))
					continue;
				seen = true;
				edge_cells = fmax(edge_cells,
						  EDGE_SHARPER * l->span0 / l->need);
				/* the probes at +1 along u and along v (wrapping
				 * round: the same distance the other way) */
				const struct probe *nb[2] = {
					&pr[j][(i + 1) % VIEW_PROBES],
					&pr[(j + 1) % VIEW_PROBES][i] };
				for (int n = 0; n < 2; n++) {
					double span = 0;
					for (int m = 0; m < nb[n]->n; m++)
						if (nb[n]->l[m].sig == l->sig)
							span = fmax(span, VIEW_PROBES *
								v3_length(v3_sub(nb[n]->l[m].p, l->p)));
					if (!(span > 0))
						span = l->span0;
					span = fmin(span, SPREAD_MAX * l->span0);
					cells[n] = fmax(cells[n], finer * span /
								  l->need);
				}
			}
	if (edge)
		for (int n = 0; n < 2; n++)
			cells[n] = fmax(cells[n], edge_cells);
	return seen;
}

/* Keeps the seen pixels of face f and their ring (seen: 1 per pixel). */
static void keep_ring(const struct itembuf *ib, int f, const uint8_t *seen,
		      uint8_t *keep)
{
	int w = ib->res_u, h = ib->res_v;
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			if (!seen[(size_t)y * w + x])
				continue;
			for (int dy = -RING; dy <= RING; dy++)
				for (int dx = -RING; dx <= RING; dx++) {
					int u = x + dx, v = y + dy;
					if (u >= 0 && v >= 0 && u < w && v < h)
						keep[((size_t)f * h + v) * w + u] = 1;
				}
		}
}

double caustics_view_cells(const struct pass *P, struct lp_light *L,
			   const struct imp_map *im, struct caustics_stats *st)
{
	struct itembuf *ib = (struct itembuf *)L->ib;
	size_t face = (size_t)ib->res_u * ib->res_v;
	uint8_t *keep = cs_calloc(face * ib->nfaces, 1);
	uint8_t *seen = cs_malloc(face);
	float *want = cs_malloc(2 * face * ib->nfaces * sizeof *want);
	double cells = 0;
	for (int f = 0; f < ib->nfaces; f++) {
		memset(seen, 0, face);
		for (int y = 0; y < ib->res_v; y++)
			for (int x = 0; x < ib->res_u; x++) {
				size_t i = (size_t)y * ib->res_u + x;
				float *w = &want[2 * (f * face + i)];
				w[0] = w[1] = -1;
				double c[2];
				if (!itembuf_is_marked(ib, f, x, y) ||
				    !pixel_cells(P, L, im, f, x, y, c))
					continue;
				seen[i] = 1;
				w[0] = (float)fmin(c[0], (double)FLT_MAX);
				w[1] = (float)fmin(c[1], (double)FLT_MAX);
				cells = fmax(cells, fmax(c[0], c[1]));
			}
		keep_ring(ib, f, seen, keep);
	}
	st->view_most_cells = fmax(st->view_most_cells, cells);
	st->view_pixels += ib->nmarked;
	itembuf_keep(ib, keep);
	st->view_kept += ib->nmarked;
	cs_free(seen);
	cs_free(keep);
	cs_free(L->view_want);
	L->view_want = want;
	return cells;
}

/* The cells per pixel side of g when every column and row of it has the
 * same (the uniform grid of that many is the same grid); 0: they vary. */
static int uniform_cells(const struct rg_grid *g, const struct itembuf *ib)
{
	int k = g->max_cells;
	for (int f = 0; f < g->nfaces; f++)
		for (int a = 0; a < 2; a++)
			if (g->axis[f][a].ncells != k * (a ? ib->res_v : ib->res_u))
				return 0;
	return k;
}

bool caustics_view_grid(struct lp_light *L, double clip_max, double rays)
{
	const struct itembuf *ib = L->ib;
	double clip = rg_clip_for(ib, L->view_want, clip_max, rays);
	struct rg_grid *g = rg_build(ib, L->view_want, clip);
	cs_free(L->view_want);
	L->view_want = NULL;
	int k = uniform_cells(g, ib);
	double pixel = ib->beam ? ib->width / ib->res_u : 2.0 / ib->res_u;
	L->cells_per_pixel = k ? k : g->max_cells;
	L->cell = pixel / L->cells_per_pixel;
	if (k)
		rg_free(g);
	else
		L->grid = g;
	return clip < clip_max;
}

double caustics_view_rays(const struct lp_light *L, double clip_max)
{
	return rg_rays(L->ib, L->view_want, clip_max);
}
