/*
 * splat: the kernels the light pass deposits power with.  Two kinds, both
 * in texel units:
 *
 * Gaussian (paper 3.2.2, w = exp(-r^2 / 2 sigma^2)): anisotropic, its
 * covariance taken from the ray's footprint, truncated at SPLAT_CUTOFF
 * standard deviations (Mahalanobis distance), sampled at texel centres.
 *
 * Tent: the bilinear hat of the ray grid, mapped onto the chart through
 * the ray's four neighbours.  Its fan is the four half-axes from the
 * ray's hit to its neighbours' hits (+u, -u, +v, -v); in the quadrant
 * between half-axes a and b a point c + s a + t b (s, t in [0, 1]) weighs
 * (1 - s)(1 - t), and a texel's weight is the hat's exact integral over
 * it (each quadrant's part a clipped polygon's moment, splat.c): no
 * sampling, so a tent of any width or position sums to its integral.  The kernel ends exactly at the neighbours, so where
 * the wavefront's spacing changes fast (toward the horizon each ray's
 * cell is several times its inner neighbour's) a wide ray cannot lay its
 * power over its narrower neighbours' ground, as a gaussian reaching 2.1
 * spacings does; and neighbouring tents add up to one along their shared
 * half-axes whatever the spacing.
 *
 * Depositing divides by the kernel's weight sum over exactly the texels
 * it touches, so the power written equals the power carried to float
 * precision, whatever the kernel's kind, size or position.
 */
#ifndef CSCENE_SPLAT_H
#define CSCENE_SPLAT_H

#include "cscene.h"

#include "render/imap.h"

/* Truncation radius in standard deviations. */
#define SPLAT_CUTOFF 3.0
/* The largest sigma (texels) a kernel may have, and the longest row of
 * texels it can then touch (2 cutoff sigma, plus the span's margins). */
#define SPLAT_SIGMA_MAX 64.0
#define SPLAT_ROW_MAX 400

struct splat_kernel {
	bool tent;
	double cx, cy;		/* centre in texel units */
	/* tent: the area |det| (texels^2) of each quadrant (+u+v, -u+v,
	 * -u-v, +u-v) and the fan's half-axes +u, -u, +v, -v after widening */
	double qarea[4];
	double fan[4][2];
	double ia, ib, ic;	/* inverse covariance: q = ia dx^2 + 2 ib dx dy + ic dy^2 */
	double curve;		/* exp(-ia), for the weights' recurrence */
	double cov[3];		/* the clamped covariance xx, xy, yy */
	int32_t x0, y0, x1, y1;	/* inclusive bounds of the texels touched */
};

/* A kernel centred at (cx, cy) with covariance cov = {xx, xy, yy}, all in
 * texel units; its principal standard deviations are clamped to
 * [sigma_min, sigma_max] (sigma_min > 0 keeps at least the nearest texel
 * centre inside the cutoff; sigma_max <= SPLAT_SIGMA_MAX).  False when the kernel lies beyond the
 * range of texel coordinates. */
bool splat_kernel_init(struct splat_kernel *k, double cx, double cy,
		       const double cov[3], double sigma_min, double sigma_max);

/* Smallest tent width, in texels, that splat_tent_init accepts after
 * widening. */
#define SPLAT_TENT_MIN_WIDTH 1.0
/* Largest tent extent, in texels from its centre: larger fans are shrunk
 * (only kernels far beyond the pyramid's coarsest level are). */
#define SPLAT_TENT_MAX_REACH 150.0

/* A tent centred at (cx, cy) with half-axes fan[0..3] = +u, -u, +v, -v
 * (vectors from the centre to the neighbours' hits, texel units).  Too
 * thin a fan is widened across its narrow direction to
 * SPLAT_TENT_MIN_WIDTH.  False where the fan folds (its quadrants do not
 * turn one way: a caustic's fold) or stays too thin or degenerate, or
 * the kernel lies beyond the range of texel coordinates: then use a
 * gaussian. */
bool splat_tent_init(struct splat_kernel *k, double cx, double cy,
		     const double fan[4][2]);

/* The unnormalised weight of texel (x, y): for a tent the hat's integral
 * over the texel (texel units, a quadrant's peak 1); for a gaussian, at
 * squared Mahalanobis distance
 * q from the centre, exp(-q/2) - exp(-cutoff^2/2) inside the cutoff, else
 * 0.  (Sums and deposits evaluate it by a recurrence along each row that
 * agrees with this to about 1e-13.) */
double splat_weight(const struct splat_kernel *k, int32_t x, int32_t y);

/* Texels of row y inside a gaussian's cutoff: [*xa, *xb]; false when
 * none. */
bool splat_row_span(const struct splat_kernel *k, int32_t y, int32_t *xa,
		    int32_t *xb);

/* Weights of some rows of a kernel: row y (y0 <= y < y0 + nrows) holds
 * texels xa[y - y0] .. xb[y - y0] (none when xa > xb), their weights
 * packed one row after another in w.  The arrays are the struct's own
 * (cs_realloc'ed), reused from kernel to kernel. */
struct splat_weights {
	int32_t y0, nrows;
	int32_t *xa, *xb;
	double *w;
	size_t cap_rows, cap_w;
	double sum;		/* of the weights held */
};

void splat_weights_fini(struct splat_weights *s);

/* Fills s with the weights of k's rows in [y_lo, y_hi).  Weighing all
 * rows at once or in parts gives each row the same weights, to the bit. */
void splat_weigh(const struct splat_kernel *k, int32_t y_lo, int32_t y_hi,
		 struct splat_weights *s);

/* Sum of splat_weight over every texel the kernel touches (> 0). */
double splat_weight_sum(const struct splat_kernel *k);

/* A tent's integral, the sum of its quadrants' areas / 4: its weight sum
 * to rounding (its texels' weights integrate it exactly), known without
 * weighing it. */
double splat_tent_integral(const struct splat_kernel *k);

/* Adds power * weight / norm to each texel whose weight s holds, in map
 * m, whose tiles must be reserved; norm is the kernel's weight sum. */
void splat_deposit(const struct splat_weights *s, double norm,
		   const double power[3], struct imap *m);

#endif
