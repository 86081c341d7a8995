/*
 * noise: POV-Ray 3.7's noise, reproduced from its published algorithm and
 * tables (source/backend/texture/texture.cpp of POV-Ray 3.7) so that
 * patterns built on it give POV-Ray's values, not just its look.
 *
 * Generators 1 and 2 are Perlin's 1985 lattice noise as POV-Ray has it:
 * each integer lattice point picks, through a shuffled hash table, four
 * consecutive entries of a fixed table of random numbers: a value and a
 * gradient; a point's noise blends the eight corners' linear functions
 * with the cubic s-curve 3t^2 - 2t^3.  Generator 1 shifts the sum by 0.5;
 * generator 2 (the default) rescales it to fill [0, 1].  Generator 3 is
 * Perlin's gradient-only noise over a second, 2048-entry table of unit
 * gradients.  Both hash tables are built once by POV-Ray's own random
 * generator, so the shuffles come out as POV-Ray's.  Every lattice sum
 * has period 4096 in each axis (the hash masks cells to 12 bits), which
 * also lets far-away points fold back exactly instead of overflowing.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>

#include "render/noise.h"

/* POV-Ray's EPSILON, in its lattice cell rule for negative coordinates */
#define POV_EPSILON	1e-10
/* POV-Ray's MINX: cells are counted from here before the 12-bit mask */
#define CELL_ORIGIN	(-10000)
#define CELL_MASK	0xfff
#define HASH_SIZE	4096
/* Generator 3: POV-Ray's NoiseEntries, and the ROLLOVER it adds to keep
 * coordinates positive */
#define SOLID_SIZE	2048
#define SOLID_ROLLOVER	10000000.023157213
/* Coordinates at least this large are folded by the period (4096, a
 * multiple of generator 3's 2048): POV-Ray's int conversion would
 * overflow there, and fmod keeps the fraction exactly. */
#define FOLD_LIMIT	1073741824.0
#define PERIOD		4096.0
/* Generator 2's range correction: POV-Ray measured the raw sum's range
 * as [-1.05242, 0.988997] and maps it onto [0, 1] */
#define RANGE_OFFSET	1.05242
#define RANGE_SCALE	0.48985582
/* Generator 3's correction of its table's bias (POV-Ray's constants) */
#define SOLID_SCALE	1.59
#define SOLID_OFFSET	0.985

/* POV-Ray's RTable: 267 random numbers in [-1, 1].  A lattice point's
 * hash h in 0..255 picks entries h..h+3 for the scalar noise (value,
 * gradient x, y, z) and h..h+11 for the three components of DNoise. */
