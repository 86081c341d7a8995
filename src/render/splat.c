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

/* |a| of a fan's half-axis: without hypot's care for overflow, which
 * costs the splat pass a tenth of its time and is not needed for
 * half-axes (splat_tent_init refuses fans whose square overflows). */
static double length2d(const double a[2])
{
	return sqrt(a[0] * a[0] + a[1] * a[1]);
}

/* fmin and fmax without their libm calls (no NaN reaches them here) */
static double min2(double a, double b)
{
	return a < b ? a : b;
}

static double max2(double a, double b)
{
	return a > b ? a : b;
}

/* Lengthens the fan's half-axes along one grid axis (their own
 * directions, so the fan does not shear) where the tent is thinner than
 * SPLAT_TENT_MIN_WIDTH across the other axis's half-axes; false when it
 * is degenerate, thinner than that across both (a point at this
 * resolution, which a gaussian of the least sigma renders), or when
 * widening by more than half would make a half-axis longer than 4
 * widths. */
static bool widen_fan(double f[4][2])
{
	const double w = SPLAT_TENT_MIN_WIDTH;
	double across[2] = { HUGE_VAL, HUGE_VAL };	/* of the u, v half-axes */
	for (int q = 0; q < 4; q++) {
		const double *a = f[tent_quadrant[q][0]], *b = f[tent_quadrant[q][1]];
		double det = fabs(cross2(a, b));
		/* a is a u half-axis in quadrants 0 and 2 */
		const double *u = q % 2 ? b : a, *v = q % 2 ? a : b;
		across[0] = min2(across[0], det / length2d(v));
		across[1] = min2(across[1], det / length2d(u));
	}
	if (across[0] < w && across[1] < w)
		return false;	/* a point at this resolution */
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
			if (g > 1.5 && !(length2d(f[i]) <= 4 * w))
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
		double len = length2d(f[i]);
		if (!isfinite(len))
			return false;
		reach = max2(reach, len);
	}
	if (reach > SPLAT_TENT_MAX_REACH / 2)
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 2; j++)
				f[i][j] *= SPLAT_TENT_MAX_REACH / 2 / reach;
	if (!widen_fan(f))
		return false;
	for (int i = 0; i < 4; i++)	/* a widened fan of nearly parallel axes */
		if (!(length2d(f[i]) <= SPLAT_TENT_MAX_REACH / 2))
			return false;
	memset(k, 0, sizeof *k);
	k->tent = true;
	k->cx = cx;
	k->cy = cy;
	memcpy(k->fan, f, sizeof f);
	double lo[2] = { 0, 0 }, hi[2] = { 0, 0 }, turn = 0;
	for (int q = 0; q < 4; q++) {
		const double *a = f[tent_quadrant[q][0]], *b = f[tent_quadrant[q][1]];
		double det = cross2(a, b);
		double height = fabs(det) / max2(length2d(a), length2d(b));
		if (!(height >= 0.999 * SPLAT_TENT_MIN_WIDTH) ||
		    (q > 0 && (det > 0) != (turn > 0)))
			return false;
		turn = det;
		k->qarea[q] = fabs(det);
		for (int j = 0; j < 2; j++) {
			lo[j] = min2(lo[j], min2(min2(a[j], b[j]), a[j] + b[j]));
			hi[j] = max2(hi[j], max2(max2(a[j], b[j]), a[j] + b[j]));
		}
	}
	if (!(fabs(cx) + hi[0] - lo[0] < SPLAT_COORD_LIMIT &&
	      fabs(cy) + hi[1] - lo[1] < SPLAT_COORD_LIMIT))
		return false;
	/* texel x covers [x, x + 1): every texel the support overlaps */
	k->x0 = (int32_t)floor(cx + lo[0]);
	k->x1 = (int32_t)ceil(cx + hi[0]) - 1;
	k->y0 = (int32_t)floor(cy + lo[1]);
	k->y1 = (int32_t)ceil(cy + hi[1]) - 1;
	return true;
}

/*
 * Exact texel integrals of a tent.  In quadrant q, with u = 1 - s and
 * v = 1 - t, the hat is u v, and its integral over a region is the
 * quadrant's area (the Jacobian) times the moment of u v over the
 * region's image in (u, v).  A row of texels is the band dy0 <= dy <= dy0
 * + 1; each quadrant's part of it is a convex polygon Q, and G(X), the
 * integral over Q left of dx = X, is a sum over Q's edges.  Texel x's
 * weight is the sum over quadrants of G(x + 1) - G(x): one such sum per
 * column boundary a quadrant crosses, no clipping per texel.
 */

