/*
 * ev_split: running a macro body that works on tokens.  POV-Ray reads a
 * macro's body token by token when it is called, so an #if may open a
 * block or an argument list in one branch and close it in a later #if
 * (shapes.inc's HFCreate_: "#if (WriteFile) #write(F, ... #else mesh2 {
 * ... #end").  The parser skips such a body (ast_macro_tokens); here, at
 * each call, the #if groups whose branches do not each close what they
 * open are decided before the body runs, with the values their
 * conditions have at the call, and the body is parsed as what is left:
 * the other branches and the directives' own words blanked out, every
 * offset kept, so that messages point at the file.  POV-Ray decides each
 * #if when it comes to it; the two agree unless the body changes what a
 * condition tests before the #if, or the #if is in a loop, which are
 * refused.  A body is parsed once for each set of choices.
 */
#include "cscene.h"

#include <assert.h>
#include <string.h>

#include "base/diag.h"
#include "lang/ev.h"
#include "lang/parse.h"

/* One branch of an #if group: its directive at dir, its condition
 * "( ... )" at [cond, cond_end) (cond 0 for #else), its items from body. */
struct split_branch {
	uint32_t dir, cond, cond_end, body;
};

struct split_group {
	enum ast_kind kind;	/* AST_IF or AST_IFDEF */
	bool negate;		/* #ifndef */
	bool split;		/* a branch leaves a bracket open or closes one */
	bool in_loop;		/* inside a #while, #for or nested #macro */
	struct split_branch *branch;
	uint32_t nbranch;
	uint32_t end, end_after;	/* the '#' of its #end, and past "end" */
};

/* A #local or #declare of the body: the name's text at [at, at + len). */
struct split_decl {
	uint32_t at, len;
};

/* A body parsed for one set of choices (a branch index per split group
 * decided, 255 for none). */
struct split_body {
	uint8_t *choices;
	uint32_t nchoices;
	struct ast_list *items;
	struct split_body *next;
};

struct ev_split {
	const struct ast *macro;
	struct split_group *group;	/* in the order of their #if */
	uint32_t ngroup;
	struct split_decl *decl;
	uint32_t ndecl;
	struct split_body *bodies;
	struct ev_split *next;
};

static bool is_word_char(char c)
{
	return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
	       (c >= '0' && c <= '9');
}

static bool word_is(const char *w, size_t n, const char *name)
{
	return strlen(name) == n && memcmp(w, name, n) == 0;
}

/* Past blanks and comments from i. */
static size_t skip_space(const char *t, size_t len, size_t i)
{
	while (i < len) {
		size_t next = parse_skip_text(t, len, i);
		if (next != i && t[i] != '"')
			i = next;
		else if (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' ||
			 t[i] == '\r' || t[i] == '\f' || t[i] == '\v')
			i++;
		else
			break;
	}
	return i;
}

/* The "( ... )" at t[i] (after blanks): [*from, *to); false if none. */
static bool find_cond(const char *t, size_t len, size_t i, uint32_t *from,
		      uint32_t *to)
{
	i = skip_space(t, len, i);
	if (i >= len || t[i] != '(')
		return false;
	*from = (uint32_t)i;
	int depth = 0;
	while (i < len) {
		size_t next = parse_skip_text(t, len, i);
		if (next != i) {
			i = next;
			continue;
		}
		if (t[i] == '(')
			depth++;
		else if (t[i] == ')' && --depth == 0) {
			*to = (uint32_t)(i + 1);
			return true;
		}
		i++;
	}
	return false;
}

/* An open directive while scanning: an #if group (its index) or another
 * directive that #end closes (group -1). */
struct scan_open {
	int group;
	bool loop;
	int depth;		/* brackets open when it began */
};

struct scan {
	struct split_group *group;
	size_t ngroup, group_cap;
	struct split_decl *decl;
	size_t ndecl, decl_cap;
	struct scan_open *open;
	size_t nopen, open_cap;
};

