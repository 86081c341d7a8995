/*
 * radiosity_pretrace: POV-Ray 3.7's radiosity pretrace, which fills the
 * irradiance cache (radiosity.h) before the final pass: camera rays at a
 * grid of film positions pretrace_start of the image's larger side apart,
 * the grid halved pass by pass down to pretrace_end.  Each pass runs in
 * tiles of a fixed size; a tile sees the records of the passes before and
 * its own, and after the pass every tile's records join the cache in tile
 * order, so the cache, and the image, are the same for any thread count.
 * A render with light layers runs it once more for each layer's terms
 * (radiosity.h's slots).
 */
#ifndef CSCENE_RADIOSITY_PRETRACE_H
#define CSCENE_RADIOSITY_PRETRACE_H

#include "cscene.h"

#include "render/camera.h"
#include "render/trace.h"

/* Runs the pretrace for a width x height film seen by cam from inside
 * camera_media, on nthreads threads, into ts->rad_cache (which must
 * exist): once for each of the nterms sums of TRACE_TERM_s in terms (the
 * beauty's first), into that sum's slot.  stats gets its counts. */
void radiosity_pretrace(const struct trace_scene *ts, const struct camera *cam,
			const struct trace_media *camera_media, int width,
			int height, uint64_t seed, int nthreads,
			const unsigned *terms, int nterms,
			struct radiosity_stats *stats);

#endif
