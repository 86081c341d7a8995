/*
 * pattern_crackle: POV-Ray 3.7's crackle, a Voronoi pattern.  Every unit
 * cube of pattern space holds one point at a random place in it; the value
 * at p is form.x F1 + form.y F2 + form.z F3 + offset, Fi the distance from
 * p to the i-th nearest point under the metric (2: Euclidean, 1: the sum of
 * the coordinates' differences, m: their m-th powers' sum, m-th root).  The
 * default form <-1, 1, 0> is F2 - F1: dark cracks along the cells' borders.
 * solid gives each cell one value instead: the pattern's value at the
 * cell's point (there F1 is 0 and F2 the distance to the nearest other
 * point), which is what POV-Ray's solid crackle shows (its cells' mean and
 * spread of grey agree with it, a uniform random value's do not).
 *
 * The points come from a hash of the cube's integer coordinates, not from
 * POV-Ray's random table: cells have POV-Ray's size and distribution but not
 * its places, so a crackle matches POV-Ray's in look, not pixel for pixel.
 * The three nearest points of one point in a unit cube lie in the 3x3x3
 * cubes around it only nearly always, as POV-Ray also assumes.
 */
#include "cscene.h"

#include <math.h>
#include <stdint.h>

#include "render/pattern_kinds.h"

/* A well-mixed 64-bit hash of a cube's coordinates and a salt
 * (splitmix64's finaliser over a mix of the three). */
static uint64_t cube_hash(int64_t x, int64_t y, int64_t z, uint64_t salt)
{
	uint64_t h = (uint64_t)x * 0x9e3779b97f4a7c15u ^
		     (uint64_t)y * 0xc2b2ae3d27d4eb4fu ^
		     (uint64_t)z * 0x165667b19e3779f9u ^ salt;
	h ^= h >> 30;
	h *= 0xbf58476d1ce4e5b9u;
	h ^= h >> 27;
	h *= 0x94d049bb133111ebu;
	h ^= h >> 31;
	return h;
}

/* A uniform number in [0, 1) from 53 bits of h. */
static cs_real unit(uint64_t h)
{
	return (cs_real)(h >> 11) * (1.0 / 9007199254740992.0);
}

static struct vec3 cube_point(int64_t x, int64_t y, int64_t z)
{
	return v3((cs_real)x + unit(cube_hash(x, y, z, 1)),
		  (cs_real)y + unit(cube_hash(x, y, z, 2)),
		  (cs_real)z + unit(cube_hash(x, y, z, 3)));
}

static cs_real distance(struct vec3 d, cs_real metric)
{
	if (metric == 2)
		return sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
	if (metric == 1)
		return fabs(d.x) + fabs(d.y) + fabs(d.z);
	return pow(pow(fabs(d.x), metric) + pow(fabs(d.y), metric) +
		   pow(fabs(d.z), metric), 1 / metric);
}

static cs_real crackle(const struct sc_pattern *pat, struct vec3 p)
{
	int64_t cx = (int64_t)floor(p.x), cy = (int64_t)floor(p.y),
		cz = (int64_t)floor(p.z);
	cs_real f[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL };
	struct vec3 nearest = p;
	for (int64_t i = cx - 1; i <= cx + 1; i++)
		for (int64_t j = cy - 1; j <= cy + 1; j++)
			for (int64_t k = cz - 1; k <= cz + 1; k++) {
				struct vec3 q = cube_point(i, j, k);
				cs_real d = distance(v3_sub(q, p),
						     pat->crackle_metric);
				if (d < f[0]) {
					f[2] = f[1], f[1] = f[0], f[0] = d;
					nearest = q;
				} else if (d < f[1]) {
					f[2] = f[1], f[1] = d;
				} else if (d < f[2]) {
					f[2] = d;
				}
			}
	if (pat->crackle_solid) {
		struct sc_pattern cell = *pat;
		cell.crackle_solid = false;
		return crackle(&cell, nearest);
	}
	struct vec3 form = pat->crackle_form;
	cs_real v = form.x * f[0] + form.y * f[1] + form.z * f[2] +
		    pat->crackle_offset;
	/* held in [0, 1] before the wave modifiers, which would wrap it:
	 * POV-Ray's F1 under metric 1 passes 1 and stays white */
	return fmin(1.0, fmax(0.0, v));
}

const struct pattern_kind crackle_pattern = { .value = crackle };
