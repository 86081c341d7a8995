/*
 * caustics.c: the light pass as a whole.  It decides which objects cast
 * caustics, builds each light's item buffer and ray grid (density from
 * the scene's caustics {} or POV-Ray photons {} settings), runs the
 * wavefront blocks of all lights on the threads, and rasterises the
 * splats into one sparse illumination map per receiving chart.  Given the
 * camera (caustics_build_viewed), rays whose kernel fits in a pixel-sized
 * view texel arrive as per-block bins instead and go to the chart's view
 * maps (viewgrid.h), so no map is finer than the image can show.
 * Tracing and footprints are wavefront.c's, kernels splat.c's, maps
 * imap.c's.
 *
 * Results do not depend on the thread count: blocks are independent, and
 * each map texel sums its splats in one fixed order (light, block, ray).
 */
#include "cscene.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "base/clock.h"
#include "base/hash.h"
#include "base/parallel.h"
#include "base/table.h"
#include "render/casters.h"
#include "render/caustics.h"
#include "render/imap.h"
#include "render/itembuf.h"
#include "render/light.h"
#include "render/wavefront.h"
#include "render/render.h"
#include "render/splat.h"
#include "render/viewgrid.h"
#include "scene/query.h"
#include "spectral/spectrum.h"

/* Item buffer pixels per cube face side, and along a beam's longer side;
 * a density too low for one ray per pixel coarsens them, down to MIN_RES
 * (the density then rules, not the buffer). */
#define CUBE_RES 64
#define BEAM_RES 128
#define MIN_RES 16
/* Texel side per median ray spacing on the chart: splats of the median
 * footprint (sigma 0.7 spacing) then span about 1.4 texels. */
#define TEXEL_PER_SPACING 0.5
/* Kernel sigma bounds in texels: below half a texel a kernel is a point;
 * the upper bound caps the cost of strongly diverging rays. */
#define SIGMA_MIN_TEXELS 0.5
#define SIGMA_MAX_TEXELS 16.0
/* Levels of a chart's map pyramid (texels up to 2^11 times the finest). */
#define MAP_LEVELS 12
/* Splats per parallel job when bounding kernels. */
#define SPLAT_CHUNK 4096
/* Threads the pass will use at most. */
#define MAX_THREADS 256

/* ---------------------------------------------------------- the lights */

struct probe_ctx {
	const struct world *w;
	const struct casters *c;
	int group;		/* of the casters sought; -1: any */
};

static bool probe_sees_caster(void *ctx, struct vec3 org, struct vec3 dir,
			      double *dist)
{
	const struct probe_ctx *p = ctx;
	struct ray r = { org, dir, 0, INFINITY, 0 };
	struct hit h;
	if (!world_intersect(p->w, &r, &h) || casters_id(p->c, h.obj) < 0 ||
	    (p->group >= 0 && casters_group(p->c, h.obj) != p->group))
		return false;
	*dist = h.t;
	return true;
}

static bool is_beam(const struct sc_light *l)
{
	return l->kind == LIGHT_PARALLEL || l->kind == LIGHT_CYLINDER;
}

/* Two unit vectors completing unit d to a frame. */
static void frame_of(struct vec3 d, struct vec3 *u, struct vec3 *v)
{
	struct vec3 t = fabs(d.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0);
	*u = v3_normalize(v3_cross(d, t));
	*v = v3_cross(d, *u);
}

/* The beam's cross-section that covers the casters: their boxes (the
 * unbounded ones cut to the scene's bounded objects) projected onto the
 * light's plane, cut to a cylinder light's falloff radius. */
static struct itembuf *beam_buffer(const struct sc_scene *scene,
				   const struct sc_light *l,
				   const struct itembuf_probe *probe,
				   const struct itembuf_bound *bounds,
				   size_t nbounds, int res)
{
	struct vec3 dir = v3_normalize(v3_sub(l->point_at, l->location)), u, v;
	frame_of(dir, &u, &v);
	struct aabb clip = casters_scene_box(scene);
	double lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
	for (size_t i = 0; i < nbounds; i++) {
		struct aabb b = aabb_around(bounds[i].centre, bounds[i].radius);
		if (!isfinite(bounds[i].radius))
			b = clip;
		if (!sc_bounds_finite(b))
			continue;
		for (int k = 0; k < 8; k++) {
			struct vec3 p = v3(k & 1 ? b.hi.x : b.lo.x,
					   k & 2 ? b.hi.y : b.lo.y,
					   k & 4 ? b.hi.z : b.lo.z);
			struct vec3 rel = v3_sub(p, l->location);
			double s = v3_dot(rel, u), t = v3_dot(rel, v);
			lo[0] = fmin(lo[0], s); hi[0] = fmax(hi[0], s);
			lo[1] = fmin(lo[1], t); hi[1] = fmax(hi[1], t);
		}
	}
	if (l->kind == LIGHT_CYLINDER)
		for (int k = 0; k < 2; k++) {
			lo[k] = fmax(lo[k], -l->falloff);
			hi[k] = fmin(hi[k], l->falloff);
		}
	if (!(hi[0] > lo[0] && hi[1] > lo[1]))
		return NULL;
	struct vec3 org = v3_add(l->location, v3_add(v3_scale(u, lo[0]),
						      v3_scale(v, lo[1])));
	return itembuf_beam(probe, org, u, v, hi[0] - lo[0], hi[1] - lo[1], dir,
			    res, bounds, nbounds);
}

/* Rays per steradian (cube) or per unit area (beam) for this light. */
static double light_density(const struct sc_caustics *cs,
			    const struct lp_light *L, size_t nlights)
{
	const struct itembuf *ib = L->ib;
	double d = ib->caster_distance > 0 ? ib->caster_distance : 1;
	double k = L->share * L->density_mult;
	if (cs->density > 0)
		return k * (ib->beam ? cs->density / (d * d) : cs->density);
	if (cs->photon_spacing > 0) {
		double s = cs->photon_spacing;
		return k * (ib->beam ? 1 / (s * s) : (d / s) * (d / s));
	}
	/* a count is split over all the points shot */
	double rays = cs->photon_count > 0 ?
		      L->density_mult * (double)cs->photon_count / (double)nlights :
		      k * DEFAULT_RAYS_PER_LIGHT;
	return rays / ib->marked_measure;
}

/* Ray cells per item buffer pixel side that the density asks for. */
static double raw_cells_per_pixel(const struct itembuf *ib, double density)
{
	if (ib->beam)
		return ib->width / ib->res_u * sqrt(density);
	/* a face's mean cell solid angle is (2 pi / 3) / N^2 */
	return sqrt(density * 2 * CS_PI / 3) / ib->res_u;
}

