/*
 * t_wavefront_spectrum: the light's colour shared among its wavefronts
 * and their strata's parts (lp_spectral_parts), which the dispersed
 * splats sweep: the parts tile the visible range, a stratum's parts add
 * up to its wavefront's share and the wavefronts to the light's colour,
 * and no part of a real spectrum has negative luminance.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "render/wavefront.h"
#include "spectral/spectrum.h"

static void make_parts(struct lp_light *L, int n, const cs_real colour[3])
{
	double u[LP_MAX_WAVES];
	for (int i = 0; i < n; i++)
		u[i] = 0.5;
	L->nwaves = n;
	spec_stratified_wavelengths(n, u, L->lambda_nm);
	lp_spectral_parts(L, colour);
}

static void t_parts_tile_the_spectrum(void **state)
{
	(void)state;
	const int counts[] = { 2, 3, 6, 7, 16, 31, 32 };
	const cs_real white[3] = { 1, 1, 1 };
	for (size_t c = 0; c < sizeof counts / sizeof counts[0]; c++) {
		static struct lp_light L;
		int n = counts[c];
		make_parts(&L, n, white);
		int m = L.nsub, parts = n * m;
		assert_true(parts >= LP_SPECTRAL_PARTS && parts <= LP_MAX_PARTS);
		assert_true(parts < LP_SPECTRAL_PARTS + n);
		assert_true(fabs(L.sub_nm[0][0] - SPEC_LAMBDA_MIN_NM) < 1e-9);
		assert_true(fabs(L.sub_nm[parts - 1][1] - SPEC_LAMBDA_MAX_NM) < 1e-9);
		for (int j = 0; j + 1 < parts; j++) {
			assert_true(L.sub_nm[j][1] > L.sub_nm[j][0]);
			assert_true(fabs(L.sub_nm[j][1] - L.sub_nm[j + 1][0]) < 1e-9);
		}
		for (int i = 0; i < n; i++)	/* each wavelength in its stratum */
			assert_true(L.lambda_nm[i] >= L.sub_nm[i * m][0] &&
				    L.lambda_nm[i] <= L.sub_nm[i * m + m - 1][1]);
	}
}

static void t_parts_add_up(void **state)
{
	(void)state;
	const cs_real colours[][3] = { { 1, 1, 1 }, { 4, 4, 4 },
				       { 1, 0.5, 0.2 }, { 0.1, 0.3, 2 } };
	for (size_t c = 0; c < sizeof colours / sizeof colours[0]; c++)
		for (int n = 2; n <= LP_MAX_WAVES; n += 5) {
			static struct lp_light L;
			make_parts(&L, n, colours[c]);
			int m = L.nsub;
			double total[3] = { 0, 0, 0 };
			for (int i = 0; i < n; i++)
				for (int k = 0; k < 3; k++) {
					double s = 0;
					for (int j = 0; j < m; j++)
						s += L.sub_rgb[i * m + j][k];
					assert_true(fabs(s - L.wave_rgb[i][k]) <
						    1e-12 * colours[c][k]);
					total[k] += L.wave_rgb[i][k];
				}
			for (int k = 0; k < 3; k++)
				assert_true(fabs(total[k] - colours[c][k]) <
					    1e-12 * colours[c][k]);
		}
}

/* A white light's parts are pieces of a real spectrum: their luminance
 * is never negative, though their R, G or B often is; and the parts'
 * luminance peaks in the green, near the eye's 555 nm. */
static void t_parts_luminance(void **state)
{
	(void)state;
	static struct lp_light L;
	const cs_real white[3] = { 1, 1, 1 };
	make_parts(&L, 6, white);
	int parts = 6 * L.nsub, best = 0;
	double best_y = -1;
	bool negative_channel = false;
	for (int j = 0; j < parts; j++) {
		const double *p = L.sub_rgb[j];
		double y = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
		assert_true(y >= 0);
		negative_channel |= p[0] < 0 || p[1] < 0 || p[2] < 0;
		if (y > best_y) {
			best_y = y;
			best = j;
		}
	}
	assert_true(negative_channel);
	assert_true(L.sub_nm[best][0] < 565 && L.sub_nm[best][1] > 545);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_parts_tile_the_spectrum),
		cmocka_unit_test(t_parts_add_up),
		cmocka_unit_test(t_parts_luminance),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
