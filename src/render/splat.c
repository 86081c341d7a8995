/*
 * splat.c: anisotropic gaussian and tent kernels and their exact-power
 * deposit.  A kernel's weights are computed once (splat_weigh) and both
 * summed and deposited from there, which is what makes the deposited
 * total equal the carried power.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <string.h>

#include "base/alloc.h"
#include "render/imap.h"
#include "render/splat.h"

/* Kernels whose bounds fall outside this many texels from the origin are
 * refused: their rows would overflow int32 texel indices. */
#define SPLAT_COORD_LIMIT 1.0e9

static double clamp(double x, double lo, double hi)
{
	return x < lo ? lo : x > hi ? hi : x;
}

/* Eigen-decomposition of the symmetric 2x2 {a, b; b, c}: values l1 >= l2
 * and the unit eigenvector (ex, ey) of l1. */
static void eigen2(double a, double b, double c, double *l1, double *l2,
		   double *ex, double *ey)
{
	double mean = 0.5 * (a + c), d = 0.5 * (a - c);
	double r = sqrt(d * d + b * b);
	*l1 = mean + r;
	*l2 = mean - r;
	if (r == 0) {
		*ex = 1;
		*ey = 0;
		return;
	}
	/* (l1 - c, b) and (b, l1 - a) are both eigenvectors; take the longer
	 * for accuracy */
	double x1 = *l1 - c, y1 = b, x2 = b, y2 = *l1 - a;
	double n1 = sqrt(x1 * x1 + y1 * y1), n2 = sqrt(x2 * x2 + y2 * y2);
	if (n1 >= n2) {
		*ex = x1 / n1;
		*ey = y1 / n1;
	} else {
		*ex = x2 / n2;
		*ey = y2 / n2;
	}
}

bool splat_kernel_init(struct splat_kernel *k, double cx, double cy,
		       const double cov[3], double sigma_min, double sigma_max)
{
	double l1, l2, ex, ey;
	double lo = sigma_min * sigma_min, hi = sigma_max * sigma_max;
	k->tent = false;
	if (isfinite(cov[0]) && isfinite(cov[1]) && isfinite(cov[2])) {
		eigen2(cov[0], cov[1], cov[2], &l1, &l2, &ex, &ey);
	} else {	/* no shape known: the widest kernel allowed */
		l1 = l2 = hi;
		ex = 1;
		ey = 0;
	}
	l1 = clamp(l1, lo, hi);
	l2 = clamp(l2, lo, hi);
	assert(sigma_max <= SPLAT_SIGMA_MAX);	/* rows fit SPLAT_ROW_MAX */
	/* C = l1 e e^T + l2 f f^T with f = (-ey, ex) */
	k->cov[0] = l1 * ex * ex + l2 * ey * ey;
	k->cov[1] = (l1 - l2) * ex * ey;
	k->cov[2] = l1 * ey * ey + l2 * ex * ex;
	k->ia = ex * ex / l1 + ey * ey / l2;
	k->ib = ex * ey * (1 / l1 - 1 / l2);
	k->ic = ey * ey / l1 + ex * ex / l2;
	k->curve = exp(-k->ia);
	k->cx = cx;
	k->cy = cy;
	double hx = SPLAT_CUTOFF * sqrt(k->cov[0]);
	double hy = SPLAT_CUTOFF * sqrt(k->cov[2]);
	if (!(fabs(cx) + hx < SPLAT_COORD_LIMIT &&
	      fabs(cy) + hy < SPLAT_COORD_LIMIT))
		return false;
	/* texel x's centre is x + 0.5 */
	k->x0 = (int32_t)ceil(cx - hx - 0.5);
	k->x1 = (int32_t)floor(cx + hx - 0.5);
	k->y0 = (int32_t)ceil(cy - hy - 0.5);
	k->y1 = (int32_t)floor(cy + hy - 0.5);
	return true;
}

/* A tent's quadrants, each between two half-axes of its fan (+u, -u, +v,
 * -v), in turning order: a fan that does not fold turns one way. */
static const int tent_quadrant[4][2] = { { 0, 2 }, { 2, 1 }, { 1, 3 },
					 { 3, 0 } };

static double cross2(const double a[2], const double b[2])
{
	return a[0] * b[1] - a[1] * b[0];
}