/* The ray grid: cells per item buffer pixel from the density, at least
 * one, and at most what the light's budget of ray traces (cells times
 * wavefronts) allows; true when the budget cut it. */
static bool choose_grid(struct lp_light *L, double density, double budget)
{
	const struct itembuf *ib = L->ib;
	double pixel = ib->beam ? ib->width / ib->res_u : 2.0 / ib->res_u;
	double cap = floor(sqrt(budget / L->nwaves / (double)ib->nmarked));
	double s = ceil(fmax(raw_cells_per_pixel(ib, density), 1));
	bool capped = s > cap && cap >= 1;
	s = capped ? cap : s;
	L->cells_per_pixel = (int)s;
	L->cell = pixel / s;
	return capped;
}

/* Ray traces light L asks for at density. */
static double traces_asked(const struct lp_light *L, double density)
{
	double s = ceil(fmax(raw_cells_per_pixel(L->ib, density), 1));
	return s * s * (double)L->ib->nmarked * L->nwaves;
}

/* The wavefronts: one RGB one, or through dispersion one per stratified
 * wavelength carrying the light's spectrum there as RGB, the shares
 * rescaled per channel to add up to the light's colour exactly (so a
 * white light through non-dispersive glass stays exactly white). */
static void choose_waves(struct lp_light *L, const struct sc_scene *scene,
			 bool dispersive)
{
	const cs_real c[3] = { L->light->colour.r, L->light->colour.g,
			       L->light->colour.b };
	int n = scene->global.spectral_samples;
	n = !dispersive || n < 1 ? 1 : n > LP_MAX_WAVES ? LP_MAX_WAVES : n;
	L->nwaves = n;
	if (n == 1) {
		L->lambda_nm[0] = 0;
		for (int k = 0; k < 3; k++)
			L->wave_rgb[0][k] = c[k];
		return;
	}
	double u[LP_MAX_WAVES], sum[3] = { 0, 0, 0 };
	for (int i = 0; i < n; i++)
		u[i] = 0.5;
	spec_stratified_wavelengths(n, u, L->lambda_nm);
	for (int i = 0; i < n; i++) {
		cs_real w[3];
		spec_rgb_weight(L->lambda_nm[i], w);
		double value = spec_rgb_to_value(c, L->lambda_nm[i]);
		for (int k = 0; k < 3; k++) {
			L->wave_rgb[i][k] = w[k] * value / n;
			sum[k] += L->wave_rgb[i][k];
		}
	}
	for (int k = 0; k < 3; k++)
		for (int i = 0; i < n && fabs(sum[k]) > 1e-12; i++)
			L->wave_rgb[i][k] *= c[k] / sum[k];
}

static void light_media(const struct world *w, struct lp_light *L)
{
	const struct sc_object *in[LP_MAX_MEDIA];
	size_t n = world_solids_containing(w, L->light->location, in,
					   LP_MAX_MEDIA);
	L->nmedia = 0;
	for (size_t i = 0; i < n; i++)
		if (in[i]->interior)
			L->media[L->nmedia++] = in[i]->interior;
}

/* ------------------------------------------------------------ threads */

/* Runs fn(ctx, j, worker) for j in [0, njobs) on at most threads workers
 * (base/parallel.h), as many as there are jobs and MAX_THREADS allow, so
 * that worker < threads for the callers' per-worker arrays.  A stoppable
 * loop ends early once a stop is requested, leaving the jobs not run as
 * they were. */
static void run_jobs(int threads, size_t njobs, bool stoppable,
		     parallel_fn *fn, void *ctx)
{
	if (threads < 1)
		threads = 1;
	if (threads > MAX_THREADS)
		threads = MAX_THREADS;
	if ((size_t)threads > njobs)
		threads = njobs ? (int)njobs : 1;
	struct parallel p = { .threads = threads };
	p.stop = stoppable ? render_stop_requested : NULL;
	parallel_for(&p, njobs, fn, ctx);
}

/* -------------------------------------------------------------- tracing */

struct job {
	size_t light;
	struct lp_block block;
};

struct trace_ctx {
	const struct lp_scene *S;
	const struct lp_light *lights;
	const struct job *jobs;
	struct lp_result *results;
	struct lp_scratch **scratch;
};

static void trace_job(void *ctx, size_t j, int worker)
{
	struct trace_ctx *t = ctx;
	lp_trace_block(t->S, &t->lights[t->jobs[j].light], &t->jobs[j].block,
		       t->scratch[worker], &t->results[j]);
}

/* ------------------------------------------------------------- the maps */

/* A receiving chart's maps: level L has texels 2^L times the finest, and
 * holds the splats that are about 1 to 2 of its texels wide, so a
 * strongly diverging ray costs a few coarse texels instead of thousands
 * of fine ones.  Irradiance is the sum over levels. */
struct chart {
	uint64_t key;
	struct imap *level[MAP_LEVELS];	/* NULL where no splat went */
	double texel;		/* of level 0 */
	/* the view texel maps of the rays binned as points (viewgrid.h),
	 * one per view level that received some, texel 2^level */
	struct view_map {
		int level;
		struct imap *map;
	} *views;
	size_t nviews;
};

struct caustic_maps {
	struct chart *charts;	/* sorted by key */
	size_t ncharts;
	struct casters casters;
	bool negative;
	double power_scale;	/* of the maps' texels (power_reference) */
	const struct sc_light **covering;	/* lights shot that refract */
	size_t ncovering;
};

/* One chart while its map is made. */
struct chart_work {
	const struct lp_splat **splats;	/* in deposit order */
	size_t n;
	struct imap *map;
	double texel;
	double sigma_fixed;	/* texels; 0: adaptive kernels */
	struct bounds {
		int32_t x0, y0, x1, y1;
		double norm;	/* weight sum, of kernels over tile rows */
		bool ok;
	} *bounds;
	int32_t ty0;		/* first band */
	size_t nrows;		/* bands */
	uint32_t *row_start;	/* nrows + 1 offsets into row_splats */
	uint32_t *row_splats;
	struct splat_weights *weights;	/* one per worker */
};