/* Branches grow one at a time on the heap; scan_body moves them. */
static void add_branch(struct split_group *g, struct split_branch b)
{
	size_t cap = g->nbranch;
	cs_grow((void **)&g->branch, &cap, g->nbranch + 1, sizeof *g->branch);
	g->branch[g->nbranch++] = b;
}

/* A branch of the innermost open group ends at i: it is split if the
 * brackets it opened and closed do not match. */
static void end_branch(struct scan *S, int *depth)
{
	struct scan_open *o = &S->open[S->nopen - 1];
	if (*depth != o->depth) {
		for (size_t k = 0; k < S->nopen; k++)
			if (S->open[k].group >= 0)
				S->group[S->open[k].group].split = true;
	}
	*depth = o->depth;
}

static bool in_loop(const struct scan *S)
{
	for (size_t k = 0; k < S->nopen; k++)
		if (S->open[k].loop)
			return true;
	return false;
}

/* The directive at t[i] == '#' whose word is w[0..n). */
static void scan_directive(struct scan *S, const char *t, size_t len,
			   size_t i, const char *w, size_t n, int *depth)
{
	size_t after = (size_t)(w - t) + n;
	bool is_if = word_is(w, n, "if"), is_ifdef = word_is(w, n, "ifdef"),
	     is_ifndef = word_is(w, n, "ifndef");
	struct scan_open *top = S->nopen ? &S->open[S->nopen - 1] : NULL;
	if (is_if || is_ifdef || is_ifndef) {
		struct split_branch b = { (uint32_t)i, 0, 0, (uint32_t)after };
		if (find_cond(t, len, after, &b.cond, &b.cond_end))
			b.body = b.cond_end;
		CS_GROW(S->group, S->group_cap, S->ngroup + 1);
		struct split_group *g = &S->group[S->ngroup];
		*g = (struct split_group){ is_if ? AST_IF : AST_IFDEF, is_ifndef,
					   false, in_loop(S), NULL, 0, 0, 0 };
		add_branch(g, b);
		CS_GROW(S->open, S->open_cap, S->nopen + 1);
		S->open[S->nopen++] = (struct scan_open){ (int)S->ngroup++,
							  false, *depth };
	} else if (word_is(w, n, "while") || word_is(w, n, "for") ||
		   word_is(w, n, "macro") || word_is(w, n, "switch")) {
		CS_GROW(S->open, S->open_cap, S->nopen + 1);
		S->open[S->nopen++] = (struct scan_open){
			-1, !word_is(w, n, "switch"), *depth };
	} else if (top && top->group >= 0 &&
		   (word_is(w, n, "else") || word_is(w, n, "elseif"))) {
		end_branch(S, depth);
		struct split_branch b = { (uint32_t)i, 0, 0, (uint32_t)after };
		if (word_is(w, n, "elseif") &&
		    find_cond(t, len, after, &b.cond, &b.cond_end))
			b.body = b.cond_end;
		add_branch(&S->group[top->group], b);
	} else if (top && word_is(w, n, "end")) {
		if (top->group >= 0) {
			end_branch(S, depth);
			S->group[top->group].end = (uint32_t)i;
			S->group[top->group].end_after = (uint32_t)after;
		}
		*depth = top->depth;
		S->nopen--;
	} else if (word_is(w, n, "local") || word_is(w, n, "declare")) {
		size_t at = skip_space(t, len, after), k = at;
		while (k < len && is_word_char(t[k]))
			k++;
		CS_GROW(S->decl, S->decl_cap, S->ndecl + 1);
		S->decl[S->ndecl++] = (struct split_decl){ (uint32_t)at,
							   (uint32_t)(k - at) };
	}
}

/* Finds the #if groups of the body [start, end) of src and which of them
 * split a bracket; kept in E's parse arena. */
