/*
 * radiosity_cache: the irradiance cache of Ward, Rubinstein and Clear
 * (1988) as POV-Ray 3.7 weighs it (radiosity.cpp AverageNearBlock).  A
 * record is one hemisphere gather: its point and normal, the mean
 * radiance it found (irradiance over pi), the harmonic mean distance of
 * its rays' hits (clamped by minimum_reuse and maximum_reuse), its
 * nearest hit, and its rotational gradient (Ward and Heckbert 1992).
 * Records live in an array in the order they were added and are found
 * through a hash of grid cells: a record of reach r sits in the one cell
 * of the level whose cells are at least 2r wide, so a point finds every
 * record that reaches it in the 2 x 2 x 2 cells nearest to it on each
 * level in use.  Deeper records are filed as if their reach were 8 times
 * less (POV-Ray 3.7's octree overfill factor): a lookup then misses some
 * that would reach it, which deeper bounces afford, and does not wade
 * through every record of a room whose radii span the room.  Which
 * records to make, and when, is radiosity.c's.
 */
#ifndef CSCENE_RADIOSITY_CACHE_H
#define CSCENE_RADIOSITY_CACHE_H

#include "cscene.h"

#include "base/table.h"
#include "base/vec.h"
#include "render/colour.h"

/* Depths a cache tells apart (recursion_limit's upper bound is 20) */
#define RCACHE_MAX_DEPTH 32

struct rcache_record {
	struct vec3 p, n;		/* point, unit normal of the gather */
	struct vec3 to_nearest;		/* unit direction of the nearest hit */
	struct col3 radiance;		/* mean radiance: irradiance / pi */
	struct vec3 grad_r[3];		/* rotational gradient of each channel */
	cs_real mean_dist;		/* harmonic mean distance, clamped */
	cs_real nearest_dist;		/* no more than mean_dist */
	cs_real reach;			/* no lookup accepts it farther away */
	int depth;			/* radiosity recursion depth */
	uint32_t next;			/* next record of its cell */
};

struct rcache {
	struct rcache_record *rec;	/* in the order they were added */
	size_t n, cap;
	struct table cells;		/* cell key -> its last record */
	uint64_t levels[RCACHE_MAX_DEPTH];	/* bit l: level l - 32 used */
};

/* One lookup: the point, its unit normal, its depth, the error bound it
 * accepts records within, and whether to weigh them smoothly (POV-Ray's
 * pseudo-sigmoid, for the final pass's top level) or linearly. */
struct rcache_query {
	struct vec3 p, n;
	int depth;
	cs_real error_bound;
	bool smooth;
};

/* What a lookup adds up: the weighted predictions and their weights. */
struct rcache_sum {
	struct col3 weighted;
	cs_real weight;
};

void rcache_init(struct rcache *c);
void rcache_fini(struct rcache *c);
/* Drops every record and keeps the memory for reuse. */
void rcache_clear(struct rcache *c);

/* Adds a copy of r (its reach set, positive and finite). */
void rcache_add(struct rcache *c, const struct rcache_record *r);

/* Adds every record of from to c, in from's order. */
void rcache_append(struct rcache *c, const struct rcache *from);

/* Adds to sum what c's records of q's depth predict at q's point. */
void rcache_lookup(const struct rcache *c, const struct rcache_query *q,
		   struct rcache_sum *sum);

#endif