static bool make_kernel(const struct chart_work *cw, const struct lp_splat *sp,
			struct splat_kernel *k)
{
	double it = 1 / cw->texel, it2 = it * it, cu = sp->u * it, cv = sp->v * it;
	double cov[3] = { (double)sp->cov[0] * it2, (double)sp->cov[1] * it2,
			  (double)sp->cov[2] * it2 };
	double fan[4][2];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 2; j++)
			fan[i][j] = (double)sp->fan[i][j] * it;
	if (cw->sigma_fixed > 0) {
		cov[0] = cov[2] = cw->sigma_fixed * cw->sigma_fixed;
		cov[1] = 0;
	} else if (splat_tent_init(k, cu, cv, fan)) {
		return true;
	}
	/* a gaussian is centred on the ray's footprint, the cell between
	 * the midpoints to its neighbours (wavefront.c's footprint_centre;
	 * a zero fan: already there) */
	for (int i = 0; i < 4; i++) {
		cu += 0.25 * fan[i][0];
		cv += 0.25 * fan[i][1];
	}
	return splat_kernel_init(k, cu, cv, cov, SIGMA_MIN_TEXELS,
				 SIGMA_MAX_TEXELS);
}

/* The texel rows of one parallel deposit job: BAND_TILES tile rows, so
 * that few kernels reach over two bands (those are weighed twice). */
#define BAND_TILES 4
#define BAND (BAND_TILES * IMAP_TILE)

static int32_t floor_div(int32_t y, int32_t d)
{
	return y >= 0 ? y / d : -((-y - 1) / d) - 1;
}

static int32_t band_of(int32_t y)
{
	return floor_div(y, BAND);
}

/* Kernel bounds, and the weight sums of kernels that reach over more
 * than one band (the others are summed as they are deposited). */
static void bound_chunk(void *ctx, size_t j, int worker)
{
	struct chart_work *cw = ctx;
	size_t end = (j + 1) * SPLAT_CHUNK < cw->n ? (j + 1) * SPLAT_CHUNK : cw->n;
	struct splat_weights *sw = &cw->weights[worker];
	for (size_t i = j * SPLAT_CHUNK; i < end; i++) {
		struct splat_kernel k;
		struct bounds *b = &cw->bounds[i];
		b->ok = make_kernel(cw, cw->splats[i], &k);
		if (!b->ok)
			continue;
		*b = (struct bounds){ k.x0, k.y0, k.x1, k.y1, 0, true };
		if (band_of(k.y0) != band_of(k.y1)) {
			splat_weigh(&k, k.y0, k.y1 + 1, sw);
			b->norm = sw->sum;
		}
	}
}

/* Reserves the tiles of every kernel (neighbouring rays' kernels mostly
 * share their tiles: a rectangle already reserved is skipped) and bins
 * kernels by band, each band's list in deposit order. */
static void bin_rows(struct chart_work *cw)
{
	int32_t lo = INT32_MAX, hi = INT32_MIN;
	int32_t last[4] = { 1, 1, 0, 0 };	/* tiles of the last reservation */
	for (size_t i = 0; i < cw->n; i++) {
		const struct bounds *b = &cw->bounds[i];
		if (!b->ok)
			continue;
		const int32_t d = IMAP_TILE;
		int32_t t[4] = { floor_div(b->x0, d), floor_div(b->y0, d),
				 floor_div(b->x1, d), floor_div(b->y1, d) };
		if (t[0] < last[0] || t[1] < last[1] || t[2] > last[2] ||
		    t[3] > last[3]) {
			imap_reserve(cw->map, b->x0, b->y0, b->x1, b->y1);
			memcpy(last, t, sizeof last);
		}
		lo = band_of(b->y0) < lo ? band_of(b->y0) : lo;
		hi = band_of(b->y1) > hi ? band_of(b->y1) : hi;
	}
	cw->ty0 = lo;
	cw->nrows = hi >= lo ? (size_t)((int64_t)hi - lo + 1) : 0;
	cw->row_start = cs_calloc(cw->nrows + 1, sizeof *cw->row_start);
	for (size_t i = 0; i < cw->n; i++)
		if (cw->bounds[i].ok)
			for (int32_t r = band_of(cw->bounds[i].y0);
			     r <= band_of(cw->bounds[i].y1); r++)
				cw->row_start[r - lo + 1]++;
	for (size_t r = 0; r < cw->nrows; r++)
		cw->row_start[r + 1] += cw->row_start[r];
	cw->row_splats = cs_malloc((cw->row_start[cw->nrows] + 1) *
				   sizeof *cw->row_splats);
	uint32_t *fill = cs_malloc((cw->nrows + 1) * sizeof *fill);
	memcpy(fill, cw->row_start, (cw->nrows + 1) * sizeof *fill);
	for (size_t i = 0; i < cw->n; i++)
		if (cw->bounds[i].ok)
			for (int32_t r = band_of(cw->bounds[i].y0);
			     r <= band_of(cw->bounds[i].y1); r++)
				cw->row_splats[fill[r - lo]++] = (uint32_t)i;
	cs_free(fill);
}

/* Deposits the part in band `row` of every kernel reaching it: the
 * kernel's weights of those rows only, computed once. */
static void deposit_row(void *ctx, size_t row, int worker)
{
	struct chart_work *cw = ctx;
	struct splat_weights *sw = &cw->weights[worker];
	int32_t y_lo = (cw->ty0 + (int32_t)row) * BAND;
	for (uint32_t e = cw->row_start[row]; e < cw->row_start[row + 1]; e++) {
		uint32_t i = cw->row_splats[e];
		const struct lp_splat *sp = cw->splats[i];
		struct splat_kernel k;
		make_kernel(cw, sp, &k);
		splat_weigh(&k, y_lo, y_lo + BAND, sw);
		double norm = cw->bounds[i].norm > 0 ? cw->bounds[i].norm : sw->sum;
		const double p[3] = { sp->power[0], sp->power[1], sp->power[2] };
		splat_deposit(sw, norm, p, cw->map);
	}
}

/* k-th smallest of v[0..n) (v is reordered): quickselect with a middle
 * pivot and a three-way partition, deterministic. */
static float select_kth(float *v, size_t n, size_t k)
{
	size_t lo = 0, hi = n;
	while (hi - lo > 1) {
		float pivot = v[lo + (hi - lo) / 2], t;
		size_t lt = lo, i = lo, gt = hi;
		while (i < gt) {
			if (v[i] < pivot) {
				t = v[lt]; v[lt++] = v[i]; v[i++] = t;
			} else if (v[i] > pivot) {
				t = v[--gt]; v[gt] = v[i]; v[i] = t;
			} else {
				i++;
			}
		}
		if (k < lt)
			hi = lt;
		else if (k >= gt)
			lo = gt;
		else
			return pivot;
	}
	return v[lo];
}

