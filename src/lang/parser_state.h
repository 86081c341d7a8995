/*
 * parser_state: what the flex scanner, the bison grammar, the AST builders
 * and parse.c share while one source is parsed.  Private to the front end:
 * nothing outside grammar/, ast.c and parse.c includes it.
 */
#ifndef CSCENE_PARSER_STATE_H
#define CSCENE_PARSER_STATE_H

#include "cscene.h"

#include <stdarg.h>

#include "base/alloc.h"
#include "lang/ast.h"
#include "lang/keywords.h"

/* An open '{', '(', '[' or block directive the scanner has seen, so that a
 * syntax error at EOF or at a wrong closer can say what was left open. */
struct lex_opener {
	const char *open;	/* "{", "(", "[", "#if", "#while", ... */
	const char *close;	/* "}", ")", "]", "#end" */
	uint32_t offset;
};

/* Per-scan state of the reentrant scanner (its yyextra). */
struct cs_lexstate {
	const struct cs_source *src;
	uint32_t offset;		/* where the next token starts */
	int comment_depth;		/* nesting of block comments */
	uint32_t comment_start;
	struct lex_opener *open;	/* stack, cs_malloc'd */
	size_t nopen, capopen;
	/* The opener the current token failed to close (an EOF, closer or
	 * #else-like directive that does not fit); .open is NULL if none. */
	struct lex_opener unclosed;
	bool eof_error;		/* a lexer error already ran to EOF */
	/* A #macro body that is no list of whole items (POV-Ray's macros
	 * work on tokens) is skipped, [skip_from, skip_to), as one token;
	 * 0: none */
	uint32_t skip_from, skip_to;
	bool crossed;		/* a closer or clause met the wrong opener */
};

/* Parsing stops after this: an unclosed opener leaves the rest of the file
 * meaningless, and what follows would only repeat the complaint. */
#define PARSE_STOPPED(P) ((P)->nerr >= PARSE_MAX_ERRORS || (P)->stopped)

struct cs_parser {
	struct arena *arena;		/* nodes and token text */
	const struct cs_source *src;
	int nerr;
	bool stopped;			/* see PARSE_STOPPED */
	uint32_t last_error;		/* offset of the last error reported */
	struct ast_list *items;		/* the result */
	bool quiet;			/* a trial parse: errors only counted */
	struct cs_lexstate lex;
};

/* ------------------------------------------------- errors (parse.c) */
/* A located error; dropped once PARSE_MAX_ERRORS have been reported. */
void parse_error(struct cs_parser *P, struct cs_span span, const char *fmt,
		 ...) __attribute__((format(printf, 3, 4)));

/* At most this many expected tokens are listed (one more than bison's
 * detailed messages, since both kinds of '[' are spelled "'['"). */
#define PARSE_MAX_EXPECTED 5

/* A syntax error at the lookahead at: unexpected is its token name (NULL
 * if unknown), expected[0..n) what would have been accepted.  Phrased as
 * bison's detailed errors, with the offending word quoted, or as "'}'
 * expected (to close '{' at line 3)" when an opener was left open. */
void parse_syntax_error(struct cs_parser *P, struct cs_span at,
			const char *unexpected, const char *const *expected,
			int n);

/* "unknown keyword 'sphre' (did you mean 'sphere'?)" at name, unless an
 * error was already reported on that line. */
void parse_unknown_keyword(struct cs_parser *P, struct cs_span at,
			   const char *name);

/* ---------------------------------- scanner helpers (parse.c) ------ */
union YYSTYPE;
/* Each returns the token kind to hand to the parser. */
int lex_word(struct cs_parser *P, union YYSTYPE *val, const char *text,
	     size_t len);
int lex_directive(struct cs_parser *P, struct cs_span span, const char *text,
		  size_t len);
