/*
 * keywords.c: lookup in the keyword table by binary search over a sorted
 * copy, built on first use (the .def file is grouped by topic, not sorted),
 * and the distance that decides which keyword a misspelt word was meant
 * to be.
 */
#include "cscene.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lang/keywords.h"

static const struct kw_entry {
	const char *name;
	enum kw_class cls;
} table[KW__COUNT] = {
#define KW(id, name, cls) [KW_##id] = { name, KWC_##cls },
#include "lang/keywords.def"
#undef KW
};

static int sorted[KW__COUNT];
static bool sorted_ready;

static int compare_by_name(const void *a, const void *b)
{
	return strcmp(table[*(const int *)a].name, table[*(const int *)b].name);
}

static void sort_table(void)
{
	for (int i = 0; i < KW__COUNT; i++)
		sorted[i] = i;
	qsort(sorted, KW__COUNT, sizeof sorted[0], compare_by_name);
	sorted_ready = true;
}

int kw_lookup(const char *word, size_t len, enum kw_class *cls)
{
	if (!sorted_ready)
		sort_table();
	int lo = 0, hi = KW__COUNT - 1;
	while (lo <= hi) {
		int mid = (lo + hi) / 2;
		const char *name = table[sorted[mid]].name;
		int c = strncmp(word, name, len);
		if (c == 0 && name[len] != '\0')
			c = -1;
		if (c == 0) {
			if (cls)
				*cls = table[sorted[mid]].cls;
			return sorted[mid];
		}
		if (c < 0)
			hi = mid - 1;
		else
			lo = mid + 1;
	}
	return -1;
}

const char *kw_name(enum kw k)
{
	return table[k].name;
}

enum kw_class kw_class_of(enum kw k)
{
	return table[k].cls;
}

#define LONGEST_WORD 32

/* The optimal string alignment distance (Damerau-Levenshtein, no
 * substring edited twice), stopping once every row exceeds limit. */
static size_t osa_distance(const char *a, const char *b, size_t limit)
{
	size_t na = strlen(a), nb = strlen(b);
	if (na >= LONGEST_WORD || nb >= LONGEST_WORD)
		return SIZE_MAX;
	size_t d[LONGEST_WORD + 1][LONGEST_WORD + 1];
	for (size_t j = 0; j <= nb; j++)
		d[0][j] = j;
	for (size_t i = 1; i <= na; i++) {
		size_t best = d[i][0] = i;
		for (size_t j = 1; j <= nb; j++) {
			size_t sub = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
			size_t del = d[i - 1][j] + 1, ins = d[i][j - 1] + 1;
			size_t v = sub < del ? sub : del;
			v = v < ins ? v : ins;
			if (i > 1 && j > 1 && a[i - 1] == b[j - 2] &&
			    a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < v)
				v = d[i - 2][j - 2] + 1;
			d[i][j] = v;
			best = v < best ? v : best;
		}
		if (best > limit)
			return SIZE_MAX;
	}
	return d[na][nb] <= limit ? d[na][nb] : SIZE_MAX;
}

size_t kw_slip_distance(const char *word, const char *name)
{
	return osa_distance(word, name, strlen(word) < 6 ? 1 : 2);
}