/* Texel side from the chart's median footprint (paper: resolution follows
 * the wavefront), over its splats and the npoint rays binned as points
 * (point_areas), so that binning leaves the splats' levels as they were;
 * fixed kernels get two texels per sigma. */
static void choose_texel(struct chart_work *cw, const struct sc_caustics *cs,
			 const float *point_areas, size_t npoint)
{
	/* footprint areas, up to the constant factor of wavefront.h */
	float *areas = cs_malloc((cw->n + npoint) * sizeof *areas);
	memcpy(areas + cw->n, point_areas, npoint * sizeof *areas);
	double ulo = INFINITY, uhi = -INFINITY;
	for (size_t i = 0; i < cw->n; i++) {
		const float *c = cw->splats[i]->cov;
		double det = (double)c[0] * (double)c[2] -
			     (double)c[1] * (double)c[1];
		areas[i] = (float)sqrt(fmax(0, det));
		ulo = fmin(ulo, fmin(cw->splats[i]->u, cw->splats[i]->v));
		uhi = fmax(uhi, fmax(cw->splats[i]->u, cw->splats[i]->v));
	}
	const double k2 = LP_SIGMA_PER_SPACING * LP_SIGMA_PER_SPACING;
	size_t n = cw->n + npoint;
	double median = (double)select_kth(areas, n, n / 2) / k2;
	cs_free(areas);
	double spacing = median > 0 ? sqrt(median) : (uhi - ulo) / 4096;
	if (!(spacing > 0))
		spacing = 1e-3;
	cw->texel = TEXEL_PER_SPACING * spacing;
	cw->sigma_fixed = 0;
	if (cs->fixed_kernel) {
		double sigma = cs->fixed_radius > 0 ?
			       cs->fixed_radius / SPLAT_CUTOFF : spacing;
		cw->texel = sigma / 2;
		cw->sigma_fixed = 2;
	}
}

/* The pyramid level of a splat: the coarsest whose texels are no more
 * than half its geometric-mean sigma, and fine enough that its longer
 * axis stays within SIGMA_MAX_TEXELS. */
static int splat_level(const struct lp_splat *sp, double texel0)
{
	double a = sp->cov[0], b = sp->cov[1], c = sp->cov[2];
	double det = a * c - b * b, d = 0.5 * (a - c);
	double s_long = sqrt(fmax(0, 0.5 * (a + c) + sqrt(d * d + b * b)));
	double s_mean = det > 0 ? sqrt(sqrt(det)) : 0;
	int level = 0;
	for (double t = texel0; level + 1 < MAP_LEVELS &&
	     (s_mean > 2 * t || s_long > SIGMA_MAX_TEXELS * t); t *= 2)
		level++;
	return level;
}

static struct imap *build_level(struct chart_work *cw, int threads)
{
	threads = threads < 1 ? 1 : threads > MAX_THREADS ? MAX_THREADS : threads;
	cw->map = imap_new(cw->texel);
	cw->bounds = cs_malloc((cw->n ? cw->n : 1) * sizeof *cw->bounds);
	cw->weights = cs_calloc((size_t)threads, sizeof *cw->weights);
	run_jobs(threads, (cw->n + SPLAT_CHUNK - 1) / SPLAT_CHUNK, false,
		 bound_chunk, cw);
	bin_rows(cw);
	run_jobs(threads, cw->nrows, false, deposit_row, cw);
	for (int i = 0; i < threads; i++)
		splat_weights_fini(&cw->weights[i]);
	cs_free(cw->weights);
	cs_free(cw->bounds);
	cs_free(cw->row_start);
	cs_free(cw->row_splats);
	return cw->map;
}

/* Builds chart ch's levels from its n splats (in deposit order). */
static void build_chart(struct chart *ch, const struct lp_splat **splats,
			size_t n, const float *point_areas, size_t npoint,
			const struct sc_caustics *cs, int threads)
{
	struct chart_work cw = { .splats = splats, .n = n };
	choose_texel(&cw, cs, point_areas, npoint);
	ch->texel = cw.texel;
	uint8_t *level = cs_malloc(n ? n : 1);
	size_t count[MAP_LEVELS] = { 0 };
	for (size_t i = 0; i < n; i++) {
		level[i] = (uint8_t)(cw.sigma_fixed > 0 ? 0 :
				     splat_level(splats[i], cw.texel));
		count[level[i]]++;
	}
	const struct lp_splat **sel = cs_malloc((n ? n : 1) * sizeof *sel);
	double texel = cw.texel;
	for (int L = 0; L < MAP_LEVELS; L++, texel *= 2) {
		if (!count[L])
			continue;
		size_t k = 0;
		for (size_t i = 0; i < n; i++)
			if (level[i] == L)
				sel[k++] = splats[i];
		struct chart_work lw = cw;
		lw.splats = sel;
		lw.n = k;
		lw.texel = texel;
		ch->level[L] = build_level(&lw, threads);
	}
	cs_free(sel);
	cs_free(level);
}

/* The view maps of chart ch from its n bins (in deposit order): one map
 * per view level, each texel the sum of its bins in that order. */
static void build_views(struct chart *ch, const struct vg_bin **bins,
			size_t n, const struct vg_view *view)
{
	for (size_t i = 0; i < n; i++) {
		const struct vg_bin *b = bins[i];
		struct imap *m = NULL;
		for (size_t v = 0; v < ch->nviews && !m; v++)
			if (ch->views[v].level == b->level)
				m = ch->views[v].map;
		if (!m) {
			ch->views = cs_realloc(ch->views, (ch->nviews + 1) *
					       sizeof *ch->views);
			m = imap_new(vg_texel(view, b->level));
			ch->views[ch->nviews++] = (struct view_map){ b->level, m };
		}
		imap_reserve(m, b->x, b->y, b->x, b->y);
		int run;
		float *t = imap_row(m, b->x, b->y, &run);
		for (int c = 0; c < 3; c++)
			t[c] += b->power[c];
	}
}

/* The index of chart key in ki, numbered in the order first seen: for
 * grouping.  hash_mix64 is a bijection, so the hash is the key. */
static uint32_t key_index_get(struct table *ki, uint64_t key)
{
	uint32_t i = table_insert(ki, hash_mix64(key), NULL, NULL,
				  (uint32_t)ki->count);
	return i == TABLE_NONE ? (uint32_t)ki->count - 1 : i;
}

static int cmp_chart(const void *a, const void *b)
{
	uint64_t ka = ((const struct chart *)a)->key;
	uint64_t kb = ((const struct chart *)b)->key;
	return (ka > kb) - (ka < kb);
}

