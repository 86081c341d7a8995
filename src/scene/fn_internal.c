/*
 * fn_internal.c: POV-Ray's internal functions, the internal(N) that
 * functions.inc declares as f_sphere, f_torus, f_heart and the rest.  Each
 * takes x, y, z and its parameters in a[], as POV-Ray passes them.  Most
 * of POV-Ray's algebraic surfaces scale their polynomial by the field
 * strength P0 and clamp it to [-10, 10] (field()); the tests compare each
 * with POV-Ray's #debug output at sample points.  A row with a NULL
 * function is one cscene does not have yet: internal() names it then.
 */
#include "cscene.h"

#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#include "scene/fn.h"

#define X a[0]
#define Y a[1]
#define Z a[2]
#define P(i) a[3 + (i)]

/* POV-Ray's algebraic surfaces: the polynomial r times the field
 * strength P0, clamped to [-10, 10]. */
static double field(const double *a, double r)
{
	return fmin(10, fmax(P(0) * r, -10));
}

static double sq(double v) { return v * v; }

/* ------------------------------------------------------------ distances */

static double f_r(const double *a) { return sqrt(X * X + Y * Y + Z * Z); }
static double f_sphere(const double *a) { return f_r(a) - P(0); }

static double f_torus(const double *a)
{
	return sqrt(sq(sqrt(X * X + Z * Z) - P(0)) + Y * Y) - P(1);
}

static double f_th(const double *a) { return atan2(X, Z); }

static double f_ph(const double *a) { return atan2(sqrt(X * X + Z * Z), Y); }

static double f_noise3d(const double *a)
{
	return fn_noise_at(a, fn_scene_noise_generator());
}

static double f_ellipsoid(const double *a)
{
	return sqrt(sq(X * P(0)) + sq(Y * P(1)) + sq(Z * P(2)));
}

/* POV-Ray's rounded box: P0 the corners' radius, P1..P3 the half sizes;
 * its value is a millionth below the distance */
static double f_rounded_box(const double *a)
{
	double r = P(0);
	double qx = fmax(fabs(X) - (P(1) - r), 0);
	double qy = fmax(fabs(Y) - (P(2) - r), 0);
	double qz = fmax(fabs(Z) - (P(3) - r), 0);
	return sqrt(qx * qx + qy * qy + qz * qz) - r - 1e-6;
}

/* POV-Ray's superellipsoid with exponents e = P0, n = P1: positive
 * inside */
static double f_superellipsoid(const double *a)
{
	double e = P(0), n = P(1);
	double s = pow(pow(fabs(X), 2 / e) + pow(fabs(Y), 2 / e), e / n) +
		   pow(fabs(Z), 2 / n);
	return 1 - pow(s, n / 2);
}

/* A helix's cross-section at (u, v) from its tube's centre: P5 = 1 a
 * circle, otherwise the superellipse of exponent 2 / P5 (P5 = 2 a
 * diamond, below 1 a rounded rectangle, 0 a square), turned by P6
 * degrees first when it is no circle, as POV-Ray's helices have it. */
static double helix_section(const double *a, double u, double v,
			    bool turned)
{
	if (P(5) == 1)
		return sqrt(u * u + v * v);
	if (turned && P(6) != 0) {
		double c = cos(P(6) * (CS_PI / 180)), s = sin(P(6) * (CS_PI / 180));
		double t = u * c - v * s;
		v = u * s + v * c;
		u = t;
	}
	if (P(5) == 0)
		return fmax(fabs(u), fabs(v));
	double e = 2 / P(5);
	return pow(pow(fabs(u), e) + pow(fabs(v), e), P(5) * 0.5);
}

/* POV-Ray's helix: P0 helices of frequency P1 about y, tube radius P2 on
 * major radius P3, P4 the shape's stretch along the turn */
static double f_helix1(const double *a)
{
	double x = X, z = Z, r = sqrt(x * x + z * z);
	if (x == 0 && z == 0)
		x = 0.000001;
	double th = fmod(atan2(z, x) * P(0) + Y * P(1) * P(0), 2 * CS_PI);
	if (th < 0)
		th += 2 * CS_PI;
	double v = (th - CS_PI) / P(4) / (P(1) * P(0));
	double u = r - P(3);
	return -P(2) + fmin(P(3) + r, helix_section(a, u, v, true));
}

