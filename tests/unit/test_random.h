/*
 * test_random.h: the unit tests' random numbers, xorshift64 from a seed
 * each test file picks (#define TEST_SEED before including), so that a
 * failing case replays exactly.
 */
#ifndef CSCENE_TEST_RANDOM_H
#define CSCENE_TEST_RANDOM_H

#include <stdint.h>

#include "base/vec.h"

static uint64_t rng_state = TEST_SEED;

/* Uniform in [0, 1). */
static inline double rnd(void)
{
	rng_state ^= rng_state << 13;
	rng_state ^= rng_state >> 7;
	rng_state ^= rng_state << 17;
	return (double)(rng_state >> 11) * 0x1p-53;
}

static inline double rnd_in(double lo, double hi)
{
	return lo + (hi - lo) * rnd();
}

/* A uniform direction (rejection from the cube, away from the centre). */
static inline struct vec3 rnd_unit(void)
{
	for (;;) {
		struct vec3 v = v3(rnd_in(-1, 1), rnd_in(-1, 1), rnd_in(-1, 1));
		double l = v3_length(v);
		if (l > 0.1 && l <= 1)
			return v3_scale(v, 1 / l);
	}
}

#endif