/* Groups the splats and bins of all jobs by chart (job order kept within
 * each) and builds each chart's maps. */
static void build_maps(struct caustic_maps *m, const struct lp_result *res,
		       size_t njobs, const struct sc_caustics *cs,
		       const struct vg_view *view, int threads)
{
	struct table ki;
	table_init(&ki);
	size_t total = 0, nbins = 0;
	for (size_t j = 0; j < njobs; j++) {
		for (size_t i = 0; i < res[j].nsplats; i++, total++)
			key_index_get(&ki, res[j].splats[i].chart);
		for (size_t i = 0; i < res[j].nbins; i++, nbins++)
			key_index_get(&ki, res[j].bins[i].chart);
	}
	size_t nc = ki.count;
	size_t *start = cs_calloc(2 * (nc + 1), sizeof *start);
	size_t *bin_start = start + nc + 1;
	uint64_t *keys = cs_malloc((nc ? nc : 1) * sizeof *keys);
	for (size_t j = 0; j < njobs; j++) {
		for (size_t i = 0; i < res[j].nsplats; i++) {
			uint32_t c = key_index_get(&ki, res[j].splats[i].chart);
			start[c + 1]++;
			keys[c] = res[j].splats[i].chart;
		}
		for (size_t i = 0; i < res[j].nbins; i++) {
			uint32_t c = key_index_get(&ki, res[j].bins[i].chart);
			bin_start[c + 1]++;
			keys[c] = res[j].bins[i].chart;
		}
	}
	for (size_t c = 0; c < nc; c++) {
		start[c + 1] += start[c];
		bin_start[c + 1] += bin_start[c];
	}
	const struct lp_splat **order = cs_malloc((total ? total : 1) *
						  sizeof *order);
	const struct vg_bin **bin_order = cs_malloc((nbins ? nbins : 1) *
						    sizeof *bin_order);
	size_t *fill = cs_malloc(2 * (nc + 1) * sizeof *fill);
	size_t *bin_fill = fill + nc + 1;
	memcpy(fill, start, 2 * (nc + 1) * sizeof *fill);
	/* the binned rays' footprint areas per chart, for the median */
	size_t *area_start = cs_calloc(nc + 1, sizeof *area_start), nareas = 0;
	for (size_t j = 0; j < njobs; j++)
		for (size_t r = 0; r < res[j].nruns; r++) {
			uint32_t c = key_index_get(&ki, res[j].area_runs[r].chart);
			area_start[c + 1] += res[j].area_runs[r].n;
			nareas += res[j].area_runs[r].n;
		}
	for (size_t c = 0; c < nc; c++)
		area_start[c + 1] += area_start[c];
	float *areas = cs_malloc((nareas ? nareas : 1) * sizeof *areas);
	size_t *area_fill = cs_malloc((nc + 1) * sizeof *area_fill);
	memcpy(area_fill, area_start, (nc + 1) * sizeof *area_fill);
	for (size_t j = 0; j < njobs; j++)
		for (size_t r = 0, a = 0; r < res[j].nruns; r++) {
			uint32_t c = key_index_get(&ki, res[j].area_runs[r].chart);
			memcpy(areas + area_fill[c], res[j].point_areas + a,
			       res[j].area_runs[r].n * sizeof *areas);
			area_fill[c] += res[j].area_runs[r].n;
			a += res[j].area_runs[r].n;
		}
	cs_free(area_fill);
	for (size_t j = 0; j < njobs; j++) {
		for (size_t i = 0; i < res[j].nsplats; i++) {
			uint32_t c = key_index_get(&ki, res[j].splats[i].chart);
			order[fill[c]++] = &res[j].splats[i];
		}
		for (size_t i = 0; i < res[j].nbins; i++) {
			uint32_t c = key_index_get(&ki, res[j].bins[i].chart);
			bin_order[bin_fill[c]++] = &res[j].bins[i];
		}
	}
	m->charts = cs_malloc((nc ? nc : 1) * sizeof *m->charts);
	m->ncharts = nc;
	for (size_t c = 0; c < nc; c++) {
		memset(&m->charts[c], 0, sizeof m->charts[c]);
		m->charts[c].key = keys[c];
		if (start[c + 1] > start[c])
			build_chart(&m->charts[c], order + start[c],
				    start[c + 1] - start[c], areas + area_start[c],
				    area_start[c + 1] - area_start[c], cs, threads);
		if (bin_start[c + 1] > bin_start[c])
			build_views(&m->charts[c], bin_order + bin_start[c],
				    bin_start[c + 1] - bin_start[c], view);
	}
	qsort(m->charts, nc, sizeof *m->charts, cmp_chart);
	cs_free(areas);
	cs_free(area_start);
	cs_free(fill);
	cs_free(bin_order);
	cs_free(order);
	cs_free(keys);
	cs_free(start);
	table_fini(&ki);
}

/* ----------------------------------------------------------- the pass */

struct pass {
	const struct sc_scene *scene;
	const struct world *w;
	struct casters *casters;
	struct lp_light *lights;
	size_t nlights;
	struct sc_light *points;	/* the lights shot, area lights split */
	size_t npoints;
	struct job *jobs;
	size_t njobs, cap_jobs;
	const struct vg_view *view;	/* NULL: no view maps */
};

/* Light l's item buffer for the casters of group (-1: all). */
static struct itembuf *light_buffer(const struct pass *P,
				    const struct sc_light *l, int res,
				    int group)
{
	const struct casters *c = P->casters;
	struct probe_ctx pc = { P->w, c, group };
	struct itembuf_probe probe = { probe_sees_caster, &pc };
	struct itembuf_bound *b = cs_malloc((c->nbounds ? c->nbounds : 1) *
					    sizeof *b);
	size_t n = 0;
	for (size_t i = 0; i < c->nbounds; i++)
		if (group < 0 || c->bound_group[i] == group)
			b[n++] = c->bounds[i];
	struct itembuf *ib = is_beam(l) ?
		beam_buffer(P->scene, l, &probe, b, n, res) :
		itembuf_cube(&probe, l->location, res, b, n);
	cs_free(b);
	return ib;
}

/* Points an area light shoots from, per axis at most: its caustics are
 * the sum of as many sharp ones, each from one point of its grid with its
 * share of the power and of the rays, which blurs them as the area's
 * penumbra blurs its shadows.  (Beams shoot from their whole cross-section
 * already.) */
#define AREA_POINTS 5

