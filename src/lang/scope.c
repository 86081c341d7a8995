/*
 * scope.c: the symbol tables, open-addressing hash maps of names (FNV-1a)
 * stacked for macro calls and includes.  Undefined names keep their slot so
 * that probing stays simple; a table never shrinks.
 */
#include "cscene.h"

#include <string.h>

#include "base/alloc.h"
#include "lang/scope.h"

#define TABLE_MIN_CAP 16

static uint32_t hash_name(const char *s)
{
	uint32_t h = 2166136261u;
	for (; *s; s++)
		h = (h ^ (unsigned char)*s) * 16777619u;
	return h;
}

static void table_init(struct scope_table *t)
{
	t->slots = NULL;
	t->cap = t->used = 0;
}

static void table_fini(struct scope_table *t)
{
	cs_free(t->slots);
	table_init(t);
}

/* The slot holding name, or the empty slot where it would go. */
static struct sym *probe(struct scope_table *t, const char *name, uint32_t h)
{
	size_t mask = t->cap - 1;
	for (size_t i = h & mask;; i = (i + 1) & mask) {
		struct sym *s = &t->slots[i];
		if (!s->name || (s->hash == h && strcmp(s->name, name) == 0))
			return s;
	}
}

static void table_grow(struct scope_table *t)
{
	struct scope_table old = *t;
	t->cap = old.cap ? old.cap * 2 : TABLE_MIN_CAP;
	t->slots = cs_calloc(t->cap, sizeof *t->slots);
	for (size_t i = 0; i < old.cap; i++)
		if (old.slots[i].name)
			*probe(t, old.slots[i].name, old.slots[i].hash) = old.slots[i];
	cs_free(old.slots);
}

static struct sym *table_find(struct scope_table *t, const char *name,
			      uint32_t h)
{
	if (!t->cap)
		return NULL;
	struct sym *s = probe(t, name, h);
	return s->name && s->kind != SYM_UNDEF ? s : NULL;
}

void scope_init(struct scope *s)
{
	s->tables = NULL;
	s->ntables = s->cap = 0;
	scope_push(s);
}

void scope_fini(struct scope *s)
{
	for (size_t i = 0; i < s->cap; i++)
		table_fini(&s->tables[i]);
	cs_free(s->tables);
	s->tables = NULL;
	s->ntables = s->cap = 0;
}

/* A popped table keeps its slots, emptied, for the next push, so that a
 * macro call costs no allocation; a big one (an include's) is freed
 * rather than cleared at every call that reuses it. */
#define TABLE_KEEP_CAP 64

void scope_push(struct scope *s)
{
	if (s->ntables == s->cap) {
		size_t old = s->cap;
		CS_GROW(s->tables, s->cap, s->ntables + 1);
		for (size_t i = old; i < s->cap; i++)
			table_init(&s->tables[i]);
	}
	s->ntables++;
}

void scope_pop(struct scope *s)
{
	struct scope_table *t = &s->tables[--s->ntables];
	if (t->cap > TABLE_KEEP_CAP)
		table_fini(t);
	else if (t->used)
		memset(t->slots, 0, t->cap * sizeof *t->slots);
	t->used = 0;
}

struct sym *scope_find(struct scope *s, const char *name)
{
	uint32_t h = hash_name(name);
	for (size_t t = s->ntables; t-- > 0;) {
		struct sym *sym = table_find(&s->tables[t], name, h);
		if (sym)
			return sym;
	}
	return NULL;
}

struct sym *scope_find_top(struct scope *s, const char *name)
{
	return table_find(&s->tables[s->ntables - 1], name, hash_name(name));
}

struct sym *scope_slot(struct scope *s, size_t t, const char *name)
{
	struct scope_table *tab = &s->tables[t];
	uint32_t h = hash_name(name);
	if ((tab->used + 1) * 4 > tab->cap * 3)
		table_grow(tab);
	struct sym *sym = probe(tab, name, h);
	if (!sym->name) {
		sym->name = name;
		sym->hash = h;
		sym->kind = SYM_UNDEF;
		tab->used++;
	}
	return sym;
}

struct sym *scope_declare_slot(struct scope *s, const char *name)
{
	uint32_t h = hash_name(name);
	for (size_t t = s->ntables; t-- > 1;)
		if (table_find(&s->tables[t], name, h))
			return scope_slot(s, t, name);
	return scope_slot(s, 0, name);
}

bool scope_undef(struct scope *s, const char *name)
{
	struct sym *sym = scope_find(s, name);
	if (!sym)
		return false;
	sym->kind = SYM_UNDEF;
	return true;
}