static struct ev_split *scan_body(struct ev *E, const struct ast *m)
{
	const struct cs_source *src = m->a->span.src;
	const char *t = src->text;
	size_t len = m->a->span.end;
	struct scan S = { 0 };
	int depth = 0;
	for (size_t i = m->a->span.start; i < len;) {
		size_t next = parse_skip_text(t, len, i);
		if (next != i) {
			i = next;
			continue;
		}
		size_t n;
		const char *w = t[i] == '#' ? parse_directive_word(t, len, i, &n)
					    : NULL;
		if (w) {
			scan_directive(&S, t, len, i, w, n, &depth);
			i = (size_t)(w - t) + n;
			continue;
		}
		if (t[i] == '{' || t[i] == '(' || t[i] == '[')
			depth++;
		else if (t[i] == '}' || t[i] == ')' || t[i] == ']')
			depth--;
		if (is_word_char(t[i]))
			while (i < len && is_word_char(t[i]))
				i++;
		else
			i++;
	}
	struct ev_split *s = ARENA_NEW(&E->parse, struct ev_split);
	*s = (struct ev_split){ .macro = m, .ngroup = (uint32_t)S.ngroup,
				.ndecl = (uint32_t)S.ndecl };
	s->group = ARENA_ARRAY(&E->parse, struct split_group, S.ngroup + 1);
	for (size_t g = 0; g < S.ngroup; g++) {
		s->group[g] = S.group[g];
		size_t nb = S.group[g].nbranch;
		s->group[g].branch = ARENA_ARRAY(&E->parse, struct split_branch, nb);
		memcpy(s->group[g].branch, S.group[g].branch, nb * sizeof
		       *S.group[g].branch);
		cs_free(S.group[g].branch);
	}
	s->decl = ARENA_ARRAY(&E->parse, struct split_decl, S.ndecl + 1);
	if (S.ndecl)
		memcpy(s->decl, S.decl, S.ndecl * sizeof *S.decl);
	cs_free(S.group);
	cs_free(S.decl);
	cs_free(S.open);
	return s;
}

/* Refuses to decide g's condition c at the call if the body sets a word
 * of it before the #if. */
static void check_not_set(struct ev *E, const struct ev_split *s,
			  const struct split_group *g,
			  const struct split_branch *b)
{
	const char *t = s->macro->a->span.src->text;
	for (uint32_t i = b->cond; i < b->cond_end;) {
		size_t next = parse_skip_text(t, b->cond_end, i);
		if (next != i || !is_word_char(t[i])) {
			i = next != i ? (uint32_t)next : i + 1;
			continue;
		}
		uint32_t k = i;
		while (k < b->cond_end && is_word_char(t[k]))
			k++;
		for (uint32_t d = 0; d < s->ndecl; d++)
			if (s->decl[d].at < g->branch[0].dir &&
			    s->decl[d].len == k - i &&
			    !memcmp(t + s->decl[d].at, t + i, k - i))
				ev_error(E, (struct cs_span){
					 s->macro->a->span.src, i, k },
					 E->frame, "macro '%s' works on tokens: "
					 "this #if opens or closes a bracket its "
					 "other branches do not, and tests '%.*s', "
					 "which the body sets before it; cscene "
					 "decides such an #if when the macro is "
					 "called", s->macro->str, (int)(k - i),
					 t + i);
		i = k;
	}
}

/* The branch of g that runs now, or g->nbranch for none. */
static uint32_t choose(struct ev *E, const struct ev_split *s,
		       const struct split_group *g)
{
	const struct cs_source *src = s->macro->a->span.src;
	for (uint32_t k = 0; k < g->nbranch; k++) {
		const struct split_branch *b = &g->branch[k];
		if (!b->cond)
			return k;	/* #else */
		struct cs_span at = { src, b->cond, b->cond_end };
		if (g->in_loop)
			ev_error(E, at, E->frame, "macro '%s' works on tokens: "
				 "this #if opens or closes a bracket its other "
				 "branches do not, inside a loop, which cscene "
				 "cannot run", s->macro->str);
		check_not_set(E, s, g, b);
		int nerr;
		struct ast_list *l = parse_items_range(&E->parse, src, b->cond,
						       b->cond_end, &nerr);
		if (nerr || l->n != 1)
			ev_error(E, at, E->frame, "macro '%s': this condition "
				 "is no expression", s->macro->str);
		bool yes = k == 0 && g->kind == AST_IFDEF
			 ? ev_is_defined(E, l->v[0]) != g->negate
			 : ev_truth(E, l->v[0]);
		if (yes)
			return k;
	}
	return g->nbranch;
}

