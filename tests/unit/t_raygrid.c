/*
 * t_raygrid: the light pass's varying ray grid (raygrid.h).  Laws checked:
 * a column or row gets the most its pixels ask, clipped and graded by at
 * most a factor 2 between neighbours; the rays counted are the cells over
 * the marked pixels, and the clip found for a budget keeps to it; the dual
 * cells tile each axis; and tents on such a grid, each carrying its dual
 * cell's power, sum to a flat field across the refined region's borders
 * to float precision (no seam), which the cells' own areas do not give.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>

#include "render/imap.h"
#include "render/raygrid.h"
#include "render/splat.h"

#define RES 12

static uint8_t marks[RES * RES];
static float want[2 * RES * RES];

/* A beam buffer of RES x RES pixels, all marked, asking nothing. */
static struct itembuf beam_buffer(void)
{
	memset(marks, 1, sizeof marks);
	for (int i = 0; i < 2 * RES * RES; i++)
		want[i] = -1;
	struct itembuf ib = { .beam = true, .res_u = RES, .res_v = RES,
			      .nfaces = 1, .mark = marks, .nmarked = RES * RES,
			      .width = RES, .height = RES };
	return ib;
}

static void ask(int x, int y, float cu, float cv)
{
	want[2 * (y * RES + x)] = cu;
	want[2 * (y * RES + x) + 1] = cv;
}

static int cells_of_pixel(const struct rg_axis *ax, int p)
{
	int n = 0;
	for (int32_t c = 0; c < ax->ncells; c++)
		n += ax->pixel[c] == p;
	return n;
}

static void t_columns_get_their_most_graded(void **state)
{
	(void)state;
	struct itembuf ib = beam_buffer();
	ask(5, 2, 8, 1);
	ask(5, 9, 3, 2.5f);
	ask(1, 1, HUGE_VAL, 1);
	struct rg_grid *g = rg_build(&ib, want, 6);
	const struct rg_axis *u = &g->axis[0][0], *v = &g->axis[0][1];
	const int cols[RES] = { 3, 6, 3, 2, 3, 6, 3, 2, 1, 1, 1, 1 };
	for (int x = 0; x < RES; x++)
		assert_int_equal(cells_of_pixel(u, x), cols[x]);
	assert_int_equal(cells_of_pixel(v, 9), 3);
	assert_int_equal(cells_of_pixel(v, 2), 1);
	assert_int_equal(g->max_cells, 6);
	int nu = 0;
	for (int x = 0; x < RES; x++)
		nu += cols[x];
	/* 9 rows of one cell, rows 8 and 10 of two, row 9 of three */
	assert_true(rg_rays(&ib, want, 6) == (double)nu * (9 + 2 + 3 + 2));
	rg_free(g);
}

static void t_clip_keeps_to_the_rays(void **state)
{
	(void)state;
	struct itembuf ib = beam_buffer();
	for (int y = 0; y < RES; y++)
		ask(3, y, 20, 20);
	double full = rg_rays(&ib, want, 20);
	double clip = rg_clip_for(&ib, want, 20, full / 3);
	assert_true(clip >= 1 && clip < 20 && clip == floor(clip));
	assert_true(rg_rays(&ib, want, clip) <= full / 3);
	assert_true(rg_rays(&ib, want, clip + 1) > full / 3);
	assert_true(rg_clip_for(&ib, want, 20, full) == 20);
	assert_true(rg_clip_for(&ib, want, 20, 1) == 1);
}

static void t_dual_cells_tile(void **state)
{
	(void)state;
	struct itembuf ib = beam_buffer();
	ask(4, 4, 7, 5);
	struct rg_grid *g = rg_build(&ib, want, 16);
	for (int a = 0; a < 2; a++) {
		const struct rg_axis *ax = &g->axis[0][a];
		double lo, hi, dlo, dhi, prev = 0;
		for (int32_t c = 0; c < ax->ncells; c++) {
			rg_cell(g, 0, a, c, &lo, &hi, &dlo, &dhi);
			assert_true(lo < hi && dlo < dhi);
			assert_true(fabs(dlo - prev) < 1e-12);
			assert_true(dlo <= 0.5 * (lo + hi) && 0.5 * (lo + hi) <= dhi);
			prev = dhi;
		}
		assert_true(fabs(prev - RES) < 1e-12);
	}
	rg_free(g);
}

/* Tents at the cells' centres (TEXELS per pixel), fans to the four
 * neighbours' centres, each carrying its dual (or own) cell's area; the
 * worst departure from 1 of the texels inside the grid's margin. */
#define TEXELS 8
static double tent_field(const struct rg_grid *g, bool dual)
{
	const struct rg_axis *u = &g->axis[0][0], *v = &g->axis[0][1];
	struct imap *m = imap_new(1);
	double cu[256], cv[256], au[256], av[256];
	assert_true(u->ncells <= 256 && v->ncells <= 256);
	for (int a = 0; a < 2; a++) {
		const struct rg_axis *ax = a ? v : u;
		for (int32_t c = 0; c < ax->ncells; c++) {
			double lo, hi, dlo, dhi;
			rg_cell(g, 0, a, c, &lo, &hi, &dlo, &dhi);
			(a ? cv : cu)[c] = TEXELS * 0.5 * (lo + hi);
			(a ? av : au)[c] = TEXELS * (dual ? dhi - dlo : hi - lo);
		}
	}
	for (int32_t j = 1; j + 1 < v->ncells; j++)
		for (int32_t i = 1; i + 1 < u->ncells; i++) {
			double f[4][2] = { { cu[i + 1] - cu[i], 0 },
					   { cu[i - 1] - cu[i], 0 },
					   { 0, cv[j + 1] - cv[j] },
					   { 0, cv[j - 1] - cv[j] } };
			struct splat_kernel k;
			assert_true(splat_tent_init(&k, cu[i], cv[j], f));
			imap_reserve(m, k.x0, k.y0, k.x1, k.y1);
			double p[3] = { au[i] * av[j], au[i] * av[j], au[i] * av[j] };
			struct splat_weights w = { 0 };
			splat_weigh(&k, INT32_MIN, INT32_MAX, &w);
			splat_deposit(&w, splat_tent_integral(&k), p, m);
			splat_weights_fini(&w);
		}
	double worst = 0;
	for (int y = 2 * TEXELS; y < (RES - 2) * TEXELS; y++)
		for (int x = 2 * TEXELS; x < (RES - 2) * TEXELS; x++)
			worst = fmax(worst, fabs(imap_texel(m, x, y)[0] - 1));
	imap_free(m);
	return worst;
}

static void t_tents_flat_across_refinement(void **state)
{
	(void)state;
	struct itembuf ib = beam_buffer();
	ask(5, 6, 8, 8);
	ask(6, 6, 5, 3);
	struct rg_grid *g = rg_build(&ib, want, 8);
	double dual = tent_field(g, true), own = tent_field(g, false);
	print_message("# tents on a graded grid: dual cells flat within %.2g, "
		      "own cells %.2g\n", dual, own);
	assert_true(dual < 1e-6);	/* the maps' float precision */
	assert_true(own > 0.02);
	rg_free(g);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_columns_get_their_most_graded),
		cmocka_unit_test(t_clip_keeps_to_the_rays),
		cmocka_unit_test(t_dual_cells_tile),
		cmocka_unit_test(t_tents_flat_across_refinement),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
