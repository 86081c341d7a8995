/*
 * table: the one open-addressing hash table (linear probing, load at most
 * one half, capacity a power of two).  It maps a key to a 32-bit value,
 * usually the index of the key's record in an array the caller owns, so
 * records do not move when the table grows and the caller keeps them in
 * insertion order.  The caller hashes its keys (base/hash.h); a slot keeps
 * the hash, so a mismatch rarely costs a look at the record.  When the
 * hash is a bijection of the key (hash_mix64 of a 64-bit key) it is the
 * key, and no comparison is needed at all.  No removal: a table only
 * grows, or is emptied whole.
 */
#ifndef CSCENE_TABLE_H
#define CSCENE_TABLE_H

#include "cscene.h"

/* The value of an empty slot; no stored value may be this. */
#define TABLE_NONE UINT32_MAX

struct table_slot {
	uint64_t hash;
	uint32_t value;		/* TABLE_NONE: empty */
};

struct table {
	struct table_slot *slots;
	size_t cap, count;	/* cap 0 or a power of two */
};

/* Whether stored value holds key: typically compares key with the record
 * the value indexes.  NULL where the hash alone decides. */
typedef bool table_eq_fn(const void *key, uint32_t value);

void table_init(struct table *t);
void table_fini(struct table *t);
/* Drops every entry and keeps the slots for reuse. */
void table_clear(struct table *t);

/* The slot holding the key, or the empty one where it belongs (cap > 0).
 * Inline, like table_find, so that a constant eq is inlined too: the
 * evaluator looks names up in its inner loop. */
static inline struct table_slot *table_probe(const struct table *t,
					     uint64_t hash, table_eq_fn *eq,
					     const void *key)
{
	size_t mask = t->cap - 1;
	for (size_t i = (size_t)hash & mask;; i = (i + 1) & mask) {
		struct table_slot *s = &t->slots[i];
		if (s->value == TABLE_NONE ||
		    (s->hash == hash && (!eq || eq(key, s->value))))
			return s;
	}
}

/* The value stored for the key with this hash for which eq holds, or
 * TABLE_NONE. */
static inline uint32_t table_find(const struct table *t, uint64_t hash,
				  table_eq_fn *eq, const void *key)
{
	return t->cap ? table_probe(t, hash, eq, key)->value : TABLE_NONE;
}
/* As table_find; a key not found is added with value, and TABLE_NONE
 * returned. */
uint32_t table_insert(struct table *t, uint64_t hash, table_eq_fn *eq,
		      const void *key, uint32_t value);

#endif
