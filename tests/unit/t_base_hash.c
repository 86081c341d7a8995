/*
 * t_base_hash.c: base/hash's functions give the published values where
 * there are some (splitmix64's first output from seed 0, FNV-1a's test
 * vector) and pinned ones elsewhere, since maps, noise and every random
 * number of the eye pass follow from them; the 64-bit finalisers are
 * bijections: their inverses undo them.
 */
#include "cscene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "base/hash.h"

#define TEST_SEED 0x6a09e667f3bcc908ull
#include "test_random.h"

/* Inverses (x ^= x >> s undone by repeating it while s < 64; the
 * multipliers' inverses mod 2^64). */
static uint64_t unshift(uint64_t x, int s)
{
	uint64_t y = x;
	for (int k = s; k < 64; k += s)
		y = x ^ y >> s;
	return y;
}

static uint64_t inverse_mix64(uint64_t k)
{
	k = unshift(k, 31);
	k *= 0x319642b2d24d8ec3ULL;
	k = unshift(k, 27);
	k *= 0x96de1b173f119089ULL;
	return unshift(k, 30);
}

static uint64_t inverse_fmix64(uint64_t x)
{
	x = unshift(x, 33);
	x *= 0x9cb4b2f8129337dbULL;
	x = unshift(x, 33);
	x *= 0x4f74430c22a54005ULL;
	return unshift(x, 33);
}

static void t_known_values(void **state)
{
	(void)state;
	/* splitmix64 seeded with 0: its first output is mix64(golden) */
	assert_true(hash_mix64(HASH_GOLDEN64) == 0xe220a8397b1dcdafULL);
	assert_true(hash_fmix64(0) == 0);
	assert_true(hash_fmix64(1) == 0xb456bcfc34c2cb2cULL);
	/* FNV-1a's offset basis for "", and its test vector for "a" */
	assert_int_equal(hash_fnv1a(""), 2166136261u);
	assert_int_equal(hash_fnv1a("a"), 0xe40c292cu);
	assert_int_equal(hash_lowbias32(0), 0);
}

static void t_finalisers_are_bijections(void **state)
{
	(void)state;
	for (int i = 0; i < 100000; i++) {
		uint64_t x = rng_state;
		rnd();
		assert_true(inverse_mix64(hash_mix64(x)) == x);
		assert_true(inverse_fmix64(hash_fmix64(x)) == x);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_known_values),
		cmocka_unit_test(t_finalisers_are_bijections),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
