/*
 * ev_intern.c: records shared by their content.  A finish is never changed
 * once made (ev_texture.c's rule for shared results), so the objects a
 * loop writes with one and the same finish { } can all hold one copy
 * instead of one each (bench/speed's 40 000 spheres: 10 MB of the scene
 * arena).  Records are compared byte for byte, padding too: two equal
 * field by field but not byte for byte are merely kept twice, and -0 and
 * 0, or two NaNs of different bits, are never taken for each other.
 */
#include "cscene.h"

#include <string.h>

#include "base/hash.h"
#include "base/table.h"
#include "lang/ev.h"

struct ev_interned {
	struct table index;	/* content hash -> index in rec */
	struct interned_rec {
		const void *p;	/* in the scene arena */
		size_t size;
	} *rec;
	size_t n, cap;
};

/* the key table_insert compares a stored record with */
struct probe {
	const struct ev_interned *in;
	const void *p;
	size_t size;
};

static bool same_record(const void *key, uint32_t value)
{
	const struct probe *k = key;
	const struct interned_rec *r = &k->in->rec[value];
	return r->size == k->size && memcmp(r->p, k->p, k->size) == 0;
}

static uint64_t record_hash(const void *p, size_t size)
{
	const unsigned char *b = p;
	uint64_t h = hash_mix64(size + HASH_GOLDEN64);
	size_t i = 0;
	for (; i + 8 <= size; i += 8) {
		uint64_t w;
		memcpy(&w, b + i, 8);
		h = hash_mix64(h ^ w) + HASH_GOLDEN64;
	}
	for (; i < size; i++)
		h = hash_mix64(h ^ b[i]) + HASH_GOLDEN64;
	return h;
}

const void *ev_intern(struct ev *E, const void *rec, size_t size)
{
	if (!E->interned) {
		E->interned = cs_calloc(1, sizeof *E->interned);
		table_init(&E->interned->index);
	}
	struct ev_interned *in = E->interned;
	struct probe k = { in, rec, size };
	uint32_t i = table_insert(&in->index, record_hash(rec, size),
				  same_record, &k, (uint32_t)in->n);
	if (i != TABLE_NONE)
		return in->rec[i].p;
	CS_GROW(in->rec, in->cap, in->n + 1);
	const void *p = arena_memdup(E->perm, rec, size);
	in->rec[in->n++] = (struct interned_rec){ p, size };
	return p;
}

void ev_intern_fini(struct ev *E)
{
	if (!E->interned)
		return;
	table_fini(&E->interned->index);
	cs_free(E->interned->rec);
	cs_free(E->interned);
	E->interned = NULL;
}
