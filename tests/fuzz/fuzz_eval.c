/*
 * fuzz_eval.c: the libFuzzer harness over the front end and the evaluator.
 * Each input is a scene source, any bytes (NULs too).  It is lexed and
 * parsed from memory; when it parses, it is evaluated as a file with tight
 * limits, an empty include path and diagnostics sent to /dev/null.  A
 * crash, a sanitizer report, a leak, a hang or runaway memory is a bug
 * (tests/fuzz/README says how to run it and keep what it finds).
 */
#include "cscene.h"

#include <stdint.h>
#include <string.h>

#include "base/diag.h"
#include "lang/eval.h"
#include "scene/scene.h"

#include "fuzz_scene.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const struct eval_options fuzz_options = {
	.include_dirs = NULL,
	.ninclude_dirs = 0,
	.loop_limit = 10000,
	.recursion_limit = 50,
	.max_array_elements = 100000,
	.memory_limit = 256u << 20,
	.image_width = 320,
	.image_height = 240,
};

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	fuzz_scene_init("fuzz_eval");
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (parses(data, size) && write_scene(data, size)) {
		struct sc_scene scene;
		sc_scene_init(&scene);
		eval_scene_file(scene_path, &fuzz_options, &scene);
		sc_scene_fini(&scene);
	}
	diag_reset();
	return 0;
}