/* POV-Ray's helix for a tube wider than its turn: the point turned with
 * the helix at its height (P1 the frequency, P3 the major radius) */
static double f_helix2(const double *a)
{
	double c = cos(Y * P(1)), s = sin(Y * P(1));
	double x2 = X - P(3) * c, z2 = Z - P(3) * s;
	return helix_section(a, x2 * c + z2 * s, -x2 * s + z2 * c, false) -
	       P(2);
}

/* ---------------------------------------------------- algebraic surfaces */

static double f_bicorn(const double *a)
{
	double x2 = X * X, z2 = Z * Z, p = P(1) * P(1);
	double s = x2 + z2 + 2 * P(1) * Y - p;
	return field(a, Y * Y * (p - (x2 + z2)) - s * s);
}

static double f_bifolia(const double *a)
{
	double xz = X * X + Z * Z, r = xz + Y * Y;
	return field(a, -(r * r - P(1) * xz * Y));
}

static double f_crossed_trough(const double *a)
{
	return field(a, X * X * Z * Z - Y);
}

static double f_cubic_saddle(const double *a)
{
	return field(a, -(X * X * X - Y * Y * Y - Z));
}

/* f_cushion and f_odd: the same polynomial */
static double f_cushion(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return field(a, z2 * x2 - z2 * z2 - 2 * Z * x2 + 2 * z2 * Z + x2 - z2
			- sq(x2 - Z) - y2 * y2 - 2 * x2 * y2 - y2 * z2
			+ 2 * y2 * Z + y2);
}

static double f_devils_curve(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return field(a, -(x2 * x2 + 2 * x2 * z2 - 0.36 * x2 - y2 * y2
			  + 0.25 * y2 + z2 * z2));
}

/* POV-Ray's constants 2/3, 1/4, 8/9 and 2/9 here are integer divisions,
 * zero in C++: kept, as they shape POV-Ray's surface. */
static double f_enneper(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	double r = (y2 - x2) / (2 * Z) + 2 * z2 / 9;
	double r2 = (y2 - x2) / (4 * Z);
	return field(a, -(r * r * r - 6 * r2 * r2));
}

static double f_folium_surface(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return field(a, (y2 + z2) * (1 + (P(2) - 4 * P(1)) * X)
			+ x2 * (1 + P(2)));
}

static double f_glob(const double *a)
{
	double x2 = X * X;
	return field(a, 0.5 * x2 * x2 * X + 0.5 * x2 * x2 - (Y * Y + Z * Z));
}

static double f_heart(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	double s = 2 * x2 + y2 + z2 - 1;
	return field(a, -(s * s * s - 0.1 * x2 * z2 * Z - y2 * z2 * Z));
}

static double f_hunt_surface(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	double s = x2 + y2 + z2 - 13;
	return field(a, -(4 * s * s * s + 27 * sq(3 * x2 + y2 - 4 * z2 - 12)));
}

static double f_hyperbolic_torus(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	double ph = P(1) * P(1), th = P(2) * P(2);
	return field(a, -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z2
			  - 2 * (ph + th) * x2 + y2 * y2 - 2 * y2 * z2
			  + 2 * (ph - th) * y2 + z2 * z2
			  + 2 * (ph + th) * z2 + sq(ph - th)));
}

static double f_kampyle_of_eudoxus(const double *a)
{
	double x2 = X * X, b = P(2) * P(2);
	return field(a, -((Y * Y + Z * Z) - b * x2 * x2
			  + b * P(1) * P(1) * x2));
}

static double f_klein_bottle(const double *a)
{
	double s = X * X + Y * Y + Z * Z, m = s - 2 * Y - 1;
	return field(a, -((s + 2 * Y - 1) * (m * m - 8 * Z * Z)
			  + 16 * X * Z * m));
}

static double f_kummer_surface_v1(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return field(a, -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2
			  - x2 * y2 - x2 * z2 - y2 * z2 + 1));
}

static double f_kummer_surface_v2(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return field(a, -(x2 * x2 + y2 * y2 + z2 * z2 + P(1) * (x2 + y2 + z2)
			  + P(2) * (x2 * y2 + x2 * z2 + y2 * z2)
			  + P(3) * X * Y * Z - 1));
}