/* Lengthens the fan's half-axes along one grid axis (their own
 * directions, so the fan does not shear) where the tent is thinner than
 * SPLAT_TENT_MIN_WIDTH across the other axis's half-axes; false when it
 * is degenerate, thinner than that across both (a point at this
 * resolution, which a gaussian of the least sigma renders), or when
 * widening by more than half would make a half-axis longer than 4
 * widths. */
static bool widen_fan(double f[4][2], double *unwidened)
{
	const double w = SPLAT_TENT_MIN_WIDTH;
	double across[2] = { HUGE_VAL, HUGE_VAL };	/* of the u, v half-axes */
	for (int q = 0; q < 4; q++) {
		const double *a = f[tent_quadrant[q][0]], *b = f[tent_quadrant[q][1]];
		double det = fabs(cross2(a, b));
		/* a is a u half-axis in quadrants 0 and 2 */
		const double *u = q % 2 ? b : a, *v = q % 2 ? a : b;
		across[0] = fmin(across[0], det / hypot(v[0], v[1]));
		across[1] = fmin(across[1], det / hypot(u[0], u[1]));
	}
	if (across[0] < w && across[1] < w)
		return false;	/* a point at this resolution */
	*unwidened = fmin(across[0] >= w ? across[0] : HUGE_VAL,
			  across[1] >= w ? across[1] : HUGE_VAL);
	for (int axis = 0; axis < 2; axis++) {
		if (across[axis] >= w)
			continue;
		if (!(across[axis] > 1e-3 * w))
			return false;
		double g = w / across[axis];
		for (int i = 2 * axis; i < 2 * axis + 2; i++) {
			f[i][0] *= g;
			f[i][1] *= g;
			/* thin for its axes' near-parallel, not short: a
			 * fold's neighbourhood */
			if (g > 1.5 && !(hypot(f[i][0], f[i][1]) <= 4 * w))
				return false;
		}
	}
	return true;
}

bool splat_tent_init(struct splat_kernel *k, double cx, double cy,
		     const double fan[4][2])
{
	double f[4][2], reach = 0;
	for (int i = 0; i < 4; i++) {
		f[i][0] = fan[i][0];
		f[i][1] = fan[i][1];
		reach = fmax(reach, hypot(f[i][0], f[i][1]));
	}
	if (!isfinite(reach))
		return false;
	if (reach > SPLAT_TENT_MAX_REACH / 2)
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 2; j++)
				f[i][j] *= SPLAT_TENT_MAX_REACH / 2 / reach;
	double narrow_sampled;
	if (!widen_fan(f, &narrow_sampled))
		return false;
	for (int i = 0; i < 4; i++)	/* a widened fan of nearly parallel axes */
		if (!(hypot(f[i][0], f[i][1]) <= SPLAT_TENT_MAX_REACH / 2))
			return false;
	memset(k, 0, sizeof *k);
	k->tent = true;
	k->cx = cx;
	k->cy = cy;
	double lo[2] = { 0, 0 }, hi[2] = { 0, 0 }, turn = 0, narrow = HUGE_VAL;
	for (int q = 0; q < 4; q++) {
		const double *a = f[tent_quadrant[q][0]], *b = f[tent_quadrant[q][1]];
		double det = cross2(a, b);
		double height = fabs(det) / fmax(hypot(a[0], a[1]), hypot(b[0], b[1]));
		if (!(height >= 0.999 * SPLAT_TENT_MIN_WIDTH) ||
		    (q > 0 && (det > 0) != (turn > 0)))
			return false;
		turn = det;
		narrow = fmin(narrow, height);
		double *m = k->qinv[q];
		m[0] = b[1] / det;
		m[1] = -b[0] / det;
		m[2] = -a[1] / det;
		m[3] = a[0] / det;
		for (int j = 0; j < 2; j++) {
			lo[j] = fmin(lo[j], fmin(fmin(a[j], b[j]), a[j] + b[j]));
			hi[j] = fmax(hi[j], fmax(fmax(a[j], b[j]), a[j] + b[j]));
		}
	}
	if (!(fabs(cx) + hi[0] - lo[0] < SPLAT_COORD_LIMIT &&
	      fabs(cy) + hi[1] - lo[1] < SPLAT_COORD_LIMIT))
		return false;
	/* a widened axis needs no samples between texel centres: its
	 * neighbours, closer than a texel, overlap it and average the
	 * sampling out */
	narrow = fmax(narrow, narrow_sampled);
	k->sub = narrow >= SPLAT_TENT_SAMPLED ? 1 :
		 (int)fmin(6, ceil(SPLAT_TENT_SAMPLING / narrow));
	for (int q = 0; q < 4; q++) {
		const double *m = k->qinv[q];
		k->texel_reach = fmax(k->texel_reach, 0.5 * fmax(fabs(m[0]) + fabs(m[1]),
							  fabs(m[2]) + fabs(m[3])));
	}
	/* with sub > 1, texels the tent only partly covers weigh too */
	double m = k->sub > 1 ? 0.5 : 0;
	k->x0 = (int32_t)ceil(cx + lo[0] - 0.5 - m);
	k->x1 = (int32_t)floor(cx + hi[0] - 0.5 + m);
	k->y0 = (int32_t)ceil(cy + lo[1] - 0.5 - m);
	k->y1 = (int32_t)floor(cy + hi[1] - 0.5 + m);
	return true;
}

