/*
 * raygrid.c: building the tensor ray grid of a light from what its pixels
 * ask (raygrid.h).
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>

#include "base/alloc.h"
#include "render/raygrid.h"

/* The cells of each pixel column (a = 0) or row (a = 1) of face f: the
 * most its pixels ask, clipped to [1, clip], then graded so that
 * neighbours differ by at most a factor 2. */
static void axis_counts(const struct itembuf *ib, const float *want,
			double clip, int f, int a, int *k)
{
	int w = ib->res_u, h = ib->res_v, n = a ? h : w;
	for (int i = 0; i < n; i++)
		k[i] = 1;
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			double c = (double)want[2 * (((size_t)f * h + y) * w + x) + a];
			if (!(c > 1))
				continue;
			int cells = (int)ceil(fmin(c, clip));
			int *ki = &k[a ? y : x];
			*ki = cells > *ki ? cells : *ki;
		}
	for (int i = 1; i < n; i++)
		k[i] = k[i] < (k[i - 1] + 1) / 2 ? (k[i - 1] + 1) / 2 : k[i];
	for (int i = n - 2; i >= 0; i--)
		k[i] = k[i] < (k[i + 1] + 1) / 2 ? (k[i + 1] + 1) / 2 : k[i];
}

double rg_rays(const struct itembuf *ib, const float *want, double clip)
{
	int *ku = cs_malloc((size_t)(ib->res_u + ib->res_v) * sizeof *ku);
	int *kv = ku + ib->res_u;
	double rays = 0;
	for (int f = 0; f < ib->nfaces; f++) {
		axis_counts(ib, want, clip, f, 0, ku);
		axis_counts(ib, want, clip, f, 1, kv);
		for (int y = 0; y < ib->res_v; y++)
			for (int x = 0; x < ib->res_u; x++)
				if (itembuf_is_marked(ib, f, x, y))
					rays += (double)ku[x] * kv[y];
	}
	cs_free(ku);
	return rays;
}

double rg_clip_for(const struct itembuf *ib, const float *want,
		   double clip_max, double rays)
{
	if (rg_rays(ib, want, clip_max) <= rays)
		return clip_max;
	/* cell counts are whole: the largest whole clip that keeps to rays */
	double lo = 1, hi = ceil(clip_max);
	while (hi - lo > 1) {
		double mid = floor(0.5 * (lo + hi));
		if (rg_rays(ib, want, mid) <= rays)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

struct rg_grid *rg_build(const struct itembuf *ib, const float *want,
			 double clip)
{
	assert(ib->nfaces <= RG_MAX_FACES);
	struct rg_grid *g = cs_calloc(1, sizeof *g);
	g->nfaces = ib->nfaces;
	int *k = cs_malloc((size_t)(ib->res_u > ib->res_v ? ib->res_u : ib->res_v) *
			   sizeof *k);
	for (int f = 0; f < ib->nfaces; f++)
		for (int a = 0; a < 2; a++) {
			int n = a ? ib->res_v : ib->res_u;
			axis_counts(ib, want, clip, f, a, k);
			struct rg_axis *ax = &g->axis[f][a];
			ax->ncells = 0;
			for (int i = 0; i < n; i++) {
				ax->ncells += k[i];
				g->max_cells = k[i] > g->max_cells ? k[i] : g->max_cells;
			}
			ax->pixel = cs_malloc((size_t)ax->ncells * sizeof *ax->pixel);
			ax->edge = cs_malloc((size_t)(ax->ncells + 1) * sizeof *ax->edge);
			int32_t c = 0;
			for (int i = 0; i < n; i++)
				for (int j = 0; j < k[i]; j++, c++) {
					ax->pixel[c] = i;
					ax->edge[c] = i + (double)j / k[i];
				}
			ax->edge[c] = n;
		}
	cs_free(k);
	return g;
}

void rg_free(struct rg_grid *g)
{
	if (!g)
		return;
	for (int f = 0; f < g->nfaces; f++)
		for (int a = 0; a < 2; a++) {
			cs_free(g->axis[f][a].pixel);
			cs_free(g->axis[f][a].edge);
		}
	cs_free(g);
}

void rg_cell(const struct rg_grid *g, int f, int a, int32_t c, double *lo,
	     double *hi, double *dlo, double *dhi)
{
	const struct rg_axis *ax = &g->axis[f][a];
	assert(c >= 0 && c < ax->ncells);
	const double *e = ax->edge;
	*lo = e[c];
	*hi = e[c + 1];
	/* the midpoint of the centres (e[c-1] + e[c]) / 2 and (e[c] + e[c+1]) / 2 */
	*dlo = c > 0 ? 0.25 * (e[c - 1] + 2 * e[c] + e[c + 1]) : e[c];
	*dhi = c + 1 < ax->ncells ? 0.25 * (e[c] + 2 * e[c + 1] + e[c + 2])
				  : e[c + 1];
}
