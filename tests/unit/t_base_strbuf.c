/*
 * t_base_strbuf.c: a strbuf holds exactly what the same pieces printed
 * one after another into a large enough array hold, across many growths
 * and pieces longer than all that came before; an empty one reads "".
 */
#include "cscene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "base/strbuf.h"

#define TEST_SEED 0xbb67ae8584caa73bull
#include "test_random.h"

static char want[1 << 20];

static void t_matches_one_array(void **state)
{
	(void)state;
	struct strbuf b;
	strbuf_init(&b);
	assert_string_equal(strbuf_str(&b), "");
	size_t n = 0;
	char piece[5000];
	for (int i = 0; i < 2000; i++) {
		size_t len = (size_t)(rnd() * (i % 100 == 0 ? 4000 : 40));
		for (size_t k = 0; k < len; k++)
			piece[k] = (char)('a' + (i + (int)k) % 26);
		piece[len] = 0;
		if (i % 3 == 0) {
			strbuf_add(&b, piece);
			n += (size_t)snprintf(want + n, sizeof want - n, "%s", piece);
		} else {
			double x = rnd();
			strbuf_printf(&b, " %d:%.3g%s", i, x, piece);
			n += (size_t)snprintf(want + n, sizeof want - n,
					      " %d:%.3g%s", i, x, piece);
		}
		assert_int_equal(b.len, n);
		assert_int_equal(strlen(strbuf_str(&b)), n);
	}
	assert_memory_equal(strbuf_str(&b), want, n + 1);
	strbuf_fini(&b);
	assert_null(b.s);
	assert_string_equal(strbuf_str(&b), "");
}

static void t_printf_formats(void **state)
{
	(void)state;
	struct strbuf b;
	strbuf_init(&b);
	strbuf_printf(&b, "%s", "");
	assert_int_equal(b.len, 0);
	strbuf_printf(&b, "<%d, %.2f, %s>", 12, 0.5, "x");
	strbuf_printf(&b, "%5s|", "ab");
	assert_string_equal(strbuf_str(&b), "<12, 0.50, x>   ab|");
	strbuf_fini(&b);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_matches_one_array),
		cmocka_unit_test(t_printf_formats),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
