/*
 * scope: POV-Ray's symbol tables.  The global table sits at the bottom of a
 * stack; each macro call and each #include pushes a local table.  Lookup
 * runs from the top of the stack down (POV-Ray's dynamic scoping: a macro
 * sees its caller's locals).  #local writes the top table, #declare writes
 * the innermost table that already holds the name, else the global one.
 * A name holds either a value or a macro.
 */
#ifndef CSCENE_SCOPE_H
#define CSCENE_SCOPE_H

#include "cscene.h"

#include "base/table.h"
#include "lang/value.h"

struct ast;

/* SYM_UNDEF: a slot whose name is not (or no longer) defined. */
enum sym_kind { SYM_UNDEF, SYM_VALUE, SYM_MACRO };

struct sym {
	const char *name;	/* must outlive the table */
	enum sym_kind kind;
	struct value val;
	const struct ast *macro;	/* SYM_MACRO: the #macro node */
	/* #declare deprecated: the message (an AST_STRING, op 1 for
	 * 'once'), shown where the name is used; NULL: none */
	const struct ast *deprecated;
	bool warned;
};

struct scope_table {
	struct table index;	/* name -> its position in syms */
	struct sym *syms;
	size_t nsyms, cap;	/* nsyms counts undefined names too */
};

struct scope {
	struct scope_table *tables;	/* [0] global */
	size_t ntables, cap;
};

void scope_init(struct scope *s);
void scope_fini(struct scope *s);
void scope_push(struct scope *s);
void scope_pop(struct scope *s);

/* The innermost symbol called name, or NULL. */
struct sym *scope_find(struct scope *s, const char *name);
/* The symbol called name in the top table only, or NULL. */
struct sym *scope_find_top(struct scope *s, const char *name);
/* The symbol called name in table t (0: global, ntables-1: top), added as
 * SYM_UNDEF when missing.  The pointer is valid until the next insertion. */
struct sym *scope_slot(struct scope *s, size_t t, const char *name);
/* Where #declare writes: the innermost existing name, else global. */
struct sym *scope_declare_slot(struct scope *s, const char *name);
/* Removes the innermost name; false when none. */
bool scope_undef(struct scope *s, const char *name);

#endif
