/*
 * wavefront_spectrum.c: the light's colour shared out among its
 * wavefronts through dispersion, and among the parts of each
 * wavefront's stratum of wavelengths that its splats sweep (wavefront.c:
 * six traced wavelengths drawn as a continuous spectrum of many).  The
 * shares are integrals of the colour's spectrum (spec_rgb_to_value)
 * times the sRGB weights over each part, by Simpson's rule, so a
 * wavefront carries the power of its whole stratum rather than its
 * centre's value times the stratum's width.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>

#include "render/wavefront.h"
#include "spectral/spectrum.h"

/* Simpson panels per part: the sRGB weights are piecewise linear on the
 * CIE table's 5 nm knots, and a part is 5.5 nm or more. */
#define PART_PANELS 8

/* The integral over [lo, hi] nm of colour's spectrum times the sRGB
 * weights, per nm of the visible range (the weights' normalisation). */
static void part_rgb(const cs_real colour[3], double lo, double hi,
		     double out[3])
{
	double h = (hi - lo) / (2 * PART_PANELS);
	double range = SPEC_LAMBDA_MAX_NM - SPEC_LAMBDA_MIN_NM;
	out[0] = out[1] = out[2] = 0;
	for (int i = 0; i <= 2 * PART_PANELS; i++) {
		double lambda = lo + i * h;
		double f = i == 0 || i == 2 * PART_PANELS ? 1 : i % 2 ? 4 : 2;
		cs_real w[3];
		spec_rgb_weight(lambda, w);
		double value = spec_rgb_to_value(colour, lambda);
		for (int k = 0; k < 3; k++)
			out[k] += f * h / 3 * value * w[k] / range;
	}
}

void lp_spectral_parts(struct lp_light *L, const cs_real colour[3])
{
	int n = L->nwaves;
	assert(n > 1 && n <= LP_MAX_WAVES);
	int m = (LP_SPECTRAL_PARTS + n - 1) / n;
	assert(n * m <= LP_MAX_PARTS);
	L->nsub = m;
	double stratum = (SPEC_LAMBDA_MAX_NM - SPEC_LAMBDA_MIN_NM) / n;
	double sum[3] = { 0, 0, 0 };
	for (int i = 0; i < n; i++) {
		double lo = SPEC_LAMBDA_MIN_NM + i * stratum;
		assert(L->lambda_nm[i] >= lo && L->lambda_nm[i] <= lo + stratum);
		for (int j = 0; j < m; j++) {
			double *nm = L->sub_nm[i * m + j], *rgb = L->sub_rgb[i * m + j];
			nm[0] = lo + stratum * j / m;
			nm[1] = lo + stratum * (j + 1) / m;
			part_rgb(colour, nm[0], nm[1], rgb);
			for (int k = 0; k < 3; k++)
				sum[k] += rgb[k];
		}
	}
	/* rescaled per channel so that the wavefronts add up to colour */
	for (int k = 0; k < 3; k++) {
		double f = fabs(sum[k]) > 1e-12 ? colour[k] / sum[k] : 1;
		for (int i = 0; i < n; i++) {
			L->wave_rgb[i][k] = 0;
			for (int j = 0; j < m; j++) {
				L->sub_rgb[i * m + j][k] *= f;
				L->wave_rgb[i][k] += L->sub_rgb[i * m + j][k];
			}
		}
	}
}
