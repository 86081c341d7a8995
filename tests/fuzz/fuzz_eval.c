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
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/alloc.h"
#include "base/diag.h"
#include "lang/eval.h"
#include "lang/parse.h"
#include "scene/scene.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char scene_path[64];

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

static void remove_scene_file(void)
{
	unlink(scene_path);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	FILE *null = fopen("/dev/null", "w");
	if (!null) {
		perror("fuzz_eval: /dev/null");
		exit(1);
	}
	diag_set_stream(null);
	/* in memory, and one per process so parallel runs do not collide */
	snprintf(scene_path, sizeof scene_path, "/dev/shm/fuzz_eval.%ld.csc",
		 (long)getpid());
	atexit(remove_scene_file);
	return 0;
}

/* The evaluator reads its main scene from a file. */
static bool write_scene(const uint8_t *data, size_t size)
{
	FILE *f = fopen(scene_path, "wb");
	if (!f)
		return false;
	bool ok = fwrite(data, 1, size, f) == size;
	return fclose(f) == 0 && ok;
}

/* A source straight from the bytes: source_from_string would stop at a
 * NUL.  The text is NUL-terminated, as every source is. */
static bool parses(const uint8_t *data, size_t size)
{
	struct arena arena;
	arena_init(&arena);
	char *text = arena_alloc(&arena, size + 1);
	memcpy(text, data, size);
	struct cs_source src = { .path = "fuzz.csc", .text = text, .len = size };
	int nerr = 0;
	parse_source(&arena, &src, &nerr);
	arena_fini(&arena);
	return nerr == 0;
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