/* The tent's weight at offset (dx, dy) from its centre: in the quadrant
 * whose coordinates s, t of the offset are both >= 0, (1 - s)(1 - t). */
static double tent_weight(const struct splat_kernel *k, double dx, double dy)
{
	for (int q = 0; q < 4; q++) {
		const double *m = k->qinv[q];
		double s = m[0] * dx + m[1] * dy, t = m[2] * dx + m[3] * dy;
		if (s >= 0 && t >= 0)
			return s < 1 && t < 1 ? (1 - s) * (1 - t) : 0;
	}
	return 0;
}

/* The tent's weight of the texel at offset (dx, dy): the mean over its
 * sub x sub points. */
static double tent_texel(const struct splat_kernel *k, double dx, double dy)
{
	if (k->sub == 1)
		return tent_weight(k, dx, dy);
	/* beyond the far edges of the centre's quadrant by more than the
	 * texel's reach in its coordinates: nothing of the texel is inside
	 * (near a half-axis, the quadrant beside shares that coordinate) */
	for (int q = 0; q < 4; q++) {
		const double *m = k->qinv[q];
		double s = m[0] * dx + m[1] * dy, t = m[2] * dx + m[3] * dy;
		if (s >= 0 && t >= 0) {
			if (s >= 1 + k->texel_reach || t >= 1 + k->texel_reach)
				return 0;
			break;
		}
	}
	double sum = 0, step = 1.0 / k->sub, o = 0.5 * step - 0.5;
	for (int j = 0; j < k->sub; j++)
		for (int i = 0; i < k->sub; i++)
			sum += tent_weight(k, dx + o + i * step, dy + o + j * step);
	return sum * step * step;
}

/* The offsets dx at which the row at offset dy crosses the tent's
 * quadrants: [*lo, *hi] (lo > hi: none).  Each quadrant is the
 * parallelogram 0 <= s, t <= 1 with s, t linear in dx. */
static void tent_row_span(const struct splat_kernel *k, double dy,
			  double *lo, double *hi)
{
	*lo = HUGE_VAL;
	*hi = -HUGE_VAL;
	for (int q = 0; q < 4; q++) {
		const double *m = k->qinv[q];
		double a = -HUGE_VAL, b = HUGE_VAL;
		for (int r = 0; r < 4; r += 2) {
			double slope = m[r], at0 = m[r + 1] * dy;	/* s or t */
			if (slope == 0) {
				if (at0 < 0 || at0 > 1)
					a = HUGE_VAL;
				continue;
			}
			double e0 = -at0 / slope, e1 = (1 - at0) / slope;
			double el = e0 < e1 ? e0 : e1, eh = e0 < e1 ? e1 : e0;
			a = a > el ? a : el;
			b = b < eh ? b : eh;
		}
		if (a <= b) {
			*lo = *lo < a ? *lo : a;
			*hi = *hi > b ? *hi : b;
		}
	}
}

/* Row y's tent weights, packed into w from the first texel of weight > 0
 * to the last: [*xa, *xb]; false when none.  Only texels the row's span
 * reaches are weighed (with sub > 1, the spans a texel's height covers,
 * widened by half a texel). */
