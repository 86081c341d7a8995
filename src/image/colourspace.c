/*
 * colourspace.c: Oklab, the BT.709 <-> BT.2020 matrices and the gamut
 * mapping of PNG output.
 *
 * Clipping each linear channel at 0 and 1 turns a dispersed spectrum, which
 * lies outside sRGB (R, G or B negative over most of it), into bands: where
 * a channel crosses zero the clipped colour's hue jumps and its luminance
 * with it.  cspace_map_to_srgb instead keeps the colour's hue and luminance
 * and gives up chroma, as CSS Color Module Level 4 (W3C, section 13.2,
 * "binary search gamut mapping with local MINDE") gives up chroma at
 * constant OkLCh lightness and hue; here the quantity held is the CIE
 * luminance Y rather than Oklab's L, because a renderer's pixel is light:
 * the mapped spectrum keeps the energy the unmapped one shows, and a
 * continuous spectrum stays continuous in brightness.  The search is a
 * regula falsi on the chroma of the colour with the original's OkLCh hue,
 * whose Oklab L is solved (Newton's method on a cubic) for the original Y
 * at each step.
 * Oklab: B. Ottosson, "A perceptual color space for image processing",
 * 2020, https://bottosson.github.io/posts/oklab/ (its matrices below).
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "image/colourspace.h"

const struct cspace_chromaticities cspace_rec709 = {
	0.640f, 0.330f, 0.300f, 0.600f, 0.150f, 0.060f, 0.3127f, 0.3290f
};
const struct cspace_chromaticities cspace_rec2020 = {
	0.708f, 0.292f, 0.170f, 0.797f, 0.131f, 0.046f, 0.3127f, 0.3290f
};

/* Newton steps for the Oklab L of a luminance (a cubic in L), and the
 * regula falsi steps for the chroma at the gamut's edge. */
#define LIGHTNESS_STEPS 8
#define CHROMA_STEPS 40
/* The chroma search stops within this fraction of the original chroma */
#define CHROMA_TOL 1e-7
/* Oklab L bracket of the bisection that backs up Newton's method */
#define LIGHTNESS_MAX 2.0
#define BISECTION_STEPS 48

static void mat3(const double m[3][3], const double in[3], double out[3])
{
	double x = in[0], y = in[1], z = in[2];
	for (int i = 0; i < 3; i++)
		out[i] = m[i][0] * x + m[i][1] * y + m[i][2] * z;
}