static const double rtable[267] = {
	-1, 0.604974, -0.937102, 0.414115, 0.576226, -0.0161593, 0.432334,
	0.103685, 0.590539, 0.0286412, 0.46981, -0.84622, -0.0734112,
	-0.304097, -0.40206, -0.210132, -0.919127, 0.652033, -0.83151,
	-0.183948, -0.671107, 0.852476, 0.043595, -0.404532, 0.75494,
	-0.335653, 0.618433, 0.605707, 0.708583, -0.477195, 0.899474,
	0.490623, 0.221729, -0.400381, -0.853727, -0.932586, 0.659113,
	0.961303, 0.325948, -0.750851, 0.842466, 0.734401, -0.649866,
	0.394491, -0.466056, -0.434073, 0.109026, 0.0847028, -0.738857,
	0.241505, 0.16228, -0.71426, -0.883665, -0.150408, -0.90396,
	-0.686549, -0.785214, 0.488548, 0.0246433, 0.142473, -0.602136,
	0.375845, -0.00779736, 0.498955, -0.268147, 0.856382, -0.386007,
	-0.596094, -0.867735, -0.570977, -0.914366, 0.28896, 0.672206,
	-0.233783, 0.94815, 0.895262, 0.343252, -0.173388, -0.767971,
	-0.314748, 0.824308, -0.342092, 0.721431, -0.24004, -0.63653,
	0.553277, 0.376272, 0.158984, -0.452659, 0.396323, -0.420676,
	-0.454154, 0.122179, 0.295857, 0.0664225, -0.202075, -0.724788,
	0.453513, 0.224567, -0.908812, 0.176349, -0.320516, -0.697139,
	0.742702, -0.900786, 0.471489, -0.133532, 0.119127, -0.889769,
	-0.23183, -0.669673, -0.046891, -0.803433, -0.966735, 0.475578,
	-0.652644, 0.0112459, -0.730007, 0.128283, 0.145647, -0.619318,
	0.272023, 0.392966, 0.646418, -0.0207675, -0.315908, 0.480797,
	0.535668, -0.250172, -0.83093, -0.653773, -0.443809, 0.119982,
	-0.897642, 0.89453, 0.165789, 0.633875, -0.886839, 0.930877,
	-0.537194, 0.587732, 0.722011, -0.209461, -0.0424659, -0.814267,
	-0.919432, 0.280262, -0.66302, -0.558099, -0.537469, -0.598779,
	0.929656, -0.170794, -0.537163, 0.312581, 0.959442, 0.722652,
	0.499931, 0.175616, -0.534874, -0.685115, 0.444999, 0.17171,
	0.108202, -0.768704, -0.463828, 0.254231, 0.546014, 0.869474,
	0.875212, -0.944427, 0.130724, -0.110185, 0.312184, -0.33138,
	-0.629206, 0.0606546, 0.722866, -0.0979477, 0.821561, 0.0931258,
	-0.972808, 0.0318151, -0.867033, -0.387228, 0.280995, -0.218189,
	-0.539178, -0.427359, -0.602075, 0.311971, 0.277974, 0.773159,
	0.592493, -0.0331884, -0.630854, -0.269947, 0.339132, 0.581079,
	0.209461, -0.317433, -0.284993, 0.181323, 0.341634, 0.804959,
	-0.229572, -0.758907, -0.336721, 0.605463, -0.991272, -0.0188754,
	-0.300191, 0.368307, -0.176135, -0.3832, -0.749569, 0.62356,
	-0.573938, 0.278309, -0.971313, 0.839994, -0.830686, 0.439078,
	0.66128, 0.694514, 0.0565042, 0.54342, -0.438804, -0.0228428,
	-0.687068, 0.857267, 0.301991, -0.494255, -0.941039, 0.775509,
	0.410575, -0.362081, -0.671534, -0.348379, 0.932433, 0.886442,
	0.868681, -0.225666, -0.062211, -0.0976425, -0.641444, -0.848112,
	0.724697, 0.473503, 0.998749, 0.174701, 0.559625, -0.029099,
	-0.337392, -0.958129, -0.659785, 0.236042, -0.246937, 0.659449,
	-0.027512, 0.821897, -0.226215, 0.0181735, 0.500481, -0.420127,
	-0.427878, 0.566186,
};

/* The tables POV-Ray builds at start-up (Initialize_Noise). */
static struct {
	/* a permutation of 0..4095, twice over so sums of two stay inside */
	uint16_t hash[2 * HASH_SIZE];
	/* generator 3: a permutation of 0..2048 and unit gradients, each
	 * repeated so that no index needs a modulus */
	int perm[2 * (SOLID_SIZE + 1)];
	double gradient[2 * (SOLID_SIZE + 1)][3];
	/* POV-Ray's pattern random numbers (gPatternRands), as many as a
	 * hash and the two after it can reach */
	double pattern_rand[HASH_SIZE + 2];
} T;

static pthread_once_t tables_once = PTHREAD_ONCE_INIT;

/* POV-Ray's random numbers: a 32-bit linear congruential generator whose
 * bits 16..30 are the result, 0..32767. */
static unsigned pov_rand(uint32_t *state)
{
	*state = *state * 1812433253u + 12345u;
	return (*state >> 16) & 0x7fff;
}

/* InitTextureTable: the identity shuffled from the top down, seed 0. */
static void build_hash_table(void)
{
	uint32_t state = 0;
	for (int i = 0; i < HASH_SIZE; i++)
		T.hash[i] = (uint16_t)i;
	for (int i = HASH_SIZE - 1; i >= 0; i--) {
		unsigned j = pov_rand(&state) % HASH_SIZE;
		uint16_t swap = T.hash[i];
		T.hash[i] = T.hash[j];
		T.hash[j] = swap;
	}
	for (int i = 0; i < HASH_SIZE; i++)
		T.hash[HASH_SIZE + i] = T.hash[i];
}

