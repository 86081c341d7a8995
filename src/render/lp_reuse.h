/*
 * lp_reuse: the light pass of an animation's frame reused for the next
 * when nothing it reads has changed.  What it reads is named by a content
 * hash: the scene's lights, objects and fogs written out exactly
 * (scene/dump.h's sc_scene_dump_exact), the global settings the pass
 * consults, and the view it adapts its rays and maps to (viewgrid.h; with
 * caustics { view_density on }, the default, the whole camera, which the
 * importance map traces through).  So a light, a caster or a receiver
 * that moves or changes traces the pass again; a change only the eye
 * pass sees (the background, the sky, radiosity, the focal blur without
 * view_density) does not.  A camera that moves makes a new pass too,
 * fitted to the new view, but where the rest hashes the same (the hash
 * without the camera, the view and the film) its blocks of rays that the
 * last pass traced are splatted again instead of traced (lp_keep.h).  The hash takes in more
 * than the pass reads (the pigments of surfaces no light reaches through
 * glass), never less, as far as the dump writes the scene: it may trace
 * again for nothing, but reuses maps only where a fresh pass would make
 * the same ones.
 */
#ifndef CSCENE_LP_REUSE_H
#define CSCENE_LP_REUSE_H

#include "cscene.h"

#include <stdio.h>

#include "accel/world.h"
#include "render/caustics.h"
#include "render/viewgrid.h"
#include "scene/scene.h"

struct lp_reuse;

struct lp_reuse *lp_reuse_new(void);
void lp_reuse_free(struct lp_reuse *r);

/* caustics_build_viewed's maps for scene on a width x height film, or the
 * previous call's when the hash of what the pass reads is the same as
 * theirs (*reused says which; stats are then the previous pass's).  The
 * maps belong to r until its next call or lp_reuse_free: do not
 * caustics_free them.  Blocks this pass traced are kept in r for the
 * next call's. */
struct caustic_maps *lp_reuse_build(struct lp_reuse *r,
				    const struct sc_scene *scene,
				    const struct world *w, int width,
				    int height, int threads, FILE *progress_out,
				    struct caustics_stats *stats, bool *reused);

#endif