double cspace_luminance(const double rgb[3])
{
	return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

//////////////////////////// Oklab ////////////////////////////

static const double srgb_to_lms[3][3] = {
	{ 0.4122214708, 0.5363325363, 0.0514459929 },
	{ 0.2119034982, 0.6806995451, 0.1073969566 },
	{ 0.0883024619, 0.2817188376, 0.6299787005 },
};
static const double lms_to_lab[3][3] = {
	{ 0.2104542553, 0.7936177850, -0.0040720468 },
	{ 1.9779984951, -2.4285922050, 0.4505937099 },
	{ 0.0259040371, 0.7827717662, -0.8086757660 },
};
static const double lab_to_lms[3][3] = {
	{ 1, 0.3963377774, 0.2158037573 },
	{ 1, -0.1055613458, -0.0638541728 },
	{ 1, -0.0894841775, -1.2914855480 },
};
static const double lms_to_srgb[3][3] = {
	{ 4.0767416621, -3.3077115913, 0.2309699292 },
	{ -1.2684380046, 2.6097574011, -0.3413193965 },
	{ -0.0041960863, -0.7034186147, 1.7076147010 },
};

void cspace_srgb_to_oklab(const double rgb[3], double lab[3])
{
	double lms[3];
	mat3(srgb_to_lms, rgb, lms);
	for (int i = 0; i < 3; i++)
		lms[i] = cbrt(lms[i]);
	mat3(lms_to_lab, lms, lab);
}

void cspace_oklab_to_srgb(const double lab[3], double rgb[3])
{
	double lms[3];
	mat3(lab_to_lms, lab, lms);
	for (int i = 0; i < 3; i++)
		lms[i] = lms[i] * lms[i] * lms[i];
	mat3(lms_to_srgb, lms, rgb);
}

//////////////////////////// BT.2020 ////////////////////////////

/* ITU-R BT.2087-0, equation (4) and its inverse. */
static const double bt709_to_bt2020[3][3] = {
	{ 0.627403895934699, 0.329283038377884, 0.043313065687417 },
	{ 0.069097289358232, 0.919540395075459, 0.011362315566309 },
	{ 0.016391438875150, 0.088013307877226, 0.895595253247624 },
};
static const double bt2020_to_bt709[3][3] = {
	{ 1.660491002108435, -0.587641138788550, -0.072849863319885 },
	{ -0.124550474521591, 1.132899897125960, -0.008349422604369 },
	{ -0.018150763354905, -0.100578898008007, 1.118729661362913 },
};

void cspace_709_to_2020(const double in[3], double out[3])
{
	mat3(bt709_to_bt2020, in, out);
}

void cspace_2020_to_709(const double in[3], double out[3])
{
	mat3(bt2020_to_bt709, in, out);
}

/* The inverse of a into inv; false when a is (nearly) singular. */
static bool invert3(const double a[3][3], double inv[3][3])
{
	double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
		     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
		     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
	if (!(fabs(det) > 1e-12))
		return false;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			int i1 = (j + 1) % 3, i2 = (j + 2) % 3;
			int j1 = (i + 1) % 3, j2 = (i + 2) % 3;
			inv[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / det;
		}
	return true;
}

/* RGB to XYZ for primaries c: the primaries' XYZ at Y 1, scaled so that
 * RGB (1, 1, 1) is the white point at Y 1. */
static bool rgb_to_xyz(const struct cspace_chromaticities *c, double m[3][3])
{
	double xy[4][2] = {
		{ (double)c->red_x, (double)c->red_y },
		{ (double)c->green_x, (double)c->green_y },
		{ (double)c->blue_x, (double)c->blue_y },
		{ (double)c->white_x, (double)c->white_y },
	};
	double p[3][3], inv[3][3], s[3];
	for (int k = 0; k < 4; k++)
		if (!(xy[k][1] > 0))
			return false;
	for (int k = 0; k < 3; k++) {
		p[0][k] = xy[k][0] / xy[k][1];
		p[1][k] = 1;
		p[2][k] = (1 - xy[k][0] - xy[k][1]) / xy[k][1];
	}
	double white[3] = { xy[3][0] / xy[3][1], 1,
			    (1 - xy[3][0] - xy[3][1]) / xy[3][1] };
	if (!invert3(p, inv))
		return false;
	mat3(inv, white, s);
	for (int i = 0; i < 3; i++)
		for (int k = 0; k < 3; k++)
			m[i][k] = p[i][k] * s[k];
	return true;
}

static bool same_chromaticities(const struct cspace_chromaticities *a,
				const struct cspace_chromaticities *b)
{
	return a->red_x == b->red_x && a->red_y == b->red_y &&
	       a->green_x == b->green_x && a->green_y == b->green_y &&
	       a->blue_x == b->blue_x && a->blue_y == b->blue_y &&
	       a->white_x == b->white_x && a->white_y == b->white_y;
}

bool cspace_matrix_to_srgb(const struct cspace_chromaticities *c,
			   double m[3][3])
{
	if (same_chromaticities(c, &cspace_rec709))
		return false;
	if (same_chromaticities(c, &cspace_rec2020)) {
		memcpy(m, bt2020_to_bt709, sizeof bt2020_to_bt709);
		return true;
	}
	double from[3][3], to[3][3], srgb_from_xyz[3][3];
	if (!rgb_to_xyz(c, from) || !rgb_to_xyz(&cspace_rec709, to) ||
	    !invert3(to, srgb_from_xyz))
		return false;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			m[i][j] = srgb_from_xyz[i][0] * from[0][j] +
				  srgb_from_xyz[i][1] * from[1][j] +
				  srgb_from_xyz[i][2] * from[2][j];
	return true;
}

//////////////////////////// Gamut mapping ////////////////////////////

static bool in_gamut(const double rgb[3], double eps)
{
	for (int i = 0; i < 3; i++)
		if (!(rgb[i] >= -eps && rgb[i] <= 1 + eps))
			return false;
	return true;
}

/* Luminance of Oklab (l, a, b) is sum_i w[i] (l + k[i])^3: w the
 * luminance row of lms_to_srgb, k the chroma's share of each cone's root. */
static void luminance_cubic(double a, double b, double w[3], double k[3])
{
	for (int i = 0; i < 3; i++) {
		w[i] = 0.2126 * lms_to_srgb[0][i] + 0.7152 * lms_to_srgb[1][i] +
		       0.0722 * lms_to_srgb[2][i];
		k[i] = lab_to_lms[i][1] * a + lab_to_lms[i][2] * b;
	}
}

static double cubic_at(const double w[3], const double k[3], double l,
		       double *slope)
{
	double f = 0, df = 0;
	for (int i = 0; i < 3; i++) {
		double u = l + k[i];
		f += w[i] * u * u * u;
		df += 3 * w[i] * u * u;
	}
	*slope = df;
	return f;
}

/* The colour of Oklab chroma (a, b) whose luminance is y, into rgb; *l is
 * the lightness to start from and becomes the one found.  Newton's method
 * on the cubic, warm-started from the previous chroma's lightness, takes a
 * few steps; where it does not settle (a slope of 0 or less, far outside
 * the gamut) a bisection over [0, LIGHTNESS_MAX] decides, Y growing with L
 * at fixed (a, b) wherever the gamut is. */
static void at_luminance(double y, double a, double b, double *l,
			 double rgb[3])
{
	double w[3], k[3], slope, x = *l;
	luminance_cubic(a, b, w, k);
	bool settled = false;
	for (int i = 0; i < LIGHTNESS_STEPS && !settled; i++) {
		double f = cubic_at(w, k, x, &slope) - y;
		if (!(slope > 0))
			break;
		x -= f / slope;
		settled = fabs(f) < 1e-12;
	}
	if (!settled) {
		double lo = 0, hi = LIGHTNESS_MAX;
		for (int i = 0; i < BISECTION_STEPS; i++) {
			x = 0.5 * (lo + hi);
			if (cubic_at(w, k, x, &slope) < y)
				lo = x;
			else
				hi = x;
		}
	}
	*l = x;
	double lab[3] = { x, a, b };
	cspace_oklab_to_srgb(lab, rgb);
}

/* How far inside [0, 1]^3 rgb is: negative outside. */
static double margin(const double rgb[3])
{
	double m = HUGE_VAL;
	for (int i = 0; i < 3; i++)
		m = fmin(m, fmin(rgb[i], 1 - rgb[i]));
	return m;
}

static void set_grey(double rgb[3], double y)
{
	rgb[0] = rgb[1] = rgb[2] = y;
}

void cspace_map_to_srgb(double rgb[3])
{
	if (in_gamut(rgb, 0))
		return;
	double y = cspace_luminance(rgb);
	if (!(y > 0) || !isfinite(rgb[0] + rgb[1] + rgb[2])) {
		set_grey(rgb, y > 0 ? 1 : 0);	/* NaN fails y > 0: black */
		return;
	}
	if (y >= 1) {
		set_grey(rgb, 1);
		return;
	}
	double lab[3];
	cspace_srgb_to_oklab(rgb, lab);
	double chroma = hypot(lab[1], lab[2]);
	if (!(chroma > 0)) {
		set_grey(rgb, y);
		return;
	}
	/* The largest chroma c along the hue whose colour of luminance y is
	 * inside: the root of the margin, inside (> 0) at c = 0, the grey of
	 * luminance y, and outside at the original's chroma.  The Illinois
	 * variant of the regula falsi keeps the root bracketed. */
	double ca = lab[1] / chroma, cb = lab[2] / chroma, l = cbrt(y), c[3];
	double lo = 0, glo = fmin(y, 1 - y), hi = chroma, ghi;
	double best[3];
	set_grey(best, y);
	at_luminance(y, hi * ca, hi * cb, &l, c);
	ghi = margin(c);
	if (ghi >= 0)	/* the original, back from Oklab, within rounding */
		memcpy(best, c, sizeof best);
	int side = 0;
	for (int i = 0; i < CHROMA_STEPS && ghi < 0 &&
	     hi - lo > CHROMA_TOL * chroma; i++) {
		double mid = (lo * ghi - hi * glo) / (ghi - glo);
		at_luminance(y, mid * ca, mid * cb, &l, c);
		double g = margin(c);
		if (g >= 0) {
			lo = mid;
			glo = g;
			memcpy(best, c, sizeof best);
			if (side == 1)
				ghi *= 0.5;
			side = 1;
		} else {
			hi = mid;
			ghi = g;
			if (side == -1)
				glo *= 0.5;
			side = -1;
		}
	}
	for (int k = 0; k < 3; k++)
		rgb[k] = best[k] < 0 ? 0 : best[k] > 1 ? 1 : best[k];
}
