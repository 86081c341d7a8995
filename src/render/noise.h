/*
 * noise: POV-Ray 3.7's solid noise, value for value: the lattice noise
 * behind bozo, granite, bumps, wrinkles, turbulence and f_noise3d, in
 * POV-Ray's three generators (noise_generator 1, 2 and 3), its vector
 * noise DNoise and the fractal sums built on them.  The tables are built
 * once, on first use, by POV-Ray's own rules; after that every function
 * here is pure and safe on every thread.
 */
#ifndef CSCENE_NOISE_H
#define CSCENE_NOISE_H

#include "cscene.h"

#include "base/vec.h"

/* POV-Ray's noise_generator values: 1 its original noise (values
 * bunched near 0.5), 2 the same rescaled to fill [0, 1] (the default), 3
 * Perlin's improved-style gradient noise. */
enum {
	NOISE_ORIGINAL = 1,
	NOISE_RANGE_CORRECTED = 2,
	NOISE_PERLIN = 3,
	NOISE_DEFAULT = NOISE_RANGE_CORRECTED
};

/* Scalar noise in [0, 1] at p from the given generator (POV-Ray's
 * Noise(); any generator other than 2 and 3 behaves as 1, as there). */
cs_real noise_value(struct vec3 p, int generator);

/* Vector noise (POV-Ray's DNoise(), which has one generator only): each
 * component an unclamped lattice sum with mean near 0 and spread 0.26. */
struct vec3 noise_dnoise(struct vec3 p);

/* POV-Ray's Turbulence(): a fractal sum of noise_value over octaves,
 * frequency times lambda and weight times omega each octave (defaults 6,
 * 0.5, 2). */
cs_real noise_turbulence(struct vec3 p, int octaves, cs_real omega,
			 cs_real lambda, int generator);

/* POV-Ray's DTurbulence(): the same sum over noise_dnoise, the
 * displacement of a turbulence warp. */
struct vec3 noise_dturbulence(struct vec3 p, int octaves, cs_real omega,
			      cs_real lambda);

/* POV-Ray's Hash3d of a unit cube, given by its integral coordinates:
 * 0..4095, period 4096 in each axis. */
int noise_hash3d(struct vec3 cube);

/* POV-Ray's table of pattern random numbers (gPatternRands) at index
 * 0..4097, each in [0, 1): what cells and crackle draw at a cube's hash
 * and the two after it. */
cs_real noise_pattern_rand(int index);

#endif