static bool tent_row(const struct splat_kernel *k, int32_t y, double *w,
		     int32_t *xa, int32_t *xb)
{
	double dy = y + 0.5 - k->cy, lo, hi;
	tent_row_span(k, dy, &lo, &hi);
	if (k->sub > 1) {
		double l2, h2;
		for (int e = -1; e <= 1; e += 2) {
			tent_row_span(k, dy + 0.5 * e, &l2, &h2);
			lo = lo < l2 ? lo : l2;
			hi = hi > h2 ? hi : h2;
		}
		lo -= 0.5;
		hi += 0.5;
	}
	if (!(lo <= hi))
		return false;
	double fa = ceil(k->cx + lo - 0.5), fb = floor(k->cx + hi - 0.5);
	int32_t xs = fa > k->x0 ? (int32_t)fa : k->x0;
	int32_t xe = fb < k->x1 ? (int32_t)fb : k->x1;
	int32_t a = xe + 1, b = xs - 1;
	for (int32_t x = xs; x <= xe; x++) {
		double v = tent_texel(k, x + 0.5 - k->cx, dy);
		if (v > 0) {
			a = a > x ? x : a;
			b = x;
		}
		w[x - xs] = v;
	}
	if (a > b)
		return false;
	memmove(w, w + (a - xs), (size_t)(b - a + 1) * sizeof *w);
	*xa = a;
	*xb = b;
	return true;
}

static double mahalanobis2(const struct splat_kernel *k, double dx, double dy)
{
	return k->ia * dx * dx + 2 * k->ib * dx * dy + k->ic * dy * dy;
}

/* The gaussian minus its value at the cutoff: continuous there, which
 * keeps a lattice of splats flat to 0.35 % at sigma = 0.7 spacing where
 * the plainly truncated one ripples by 1 %. */
double splat_weight(const struct splat_kernel *k, int32_t x, int32_t y)
{
	if (k->tent)
		return x < k->x0 || x > k->x1 || y < k->y0 || y > k->y1 ? 0 :
		       tent_texel(k, x + 0.5 - k->cx, y + 0.5 - k->cy);
	const double c2 = SPLAT_CUTOFF * SPLAT_CUTOFF;
	double q = mahalanobis2(k, x + 0.5 - k->cx, y + 0.5 - k->cy);
	return q < c2 ? exp(-0.5 * q) - exp(-0.5 * c2) : 0;
}

/* floor(v) for v within the kernel's bounds (far inside int32), without
 * a libm call on the hot path. */
static int32_t floor_int(double v)
{
	int32_t f = (int32_t)v;
	return f - (f > v);
}

/* Row y's span from the quadratic ia dx^2 + 2 ib dx dy + ic dy^2 = cutoff^2:
 * the texels whose centres lie inside.  Rounding may drop or add a texel
 * on the cutoff, where the weight is 0 to rounding (the kernel is
 * continuous there); the weights' sum and deposit share the span, so
 * the power stays exact. */
bool splat_row_span(const struct splat_kernel *k, int32_t y, int32_t *xa,
		    int32_t *xb)
{
	if (y < k->y0 || y > k->y1)
		return false;
	double dy = y + 0.5 - k->cy;
	double c2 = SPLAT_CUTOFF * SPLAT_CUTOFF;
	double disc = k->ib * k->ib * dy * dy - k->ia * (k->ic * dy * dy - c2);
	if (disc < 0)
		return false;
	double root = sqrt(disc), mid = -k->ib * dy;
	double lo = k->cx + (mid - root) / k->ia, hi = k->cx + (mid + root) / k->ia;
	int32_t a = -floor_int(0.5 - lo), b = floor_int(hi - 0.5);
	*xa = a > k->x0 ? a : k->x0;
	*xb = b < k->x1 ? b : k->x1;
	return *xa <= *xb;
}

/*
 * The weights of texels xa..xb of row y, into w: exp(-q/2) - exp(-c^2/2)
 * inside the cutoff.  Along a row q is quadratic in x, so each texel's
 * exponential is the previous one times a factor that itself changes by
 * a constant factor: two multiplications a texel instead of an exp (the
 * splat pass's hot spot).  Summing and depositing both take their weights
 * from here, so they agree to the last bit.
 */
