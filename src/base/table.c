/*
 * table.c: open addressing with linear probing; the table doubles before
 * it is half full, so a probe sequence stays short and always ends at an
 * empty slot.
 */
#include "cscene.h"

#include <assert.h>
#include <string.h>

#include "base/alloc.h"
#include "base/table.h"

#define TABLE_MIN_CAP 16

void table_init(struct table *t)
{
	t->slots = NULL;
	t->cap = t->count = 0;
}

void table_fini(struct table *t)
{
	cs_free(t->slots);
	table_init(t);
}

static void set_empty(struct table_slot *slots, size_t n)
{
	for (size_t i = 0; i < n; i++)
		slots[i].value = TABLE_NONE;
}

void table_clear(struct table *t)
{
	if (t->count)
		set_empty(t->slots, t->cap);
	t->count = 0;
}

/* Stored entries are distinct keys, so each goes to the first empty slot
 * of its probe sequence. */
static void grow(struct table *t)
{
	struct table old = *t;
	t->cap = old.cap ? old.cap * 2 : TABLE_MIN_CAP;
	t->slots = cs_malloc(t->cap * sizeof *t->slots);
	set_empty(t->slots, t->cap);
	size_t mask = t->cap - 1;
	for (size_t i = 0; i < old.cap; i++) {
		if (old.slots[i].value == TABLE_NONE)
			continue;
		size_t j = (size_t)old.slots[i].hash & mask;
		while (t->slots[j].value != TABLE_NONE)
			j = (j + 1) & mask;
		t->slots[j] = old.slots[i];
	}
	cs_free(old.slots);
}

uint32_t table_insert(struct table *t, uint64_t hash, table_eq_fn *eq,
		      const void *key, uint32_t value)
{
	assert(value != TABLE_NONE);
	if (2 * (t->count + 1) > t->cap)
		grow(t);
	struct table_slot *s = table_probe(t, hash, eq, key);
	if (s->value != TABLE_NONE)
		return s->value;
	s->hash = hash;
	s->value = value;
	t->count++;
	return TABLE_NONE;
}
