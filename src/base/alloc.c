/*
 * alloc.c: cs_realloc, cs_calloc and the arena.  Every heap byte of cscene
 * passes through one of the two, so allocation failure can be injected there.
 */
#include "cscene.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include "base/alloc.h"

static long fail_countdown = -1;	/* -1: never inject a failure */
static void (*oom_hook)(void);

void cs_set_oom_hook(void (*hook)(void))
{
	oom_hook = hook;
}

/* An I/O-like failure of the run (status 2), not an abort: the hook
 * removes a temporary output, and _exit skips the other threads' state. */
static _Noreturn void out_of_memory(void)
{
	fputs("cscene: fatal: out of memory (a smaller image or area light, "
	      "or a lower --memory-limit, needs less)\n", stderr);
	if (oom_hook)
		oom_hook();
	_exit(2);
}

static void read_fail_setting(void)
{
	static bool read_done;
	if (read_done)
		return;
	read_done = true;
	const char *s = getenv("CSCENE_FAIL_ALLOC");
	if (s && *s)
		fail_countdown = atol(s);
}

void *cs_realloc(void *p, size_t size)
{
	if (size == 0) {
		free(p);
		return NULL;
	}
	read_fail_setting();
	void *q = NULL;
	if (fail_countdown != 0)
		q = realloc(p, size);
	if (fail_countdown > 0)
		fail_countdown--;
	if (!q)
		out_of_memory();
	return q;
}

void *cs_malloc(size_t size)
{
	return cs_realloc(NULL, size ? size : 1);
}

/* calloc itself, not malloc and memset: a large block comes zeroed from
 * the kernel and its pages are touched only when used (an area light's
 * 25 M-point grid is 600 MB of address space, not of writes). */
void *cs_calloc(size_t n, size_t size)
{
	if (size && n > SIZE_MAX / size)
		out_of_memory();
	if (n == 0 || size == 0)
		n = size = 1;
	read_fail_setting();
	void *q = NULL;
	if (fail_countdown != 0)
		q = calloc(n, size);
	if (fail_countdown > 0)
		fail_countdown--;
	if (!q)
		out_of_memory();
	return q;
}

void cs_free(void *p)
{
	free(p);
}

char *cs_strdup(const char *s)
{
	size_t n = strlen(s) + 1;
	return memcpy(cs_malloc(n), s, n);
}

void cs_grow(void **array, size_t *cap, size_t need, size_t elem_size)
{
	if (need <= *cap)
		return;
	size_t n = *cap ? *cap : 8;
	while (n < need)
		n *= 2;
	*array = cs_realloc(*array, n * elem_size);
	*cap = n;
}

/* Arena blocks are at least ARENA_BLOCK_BYTES so small nodes pack densely.
 * An arena past ARENA_HUGE_AFTER bytes of blocks (a scene of 10^5 objects)
 * takes blocks of ARENA_HUGE_BYTES and asks for transparent huge pages in
 * them: in 4 KiB pages its first writes are one page fault per page, 5 us
 * each on a virtual machine, a third of the evaluation of such a scene.
 * The blocks past the threshold waste at most an eighth of the arena, and
 * --memory-limit (which counts blocks) then runs out 8 MiB at a time; a
 * limit of 64 MiB or less is still met where the 64 KiB blocks meet it. */
#define ARENA_BLOCK_BYTES (64 * 1024)
#define ARENA_HUGE_AFTER ((size_t)64 << 20)
#define ARENA_HUGE_BYTES ((size_t)8 << 20)
#define HUGE_PAGE_BYTES ((uintptr_t)2 << 20)

/* A block fresh from calloc is zero past used, so arena_alloc need not
 * clear what it hands out of it (calloc gets fresh pages zeroed from the
 * kernel and clears only recycled heap memory); a spare, reused, is not. */
struct arena_block {
	struct arena_block *next;
	size_t size, used;
	bool zero;		/* the bytes past used are 0 */
	max_align_t data[];
};

/* Whether arena_reset may keep one more block: up to 8 MiB, above the
 * evaluator's 4 MiB resets. */
#if defined(__has_feature)
#if __has_feature(address_sanitizer)	/* clang's name for it */
#define CS_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(CS_ASAN)
static bool may_keep_spare(const struct arena *a)
{
	(void)a;
	return false;
}
#else
static bool may_keep_spare(const struct arena *a)
{
	return a->nspare < 128;
}
#endif