static double f_lemniscate_of_gerono(const double *a)
{
	double x2 = X * X;
	return field(a, -(x2 * x2 - x2 + Y * Y + Z * Z));
}

static double f_mitre(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return field(a, -(4 * x2 * (x2 + y2 + z2) - y2 * (1 - y2 - z2)));
}

static double f_nodal_cubic(const double *a)
{
	return field(a, -(Y * Y * Y + Z * Z * Z - 6 * Y * Z));
}

static double f_ovals_of_cassini(const double *a)
{
	double x2 = X * X, z2 = Z * Z, p = P(1) * P(1);
	double s = x2 + Y * Y + z2 + p;
	return field(a, -(s * s - P(3) * p * (x2 + z2) - P(2) * P(2)));
}

static double f_paraboloid(const double *a)
{
	return field(a, -(X * X - Y + Z * Z));
}

static double f_parabolic_torus(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	double ph = P(1) * P(1), th = P(2) * P(2);
	return field(a, -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * Z - (ph + th) * x2
			  + y2 * y2 - 2 * y2 * Z + (ph - th) * y2 + z2
			  + (ph + th) * Z + sq(ph - th)));
}

static double f_pillow(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return field(a, x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2));
}

static double f_piriform(const double *a)
{
	double x2 = X * X;
	return -field(a, -((x2 * x2 - x2 * X) + Y * Y + Z * Z));
}

static double f_quartic_paraboloid(const double *a)
{
	double x2 = X * X, z2 = Z * Z;
	return field(a, -(x2 * x2 + z2 * z2 - Y));
}

static double f_quartic_saddle(const double *a)
{
	double x2 = X * X, z2 = Z * Z;
	return field(a, -(x2 * x2 - z2 * z2 - Y));
}

static double f_quartic_cylinder(const double *a)
{
	double xz = X * X + Z * Z, b = P(2) * P(2);
	return field(a, -(xz * Y * Y + b * xz - b * P(1) * P(1)));
}

static double f_steiners_roman(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	return field(a, -(x2 * y2 + x2 * z2 + y2 * z2 + X * Y * Z));
}

static double f_strophoid(const double *a)
{
	double x2 = X * X, b = P(3) * P(3);
	return field(a, -((P(2) - X) * (Y * Y + Z * Z) - b * P(1) * x2
			  - b * x2 * X));
}

static double f_torus2(const double *a)
{
	double x2 = X * X, y2 = Y * Y, z2 = Z * Z;
	double ph = P(1) * P(1), th = P(2) * P(2);
	return field(a, -(x2 * x2 + y2 * y2 + z2 * z2 + 2 * x2 * y2
			  + 2 * x2 * z2 + 2 * y2 * z2 - 2 * (ph + th) * x2
			  + 2 * (ph - th) * y2 - 2 * (ph + th) * z2
			  + sq(ph - th)));
}

static double f_torus_gumdrop(const double *a)
{
	double x2 = X * X, yz = Y * Y + Z * Z;
	return field(a, -(4 * (x2 * x2 + yz * yz) + 17 * x2 * yz
			  - 20 * (x2 + yz) + 17));
}

static double f_umbrella(const double *a)
{
	return field(a, -(X * X - Y * Z * Z));
}

static double f_witch_of_agnesi(const double *a)
{
	return field(a, -(P(1) * (Y - 1) + (X * X + Z * Z) * Y));
}

/* ------------------------------------------------------------- fractals */

/* The generator a fractal's last parameter names, as POV-Ray reads it:
 * its low two bits (0 and 1 both give the original noise). */
static int generator_of(double param)
{
	return (int)param & 3;
}

/* The noise in [-1, 1] at p (POV-Ray's 2 Noise - 1). */
static double signed_noise(const double p[3], int generator)
{
	return 2 * fn_noise_at(p, generator) - 1;
}

/* f_noise_generator(x, y, z, generator): the noise of that generator. */
static double f_noise_generator(const double *a)
{
	return fn_noise_at(a, generator_of(P(0)));
}

/* f_ridge(x, y, z, lambda, octaves, omega, offset, ridge, generator):
 * POV-Ray's internal(58), a turbulence sum of |noise - ridge| rescaled by
 * the ridge and offset, the fraction of octaves left over added in
 * part, normalised by the total weight. */
