/*
 * caustics_maps.c: the illumination maps made from the splats, and read.
 * Each batch of jobs' splats (and view bins) is grouped by receiving
 * chart; each chart's splats are rasterised into its sparse maps of
 * power-of-two texel sides (imap.c; kernels are splat.c's), a splat into
 * the one of its size but, with a view, none finer than half its view
 * texel, and its bins summed into the maps of their view texels
 * (viewgrid.h).  Then a batch's splats can go: the maps' memory follows
 * the area the light covers at the image's resolution, not the rays.
 * The eye pass reads irradiance back through caustics_irradiance.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "base/table.h"
#include "render/caustics_pass.h"
#include "render/imap.h"
#include "render/mesh_atlas.h"
#include "render/render.h"
#include "render/splat.h"
#include "render/viewgrid.h"
#include "render/wavefront.h"

/* Texel side per median ray spacing on the chart: splats of the median
 * footprint (sigma 0.7 spacing) then span about 1.4 texels. */
#define TEXEL_PER_SPACING 0.5

/* Kernel sigma bounds in texels: below half a texel a kernel is a point;
 * the upper bound caps the cost of strongly diverging rays. */
#define SIGMA_MIN_TEXELS 0.5
#define SIGMA_MAX_TEXELS 16.0

/* Splats per parallel job when bounding kernels. */
#define SPLAT_CHUNK 4096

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
	/* under mpirun, the bands this rank builds (caustics_maps_band_owner) */
	uint64_t key;
	int rank, ranks;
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

int caustics_maps_band_owner(uint64_t key, double texel, int32_t band,
			     int ranks)
{
	uint64_t bits;
	memcpy(&bits, &texel, sizeof bits);
	uint64_t first = hash_mix64(key ^ hash_mix64(bits));
	return (int)((first + (uint64_t)(int64_t)band) % (uint64_t)ranks);
}

static bool owns(const struct chart_work *cw, int32_t band)
{
	return cw->ranks <= 1 ||
	       caustics_maps_band_owner(cw->key, cw->texel, band, cw->ranks) ==
	       cw->rank;
}

/* Kernel bounds, and the weight sums of kernels that reach over more
 * than one band (the others are summed as they are deposited): a tent's
 * is its integral, a gaussian's is weighed. */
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
		if (band_of(k.y0) == band_of(k.y1))
			continue;
		if (k.tent) {
			b->norm = splat_tent_integral(&k);
		} else {
			splat_weigh(&k, k.y0, k.y1 + 1, sw);
			b->norm = sw->sum;
		}
	}
}

/* Reserves the tiles of texels [x0, x1] x [y0, y1] unless those of the
 * last reservation hold them (neighbouring rays' kernels mostly share
 * their tiles). */
static void reserve(struct chart_work *cw, int32_t last[4], int32_t x0,
		    int32_t y0, int32_t x1, int32_t y1)
{
	const int32_t d = IMAP_TILE;
	int32_t t[4] = { floor_div(x0, d), floor_div(y0, d), floor_div(x1, d),
			 floor_div(y1, d) };
	if (t[0] < last[0] || t[1] < last[1] || t[2] > last[2] ||
	    t[3] > last[3]) {
		imap_reserve(cw->map, x0, y0, x1, y1);
		memcpy(last, t, sizeof t);
	}
}

/* Reserves the tiles of every kernel in the bands this rank builds (a
 * band is whole tile rows) and bins kernels by band, each band's list in
 * deposit order; a kernel reaching no band of the rank's counts as not
 * ok. */
