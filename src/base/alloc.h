/*
 * alloc: the one allocator every lifetime goes through (Lua luaM_realloc_), and
 * arenas built on it.  Out of memory prints one message and aborts.  A test
 * build can make the Nth allocation fail (CSCENE_FAIL_ALLOC=N in the
 * environment) to exercise error paths; a failed allocation then behaves as
 * out of memory.
 */
#ifndef CSCENE_ALLOC_H
#define CSCENE_ALLOC_H

#include "cscene.h"

/* Out of memory, the cs_ allocators print a message and exit with status
 * 2; hook, if set, runs first (main removes a temporary output with it). */
void cs_set_oom_hook(void (*hook)(void));
/* realloc semantics: size 0 frees and returns NULL. */
void *cs_realloc(void *p, size_t size);
void *cs_malloc(size_t size);
void *cs_calloc(size_t n, size_t size);
void cs_free(void *p);
char *cs_strdup(const char *s);

/* Asks for transparent huge pages in the whole 2 MiB pages of [p, p + n)
 * (a hint; best before the memory is first written): a large array then
 * costs a page fault per 2 MiB instead of per 4 KiB. */
void cs_advise_huge(void *p, size_t n);

/* Grow *array (of *cap elements of elem_size) so that it holds at least need. */
void cs_grow(void **array, size_t *cap, size_t need, size_t elem_size);
#define CS_GROW(arr, cap, need) \
	cs_grow((void **)&(arr), &(cap), (need), sizeof *(arr))

/* A bump allocator: blocks freed all at once with arena_fini. */
struct arena {
	struct arena_block *head;
	struct arena_block *spare;	/* kept by arena_reset for reuse */
	size_t nspare;
	size_t used_bytes;	/* total handed out, for --stats */
	size_t block_bytes;	/* of the blocks held, spares too: the memory
				 * the arena really takes */
};

void arena_init(struct arena *a);
void arena_fini(struct arena *a);
/* Everything allocated is dropped, as by arena_fini, but up to a few MiB
 * of blocks are kept for the next allocations: an arena emptied often (the
 * evaluator's scratch) then does not hand pages back to the system and
 * fault them in again each time.  Sanitizer builds keep none, so a
 * pointer used after the reset is still caught. */
void arena_reset(struct arena *a);
/* Zeroed memory aligned for any type; lives until arena_fini. */
void *arena_alloc(struct arena *a, size_t size);
char *arena_strdup(struct arena *a, const char *s);
char *arena_strndup(struct arena *a, const char *s, size_t n);
void *arena_memdup(struct arena *a, const void *p, size_t size);
/* A copy of the n items of size bytes at v with item after them: a list
 * that grows one at a time in an arena, which cannot grow in place. */
void *arena_append(struct arena *a, const void *v, size_t n, const void *item,
		   size_t size);
#define ARENA_NEW(a, type) ((type *)arena_alloc((a), sizeof(type)))
#define ARENA_ARRAY(a, type, n) ((type *)arena_alloc((a), sizeof(type) * (n)))

/* Peak resident set size of this process in bytes (for --stats). */
size_t cs_peak_rss_bytes(void);

#endif
