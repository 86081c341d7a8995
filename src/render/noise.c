/*
 * noise: POV-Ray-style solid noise and turbulence.
 *
 * Like POV-Ray's original generator (Perlin 1985, "An Image Synthesizer"),
 * every integer lattice point carries a random value and a random gradient;
 * a point's noise blends the eight surrounding corners' linear functions
 * a + g.(p - corner).  The corner data come from an integer hash instead of
 * POV-Ray's shuffled tables, so values are not bit-compatible with POV-Ray,
 * but the look is: features about one unit across, mean 0.5, and POV-Ray
 * 3.7's spread (its default range-corrected generator has a standard
 * deviation near 0.126).  The blend uses Perlin's quintic fade so the
 * gradient, which bumps use as their slope, is continuous too.
 */
#include "cscene.h"

#include <math.h>

#include "base/hash.h"
#include "render/noise.h"

/* Gains that give the raw lattice sum POV-Ray's statistics: noise_value
 * then has standard deviation 0.126 about 0.5, and each noise_dnoise
 * component 0.257 (POV-Ray's DNoise, which is its raw, unshifted sum).
 * Measured over 10^6 random points: raw sum 0.2774, gradient component
 * 0.6305. */
#define NOISE_GAIN	(0.126 / 0.2774)
#define DNOISE_GAIN	(0.257 / 0.6305)

/* Cells further out than this are all the same: coordinates there have no
 * fractional part left in a double anyway. */
#define CELL_LIMIT	1e15

static uint32_t hash_corner(int64_t x, int64_t y, int64_t z)
{
	uint32_t h = (uint32_t)x * 0x8da6b343u ^ (uint32_t)y * 0xd8163841u ^
		     (uint32_t)z * 0xcb1ab31fu;
	return hash_lowbias32(h);
}

/* One byte of the hash as a number in [-1, 1]. */
static cs_real hash_byte(uint32_t h, int which)
{
	return (cs_real)((h >> (8 * which)) & 0xffu) / 127.5 - 1;
}

/* Corner (i, j, k) of the cell at c, evaluated at offset d from it: its
 * linear function's value, and its gradient in *g. */
static cs_real corner(const int64_t c[3], int i, int j, int k, struct vec3 d,
		      struct vec3 *g)
{
	uint32_t h = hash_corner(c[0] + i, c[1] + j, c[2] + k);
	*g = v3(hash_byte(h, 1), hash_byte(h, 2), hash_byte(h, 3));
	return 0.5 * hash_byte(h, 0) + v3_dot(*g, d);
}

static cs_real fade(cs_real t)
{
	return t * t * t * (t * (6 * t - 15) + 10);
}

static cs_real fade_slope(cs_real t)
{
	return 30 * t * t * (t - 1) * (t - 1);
}

static int64_t cell_of(cs_real x)
{
	return (int64_t)fmax(fmin(floor(x), CELL_LIMIT), -CELL_LIMIT);
}

/* The raw lattice sum at p and its exact gradient. */
static cs_real lattice(struct vec3 p, struct vec3 *grad)
{
	int64_t c[3] = { cell_of(p.x), cell_of(p.y), cell_of(p.z) };
	struct vec3 f = v3(p.x - (cs_real)c[0], p.y - (cs_real)c[1],
			   p.z - (cs_real)c[2]);
	struct vec3 w = v3(fade(f.x), fade(f.y), fade(f.z));
	struct vec3 dw = v3(fade_slope(f.x), fade_slope(f.y), fade_slope(f.z));
	cs_real sum = 0;
	struct vec3 g_sum = v3(0, 0, 0), w_slope = v3(0, 0, 0);

	for (int n = 0; n < 8; n++) {
		int i = n & 1, j = (n >> 1) & 1, k = n >> 2;
		struct vec3 g;
		cs_real v = corner(c, i, j, k, v3(f.x - i, f.y - j, f.z - k), &g);
		cs_real wx = i ? w.x : 1 - w.x, wy = j ? w.y : 1 - w.y;
		cs_real wz = k ? w.z : 1 - w.z;
		cs_real sx = i ? dw.x : -dw.x, sy = j ? dw.y : -dw.y;
		cs_real sz = k ? dw.z : -dw.z;
		sum += wx * wy * wz * v;
		g_sum = v3_madd(g_sum, g, wx * wy * wz);
		w_slope = v3_add(w_slope, v3_scale(v3(sx * wy * wz,
						       wx * sy * wz,
						       wx * wy * sz), v));
	}
	*grad = v3_add(g_sum, w_slope);
	return sum;
}

cs_real noise_value(struct vec3 p)
{
	struct vec3 g;
	cs_real n = 0.5 + NOISE_GAIN * lattice(p, &g);
	return fmin(fmax(n, 0), 1);
}

struct vec3 noise_gradient(struct vec3 p)
{
	struct vec3 g;
	lattice(p, &g);
	return v3_scale(g, NOISE_GAIN);
}

struct vec3 noise_dnoise(struct vec3 p)
{
	struct vec3 g;
	lattice(p, &g);
	return v3_scale(g, DNOISE_GAIN);
}

/* POV-Ray 3.7's Turbulence() with its default (range-corrected) generator:
 * each octave adds 2*noise - 0.5, the first one clipped to [0, 1]. */
cs_real noise_turbulence(struct vec3 p, int octaves, cs_real omega,
			 cs_real lambda)
{
	cs_real value = fmin(fmax(2 * noise_value(p) - 0.5, 0), 1);
	cs_real l = lambda, o = omega;

	for (int i = 2; i <= octaves; i++) {
		value += o * (2 * noise_value(v3_scale(p, l)) - 0.5);
		l *= lambda;
		o *= omega;
	}
	return value;
}

struct vec3 noise_dturbulence(struct vec3 p, int octaves, cs_real omega,
			      cs_real lambda)
{
	struct vec3 sum = noise_dnoise(p);
	cs_real l = lambda, o = omega;

	for (int i = 2; i <= octaves; i++) {
		sum = v3_madd(sum, noise_dnoise(v3_scale(p, l)), o);
		l *= lambda;
		o *= omega;
	}
	return sum;
}