static int area_points(const struct sc_light *l, int axis)
{
	int n = axis ? l->area_size2 : l->area_size1;
	if (is_beam(l) || l->area_size1 <= 0 || l->area_size2 <= 0)
		return 1;
	return n < AREA_POINTS ? n : AREA_POINTS;
}

/* Centre of the casters' bounded boxes, toward which an orient area
 * light turns (the eye pass turns it toward each point it lights). */
static bool casters_centre(const struct casters *c, struct vec3 *centre)
{
	struct aabb b = aabb_empty();
	for (size_t i = 0; i < c->nbounds; i++)
		if (isfinite(c->bounds[i].radius))
			b = aabb_union(b, aabb_around(c->bounds[i].centre,
						 c->bounds[i].radius));
	*centre = v3_scale(v3_add(b.lo, b.hi), 0.5);
	return sc_bounds_finite(b);
}

/* The view texels' unit (viewgrid.h): the pixel footprint at the centre
 * of the casters' bounded boxes (1 where they have none). */
static double view_unit(const struct casters *c, const struct vg_view *view)
{
	struct vec3 centre;
	if (!casters_centre(c, &centre))
		return 1;
	double u = vg_pixel_at(view, centre) * VG_PIXEL_FRACTION;
	return u > 0 && isfinite(u) ? u : 1;
}

/* Light l as the point lights the pass shoots (appended to P->points):
 * itself, or its area grid's points. */
static void split_light(struct pass *P, const struct sc_light *l)
{
	int m1 = area_points(l, 0), m2 = area_points(l, 1);
	struct light shape;
	light_prepare(&shape, l);
	struct vec3 a1 = l->area_axis1, a2 = l->area_axis2, centre;
	if (l->orient && casters_centre(P->casters, &centre)) {
		struct vec3 dir;
		cs_real dist;
		light_toward(&shape, v3(0, 0, 0), centre, &dir, &dist);
		light_area_axes(&shape, dir, &a1, &a2);
	}
	double share = 1.0 / (m1 * m2);
	for (int j = 0; j < m2; j++)
		for (int i = 0; i < m1; i++) {
			struct sc_light *p = &P->points[P->npoints++];
			*p = *l;
			if (m1 * m2 == 1)
				continue;
			/* POV-Ray's grid spans the axes corner to corner */
			double u = m1 > 1 ? i * (l->area_size1 - 1.0) / (m1 - 1) : 0;
			double v = m2 > 1 ? j * (l->area_size2 - 1.0) / (m2 - 1) : 0;
			struct vec3 o = light_area_offset(&shape, a1, a2, u, v);
			p->location = v3_add(l->location, o);
			p->point_at = v3_add(l->point_at, o);	/* spots aim parallel */
			p->colour.r *= share;
			p->colour.g *= share;
			p->colour.b *= share;
			p->area_size1 = p->area_size2 = 0;
		}
}

/* Item buffers for every light (every point of an area light); lights
 * that see no caster are dropped. */
static void setup_lights(struct pass *P, struct caustics_stats *st)
{
	const struct sc_scene *sc = P->scene;
	size_t n = 0;
	for (size_t i = 0; i < sc->nlights; i++)
		n += (size_t)(area_points(&sc->lights[i], 0) *
			      area_points(&sc->lights[i], 1));
	P->points = cs_calloc(n ? n : 1, sizeof *P->points);
	size_t ng = (size_t)P->casters->ngroups;
	P->lights = cs_calloc(n * (ng > 1 ? ng : 1) + 1, sizeof *P->lights);
	for (size_t i = 0; i < sc->nlights; i++) {
		const struct sc_light *src = &sc->lights[i];
		if (!src->photons_refraction && !src->photons_reflection)
			continue;	/* POV-Ray: this light shoots no photons */
		size_t first = P->npoints;
		split_light(P, src);
		bool shot = false;
		for (size_t k = first; k < P->npoints; k++)
			for (size_t gi = 0; gi < (ng > 1 ? ng : 1); gi++) {
				int g = ng > 1 ? (int)gi : -1;
				const struct sc_light *l = &P->points[k];
				struct itembuf *ib = light_buffer(P, l,
					is_beam(l) ? BEAM_RES : CUBE_RES, g);
				if (!ib || !ib->nmarked) {
					itembuf_free(ib);
					continue;
				}
				double m = P->casters->mult[g < 0 ? 0 : g];
				struct lp_light *L = &P->lights[P->nlights++];
				*L = (struct lp_light){ .light = l, .source = src,
					.ib = ib, .group = g,
					.share = 1.0 / (double)(P->npoints - first),
					.density_mult = 1 / (m * m),
					.reflect = l->photons_reflection,
					.refract = l->photons_refraction };
				light_prepare(&L->shape, l);
				st->sphere_fraction_sampled += ib->marked_measure /
							       ib->total_measure;
				shot = true;
			}
		st->nlights_shot += shot;
	}
	if (P->nlights)
		st->sphere_fraction_sampled /= (double)P->nlights;
}

/* Where the density asks for fewer rays than the buffer has pixels, a
 * coarser buffer, so that the density is what is shot. */
static void coarsen_buffer(const struct pass *P, struct lp_light *L,
			   double density)
{
	double raw = raw_cells_per_pixel(L->ib, density);
	if (raw >= 1 || L->ib->res_u <= MIN_RES)
		return;
	int res = (int)ceil(L->ib->res_u * raw);
	struct itembuf *ib = light_buffer(P, L->light, res < MIN_RES ? MIN_RES
								      : res, L->group);
	if (!ib || !ib->nmarked) {
		itembuf_free(ib);
		return;
	}
	itembuf_free((struct itembuf *)L->ib);
	L->ib = ib;
}

/* The cap on the ray traces of the whole pass (cells times wavefronts over
 * all lights), caustics { max_rays }, whatever the density asks: the
 * default 4e6 is some 400 MB of splats and a few tens of seconds on 2
 * cores.  A scene's density suits its main light; a lamp seeing the same
 * casters over a wide angle would ask for far more, and gets what the
 * others leave.  Shared by water-filling: lights asking less than an
 * equal share get what they ask, the rest split what remains. */
static void share_budget(const struct pass *P, const double *asked,
			 double *budget)
{
	size_t n = P->nlights, left = n;
	double remaining = (double)P->scene->global.caustics.max_rays;
	bool *done = cs_calloc(n ? n : 1, sizeof *done);
	for (bool changed = true; changed && left;) {
		changed = false;
		for (size_t i = 0; i < n; i++)
			if (!done[i] && asked[i] <= remaining / (double)left) {
				budget[i] = asked[i];
				remaining -= asked[i];
				done[i] = true;
				left--;
				changed = true;
			}
	}
	for (size_t i = 0; i < n; i++)
		if (!done[i])
			budget[i] = remaining / (double)left;
	cs_free(done);
}