static void row_weights(const struct splat_kernel *k, int32_t y, int32_t xa,
			int32_t xb, double *w)
{
	const double c2 = SPLAT_CUTOFF * SPLAT_CUTOFF, floor_w = exp(-0.5 * c2);
	double dx = xa + 0.5 - k->cx, dy = y + 0.5 - k->cy;
	double q = mahalanobis2(k, dx, dy);
	double dq = k->ia * (2 * dx + 1) + 2 * k->ib * dy;	/* q(x+1) - q(x) */
	double g = exp(-0.5 * q), step = exp(-0.5 * dq), curve = k->curve;
	for (int32_t i = 0; i <= xb - xa; i++) {
		w[i] = q < c2 ? g - floor_w : 0;
		q += dq;
		dq += 2 * k->ia;
		g *= step;
		step *= curve;
	}
}

void splat_weights_fini(struct splat_weights *s)
{
	cs_free(s->xa);
	cs_free(s->xb);
	cs_free(s->w);
	memset(s, 0, sizeof *s);
}

void splat_weigh(const struct splat_kernel *k, int32_t y_lo, int32_t y_hi,
		 struct splat_weights *s)
{
	int32_t ya = k->y0 > y_lo ? k->y0 : y_lo;
	int32_t yb = k->y1 < y_hi - 1 ? k->y1 : y_hi - 1;
	size_t rows = yb >= ya ? (size_t)((int64_t)yb - ya + 1) : 0;
	size_t most = rows * (size_t)((int64_t)k->x1 - k->x0 + 1);
	if (rows > s->cap_rows) {
		s->xa = cs_realloc(s->xa, rows * sizeof *s->xa);
		s->xb = cs_realloc(s->xb, rows * sizeof *s->xb);
		s->cap_rows = rows;
	}
	if (most > s->cap_w) {
		s->w = cs_realloc(s->w, most * sizeof *s->w);
		s->cap_w = most;
	}
	s->y0 = ya;
	s->nrows = (int32_t)rows;
	double sum = 0, *w = s->w;
	for (int32_t r = 0; r < s->nrows; r++) {
		int32_t *xa = &s->xa[r], *xb = &s->xb[r];
		bool any = k->tent ? tent_row(k, ya + r, w, xa, xb) :
			   splat_row_span(k, ya + r, xa, xb);
		if (!any) {
			*xa = 1;
			*xb = 0;
			continue;
		}
		if (!k->tent)
			row_weights(k, ya + r, *xa, *xb, w);
		for (int32_t i = 0; i <= *xb - *xa; i++)
			sum += w[i];
		w += *xb - *xa + 1;
	}
	s->sum = sum;
}

double splat_weight_sum(const struct splat_kernel *k)
{
	struct splat_weights s = { 0 };
	splat_weigh(k, k->y0, k->y1 + 1, &s);
	double sum = s.sum;
	splat_weights_fini(&s);
	return sum;
}

/* Adds scaled * w[i] to texels xa .. xb of row y, a tile row at a time. */
static void deposit_row(const double *w, int32_t xa, int32_t xb,
			const double scaled[3], struct imap *m, int32_t y)
{
	for (int32_t x = xa; x <= xb;) {
		int run;
		float *t = imap_row(m, x, y, &run);
		assert(t);	/* the caller reserved the tiles */
		for (int i = 0; i < run && x <= xb; i++, x++) {
			double wx = w[x - xa];
			for (int c = 0; c < 3; c++)
				t[i * 3 + c] += (float)(scaled[c] * wx);
		}
	}
}

void splat_deposit(const struct splat_weights *s, double norm,
		   const double power[3], struct imap *m)
{
	/* the power written is the share of power that s's weights hold of
	 * norm: finite, and never more than all of it (s may hold some rows
	 * of the kernel only; its sum then differs from theirs by rounding) */
	assert(norm > 0 && s->sum >= 0 && s->sum <= norm * (1 + 1e-9));
	assert(isfinite(power[0]) && isfinite(power[1]) && isfinite(power[2]));
	double scaled[3] = { power[0] / norm, power[1] / norm, power[2] / norm };
	const double *w = s->w;
	for (int32_t r = 0; r < s->nrows; r++) {
		int32_t xa = s->xa[r], xb = s->xb[r];
		if (xa > xb)
			continue;
		deposit_row(w, xa, xb, scaled, m, s->y0 + r);
		w += xb - xa + 1;
	}
}