static void bin_rows(struct chart_work *cw)
{
	int32_t lo = INT32_MAX, hi = INT32_MIN;
	int32_t last[4] = { 1, 1, 0, 0 };	/* tiles of the last reservation */
	for (size_t i = 0; i < cw->n; i++) {
		struct bounds *b = &cw->bounds[i];
		if (!b->ok)
			continue;
		if (cw->ranks <= 1) {
			reserve(cw, last, b->x0, b->y0, b->x1, b->y1);
		} else {
			bool any = false;
			for (int32_t r = band_of(b->y0); r <= band_of(b->y1); r++)
				if (owns(cw, r)) {
					any = true;
					reserve(cw, last, b->x0,
						b->y0 > r * BAND ? b->y0 : r * BAND,
						b->x1, b->y1 < (r + 1) * BAND - 1 ?
						b->y1 : (r + 1) * BAND - 1);
				}
			if (!(b->ok = any))
				continue;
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
				cw->row_start[r - lo + 1] += owns(cw, r);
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
				if (owns(cw, r))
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
		const double p[3] = { (double)sp->power[0], (double)sp->power[1],
				      (double)sp->power[2] };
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

/* choose_texel's texel from the n splats' areas (reordered) and the
 * least and greatest of their u and v. */
static void texel_of(struct chart_work *cw, const struct sc_caustics *cs,
		     float *areas, size_t n, double ulo, double uhi)
{
	const double k2 = LP_SIGMA_PER_SPACING * LP_SIGMA_PER_SPACING;
	double median = n ? (double)select_kth(areas, n, n / 2) / k2 : 0;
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

/* The texel of a chart's level 0 from the median footprint of its
 * splats (paper: resolution follows the wavefront), so that a regular
 * wavefront's splats are two texels apart; fixed kernels get two texels
 * per sigma. */
static void choose_texel(struct chart_work *cw, const struct sc_caustics *cs)
{
	/* footprint areas, up to the constant factor of wavefront.h */
	float *areas = cs_malloc((cw->n ? cw->n : 1) * sizeof *areas);
	double ulo = HUGE_VAL, uhi = -HUGE_VAL;
	for (size_t i = 0; i < cw->n; i++) {
		areas[i] = cw->splats[i]->area;
		ulo = fmin(ulo, fmin(cw->splats[i]->u, cw->splats[i]->v));
		uhi = fmax(uhi, fmax(cw->splats[i]->u, cw->splats[i]->v));
	}
	texel_of(cw, cs, areas, cw->n, ulo, uhi);
	cs_free(areas);
}

/* The map level of a splat (texel unit 2^level): the coarsest whose
 * texels are no more than half its geometric-mean sigma, and fine enough
 * that its longer axis stays within SIGMA_MAX_TEXELS, but none finer
 * than floor.  Levels are not capped above (but for overflow, counted
 * from the chart's unit: from a floor far below it, a cap would hold
 * large splats at tiny texels): a ray to the horizon costs its few
 * texels at its own level. */
static int splat_level(const struct lp_splat *sp, double unit, int floor)
{
	double a = (double)sp->cov[0], b = (double)sp->cov[1],
	       c = (double)sp->cov[2];
	double d = 0.5 * (a - c);
	double s_long = sqrt(fmax(0, 0.5 * (a + c) + sqrt(d * d + b * b)));
	double s_mean = sqrt((double)sp->area);
	int level = floor, top = (floor > 0 ? floor : 0) + MAP_LEVEL_SPAN;
	for (double t = ldexp(unit, floor); level < top &&
	     (s_mean > 2 * t || s_long > SIGMA_MAX_TEXELS * t); t *= 2)
		level++;
	return level;
}

/* Rasterises cw's splats into cw->map, or stops part way after a stop
 * request (render_stop_requested). */
static void build_level(struct chart_work *cw, int threads)
{
	threads = threads < 1 ? 1 : threads > MAX_THREADS ? MAX_THREADS : threads;
	cw->bounds = cs_malloc((cw->n ? cw->n : 1) * sizeof *cw->bounds);
	cw->weights = cs_calloc((size_t)threads, sizeof *cw->weights);
	size_t nchunks = (cw->n + SPLAT_CHUNK - 1) / SPLAT_CHUNK;
	/* a stop leaves bounds unset: the map is not made (no image follows) */
	caustics_run_jobs(threads, nchunks, true, bound_chunk, cw);
	if (!render_stop_requested()) {
		bin_rows(cw);
		caustics_run_jobs(threads, cw->nrows, true, deposit_row, cw);
	}
	for (int i = 0; i < threads; i++)
		splat_weights_fini(&cw->weights[i]);
	cs_free(cw->weights);
	cs_free(cw->bounds);
	cs_free(cw->row_start);
	cs_free(cw->row_splats);
}

/* Chart ch's map of this texel side, made if missing (the sides are
 * powers of two times a unit, exact: a splat level and a view level of
 * the same side share their map). */
static struct imap *level_map(struct chart *ch, double texel)
{
	for (size_t i = 0; i < ch->nmaps; i++)
		if (imap_texel_size(ch->maps[i]) == texel)
			return ch->maps[i];
	ch->maps = cs_realloc(ch->maps, (ch->nmaps + 1) * sizeof *ch->maps);
	struct imap *m = imap_new(texel);
	ch->maps[ch->nmaps++] = m;
	return m;
}

/* The level of texels at least side long, unit 2^level: ties are moved
 * off exact powers of two, where rounding would pick either level (a
 * scaled scene must get the same levels). */
static int floor_level(double unit, double side)
{
	double r = log2(side / unit);
	if (!(fabs(r) < MAP_LEVEL_SPAN))
		return r > 0 ? MAP_LEVEL_SPAN : -MAP_LEVEL_SPAN;
	return (int)ceil(r - 1e-6);
}

/* The map level of splat sp on chart ch, whose unit is set. */
static int level_of(const struct map_build *mb, const struct chart *ch,
		    const struct lp_splat *sp)
{
	assert(ch->unit_set);
	/* with a view, half the view texel: rays that fit in it were
	 * binned (wavefront.c), and a finer map of the others holds
	 * detail no pixel shows, at a cost growing with the rays */
	int floor = mb->view ? floor_level(ch->unit, 0.5 * vg_texel(mb->view,
					   sp->view_level)) : 0;
	return ch->sigma_fixed > 0 ? 0 : splat_level(sp, ch->unit, floor);
}

/* Adds chart ch's n splats (in deposit order) to its maps, a level at a
 * time; the chart's first splats set its unit. */
static void add_splats(struct map_build *mb, struct chart *ch,
		       const struct lp_splat **splats, size_t n, int threads)
{
	struct chart_work cw = { .splats = splats, .n = n, .key = ch->key,
				 .rank = mb->rank, .ranks = mb->ranks };
	if (!ch->unit_set) {
		choose_texel(&cw, mb->cs);
		ch->unit = cw.texel;
		ch->sigma_fixed = cw.sigma_fixed;
		ch->unit_set = true;
	}
	cw.sigma_fixed = ch->sigma_fixed;
	int *level = cs_malloc((n ? n : 1) * sizeof *level);
	int lo = INT32_MAX, hi = INT32_MIN;
	for (size_t i = 0; i < n; i++) {
		level[i] = level_of(mb, ch, splats[i]);
		lo = level[i] < lo ? level[i] : lo;
		hi = level[i] > hi ? level[i] : hi;
	}
	const struct lp_splat **sel = cs_malloc((n ? n : 1) * sizeof *sel);
	for (int L = lo; n && L <= hi && !render_stop_requested(); L++) {
		size_t k = 0;
		for (size_t i = 0; i < n; i++)
			if (level[i] == L)
				sel[k++] = splats[i];
		if (!k)
			continue;
		struct chart_work lw = cw;
		lw.splats = sel;
		lw.n = k;
		lw.map = level_map(ch, ldexp(ch->unit, L));
		lw.texel = imap_texel_size(lw.map);
		build_level(&lw, threads);
	}
	cs_free(sel);
	cs_free(level);
}

/* Adds chart ch's n bins (in deposit order) to its maps of their view
 * levels, whose texels the bins are. */
static void add_bins(struct chart *ch, const struct vg_bin **bins, size_t n,
		     const struct vg_view *view)
{
	for (size_t i = 0; i < n; i++) {
		const struct vg_bin *b = bins[i];
		struct imap *m = level_map(ch, vg_texel(view, b->level));
		imap_reserve(m, b->x, b->y, b->x, b->y);
		int run;
		float *t = imap_row(m, b->x, b->y, &run);
		for (int c = 0; c < 3; c++)
			t[c] += b->power[c];
	}
}

static int cmp_chart(const void *a, const void *b)
{
	uint64_t ka = ((const struct chart *)a)->key;
	uint64_t kb = ((const struct chart *)b)->key;
	return (ka > kb) - (ka < kb);
}

struct map_build *caustics_maps_begin(struct caustic_maps *m,
				      const struct sc_caustics *cs,
				      const struct vg_view *view)
{
	struct map_build *mb = cs_calloc(1, sizeof *mb);
	mb->m = m;
	mb->cs = cs;
	mb->view = view;
	mb->ranks = 1;
	table_init(&mb->index);
	return mb;
}

/* The index in m->charts of chart key, made if new.  hash_mix64 is a
 * bijection, so the hash is the key. */
static uint32_t chart_index(struct map_build *mb, uint64_t key)
{
	struct caustic_maps *m = mb->m;
	uint32_t i = table_insert(&mb->index, hash_mix64(key), NULL, NULL,
				  (uint32_t)m->ncharts);
	if (i != TABLE_NONE)
		return i;
	CS_GROW(m->charts, mb->cap_charts, m->ncharts + 1);
	memset(&m->charts[m->ncharts], 0, sizeof m->charts[0]);
	m->charts[m->ncharts].key = key;
	return (uint32_t)m->ncharts++;
}

bool caustics_maps_has_unit(struct map_build *mb, uint64_t key)
{
	uint32_t c = chart_index(mb, key);	/* may move the charts */
	return mb->m->charts[c].unit_set;
}

void caustics_maps_set_unit(struct map_build *mb, uint64_t key, float *areas,
			    size_t n, double ulo, double uhi)
{
	uint32_t c = chart_index(mb, key);
	struct chart *ch = &mb->m->charts[c];
	assert(!ch->unit_set);
	struct chart_work cw = { 0 };
	texel_of(&cw, mb->cs, areas, n, ulo, uhi);
	ch->unit = cw.texel;
	ch->sigma_fixed = cw.sigma_fixed;
	ch->unit_set = true;
}

struct imap *caustics_maps_map(struct map_build *mb, uint64_t key,
			       double texel)
{
	uint32_t c = chart_index(mb, key);
	return level_map(&mb->m->charts[c], texel);
}

bool caustics_maps_splat_bands(const struct map_build *mb,
			       const struct lp_splat *sp, double *texel,
			       int32_t *band0, int32_t *band1)
{
	uint32_t c = table_find(&mb->index, hash_mix64(sp->chart), NULL, NULL);
	assert(c != TABLE_NONE);
	const struct chart *ch = &mb->m->charts[c];
	struct chart_work cw = { .sigma_fixed = ch->sigma_fixed };
	cw.texel = *texel = ldexp(ch->unit, level_of(mb, ch, sp));
	struct splat_kernel k;
	if (!make_kernel(&cw, sp, &k))
		return false;
	*band0 = band_of(k.y0);
	*band1 = band_of(k.y1);
	return true;
}

double caustics_maps_bin_texel(const struct map_build *mb,
			       const struct vg_bin *b)
{
	return vg_texel(mb->view, b->level);
}

int32_t caustics_maps_band(int32_t y)
{
	return band_of(y);
}

/* Groups the batch's splats and bins by chart (job order kept within
 * each) and adds them to the charts' maps: splats first, then bins. */
void caustics_maps_add(struct map_build *mb, const struct lp_result *res,
		       size_t njobs, int threads)
{
	struct caustic_maps *m = mb->m;
	size_t total = 0, nbins = 0;
	for (size_t j = 0; j < njobs; j++) {
		for (size_t i = 0; i < res[j].nsplats; i++, total++)
			chart_index(mb, res[j].splats[i].chart);
		for (size_t i = 0; i < res[j].nbins; i++, nbins++)
			chart_index(mb, res[j].bins[i].chart);
	}
	size_t nc = m->ncharts;
	size_t *start = cs_calloc(4 * (nc + 1), sizeof *start);
	size_t *bin_start = start + nc + 1;
	size_t *fill = bin_start + nc + 1, *bin_fill = fill + nc + 1;
	for (size_t j = 0; j < njobs; j++) {
		for (size_t i = 0; i < res[j].nsplats; i++)
			start[chart_index(mb, res[j].splats[i].chart) + 1]++;
		for (size_t i = 0; i < res[j].nbins; i++)
			bin_start[chart_index(mb, res[j].bins[i].chart) + 1]++;
	}
	for (size_t c = 0; c < nc; c++) {
		start[c + 1] += start[c];
		bin_start[c + 1] += bin_start[c];
	}
	memcpy(fill, start, 2 * (nc + 1) * sizeof *fill);
	const struct lp_splat **order = cs_malloc((total ? total : 1) *
						  sizeof *order);
	const struct vg_bin **bin_order = cs_malloc((nbins ? nbins : 1) *
						    sizeof *bin_order);
	for (size_t j = 0; j < njobs; j++) {
		for (size_t i = 0; i < res[j].nsplats; i++) {
			uint32_t c = chart_index(mb, res[j].splats[i].chart);
			order[fill[c]++] = &res[j].splats[i];
		}
		for (size_t i = 0; i < res[j].nbins; i++) {
			uint32_t c = chart_index(mb, res[j].bins[i].chart);
			bin_order[bin_fill[c]++] = &res[j].bins[i];
		}
	}
	for (size_t c = 0; c < nc && !render_stop_requested(); c++)
		if (start[c + 1] > start[c])
			add_splats(mb, &m->charts[c], order + start[c],
				   start[c + 1] - start[c], threads);
	for (size_t c = 0; c < nc; c++)
		if (bin_start[c + 1] > bin_start[c]) {
			add_bins(&m->charts[c], bin_order + bin_start[c],
				 bin_start[c + 1] - bin_start[c], mb->view);
		}
	cs_free(bin_order);
	cs_free(order);
	cs_free(start);
}

void caustics_maps_end(struct map_build *mb)
{
	struct caustic_maps *m = mb->m;
	if (m->ncharts > 1)	/* no charts: charts is NULL, not for qsort */
		qsort(m->charts, m->ncharts, sizeof *m->charts, cmp_chart);
	table_fini(&mb->index);
	cs_free(mb);
}

/* The dense comparison is a pyramid like the sparse one, each level one
 * dense RGB float map over the bounding rectangle of its tiles: a single
 * dense map at the finest texel over everything a chart received would
 * count a floor lit to the horizon at its finest resolution out there
 * (terabytes for a point light over a plane). */
void caustics_map_stats(const struct caustic_maps *m, struct caustics_stats *st)
{
	st->nmaps = m->ncharts;
	for (size_t c = 0; c < m->ncharts; c++) {
		const struct chart *ch = &m->charts[c];
		for (size_t i = 0; i < ch->nmaps; i++) {
			double tot[3];
			imap_total_power(ch->maps[i], tot);
			/* a reach chart holds its foci's power again */
			if (!(ch->key & VG_REACH_CHART))
				st->power_deposited += m->power_scale * mean3(tot);
			st->map_bytes += imap_bytes(ch->maps[i]);
			st->dense_map_bytes += imap_dense_bytes(ch->maps[i]);
		}
	}
	double c = fabs(st->power_carried);
	st->energy_error = c > 0 ? fabs(st->power_deposited - st->power_carried) / c
				 : 0;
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

/* Adds f times the irradiance of chart key at chart point (u, v). */
static void add_chart(const struct caustic_maps *m, uint64_t key, double u,
		      double v, double f, cs_real rgb[3])
{
	const struct chart *ch = find_chart(m, key);
	if (!ch)
		return;
	for (size_t i = 0; i < ch->nmaps; i++) {
		cs_real e[3];
		imap_irradiance(ch->maps[i], u, v, e);
		for (int k = 0; k < 3; k++)
			rgb[k] += f * e[k];
	}
}

/* Chart key's side, or both sides: its caustic, its spread foci (sharp)
 * and, if asked, their view texels' share (reach), each f times. */
static void add_sides(const struct caustic_maps *m, uint64_t key,
		      bool back_too, double u, double v, double f,
		      cs_real rgb[3], cs_real sharp[3], cs_real *reach)
{
	for (int i = 0; i < (back_too ? 2 : 1); i++) {
		uint64_t side = i ? key ^ LP_BACK_SIDE : key;
		add_chart(m, side, u, v, f, rgb);
		add_chart(m, side | VG_FOCI_CHART, u, v, f, sharp);
		if (reach)
			add_chart(m, side | VG_REACH_CHART, u, v, f, reach);
	}
}

/* Both sides (back_too) or the one a ray along dir meets; with foci,
 * the part from the sides' spread foci and their view texels' share
 * (viewgrid.h VG_FOCI_CHART, VG_REACH_CHART). */
static void irradiance(const struct caustic_maps *m, const struct hit *h,
		       struct vec3 dir, bool back_too, cs_real rgb[3],
		       cs_real foci[2][3])
{
	cs_real sharp[3] = { 0, 0, 0 }, reach[3] = { 0, 0, 0 };
	rgb[0] = rgb[1] = rgb[2] = 0;
	if (foci)
		memset(foci, 0, 2 * sizeof *foci);
	if (!m)
		return;
	/* a mesh: its face's chart and the spill of the charts around
	 * (mesh_atlas.h), each per its own chart area */
	struct mesh_atlas_pos ap;
	bool mesh = false;
	for (int i = 0; i <= MESH_ATLAS_NEAR; i++) {
		if (!mesh_atlas_at(m->casters.atlases, h, i, &ap)) {
			if (i == 0)
				break;
			continue;
		}
		mesh = true;
		add_sides(m, lp_atlas_chart_key(h, ap.chart, dir), back_too,
			  ap.u, ap.v, m->power_scale / ap.stretch, rgb, sharp,
			  foci ? reach : NULL);
	}
	/* else the hit's own chart, per chart area to per world area, and
	 * back to absolute power */
	double f = 1;
	if (!mesh) {
		add_sides(m, lp_chart_key(h, dir), back_too, h->uv.x, h->uv.y, 1,
			  rgb, sharp, foci ? reach : NULL);
		f = m->power_scale / lp_chart_stretch(h);
	}
	for (int k = 0; k < 3; k++) {
		rgb[k] = (rgb[k] + sharp[k]) * f;
		if (foci) {
			foci[0][k] = sharp[k] * f;
			foci[1][k] = reach[k] * f;
		}
	}
}

void caustics_irradiance(const struct caustic_maps *m, const struct hit *h,
			 cs_real rgb[3])
{
	irradiance(m, h, h->ng, true, rgb, NULL);
}

void caustics_irradiance_facing(const struct caustic_maps *m,
				const struct hit *h, struct vec3 dir,
				cs_real rgb[3], cs_real foci[2][3])
{
	irradiance(m, h, dir, false, rgb, foci);
}