/* InitSolidNoise, seed 1: gradients drawn in the cube on a 1/2048 grid,
 * kept inside the unit ball and normalised; then every second entry of
 * the permutation swapped from the top down.  POV-Ray's loop starts at
 * entry 2048, one past the identity it set up (still 0 there), and its
 * copying pass reads entries it has just written; both are kept, as the
 * permutation they make is POV-Ray's. */
static void build_solid_tables(void)
{
	uint32_t state = 1;
	for (int i = 0; i < SOLID_SIZE; i++) {
		double v[3], s;
		do {
			for (int j = 0; j < 3; j++)
				v[j] = (double)((int)(pov_rand(&state) %
						      (2 * SOLID_SIZE)) -
						SOLID_SIZE) / SOLID_SIZE;
			s = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
		} while (s > 1.0 || s < 1.0e-5);
		s = 1.0 / sqrt(s);
		for (int j = 0; j < 3; j++)
			T.gradient[i][j] = v[j] * s;
	}
	for (int i = 0; i < SOLID_SIZE; i++)
		T.perm[i] = i;
	for (int i = SOLID_SIZE; i > 0; i -= 2) {
		int k = T.perm[i];
		unsigned j = pov_rand(&state) % SOLID_SIZE;
		T.perm[i] = T.perm[j];
		T.perm[j] = k;
	}
	for (int i = 0; i < SOLID_SIZE + 2; i++) {
		T.perm[SOLID_SIZE + i] = T.perm[i];
		for (int j = 0; j < 3; j++)
			T.gradient[SOLID_SIZE + i][j] = T.gradient[i][j];
	}
}

/* gPatternRands: boost's uniform_real over [0, 1) of a Mersenne twister
 * (MT19937, Matsumoto and Nishimura 1998) with its default seed 5489,
 * each 32-bit output divided by 2^32. */
static void build_pattern_rands(void)
{
	enum { N = 624, M = 397 };
	uint32_t mt[N];
	mt[0] = 5489u;
	for (uint32_t i = 1; i < N; i++)
		mt[i] = 1812433253u * (mt[i - 1] ^ (mt[i - 1] >> 30)) + i;
	int next = N;
	for (int k = 0; k < HASH_SIZE + 2; k++) {
		if (next == N) {
			for (int i = 0; i < N; i++) {
				uint32_t y = (mt[i] & 0x80000000u) |
					     (mt[(i + 1) % N] & 0x7fffffffu);
				mt[i] = mt[(i + M) % N] ^ (y >> 1) ^
					(y & 1 ? 0x9908b0dfu : 0);
			}
			next = 0;
		}
		uint32_t y = mt[next++];
		y ^= y >> 11;
		y ^= (y << 7) & 0x9d2c5680u;
		y ^= (y << 15) & 0xefc60000u;
		y ^= y >> 18;
		T.pattern_rand[k] = (double)y / 4294967296.0;
	}
}

static void build_tables(void)
{
	build_hash_table();
	build_solid_tables();
	build_pattern_rands();
}

static void need_tables(void)
{
	pthread_once(&tables_once, build_tables);
}

/* A coordinate POV-Ray's int arithmetic can take: non-finite ones at 0,
 * huge ones folded by the period. */
static double tame(double x)
{
	if (!isfinite(x))
		return 0;
	return fabs(x) >= FOLD_LIMIT ? fmod(x, PERIOD) : x;
}

/* ------------------------------------------------- generators 1 and 2 */

/* One axis of a lattice cell: the cell's 12-bit index, the point's
 * offsets from its lower and upper faces, and the s-curve weight of the
 * upper face. */
struct axis {
	int cell;
	double below, above, weight;
};

static double s_curve(double t)
{
	return t * t * (3.0 - 2.0 * t);
}