int lex_bracket(struct cs_parser *P, struct cs_span span);
int lex_open(struct cs_parser *P, int c, struct cs_span span);
int lex_close(struct cs_parser *P, int c);
int lex_eof(struct cs_parser *P, struct cs_span *loc);
/* Returns the decoded text of the literal text[0..len) in the arena. */
const char *lex_string(struct cs_parser *P, struct cs_span span,
		       const char *text, size_t len);
double lex_number(struct cs_parser *P, struct cs_span span, const char *text);
/* text[0..len): one byte, or the bytes of one UTF-8 character. */
void lex_bad_char(struct cs_parser *P, struct cs_span span, const char *text,
		  size_t len);
/* An unterminated comment or string: reported at its start, and the
 * parser's complaints about the end of file it caused are dropped. */
void lex_unterminated(struct cs_parser *P, uint32_t start, const char *what);

/* ------------------------------------------- AST builders (ast.c) */
/* Every result lives in P's arena; every node records span. */
struct ast *ast_number(struct cs_parser *P, struct cs_span span, double v);
struct ast *ast_string(struct cs_parser *P, struct cs_span span,
		       const char *s);
struct ast *ast_ident(struct cs_parser *P, struct cs_span span,
		      const char *name);
struct ast *ast_vector(struct cs_parser *P, struct cs_span span,
		       struct ast_list *components);
struct ast *ast_unary(struct cs_parser *P, struct cs_span span, int op,
		      struct ast *a);
struct ast *ast_binary(struct cs_parser *P, struct cs_span span, int op,
		       struct ast *a, struct ast *b);
struct ast *ast_ternary(struct cs_parser *P, struct cs_span span,
			struct ast *a, struct ast *b, struct ast *c);
struct ast *ast_call(struct cs_parser *P, struct cs_span span,
		     const char *name, struct ast_list *args);
struct ast *ast_member(struct cs_parser *P, struct cs_span span,
		       struct ast *a, const char *name);
struct ast *ast_member_component(struct cs_parser *P, struct cs_span span,
				 struct ast *a, enum kw component);
struct ast *ast_index(struct cs_parser *P, struct cs_span span,
		      struct ast *a, struct ast *b);
struct ast *ast_colour(struct cs_parser *P, struct cs_span span, enum kw op,
		       struct ast *a);
struct ast *ast_colour_part(struct cs_parser *P, struct cs_span span,
			    struct ast *colour, struct cs_span comp,
			    enum kw component, struct ast *value);
struct ast *ast_array(struct cs_parser *P, struct cs_span span,
		      struct ast_list *dims, struct ast *init);
struct ast *ast_init(struct cs_parser *P, struct cs_span span,
		     struct ast_list *elements);
struct ast *ast_block(struct cs_parser *P, struct cs_span span, enum kw kw,
		      struct ast_list *items);
/* value -> KEYWORD postfix: KW_TRANSFORM's block of one item (an error for
 * any other keyword). */
struct ast *ast_bare_block(struct cs_parser *P, struct cs_span span,
			   enum kw kw, struct ast *value);
/* function W, H { body }: an AST_BLOCK of kw KW_FUNCTION, op 1, whose
 * list holds W, H and the function { body } (ast_function). */
struct ast *ast_function_image(struct cs_parser *P, struct cs_span span,
			       struct ast *width, struct ast *height,
			       struct ast *body);
struct ast *ast_keyword(struct cs_parser *P, struct cs_span span, enum kw kw);
/* function [(params)] { body }: an AST_BLOCK of kw KW_FUNCTION whose list
 * holds the body alone and list2 the parameters (NULL: x, y, z). */
struct ast *ast_function(struct cs_parser *P, struct cs_span span,
			 struct ast_list *params, struct ast *body);
/* A file directive: an AST_KEYWORD of kw KW_DIR_*, with the handle's name
 * in str, the file in a and the mode (an AST_STRING) in b for #fopen, the
 * items in list for #read and #write. */
struct ast *ast_file(struct cs_parser *P, struct cs_span span, enum kw kw,
		     const char *handle, struct ast *file, struct ast *mode,
		     struct ast_list *items);
