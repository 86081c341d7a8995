/*
 * lp_keep: an animation's traced light pass blocks, kept for the next
 * frame when only the camera moves.  The pass fits itself to the view:
 * which item buffer pixels it shoots (the eye's importance), the grid of
 * a light without dispersion (what the seen pixels ask), and, for every
 * ray, the view texel its splat goes to.  The rays of a block on a
 * uniform grid over the same marked cells are the same rays, though, and
 * trace the same paths to the same receiver hits: only their splats
 * follow the view.  So a block the last pass traced (wavefront.h's
 * lp_traced) is splatted again under the new view instead of traced,
 * where the light is the same (the scene apart from its camera hashes the
 * same: lp_reuse.c) and the block fits (lp_traced_fits); the maps are then
 * the bytes a fresh pass makes.  A graded grid (raygrid.h), which the
 * view sets, fits where its cells over the block are the same: where
 * the columns and rows up to there ask as many cells as before (the
 * asks clip at the scene's density, so a light whose seen pixels all
 * ask more than it has keeps its grid while the camera moves).
 *
 * Memory: the rays kept are some 112 bytes a receiver hit, more than the
 * maps.  Once the blocks held (the last pass's not yet taken, and this
 * one's) reach LP_KEEP_BYTES, a pass keeps no more (those it traces then
 * are traced again next frame).
 */
#ifndef CSCENE_LP_KEEP_H
#define CSCENE_LP_KEEP_H

#include "cscene.h"

#include <stddef.h>

#include "render/caustics_pass.h"
#include "render/wavefront.h"

#define LP_KEEP_BYTES ((size_t)512 << 20)

struct lp_keep;

struct lp_keep *lp_keep_new(void);
void lp_keep_free(struct lp_keep *k);
/* Drops the blocks kept: the scene the pass traces changed. */
void lp_keep_clear(struct lp_keep *k);

/* Opens a pass of njobs jobs. */
void lp_keep_begin(struct lp_keep *k, size_t njobs);
/* lp_trace_block of job j (job, of light L, under S), for distinct jobs
 * at once on the threads: from the last pass's traced block where one
 * fits, else traced and kept for the next pass. */
void lp_keep_trace(struct lp_keep *k, size_t j, const struct job *job,
		   const struct lp_scene *S, const struct lp_light *L,
		   struct lp_scratch *s, struct lp_result *out);
/* Closes the pass: what it kept of jobs[0 .. njobs) is for the next one;
 * the jobs found kept, and the bytes kept. */
void lp_keep_end(struct lp_keep *k, const struct job *jobs, size_t njobs,
		 size_t *found, size_t *bytes);

#endif