static double f_ridge(const double *a)
{
	double p[3] = { X, Y, Z }, q[3];
	double lambda = P(0), omega = P(2), offset = P(3), ridge = P(4);
	int gen = generator_of(P(5));
	double octaves = fmin(P(1), 64);
	int whole = (int)octaves;
	double rscale = 1 / fmax(ridge, 1 - ridge);
	double scale = 1 / fmax(offset, 1 - offset);
	double value = fabs(fn_noise_at(p, gen) - ridge) * rscale - offset;
	double total = 1, l = lambda, o = omega;

	for (int i = 2; i <= whole; i++) {
		for (int k = 0; k < 3; k++)
			q[k] = p[k] * l;
		value += o * (fabs(fn_noise_at(q, gen) - ridge) * rscale -
			      offset);
		total += o;
		l *= lambda;
		o *= omega;
	}
	double rest = octaves - whole;
	if (rest != 0) {
		for (int k = 0; k < 3; k++)
			q[k] = p[k] * l;
		value += o * (fabs(fn_noise_at(q, gen) - ridge) * rscale -
			      offset) * rest;
		total += o * rest;
	}
	return value * scale / total;
}

/* Octave i's ridge (offset - |noise|)^2 at p. */
static double ridge_at(const double p[3], double offset, int gen)
{
	double signal = offset - fabs(signed_noise(p, gen));
	return signal * signal;
}

/* f_ridged_mf(x, y, z, H, lacunarity, octaves, offset, gain, generator):
 * Musgrave's ridged multifractal (Texturing and Modeling, 2nd ed., ch.
 * 14), as POV-Ray's internal(59) builds it: each octave's ridge,
 * weighted by the one before times gain (held in [0, 1]) and by
 * frequency^-H. */
static double f_ridged_mf(const double *a)
{
	double p[3] = { X, Y, Z }, h = P(0), lacunarity = P(1);
	double offset = P(3), gain = P(4);
	int gen = generator_of(P(5));
	double signal = ridge_at(p, offset, gen);
	double result = signal, freq = 1;
	for (int i = 1; i < P(2) && i < 64; i++) {
		for (int k = 0; k < 3; k++)
			p[k] *= lacunarity;
		freq *= lacunarity;
		double weight = fmin(1.0, fmax(0.0, signal * gain));
		signal = ridge_at(p, offset, gen) * weight;
		result += signal * pow(freq, -h);
	}
	return result;
}

/* f_hetero_mf(x, y, z, H, lacunarity, octaves, offset, T, generator):
 * Musgrave's hetero terrain (the same chapter), POV-Ray's internal(29):
 * each octave (noise + offset) lacunarity^(-i H), times the sum so far
 * T times (T = 0 a plain 1/f sum), the fraction of octaves left over
 * added in part. */
static double f_hetero_mf(const double *a)
{
	double p[3] = { X, Y, Z }, lacunarity = P(1);
	double octaves = fmin(P(2), 64), offset = P(3);
	int gen = generator_of(P(5)), times = (int)fmin(P(4), 64);
	double step = pow(lacunarity, -P(0)), weight = step;
	double result = signed_noise(p, gen) + offset;
	for (int k = 0; k < 3; k++)
		p[k] *= lacunarity;
	for (int i = 1; i < octaves; i++) {
		double increment = (signed_noise(p, gen) + offset) * weight;
		for (int t = times; t > 0; t--)
			increment *= result;
		result += increment;
		for (int k = 0; k < 3; k++)
			p[k] *= lacunarity;
		weight *= step;
	}
	double remainder = octaves - (int)octaves;
	if (remainder != 0) {
		double increment = (signed_noise(p, gen) + offset) * weight;
		result += remainder * increment * result;
	}
	return result;
}

/* ---------------------------------------------------------------- table */

#define ROW(name, n, fn) { #name, n, fn }
#define NONE(name, n) { #name, n, NULL }

