/*
 * t_alloc.c: the arena's promises.  Every allocation is zeroed and
 * aligned for any type, also from blocks arena_reset kept for reuse; a
 * reset forgets what was allocated; the blocks it keeps are bounded, so an
 * arena reset in a loop reaches a steady footprint.
 */
#include "cscene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "base/alloc.h"

static bool all_zero(const unsigned char *p, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (p[i])
			return false;
	return true;
}

/* Fill an arena with sizes from 1 byte to a few blocks, scribble on each,
 * reset, and ask again: the second round must see zeroed, aligned memory. */
static void t_reset_memory_is_zeroed_and_aligned(void **state)
{
	(void)state;
	struct arena a;
	arena_init(&a);
	for (int round = 0; round < 3; round++) {
		size_t total = 0;
		for (size_t size = 1; size < 300000; size = size * 3 + 1) {
			unsigned char *p = arena_alloc(&a, size);
			assert_true((uintptr_t)p % _Alignof(max_align_t) == 0);
			assert_true(all_zero(p, size));
			memset(p, 0xa5, size);
			total += size;
		}
		assert_true(a.used_bytes >= total);
		arena_reset(&a);
		assert_int_equal(a.used_bytes, 0);
	}
	arena_fini(&a);
}

/* Blocks kept by resets are bounded: many rounds of 16 MiB each leave the
 * spare list no longer than after the first. */
static void t_reset_keeps_a_bounded_spare_list(void **state)
{
	(void)state;
	struct arena a;
	arena_init(&a);
	size_t first = 0;
	for (int round = 0; round < 4; round++) {
		for (int i = 0; i < 4096; i++)
			memset(arena_alloc(&a, 4000), 1, 4000);
		arena_reset(&a);
		size_t n = a.nspare;
		if (round == 0)
			first = n;
		assert_true(n == first);
		assert_true(n <= 256);	/* at most a few MiB of 64 KiB blocks */
	}
	arena_fini(&a);
	assert_null(a.head);
	assert_null(a.spare);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_reset_memory_is_zeroed_and_aligned),
		cmocka_unit_test(t_reset_keeps_a_bounded_spare_list),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
