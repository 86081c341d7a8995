/*
 * caustics_maps.c: the illumination maps made from the splats, and read.
 * The splats (and view bins) of all jobs are grouped by receiving chart;
 * each chart's splats are rasterised into a pyramid of sparse maps
 * (imap.c; kernels are splat.c's) and its bins summed into its view maps
 * (viewgrid.h).  The eye pass reads irradiance back through
 * caustics_irradiance.
 */
#include "cscene.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "base/table.h"
#include "render/caustics_pass.h"
#include "render/imap.h"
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
	double ulo = HUGE_VAL, uhi = -HUGE_VAL;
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
	double a = (double)sp->cov[0], b = (double)sp->cov[1],
	       c = (double)sp->cov[2];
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
	size_t nchunks = (cw->n + SPLAT_CHUNK - 1) / SPLAT_CHUNK;
	caustics_run_jobs(threads, nchunks, false, bound_chunk, cw);
	bin_rows(cw);
	caustics_run_jobs(threads, cw->nrows, false, deposit_row, cw);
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
void caustics_build_maps(struct caustic_maps *m, const struct lp_result *res,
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