static const struct fn_internal internals[] = {
	NONE(f_algbr_cyl1, 8), NONE(f_algbr_cyl2, 8), NONE(f_algbr_cyl3, 8),
	NONE(f_algbr_cyl4, 8), ROW(f_bicorn, 5, f_bicorn),
	ROW(f_bifolia, 5, f_bifolia), NONE(f_blob, 8), NONE(f_blob2, 7),
	NONE(f_boy_surface, 5), NONE(f_comma, 4),
	NONE(f_cross_ellipsoids, 7),
	ROW(f_crossed_trough, 4, f_crossed_trough),
	ROW(f_cubic_saddle, 4, f_cubic_saddle), ROW(f_cushion, 4, f_cushion),
	ROW(f_devils_curve, 4, f_devils_curve), NONE(f_devils_curve_2d, 9),
	NONE(f_dupin_cyclid, 9), ROW(f_ellipsoid, 6, f_ellipsoid),
	ROW(f_enneper, 4, f_enneper), NONE(f_flange_cover, 7),
	ROW(f_folium_surface, 6, f_folium_surface),
	NONE(f_folium_surface_2d, 9), ROW(f_glob, 4, f_glob),
	ROW(f_heart, 4, f_heart), NONE(f_helical_torus, 13),
	ROW(f_helix1, 10, f_helix1), ROW(f_helix2, 10, f_helix2), NONE(f_hex_x, 4),
	NONE(f_hex_y, 4), ROW(f_hetero_mf, 9, f_hetero_mf),
	ROW(f_hunt_surface, 4, f_hunt_surface),
	ROW(f_hyperbolic_torus, 6, f_hyperbolic_torus),
	NONE(f_isect_ellipsoids, 7),
	ROW(f_kampyle_of_eudoxus, 6, f_kampyle_of_eudoxus),
	NONE(f_kampyle_of_eudoxus_2d, 9),
	ROW(f_klein_bottle, 4, f_klein_bottle),
	ROW(f_kummer_surface_v1, 4, f_kummer_surface_v1),
	ROW(f_kummer_surface_v2, 7, f_kummer_surface_v2),
	ROW(f_lemniscate_of_gerono, 4, f_lemniscate_of_gerono),
	NONE(f_lemniscate_of_gerono_2d, 9), NONE(f_mesh1, 8),
	ROW(f_mitre, 4, f_mitre), ROW(f_nodal_cubic, 4, f_nodal_cubic),
	ROW(f_odd, 4, f_cushion),
	ROW(f_ovals_of_cassini, 7, f_ovals_of_cassini),
	ROW(f_paraboloid, 4, f_paraboloid),
	ROW(f_parabolic_torus, 6, f_parabolic_torus), ROW(f_ph, 3, f_ph),
	ROW(f_pillow, 4, f_pillow), ROW(f_piriform, 4, f_piriform),
	NONE(f_piriform_2d, 10), NONE(f_poly4, 8), NONE(f_polytubes, 9),
	NONE(f_quantum, 4),
	ROW(f_quartic_paraboloid, 4, f_quartic_paraboloid),
	ROW(f_quartic_saddle, 4, f_quartic_saddle),
	ROW(f_quartic_cylinder, 6, f_quartic_cylinder), ROW(f_r, 3, f_r),
	ROW(f_ridge, 9, f_ridge), ROW(f_ridged_mf, 9, f_ridged_mf), ROW(f_rounded_box, 7, f_rounded_box),
	ROW(f_sphere, 4, f_sphere), NONE(f_spikes, 8), NONE(f_spikes_2d, 7),
	NONE(f_spiral, 9), ROW(f_steiners_roman, 4, f_steiners_roman),
	ROW(f_strophoid, 7, f_strophoid), NONE(f_strophoid_2d, 10),
	ROW(f_superellipsoid, 5, f_superellipsoid), ROW(f_th, 3, f_th),
	ROW(f_torus, 5, f_torus), ROW(f_torus2, 6, f_torus2),
	ROW(f_torus_gumdrop, 4, f_torus_gumdrop),
	ROW(f_umbrella, 4, f_umbrella),
	ROW(f_witch_of_agnesi, 5, f_witch_of_agnesi),
	NONE(f_witch_of_agnesi_2d, 9), ROW(f_noise3d, 3, f_noise3d),
	NONE(f_pattern, 3), ROW(f_noise_generator, 4, f_noise_generator),
};

const struct fn_internal *fn_internal_at(int id)
{
	if (id < 0 || (size_t)id >= sizeof internals / sizeof internals[0])
		return NULL;
	return &internals[id];
}