/* block -> IDENT '{' items '}': a misspelt keyword such as 'sphre'.
 * Reports it (parse_unknown_keyword) and returns an AST_ERROR. */
struct ast *ast_unknown_block(struct cs_parser *P, struct cs_span name_span,
			      const char *name);
struct ast *ast_bracket(struct cs_parser *P, struct cs_span span,
			struct ast_list *items);
struct ast *ast_declare(struct cs_parser *P, struct cs_span span, bool local,
			const char *name, struct ast_list *indices,
			struct ast *value);
/* #declare deprecated [once] "message" name = value: the AST_DECLARE gets
 * the message in b (an AST_STRING whose op is 1 for 'once'). */
struct ast *ast_deprecated(struct cs_parser *P, struct cs_span span,
			   bool local, struct ast *message, const char *name,
			   struct ast_list *indices, struct ast *value);
/* deprecation -> KEYWORD STRING: the keyword must be 'once'. */
struct ast *ast_once(struct cs_parser *P, struct cs_span span, enum kw kw,
		     struct ast *message);
struct ast *ast_undef(struct cs_parser *P, struct cs_span span,
		      const char *name);
struct ast *ast_if(struct cs_parser *P, struct cs_span span, struct ast *cond,
		   struct ast_list *then, struct ast_list *otherwise);
/* #if (cond) before KW1 { #else KW2 { #end body }: an AST_IF whose
 * branches end in a block of each keyword, both holding body. */
struct ast *ast_if_split(struct cs_parser *P, struct cs_span span,
			 struct ast *cond, struct ast_list *before,
			 struct cs_span span1, enum kw kw1,
			 struct cs_span span2, enum kw kw2,
			 struct ast_list *body);
struct ast_list *ast_elseif(struct cs_parser *P, struct cs_span span,
			    struct ast *cond, struct ast_list *then,
			    struct ast_list *otherwise);
struct ast *ast_ifdef(struct cs_parser *P, struct cs_span span, bool negate,
		      struct ast *name, struct ast_list *then,
		      struct ast_list *otherwise);
struct ast *ast_while(struct cs_parser *P, struct cs_span span,
		      struct ast *cond, struct ast_list *body);
struct ast *ast_for(struct cs_parser *P, struct cs_span span, const char *name,
		    struct ast *from, struct ast *to, struct ast *step,
		    struct ast_list *body);
/* otherwise: an AST_ELSE clause to append, or NULL; clauses may hold
 * AST_ELSE clauses of their own, between #case clauses. */
struct ast *ast_switch(struct cs_parser *P, struct cs_span span,
		       struct ast *cond, struct ast_list *clauses,
		       struct ast *otherwise);
struct ast *ast_case(struct cs_parser *P, struct cs_span span, struct ast *lo,
		     struct ast *hi, struct ast_list *body);
struct ast *ast_else(struct cs_parser *P, struct cs_span span,
		     struct ast_list *body);
struct ast *ast_break(struct cs_parser *P, struct cs_span span);
struct ast *ast_macro(struct cs_parser *P, struct cs_span span,
		      const char *name, struct ast_list *params,
		      struct ast_list *body);
/* A macro whose body [body) was skipped (cs_lexstate.skip_from): op 1,
 * the body's span in a, an AST_ERROR never run. */
struct ast *ast_macro_tokens(struct cs_parser *P, struct cs_span span,
			     const char *name, struct ast_list *params,
			     struct cs_span body);
struct ast_list *ast_param(struct cs_parser *P, struct ast_list *params,
			   struct cs_span span, const char *name);
struct ast *ast_directive(struct cs_parser *P, struct cs_span span,
			  enum ast_kind kind, struct ast *a);
struct ast *ast_default(struct cs_parser *P, struct cs_span span,
			struct ast_list *items);
struct ast *ast_message(struct cs_parser *P, struct cs_span span,
			enum ast_message level, struct ast *text);
struct ast_list *ast_error_item(struct cs_parser *P, struct ast_list *items,
				struct cs_span span);

#endif
