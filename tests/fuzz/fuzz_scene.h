/*
 * fuzz_scene.h: what the two libFuzzer harnesses share.  The evaluator
 * reads its main scene from a file, so each input is written to one file
 * in /dev/shm per process (parallel runs do not collide); inputs that do
 * not parse are skipped from memory first, without the file.  Included by
 * fuzz_eval.c and fuzz_render.c only, so its functions are static.
 */
#ifndef CSCENE_FUZZ_SCENE_H
#define CSCENE_FUZZ_SCENE_H

#include "cscene.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/alloc.h"
#include "base/diag.h"
#include "lang/parse.h"

static char scene_path[64];

static void remove_scene_file(void)
{
	unlink(scene_path);
}

/* Diagnostics to /dev/null, and the scene file of harness name. */
static void fuzz_scene_init(const char *name)
{
	FILE *null = fopen("/dev/null", "w");
	if (!null) {
		fprintf(stderr, "%s: cannot open /dev/null\n", name);
		exit(1);
	}
	diag_set_stream(null);
	snprintf(scene_path, sizeof scene_path, "/dev/shm/%s.%ld.csc", name,
		 (long)getpid());
	atexit(remove_scene_file);
}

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

#endif
