/*
 * t_base_table.c: base/table against a brute-force list: random inserts
 * and lookups of 64-bit keys (the hash is the key) and of strings (an
 * equality callback; some keys forced to share a hash), through many
 * growths, give the same answers as a linear search; clear empties it.
 */
#include "cscene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "base/hash.h"
#include "base/table.h"

#define TEST_SEED 0x243f6a8885a308d3ull
#include "test_random.h"

#define NKEYS 20000

/* The brute-force reference: keys in insertion order. */
static uint64_t keys[NKEYS];
static size_t nkeys;

static uint32_t brute_find(uint64_t k)
{
	for (size_t i = 0; i < nkeys; i++)
		if (keys[i] == k)
			return (uint32_t)i;
	return TABLE_NONE;
}

/* A random key from a small range, so that many repeat. */
static uint64_t rnd_key(void)
{
	return (uint64_t)(rnd() * NKEYS / 2) * 0x100000001ull;
}

static void t_u64_keys_match_brute_force(void **state)
{
	(void)state;
	struct table t;
	table_init(&t);
	assert_int_equal(table_find(&t, 1, NULL, NULL), TABLE_NONE);
	nkeys = 0;
	for (int i = 0; i < NKEYS; i++) {
		uint64_t k = rnd_key();
		uint32_t want = brute_find(k);
		if (i % 2) {
			assert_int_equal(table_find(&t, hash_mix64(k), NULL, NULL), want);
			continue;
		}
		uint32_t got = table_insert(&t, hash_mix64(k), NULL, NULL,
					    (uint32_t)nkeys);
		assert_int_equal(got, want);
		if (want == TABLE_NONE)
			keys[nkeys++] = k;
		assert_int_equal(t.count, nkeys);
		assert_true(2 * t.count <= t.cap);
	}
	for (size_t i = 0; i < nkeys; i++)
		assert_int_equal(table_find(&t, hash_mix64(keys[i]), NULL, NULL), i);
	table_clear(&t);
	assert_int_equal(t.count, 0);
	for (size_t i = 0; i < nkeys; i++)
		assert_int_equal(table_find(&t, hash_mix64(keys[i]), NULL, NULL),
				 TABLE_NONE);
	table_fini(&t);
}

static char names[NKEYS][24];

static bool name_is(const void *key, uint32_t value)
{
	return strcmp(names[value], key) == 0;
}

/* A weak hash on purpose: one name in four hashes to 7. */
static uint64_t name_hash(const char *s)
{
	return strlen(s) % 4 == 0 ? 7 : hash_fnv1a(s);
}

static void t_string_keys_match_brute_force(void **state)
{
	(void)state;
	struct table t;
	table_init(&t);
	size_t n = 0;
	for (int i = 0; i < NKEYS; i++) {
		char name[24];
		snprintf(name, sizeof name, "n%d", (int)(rnd() * 3000));
		uint32_t want = TABLE_NONE;
		for (size_t j = 0; j < n && want == TABLE_NONE; j++)
			if (strcmp(names[j], name) == 0)
				want = (uint32_t)j;
		uint32_t got = table_find(&t, name_hash(name), name_is, name);
		assert_int_equal(got, want);
		if (want != TABLE_NONE)
			continue;
		strcpy(names[n], name);
		assert_int_equal(table_insert(&t, name_hash(name), name_is, name,
					      (uint32_t)n), TABLE_NONE);
		n++;
	}
	assert_int_equal(t.count, n);
	for (size_t j = 0; j < n; j++)
		assert_int_equal(table_find(&t, name_hash(names[j]), name_is,
					    names[j]), j);
	table_fini(&t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_u64_keys_match_brute_force),
		cmocka_unit_test(t_string_keys_match_brute_force),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