void arena_init(struct arena *a)
{
	a->head = NULL;
	a->spare = NULL;
	a->nspare = 0;
	a->used_bytes = 0;
	a->block_bytes = 0;
}

static void free_blocks(struct arena_block *b)
{
	while (b) {
		struct arena_block *next = b->next;
		cs_free(b);
		b = next;
	}
}

void arena_fini(struct arena *a)
{
	free_blocks(a->head);
	free_blocks(a->spare);
	arena_init(a);
}

void arena_reset(struct arena *a)
{
	struct arena_block *b = a->head;
	while (b) {
		struct arena_block *next = b->next;
		if (b->size == ARENA_BLOCK_BYTES && may_keep_spare(a)) {
			b->next = a->spare;
			a->spare = b;
			a->nspare++;
		} else {
			a->block_bytes -= sizeof *b + b->size;
			cs_free(b);
		}
		b = next;
	}
	a->head = NULL;
	a->used_bytes = 0;
}

/* A block for size bytes.  One larger than ARENA_BLOCK_BYTES is made to
 * measure and goes behind the head, which keeps the rest of its room for
 * the small allocations that follow: put in front, a string of 100 KB
 * would leave a fresh 64 KiB block behind every time. */
void cs_advise_huge(void *p, size_t n)
{
#if defined(MADV_HUGEPAGE)
	uintptr_t lo = ((uintptr_t)p + HUGE_PAGE_BYTES - 1) & ~(HUGE_PAGE_BYTES - 1);
	uintptr_t hi = ((uintptr_t)p + n) & ~(HUGE_PAGE_BYTES - 1);
	if (hi > lo)
		madvise((void *)lo, hi - lo, MADV_HUGEPAGE);
#else
	(void)p, (void)n;
#endif
}

static struct arena_block *new_block(struct arena *a, size_t size)
{
	size_t normal = a->block_bytes >= ARENA_HUGE_AFTER ? ARENA_HUGE_BYTES :
		ARENA_BLOCK_BYTES;
	size_t bsize = size > normal ? size : normal;
	struct arena_block *b = a->spare;
	if (b && bsize == ARENA_BLOCK_BYTES) {
		a->spare = b->next, a->nspare--;
		b->zero = false;
	} else {
		b = cs_calloc(1, sizeof *b + bsize);
		a->block_bytes += sizeof *b + bsize;
		b->zero = true;
		if (bsize >= ARENA_HUGE_BYTES)
			cs_advise_huge(b->data, bsize);
	}
	b->size = bsize;
	b->used = 0;
	if (bsize > normal && a->head) {
		b->next = a->head->next;
		a->head->next = b;
	} else {
		b->next = a->head;
		a->head = b;
	}
	return b;
}

/* size bytes, aligned, in a; *zero tells whether they are 0 already. */
static void *take(struct arena *a, size_t size, bool *zero)
{
	size_t align = sizeof(max_align_t);
	size = (size + align - 1) / align * align;
	struct arena_block *b = a->head;
	if (!b || b->size - b->used < size)
		b = new_block(a, size);
	void *p = (char *)b->data + b->used;
	b->used += size;
	a->used_bytes += size;
	*zero = b->zero;
	return p;
}

void *arena_alloc(struct arena *a, size_t size)
{
	bool zero;
	void *p = take(a, size, &zero);
	if (!zero)
		memset(p, 0, size);
	return p;
}

char *arena_strndup(struct arena *a, const char *s, size_t n)
{
	bool zero;
	char *d = take(a, n + 1, &zero);
	memcpy(d, s, n);
	d[n] = '\0';
	return d;
}

char *arena_strdup(struct arena *a, const char *s)
{
	return arena_strndup(a, s, strlen(s));
}

void *arena_memdup(struct arena *a, const void *p, size_t size)
{
	bool zero;
	void *d = take(a, size, &zero);
	if (size)
		memcpy(d, p, size);
	return d;
}

void *arena_append(struct arena *a, const void *v, size_t n, const void *item,
		   size_t size)
{
	char *grown = arena_alloc(a, n * size + size);
	if (n)
		memcpy(grown, v, n * size);
	memcpy(grown + n * size, item, size);
	return grown;
}

size_t cs_peak_rss_bytes(void)
{
	struct rusage ru;
	if (getrusage(RUSAGE_SELF, &ru) != 0)
		return 0;
	return (size_t)ru.ru_maxrss * 1024;
}
