/*
 * pattern_cells: POV-Ray's cells pattern, one random value in [0, 1) for
 * each unit cube of pattern space: POV-Ray's pattern random number at the
 * Hash3d of the cube's floored coordinates, both the tables render/noise.c
 * builds as POV-Ray 3.7 does, so a cells pattern gives POV-Ray's values.
 */
#include "cscene.h"

#include <math.h>

#include "render/noise.h"
#include "render/pattern_kinds.h"

/* POV-Ray floors each coordinate after adding its EPSILON, so that points
 * a rounding error below an integer face (a plane at z = 0) fall in the
 * cube above it, as POV-Ray 3.7 prints for cells functions. */
#define CELLS_EPSILON	1e-10

static cs_real cells(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat;
	struct vec3 cube = v3(floor(p.x + CELLS_EPSILON),
			      floor(p.y + CELLS_EPSILON),
			      floor(p.z + CELLS_EPSILON));
	return noise_pattern_rand(noise_hash3d(cube));
}

const struct pattern_kind cells_pattern = { .value = cells };
