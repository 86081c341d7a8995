/*
 * scope.c: the symbol tables, arrays of symbols found by name through a
 * base/table index (FNV-1a of the name), stacked for macro calls and
 * includes.  Undefined names keep their symbol, so a table never shrinks.
 */
#include "cscene.h"

#include <string.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "base/table.h"
#include "lang/scope.h"

static void symtab_init(struct scope_table *t)
{
	table_init(&t->index);
	t->syms = NULL;
	t->nsyms = t->cap = 0;
}

static void symtab_fini(struct scope_table *t)
{
	table_fini(&t->index);
	cs_free(t->syms);
	symtab_init(t);
}

struct name_key {
	const struct scope_table *t;
	const char *name;
};

static bool name_is(const void *key, uint32_t value)
{
	const struct name_key *k = key;
	return strcmp(k->t->syms[value].name, k->name) == 0;
}

/* The symbol called name in t, defined or not, or NULL. */
static struct sym *lookup(struct scope_table *t, const char *name, uint32_t h)
{
	struct name_key k = { t, name };
	uint32_t i = table_find(&t->index, h, name_is, &k);
	return i == TABLE_NONE ? NULL : &t->syms[i];
}

static struct sym *symtab_find(struct scope_table *t, const char *name,
				  uint32_t h)
{
	struct sym *s = lookup(t, name, h);
	return s && s->kind != SYM_UNDEF ? s : NULL;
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
		symtab_fini(&s->tables[i]);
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
			symtab_init(&s->tables[i]);
	}
	s->ntables++;
}

void scope_pop(struct scope *s)
{
	struct scope_table *t = &s->tables[--s->ntables];
	if (t->index.cap > TABLE_KEEP_CAP) {
		symtab_fini(t);
	} else {
		table_clear(&t->index);
		t->nsyms = 0;
	}
}

struct sym *scope_find(struct scope *s, const char *name)
{
	uint32_t h = hash_fnv1a(name);
	for (size_t t = s->ntables; t-- > 0;) {
		struct sym *sym = symtab_find(&s->tables[t], name, h);
		if (sym)
			return sym;
	}
	return NULL;
}

struct sym *scope_find_top(struct scope *s, const char *name)
{
	return symtab_find(&s->tables[s->ntables - 1], name, hash_fnv1a(name));
}

struct sym *scope_slot(struct scope *s, size_t t, const char *name)
{
	struct scope_table *tab = &s->tables[t];
	uint32_t h = hash_fnv1a(name);
	struct sym *sym = lookup(tab, name, h);
	if (sym)
		return sym;
	CS_GROW(tab->syms, tab->cap, tab->nsyms + 1);
	sym = &tab->syms[tab->nsyms];
	memset(sym, 0, sizeof *sym);
	sym->name = name;
	sym->kind = SYM_UNDEF;
	struct name_key k = { tab, name };
	table_insert(&tab->index, h, name_is, &k, (uint32_t)tab->nsyms++);
	return sym;
}

struct sym *scope_declare_slot(struct scope *s, const char *name)
{
	uint32_t h = hash_fnv1a(name);
	for (size_t t = s->ntables; t-- > 1;)
		if (symtab_find(&s->tables[t], name, h))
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