/* A polygon vertex: offset dx, dy from the tent's centre and the hat's
 * u, v there (affine in dx, dy, so clipping interpolates them exactly). */
struct tent_vertex {
	double d[2], u, v;
};

/* A quadrant's parallelogram clipped to a band and a half-plane: at most
 * 4 + 2 + 1 vertices. */
#define TENT_POLY_MAX 8

/* Clips polygon p (n vertices) to d[axis] >= bound (below = false) or
 * d[axis] <= bound (below = true), into out; returns its vertex count
 * (Sutherland and Hodgman 1974, one side). */
static int clip_axis(const struct tent_vertex *p, int n, int axis,
		     double bound, bool below, struct tent_vertex *out)
{
	int m = 0;
	for (int i = 0, j = n - 1; i < n; j = i++) {
		const struct tent_vertex *a = &p[j], *b = &p[i];
		double da = below ? bound - a->d[axis] : a->d[axis] - bound;
		double db = below ? bound - b->d[axis] : b->d[axis] - bound;
		if ((da < 0) != (db < 0)) {
			double r = da / (da - db);
			struct tent_vertex *o = &out[m++];
			o->d[0] = a->d[0] + r * (b->d[0] - a->d[0]);
			o->d[1] = a->d[1] + r * (b->d[1] - a->d[1]);
			o->d[axis] = bound;
			o->u = a->u + r * (b->u - a->u);
			o->v = a->v + r * (b->v - a->v);
		}
		if (db >= 0)
			out[m++] = *b;
	}
	assert(m <= TENT_POLY_MAX);
	return m;
}

/* Green's theorem turns the integral of u v over a polygon into a sum
 * over its edges p -> q of c (2 u_p v_p + u_p v_q + u_q v_p + 2 u_q v_q)
 * / 24, c = u_p v_q - u_q v_p (Steger 1996, "On the calculation of
 * arbitrary moments of polygons"): the edge's term, times 24. */
static double edge_term(const struct tent_vertex *p, const struct tent_vertex *q)
{
	double c = p->u * q->v - q->u * p->v;
	return c * (2 * p->u * p->v + p->u * q->v + q->u * p->v + 2 * q->u * q->v);
}

/* The point of edge p -> q at d[0] = x (p, q on either side of it). */
static struct tent_vertex at_x(const struct tent_vertex *p,
			       const struct tent_vertex *q, double x)
{
	double r = (x - p->d[0]) / (q->d[0] - p->d[0]);
	return (struct tent_vertex){ { x, p->d[1] + r * (q->d[1] - p->d[1]) },
				     p->u + r * (q->u - p->u),
				     p->v + r * (q->v - p->v) };
}

/*
 * 24 times the integral of u v over the part of convex polygon Q (n
 * vertices, either turning; term[i] the edge term of Q[i] -> Q[i + 1]) left of
 * d[0] = x: the terms of the edges left of x, the left parts of the edges
 * it cuts, and the chord along x from where Q leaves that side to where
 * it comes back.
 */
static double moment_left_of(const struct tent_vertex *Q, const double *term,
			     int n, double x)
{
	double sum = 0;
	struct tent_vertex out = Q[0], in = Q[0];
	for (int i = 0; i < n; i++) {
		const struct tent_vertex *p = &Q[i], *q = &Q[i + 1 < n ? i + 1 : 0];
		bool p_left = p->d[0] <= x, q_left = q->d[0] <= x;
		if (p_left && q_left) {
			sum += term[i];
		} else if (p_left) {
			out = at_x(p, q, x);
			sum += edge_term(p, &out);
		} else if (q_left) {
			in = at_x(p, q, x);
			sum += edge_term(&in, q);
		}
	}
	sum += edge_term(&out, &in);
	return fabs(sum);
}

/* Quadrant q's part of the band dy0 <= dy <= dy1: into Q, its vertex
 * count returned (0: none). */