static void setup_grids(struct pass *P, struct caustics_stats *st)
{
	const struct sc_caustics *cs = &P->scene->global.caustics;
	double *density = cs_malloc(P->nlights * 3 * sizeof *density);
	double *asked = density + P->nlights, *budget = asked + P->nlights;
	for (size_t i = 0; i < P->nlights; i++) {
		struct lp_light *L = &P->lights[i];
		choose_waves(L, P->scene, P->casters->dispersive);
		coarsen_buffer(P, L, light_density(cs, L, P->nlights));
		density[i] = light_density(cs, L, P->nlights);
		asked[i] = traces_asked(L, density[i]);
	}
	share_budget(P, asked, budget);
	for (size_t i = 0; i < P->nlights; i++) {
		struct lp_light *L = &P->lights[i];
		st->capped |= choose_grid(L, density[i], budget[i]);
		light_media(P->w, L);
		struct lp_block *blocks;
		size_t nb = lp_blocks(L, &blocks);
		CS_GROW(P->jobs, P->cap_jobs, P->njobs + nb);
		for (size_t b = 0; b < nb; b++)
			P->jobs[P->njobs++] = (struct job){ i, blocks[b] };
		cs_free(blocks);
	}
	cs_free(density);
}

static double mean3(const double v[3])
{
	return (v[0] + v[1] + v[2]) / 3;
}

/*
 * Maps and splats hold power as float, and a ray's power C D^2 d_omega
 * spans the range of double with the light's colour and the scene's
 * scale (issue 6): at 1e-38 floats turn denormal.  The light pass
 * therefore carries power relative to a scene-wide reference, the
 * largest light's colour times the square of its farthest reach to a
 * bounded caster, and only the stats and caustics_irradiance multiply it
 * back, in double.
 */
static double power_reference(const struct pass *P)
{
	double ref = 0;
	for (size_t i = 0; i < P->nlights; i++) {
		const struct lp_light *L = &P->lights[i];
		double c = (fabs(L->light->colour.r) + fabs(L->light->colour.g) +
			    fabs(L->light->colour.b)) / 3, d = 0;
		for (size_t b = 0; b < P->casters->nbounds; b++) {
			const struct itembuf_bound *bd = &P->casters->bounds[b];
			if (isfinite(bd->radius))
				d = fmax(d, v3_length(v3_sub(bd->centre,
					L->light->location)) + bd->radius);
		}
		ref = fmax(ref, c * (d > 0 && isfinite(d) ? d * d : 1));
	}
	/* a power of two, so that scaling rounds nothing */
	return ref > 0 && isfinite(ref) ? ldexp(1, ilogb(ref)) : 1;
}

static void scale_lights(struct pass *P, double ref)
{
	for (size_t i = 0; i < P->nlights; i++)
		for (int w = 0; w < P->lights[i].nwaves; w++)
			for (int k = 0; k < 3; k++)
				P->lights[i].wave_rgb[w][k] /= ref;
}

static void trace_all(struct pass *P, int threads, struct lp_result *res,
		      double ref, struct caustics_stats *st)
{
	const struct sc_caustics *cs = &P->scene->global.caustics;
	struct lp_scene S = {
		.w = P->w, .caster_id = casters_id,
		.caster_group = casters_group, .ctx = P->casters,
		.max_depth = cs->max_depth > 0 ? cs->max_depth : 10,
		.min_power = cs->min_power >= 0 ? cs->min_power : 1e-4,
		.negative_shadows = cs->shadow_rays_negative,
		.view = P->view,
	};
	int nw = threads < 1 ? 1 : threads > MAX_THREADS ? MAX_THREADS : threads;
	struct lp_scratch *scratch[MAX_THREADS];
	for (int i = 0; i < nw; i++)
		scratch[i] = lp_scratch_new();
	struct trace_ctx t = { &S, P->lights, P->jobs, res, scratch };
	run_jobs(nw, P->njobs, true, trace_job, &t);
	for (int i = 0; i < nw; i++)
		lp_scratch_free(scratch[i]);
	for (size_t j = 0; j < P->njobs; j++) {
		st->rays_shot += res[j].rays_shot;
		st->rays_to_casters += res[j].rays_to_casters;
		st->splats += res[j].nsplats + res[j].points;
		st->points += res[j].points;
		st->bins += res[j].nbins;
		st->power_carried += ref * mean3(res[j].point_power);
		st->power_sent += ref * mean3(res[j].power_sent);
		st->power_shadow += ref * mean3(res[j].power_shadow);
		for (size_t i = 0; i < res[j].nsplats; i++) {
			const float *p = res[j].splats[i].power;
			st->power_carried += ref * ((double)p[0] + (double)p[1] +
						    (double)p[2]) / 3;
		}
	}
	st->waves = P->nlights ? P->lights[0].nwaves : 0;
}

/* The dense comparison is a pyramid like the sparse one, each level one
 * dense RGB float map over the bounding rectangle of its tiles: a single
 * dense map at the finest texel over everything a chart received would
 * count a floor lit to the horizon at its finest resolution out there
 * (terabytes for a point light over a plane). */
static void map_stats(const struct caustic_maps *m, struct caustics_stats *st)
{
	st->nmaps = m->ncharts;
	for (size_t c = 0; c < m->ncharts; c++) {
		const struct chart *ch = &m->charts[c];
		for (int L = 0; L < MAP_LEVELS; L++) {
			if (!ch->level[L])
				continue;
			double tot[3];
			imap_total_power(ch->level[L], tot);
			st->power_deposited += m->power_scale * mean3(tot);
			st->map_bytes += imap_bytes(ch->level[L]);
			st->dense_map_bytes += imap_dense_bytes(ch->level[L]);
		}
		for (size_t v = 0; v < ch->nviews; v++) {
			double tot[3];
			imap_total_power(ch->views[v].map, tot);
			st->power_deposited += m->power_scale * mean3(tot);
			st->map_bytes += imap_bytes(ch->views[v].map);
			st->dense_map_bytes += imap_dense_bytes(ch->views[v].map);
		}
	}
	double c = fabs(st->power_carried);
	st->energy_error = c > 0 ? fabs(st->power_deposited - st->power_carried) / c
				 : 0;
}

