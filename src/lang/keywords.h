/*
 * keywords: the table in keywords.def, looked up by the lexer and named by
 * the evaluator.  The lexer never needs editing when a keyword is added.
 */
#ifndef CSCENE_KEYWORDS_H
#define CSCENE_KEYWORDS_H

#include "cscene.h"

enum kw_class {
	KWC_SCENE, KWC_COLOR, KWC_COMPONENT, KWC_COLOUR_OP, KWC_ARRAY,
	KWC_UNSUPPORTED,
};

enum kw {
#define KW(id, name, cls) KW_##id,
#include "lang/keywords.def"
#undef KW
	KW__COUNT
};

/* The keyword spelled by word[0..len), or -1 when it is an identifier. */
int kw_lookup(const char *word, size_t len, enum kw_class *cls);
const char *kw_name(enum kw k);
enum kw_class kw_class_of(enum kw k);
/* How many edits (a letter changed, added or dropped, or two neighbours
 * swapped) turn word into name, when that few make a likely slip: one in
 * a word of under six letters, two in a longer one; else SIZE_MAX.  The
 * one rule behind every "did you mean" of the parser and the schema. */
size_t kw_slip_distance(const char *word, const char *name);

#endif