static int quadrant_band(const struct splat_kernel *k, int q, double dy0,
			 double dy1, struct tent_vertex *Q)
{
	const double *a = k->fan[tent_quadrant[q][0]];
	const double *b = k->fan[tent_quadrant[q][1]];
	/* s = 1 at a's end, t = 1 at b's */
	const struct tent_vertex v[4] = {
		{ { 0, 0 }, 1, 1 },
		{ { a[0], a[1] }, 0, 1 },
		{ { a[0] + b[0], a[1] + b[1] }, 0, 0 },
		{ { b[0], b[1] }, 1, 0 },
	};
	double lo = v[0].d[1], hi = lo;
	for (int i = 1; i < 4; i++) {
		lo = v[i].d[1] < lo ? v[i].d[1] : lo;
		hi = v[i].d[1] > hi ? v[i].d[1] : hi;
	}
	if (hi <= dy0 || lo >= dy1)
		return 0;
	struct tent_vertex t[TENT_POLY_MAX];
	int n = 4;
	memcpy(t, v, sizeof v);
	if (lo < dy0)
		n = clip_axis(v, 4, 1, dy0, false, t);
	if (hi > dy1) {
		n = clip_axis(t, n, 1, dy1, true, Q);
	} else {
		memcpy(Q, t, (size_t)n * sizeof *t);
	}
	return n >= 3 ? n : 0;
}

/* Row y's tent weights, packed into w from the first texel of weight > 0
 * to the last: [*xa, *xb]; false when none.  w must hold the kernel's
 * x1 - x0 + 1 texels. */
static bool tent_row(const struct splat_kernel *k, int32_t y, double *w,
		     int32_t *xa, int32_t *xb)
{
	double dy0 = y - k->cy;
	struct tent_vertex Q[4][TENT_POLY_MAX];
	int n[4];
	double xlo[4], xhi[4], lo = HUGE_VAL, hi = -HUGE_VAL;
	for (int q = 0; q < 4; q++) {
		n[q] = quadrant_band(k, q, dy0, dy0 + 1, Q[q]);
		xlo[q] = HUGE_VAL;
		xhi[q] = -HUGE_VAL;
		for (int i = 0; i < n[q]; i++) {
			double x = Q[q][i].d[0];
			xlo[q] = x < xlo[q] ? x : xlo[q];
			xhi[q] = x > xhi[q] ? x : xhi[q];
		}
		lo = xlo[q] < lo ? xlo[q] : lo;
		hi = xhi[q] > hi ? xhi[q] : hi;
	}
	if (!(lo < hi))
		return false;
	/* texel x covers dx in [x - cx, x + 1 - cx) */
	double fa = floor(k->cx + lo), fb = ceil(k->cx + hi) - 1;
	int32_t xs = fa > k->x0 ? (int32_t)fa : k->x0;
	int32_t xe = fb < k->x1 ? (int32_t)fb : k->x1;
	if (xs > xe)
		return false;
	memset(w, 0, (size_t)(xe - xs + 1) * sizeof *w);
	for (int q = 0; q < 4; q++) {
		if (!n[q])
			continue;
		/* moments times 24, the 24 folded into the area */
		double term[TENT_POLY_MAX], total = 0, left = 0, area = k->qarea[q] / 24;
		for (int i = 0; i < n[q]; i++) {
			term[i] = edge_term(&Q[q][i], &Q[q][i + 1 < n[q] ? i + 1 : 0]);
			total += term[i];
		}
		total = fabs(total);
		int32_t x = (int32_t)floor(k->cx + xlo[q]);
		x = x > xs ? x : xs;
		for (; x <= xe; x++) {
			double X = x + 1 - k->cx, g = total;
			if (X < xhi[q])
				g = moment_left_of(Q[q], term, n[q], X);
			/* rounding may make g - left a hair negative */
			w[x - xs] += area * (g > left ? g - left : 0);
			left = g;
			if (X >= xhi[q])
				break;
		}
	}
	int32_t a = xe + 1, b = xs - 1;
	for (int32_t x = xs; x <= xe; x++)
		if (w[x - xs] > 0) {
			a = a > x ? x : a;
			b = x;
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
	if (k->tent) {
		double w[SPLAT_ROW_MAX];
		int32_t xa, xb;
		assert(k->x1 - k->x0 < SPLAT_ROW_MAX);
		return y >= k->y0 && y <= k->y1 && tent_row(k, y, w, &xa, &xb) &&
		       x >= xa && x <= xb ? w[x - xa] : 0;
	}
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

double splat_tent_integral(const struct splat_kernel *k)
{
	assert(k->tent);
	return 0.25 * (k->qarea[0] + k->qarea[1] + k->qarea[2] + k->qarea[3]);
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