static struct axis axis_of(double x)
{
	x = tame(x);
	/* POV-Ray's floor: negative integers stay in their own cell */
	int lower = x >= 0 ? (int)x : (int)(x - (1 - POV_EPSILON));
	struct axis a;
	a.cell = (lower - CELL_ORIGIN) & CELL_MASK;
	a.below = x - lower;
	a.above = a.below - 1;
	a.weight = s_curve(a.below);
	return a;
}

/* The cell at p: its three axes and the hashes of its four x-y columns,
 * hash[i + 2j] for the corner column (i, j). */
struct cell {
	struct axis a[3];
	int hash[4];
};

static struct cell cell_of(struct vec3 p)
{
	struct cell c;
	c.a[0] = axis_of(p.x);
	c.a[1] = axis_of(p.y);
	c.a[2] = axis_of(p.z);
	for (int n = 0; n < 4; n++) {
		int ix = c.a[0].cell + (n & 1), iy = c.a[1].cell + (n >> 1);
		c.hash[n] = T.hash[T.hash[ix] ^ iy];
	}
	return c;
}

/* Corner n = i + 2j + 4k of the cell: its blend weight, its offset from
 * the point in d[], and its entries of rtable. */
static const double *corner(const struct cell *c, int n, double *weight,
			    double d[3])
{
	int i = n & 1, j = (n >> 1) & 1, k = n >> 2;
	const struct axis *ax = &c->a[0], *ay = &c->a[1], *az = &c->a[2];
	double wx = i ? ax->weight : 1 - ax->weight;
	double wy = j ? ay->weight : 1 - ay->weight;
	double wz = k ? az->weight : 1 - az->weight;
	*weight = wx * wy * wz;
	d[0] = i ? ax->above : ax->below;
	d[1] = j ? ay->above : ay->below;
	d[2] = k ? az->above : az->below;
	return &rtable[T.hash[c->hash[i + 2 * j] ^ (az->cell + k)] & 0xff];
}

/* A corner's linear function: value r[0]/2, gradient r[1..3]. */
static double linear(const double *r, const double d[3])
{
	return 0.5 * r[0] + r[1] * d[0] + r[2] * d[1] + r[3] * d[2];
}

/* The raw lattice sum, in about [-1.05, 0.99]. */
static double lattice_sum(struct vec3 p)
{
	struct cell c = cell_of(p);
	double sum = 0;
	for (int n = 0; n < 8; n++) {
		double w, d[3];
		const double *r = corner(&c, n, &w, d);
		sum += w * linear(r, d);
	}
	return sum;
}

/* -------------------------------------------------------- generator 3 */

struct solid_axis {
	int b0, b1;
	double r0, r1;
};

static struct solid_axis solid_axis_of(double x)
{
	double t = tame(x) + SOLID_ROLLOVER;
	int it = (int)floor(t);
	struct solid_axis a;
	a.b0 = it & (SOLID_SIZE - 1);
	a.b1 = (a.b0 + 1) & (SOLID_SIZE - 1);
	a.r0 = t - it;
	a.r1 = a.r0 - 1.0;
	return a;
}

static double lerp(double t, double a, double b)
{
	return a + t * (b - a);
}

static double dot_gradient(int index, double rx, double ry, double rz)
{
	const double *g = T.gradient[index];
	return rx * g[0] + ry * g[1] + rz * g[2];
}

/* POV-Ray's SolidNoise: gradient noise in about [-0.62, 0.64]. */
static double solid_noise(struct vec3 p)
{
	struct solid_axis x = solid_axis_of(p.x), y = solid_axis_of(p.y);
	struct solid_axis z = solid_axis_of(p.z);
	int i = T.perm[x.b0], j = T.perm[x.b1];
	int b00 = T.perm[i + y.b0], b10 = T.perm[j + y.b0];
	int b01 = T.perm[i + y.b1], b11 = T.perm[j + y.b1];
	double sx = s_curve(x.r0), sy = s_curve(y.r0), sz = s_curve(z.r0);
	double layer[2];

	for (int k = 0; k < 2; k++) {
		int bz = k ? z.b1 : z.b0;
		double rz = k ? z.r1 : z.r0;
		double a = lerp(sx, dot_gradient(b00 + bz, x.r0, y.r0, rz),
				dot_gradient(b10 + bz, x.r1, y.r0, rz));
		double b = lerp(sx, dot_gradient(b01 + bz, x.r0, y.r1, rz),
				dot_gradient(b11 + bz, x.r1, y.r1, rz));
		layer[k] = lerp(sy, a, b);
	}
	return lerp(sz, layer[0], layer[1]);
}

