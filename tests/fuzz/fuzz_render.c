/*
 * fuzz_render.c: the libFuzzer harness over the whole pipeline, scene text
 * to image (issue 18).  Each input is evaluated as fuzz_eval.c does it;
 * when the scene has no error it is built into a world and rendered at
 * 8 x 8 pixels, one thread, one sample a pixel, into a film in memory
 * (nothing is written).  What may take long for a valid reason is cut down
 * first, as a user would lower it: the light pass traces at most 20000
 * rays to depth 4, an area light has at most 3 x 3 points, a ray at most 5
 * levels.  A crash, a sanitizer report, a leak, a NaN in the film (the
 * renderer replaces non-finite samples by black), a hang or runaway memory
 * is a bug (tests/fuzz/README says how to run it and keep what it finds).
 */
#include "cscene.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "accel/world.h"
#include "base/diag.h"
#include "image/film.h"
#include "lang/eval.h"
#include "render/render.h"
#include "scene/scene.h"

#include "fuzz_scene.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FUZZ_SIDE 8
#define FUZZ_LIGHT_RAYS 2e4
#define FUZZ_LIGHT_DEPTH 4
#define FUZZ_AREA_SIZE 3
#define FUZZ_TRACE_LEVEL 5

static const struct eval_options fuzz_options = {
	.include_dirs = NULL,
	.ninclude_dirs = 0,
	.loop_limit = 10000,
	.recursion_limit = 50,
	.max_array_elements = 100000,
	.memory_limit = 256u << 20,
	.image_width = FUZZ_SIDE,
	.image_height = FUZZ_SIDE,
};

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	fuzz_scene_init("fuzz_render");
	return 0;
}

static void cut_down(struct sc_scene *s)
{
	struct sc_caustics *c = &s->global.caustics;
	if (c->max_rays > FUZZ_LIGHT_RAYS)
		c->max_rays = FUZZ_LIGHT_RAYS;
	if (c->max_depth > FUZZ_LIGHT_DEPTH)
		c->max_depth = FUZZ_LIGHT_DEPTH;
	if (s->global.max_trace_level > FUZZ_TRACE_LEVEL)
		s->global.max_trace_level = FUZZ_TRACE_LEVEL;
	for (size_t i = 0; i < s->nlights; i++) {
		struct sc_light *l = &s->lights[i];
		if (l->area_size1 > FUZZ_AREA_SIZE)
			l->area_size1 = FUZZ_AREA_SIZE;
		if (l->area_size2 > FUZZ_AREA_SIZE)
			l->area_size2 = FUZZ_AREA_SIZE;
	}
}

static void render(const struct sc_scene *scene)
{
	struct world_stats ws;
	memset(&ws, 0, sizeof ws);
	struct world *w = world_build(scene, &ws);
	struct film film;
	if (!film_init(&film, FUZZ_SIDE, FUZZ_SIDE))
		abort();
	struct render_options o;
	render_options_default(&o);
	o.width = o.height = FUZZ_SIDE;
	o.samples = 1;
	o.adaptive_aa = false;
	struct render_stats rs;
	memset(&rs, 0, sizeof rs);
	render_scene(scene, w, &o, &film, &rs);
	for (size_t i = 0; i < (size_t)FUZZ_SIDE * FUZZ_SIDE * 4; i++)
		if (film.rgba[i] != film.rgba[i])
			abort();
	film_fini(&film);
	world_free(w);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (parses(data, size) && write_scene(data, size)) {
		struct sc_scene scene;
		sc_scene_init(&scene);
		if (eval_scene_file(scene_path, &fuzz_options, &scene) &&
		    diag_worst() < DIAG_ERROR) {
			cut_down(&scene);
			render(&scene);
		}
		sc_scene_fini(&scene);
	}
	diag_reset();
	return 0;
}