static void free_pass(struct pass *P)
{
	for (size_t i = 0; i < P->nlights; i++)
		itembuf_free((struct itembuf *)P->lights[i].ib);
	cs_free(P->lights);
	cs_free(P->points);
	cs_free(P->jobs);
}

struct caustic_maps *caustics_build(const struct sc_scene *scene,
				    const struct world *w, int threads,
				    struct caustics_stats *st)
{
	return caustics_build_viewed(scene, w, NULL, threads, st);
}

struct caustic_maps *caustics_build_viewed(const struct sc_scene *scene,
					   const struct world *w,
					   const struct vg_view *view,
					   int threads,
					   struct caustics_stats *st)
{
	memset(st, 0, sizeof *st);
	double t0 = clock_now(), c0 = clock_cpu_now();
	st->nlights = scene->nlights;
	st->skipped = true;
	if (!scene->global.caustics.enabled || !scene->nlights)
		return NULL;
	struct casters c = { 0 };
	casters_find(scene, &c);
	st->ncasters = c.n;
	struct vg_view scaled;
	if (view) {	/* texels in the casters' unit: scale-covariant maps */
		scaled = *view;
		scaled.unit = view_unit(&c, view);
	}
	struct pass P = { .scene = scene, .w = w, .casters = &c,
			  .view = view ? &scaled : NULL };
	if (c.n)
		setup_lights(&P, st);
	if (!P.nlights) {
		free_pass(&P);
		casters_fini(&c);
		st->seconds = clock_now() - t0;
		return NULL;
	}
	st->skipped = false;
	setup_grids(&P, st);
	double ref = power_reference(&P);
	scale_lights(&P, ref);
	struct lp_result *res = cs_calloc(P.njobs ? P.njobs : 1, sizeof *res);
	trace_all(&P, threads, res, ref, st);
	if (render_stop_requested()) {	/* after a Ctrl-C: no image follows */
		for (size_t j = 0; j < P.njobs; j++)
			lp_result_fini(&res[j]);
		cs_free(res);
		free_pass(&P);
		casters_fini(&c);
		return NULL;
	}
	double t1 = clock_now(), c1 = clock_cpu_now();
	struct caustic_maps *m = cs_calloc(1, sizeof *m);
	m->power_scale = ref;
	m->negative = scene->global.caustics.shadow_rays_negative;
	m->covering = cs_malloc(P.nlights * sizeof *m->covering);
	for (size_t i = 0; i < P.nlights; i++)
		if (P.lights[i].refract)
			m->covering[m->ncovering++] = P.lights[i].source;
	build_maps(m, res, P.njobs, &scene->global.caustics, P.view, threads);
	for (size_t j = 0; j < P.njobs; j++)
		lp_result_fini(&res[j]);
	cs_free(res);
	free_pass(&P);
	m->casters = c;
	map_stats(m, st);
	double t2 = clock_now(), c2 = clock_cpu_now();
	st->trace_seconds = t1 - t0;
	st->splat_seconds = t2 - t1;
	st->seconds = t2 - t0;
	st->trace_cpu_seconds = c1 - c0;
	st->splat_cpu_seconds = c2 - c1;
	return m;
}

void caustics_free(struct caustic_maps *m)
{
	if (!m)
		return;
	for (size_t c = 0; c < m->ncharts; c++) {
		for (int L = 0; L < MAP_LEVELS; L++)
			imap_free(m->charts[c].level[L]);
		for (size_t v = 0; v < m->charts[c].nviews; v++)
			imap_free(m->charts[c].views[v].map);
		cs_free(m->charts[c].views);
	}
	cs_free(m->charts);
	casters_fini(&m->casters);
	cs_free(m->covering);
	cs_free(m);
}

static const struct chart *find_chart(const struct caustic_maps *m,
				      uint64_t key)
{
	size_t lo = 0, hi = m->ncharts;
	while (lo < hi) {
		size_t mid = (lo + hi) / 2;
		if (m->charts[mid].key < key)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo < m->ncharts && m->charts[lo].key == key ? &m->charts[lo]
							   : NULL;
}

/* Adds the irradiance of chart key at h. */
static void add_chart(const struct caustic_maps *m, uint64_t key,
		      const struct hit *h, cs_real rgb[3])
{
	const struct chart *ch = find_chart(m, key);
	if (!ch)
		return;
	for (int L = 0; L < MAP_LEVELS; L++) {
		if (!ch->level[L])
			continue;
		cs_real e[3];
		imap_irradiance(ch->level[L], h->uv.x, h->uv.y, e);
		for (int k = 0; k < 3; k++)
			rgb[k] += e[k];
	}
	for (size_t v = 0; v < ch->nviews; v++) {
		cs_real e[3];
		imap_irradiance(ch->views[v].map, h->uv.x, h->uv.y, e);
		for (int k = 0; k < 3; k++)
			rgb[k] += e[k];
	}
}

/* Both sides (back_too) or the one a ray along dir meets. */
static void irradiance(const struct caustic_maps *m, const struct hit *h,
		       struct vec3 dir, bool back_too, cs_real rgb[3])
{
	rgb[0] = rgb[1] = rgb[2] = 0;
	if (!m)
		return;
	uint64_t key = lp_chart_key(h, dir);
	add_chart(m, key, h, rgb);
	if (back_too)
		add_chart(m, key ^ LP_BACK_SIDE, h, rgb);
	/* per chart area to per world area, and back to absolute power */
	double f = m->power_scale / lp_chart_stretch(h);
	for (int k = 0; k < 3; k++)
		rgb[k] *= f;
}

void caustics_irradiance(const struct caustic_maps *m, const struct hit *h,
			 cs_real rgb[3])
{
	irradiance(m, h, h->ng, true, rgb);
}

void caustics_irradiance_facing(const struct caustic_maps *m,
				const struct hit *h, struct vec3 dir,
				cs_real rgb[3])
{
	irradiance(m, h, dir, false, rgb);
}

bool caustics_is_caster(const struct caustic_maps *m,
			const struct sc_object *obj)
{
	return m && casters_id(&m->casters, obj) >= 0;
}

bool caustics_covers(const struct caustic_maps *m, const struct sc_light *l,
		     const struct sc_object *obj)
{
	if (!caustics_is_caster(m, obj))
		return false;
	for (size_t i = 0; i < m->ncovering; i++)
		if (m->covering[i] == l)
			return true;
	return false;
}

bool caustics_negative_shadows(const struct caustic_maps *m)
{
	return m && m->negative;
}