/* ----------------------------------------------------------- interface */

static double clamp01(double v)
{
	return v < 0 ? 0 : v > 1 ? 1 : v;
}

cs_real noise_value(struct vec3 p, int generator)
{
	need_tables();
	if (generator == NOISE_PERLIN)
		return clamp01(0.5 * (SOLID_SCALE * solid_noise(p) +
				      SOLID_OFFSET));
	double sum = lattice_sum(p);
	if (generator == NOISE_RANGE_CORRECTED)
		return clamp01((sum + RANGE_OFFSET) * RANGE_SCALE);
	return clamp01(sum + 0.5);
}

/* POV-Ray's Hash3d: three lookups of the coordinates' low 12 bits. */
static int hash3d(int64_t x, int64_t y, int64_t z)
{
	return T.hash[T.hash[T.hash[x & CELL_MASK] ^ (y & CELL_MASK)] ^
		      (z & CELL_MASK)];
}

/* An integral coordinate as an int; far ones folded by the period, which
 * the 12-bit hash does not see. */
static int64_t lattice(double x)
{
	return (int64_t)tame(x);
}

int noise_hash3d(struct vec3 cube)
{
	need_tables();
	return hash3d(lattice(cube.x), lattice(cube.y), lattice(cube.z));
}

cs_real noise_pattern_rand(int index)
{
	assert(index >= 0 && index < HASH_SIZE + 2);
	need_tables();
	return T.pattern_rand[index];
}

/* DNoise visits the corners in this order in POV-Ray; kept, so that the
 * sums round as POV-Ray's do. */
static const unsigned char dnoise_order[8] = { 0, 1, 3, 2, 6, 7, 5, 4 };

struct vec3 noise_dnoise(struct vec3 p)
{
	need_tables();
	struct cell c = cell_of(p);
	double sum[3] = { 0, 0, 0 };
	for (int n = 0; n < 8; n++) {
		double w, d[3];
		const double *r = corner(&c, dnoise_order[n], &w, d);
		for (int axis = 0; axis < 3; axis++)
			sum[axis] += w * linear(r + 4 * axis, d);
	}
	return v3(sum[0], sum[1], sum[2]);
}

/* POV-Ray keeps a turbulence's omega and lambda in single precision. */
static double single(double v)
{
	return (double)(float)v;
}

/* Generators 2 and 3 stretch each octave's noise to 2n - 0.5 (the first
 * clamped to [0, 1]); generator 1 adds the noise as it is. */
cs_real noise_turbulence(struct vec3 p, int octaves, cs_real omega,
			 cs_real lambda, int generator)
{
	bool stretch = generator > NOISE_ORIGINAL;
	omega = single(omega);
	lambda = single(lambda);
	cs_real value = noise_value(p, generator);
	if (stretch)
		value = clamp01(2 * value - 0.5);
	cs_real l = lambda, o = omega;

	for (int i = 2; i <= octaves; i++) {
		cs_real n = noise_value(v3_scale(p, l), generator);
		value += o * (stretch ? 2 * n - 0.5 : n);
		l *= lambda;
		o *= omega;
	}
	return value;
}

struct vec3 noise_dturbulence(struct vec3 p, int octaves, cs_real omega,
			      cs_real lambda)
{
	struct vec3 sum = noise_dnoise(p);
	omega = single(omega);
	lambda = single(lambda);
	cs_real l = lambda, o = omega;

	for (int i = 2; i <= octaves; i++) {
		sum = v3_madd(sum, noise_dnoise(v3_scale(p, l)), o);
		l *= lambda;
		o *= omega;
	}
	return sum;
}