static bool masked(const uint32_t (*mask)[2], size_t nmask, uint32_t at)
{
	for (size_t k = 0; k < nmask; k++)
		if (at >= mask[k][0] && at < mask[k][1])
			return true;
	return false;
}

/* The body's text with masks blanked (newlines kept): a source of its own,
 * the same length, path and parent. */
static const struct cs_source *masked_source(struct ev *E,
					     const struct cs_source *src,
					     const uint32_t (*mask)[2],
					     size_t nmask)
{
	char *text = arena_alloc(&E->parse, src->len + 1);
	memcpy(text, src->text, src->len + 1);
	for (size_t k = 0; k < nmask; k++)
		for (uint32_t i = mask[k][0]; i < mask[k][1]; i++)
			if (text[i] != '\n')
				text[i] = ' ';
	struct cs_source *copy = ARENA_NEW(&E->parse, struct cs_source);
	*copy = *src;
	copy->text = text;
	return copy;
}

const struct ast_list *ev_split_body(struct ev *E, const struct ast *call,
				     const struct ast *m)
{
	struct ev_split *s = E->splits;
	while (s && s->macro != m)
		s = s->next;
	if (!s) {
		s = scan_body(E, m);
		s->next = E->splits;
		E->splits = s;
	}
	uint8_t *choices = ARENA_ARRAY(&E->scratch, uint8_t, s->ngroup + 1);
	uint32_t (*mask)[2] = arena_alloc(&E->scratch, sizeof *mask *
					  (2 * (size_t)s->ngroup + 1));
	size_t nmask = 0;
	for (uint32_t i = 0; i < s->ngroup; i++) {
		const struct split_group *g = &s->group[i];
		choices[i] = 255;
		if (!g->split || !g->end || masked(mask, nmask, g->branch[0].dir))
			continue;
		uint32_t k = choose(E, s, g);
		assert(k < 255);
		choices[i] = (uint8_t)k;
		if (k == g->nbranch) {
			mask[nmask][0] = g->branch[0].dir;
			mask[nmask++][1] = g->end_after;
			continue;
		}
		mask[nmask][0] = g->branch[0].dir;
		mask[nmask++][1] = g->branch[k].body;
		mask[nmask][0] = k + 1 < g->nbranch ? g->branch[k + 1].dir
						    : g->end;
		mask[nmask++][1] = g->end_after;
	}
	for (struct split_body *b = s->bodies; b; b = b->next)
		if (!memcmp(b->choices, choices, s->ngroup))
			return b->items;
	const struct cs_source *src = masked_source(E, m->a->span.src, mask,
						    nmask);
	int nerr;
	struct ast_list *items = parse_items_range(&E->parse, src,
						   m->a->span.start,
						   m->a->span.end, &nerr);
	if (nerr) {
		diag_at(DIAG_ERROR, call->span, "macro '%s' works on tokens, "
			"which cscene runs only where an #if that splits a "
			"block or a list can be decided when it is called: "
			"with those decided, its body is no list of whole "
			"items", m->str);
		parse_report_range(&E->parse, src, m->a->span.start,
				   m->a->span.end);
		ev_fail(E);
	}
	struct split_body *b = ARENA_NEW(&E->parse, struct split_body);
	*b = (struct split_body){ ARENA_ARRAY(&E->parse, uint8_t, s->ngroup + 1),
				  s->ngroup, items, s->bodies };
	memcpy(b->choices, choices, s->ngroup);
	s->bodies = b;
	return items;
}
