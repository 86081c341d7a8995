/*
 * scene.y: the grammar of cscene's scene language, POV-Ray 3.7's wherever
 * the concept is the same.  It is generic about scene items (see
 * src/lang/ast.h): a file and every block body is a list of items, and an
 * item is an expression, a bare keyword, a block "keyword { items }", a
 * bracketed list "[ items ]" or a directive.  Which items a sphere or a
 * finish accepts is the evaluator's business, so a #macro body may be a
 * fragment such as "translate x".  Actions only call ast_* builders.
 *
 * Expressions are greedy, as in POV-Ray: in "scale 2 -x" the item is 2-x.
 * Every conflict between "the expression ends here" and "it goes on" is
 * settled by precedence (the rules marked %prec ITEM lose to any operator).
 * As in POV-Ray 3.7, relational, logical and conditional operators work
 * only inside parentheses (which include those of #if, #while, ...) and,
 * where nothing is ambiguous, in indices and arguments; elsewhere an
 * expression is arithmetic, so that "box { <0,0,0> <1,1,1> }" holds two
 * vectors and '>' closes a vector.
 */
%require "3.8"
%define api.pure full                  // no globals; the parser is reentrant
%define api.token.prefix {TOK_}        // TOK_NUMBER, no clash with EOF et al.
%define api.value.type union           // YYSTYPE from the %token/%nterm types
%define api.location.type {struct cs_span}
%define parse.error custom             // detailed's wording, phrased in parse.c
%define parse.lac full                 // so that "expecting" lists are exact
%locations
%expect 0                              // fix conflicts with precedence, not luck
%param {void *scanner} {struct cs_parser *P}

%code requires {
#include "cscene.h"

#include "lang/ast.h"
#include "lang/keywords.h"
#include "lang/parser_state.h"

/* A node spans its first child's start to its last child's end (jq); an
 * empty rule sits at the end of what precedes it. */
#define YYLLOC_DEFAULT(Cur, Rhs, N)					\
	do {								\
		if (N) {						\
			(Cur).src = YYRHSLOC(Rhs, 1).src;		\
			(Cur).start = YYRHSLOC(Rhs, 1).start;		\
			(Cur).end = YYRHSLOC(Rhs, N).end;		\
		} else {						\
			(Cur).src = YYRHSLOC(Rhs, 0).src;		\
			(Cur).start = (Cur).end = YYRHSLOC(Rhs, 0).end;	\
		}							\
	} while (0)
/* The parser's stack grows through the project allocator. */
#define YYMALLOC cs_malloc
#define YYFREE cs_free
}

%code provides {
/* One prototype for both sides, so they cannot drift (bison reccalc). */
#define YY_DECL int yylex(YYSTYPE *yylval_param, YYLTYPE *yylloc_param, \
			  void *yyscanner, struct cs_parser *P)
YY_DECL;
void yyerror(YYLTYPE *loc, void *scanner, struct cs_parser *P,
	     const char *msg);
}

%initial-action { @$ = (struct cs_span){ P->src, 0, 0 }; }

%token <double> NUMBER "number"
%token <const char *> STRING "string" IDENT "identifier"
%token <enum kw> KEYWORD "keyword"	// classes SCENE and UNSUPPORTED
%token <enum kw> COLOR "colour keyword"		// color, colour
%token <enum kw> COMPONENT "colour component"	// red green ... grey
%token <enum kw> COLOUR_OP "colour operator"	// rgb rgbf ... srgbft
%token <const char *> BUILTIN "builtin function"	// a builtin's name before '('
%token ARRAY "'array'"
%token FUNCTION "'function'"
%token DEPRECATED "'deprecated'"
%token MACRO_TOKENS "macro body"	// one that is no list of items
%token INDEX "'['"		// a '[' glued to a name or ']': A[i], A[i][j]
%token LE "'<='" GE "'>='" NE "'!='"
%token DECLARE "'#declare'" LOCAL "'#local'" UNDEF "'#undef'"
%token IF "'#if'" IFDEF "'#ifdef'" IFNDEF "'#ifndef'" ELSEIF "'#elseif'"
%token ELSE "'#else'" END "'#end'"
%token SWITCH "'#switch'" CASE "'#case'" RANGE "'#range'" BREAK "'#break'"
%token WHILE "'#while'" FOR "'#for'" MACRO "'#macro'"
%token INCLUDE "'#include'" VERSION "'#version'" DEFAULT "'#default'"
%token DEBUG "'#debug'" WARNING "'#warning'" ERROR "'#error'"
%token FOPEN "'#fopen'" FCLOSE "'#fclose'" READ "'#read'" WRITE "'#write'"

%nterm <struct ast_list *> items vcomps args arglist dims init_elems
%nterm <struct ast_list *> init_list indices else_part clauses params
%nterm <struct ast_list *> param_list case_list margs marglist
%nterm <struct ast *> deprecation
%nterm <const char *> word
%nterm <struct ast *> item block bracket directive value cond name_ref
%nterm <struct ast *> expr arith postfix primary colour arg init init_elem
%nterm <struct ast *> clause marg fbody

// Lowest first.  ITEM: an expression that could go on ends an item.
%precedence ITEM
%precedence ';'			// a ';' after a #declare ends it
%right '?' ':'
%left '|' '&'				// one level in POV-Ray 3.7
%left '<' LE '=' GE '>' NE
%precedence COMPONENT		// a colour's operand is additive-level
%left '+' '-'
%left '*' '/'
%precedence UNARY
%precedence '(' '[' INDEX '{'		// calls and indices bind tightest; a '{'
				// after a name or array[N] opens its block or
				// initialiser, not the next element of a list

%%
//////////////////////////// Files and items ///////////////////////////
file:
	  items					{ P->items = $1; }
	;

items:
	  %empty				{ $$ = ast_list_new(P); }
	| items item				{ $$ = ast_list_append(P, $1, $2); }
	| items ','				{ $$ = $1; }
	| items ';'				{ $$ = $1; }	// meshmaker.inc's "P + Q;"
	| items error				{ $$ = ast_error_item(P, $1, @2); }
	;

item:
	  arith %prec ITEM
	| KEYWORD				{ $$ = ast_keyword(P, @$, $1); }
	| COMPONENT				{ $$ = ast_keyword(P, @$, $1); }
	| block
	| bracket
	| directive
	;

block:
	  KEYWORD '{' items '}'			{ $$ = ast_block(P, @$, $1, $3); }
	| IDENT '{' items '}'			{ $$ = ast_unknown_block(P, @1, $1); }
	// height_field's image of a pigment, W by H pixels
	| FUNCTION NUMBER ',' arith '{' fbody '}'
		{ $$ = ast_function_image(P, @$, ast_number(P, @2, $2), $4, $6); }
	| FUNCTION '{' fbody '}'		{ $$ = ast_function(P, @$, NULL, $3); }
	| FUNCTION '(' params ')' '{' fbody '}'	{ $$ = ast_function(P, @$, $3, $6); }
	;

// A function's body: one full expression (comparisons need no
// parentheses there, as in POV-Ray), or a pattern or pigment block.
fbody:
	  expr
	| block
	;

// A colour_map entry; both spellings of '[' open one in item position.
bracket:
	  '[' items ']'				{ $$ = ast_bracket(P, @$, $2); }
	| INDEX items ']'			{ $$ = ast_bracket(P, @$, $2); }
	;

//////////////////////////// Directives ////////////////////////////////
directive:
	  DECLARE IDENT indices '=' value opt_semi
		{ $$ = ast_declare(P, @$, false, $2, $3, $5); }
	| LOCAL IDENT indices '=' value opt_semi
		{ $$ = ast_declare(P, @$, true, $2, $3, $5); }
	| DECLARE DEPRECATED deprecation IDENT indices '=' value opt_semi
		{ $$ = ast_deprecated(P, @$, false, $3, $4, $5, $7); }
	| LOCAL DEPRECATED deprecation IDENT indices '=' value opt_semi
		{ $$ = ast_deprecated(P, @$, true, $3, $4, $5, $7); }
	| UNDEF IDENT				{ $$ = ast_undef(P, @$, $2); }
	| IF cond items else_part END		{ $$ = ast_if(P, @$, $2, $3, $4); }
	/* POV-Ray's directives work on tokens, so #if may choose the
	 * opening of a block: "#if (M) merge { #else union { #end ... }".
	 * Both blocks get the items that follow. */
	| IF cond items KEYWORD '{' ELSE KEYWORD '{' END items '}'
		{ $$ = ast_if_split(P, @$, $2, $3, @4, $4, @7, $7, $10); }
	| IFDEF '(' name_ref ')' items else_part END
		{ $$ = ast_ifdef(P, @$, false, $3, $5, $6); }
	| IFNDEF '(' name_ref ')' items else_part END
		{ $$ = ast_ifdef(P, @$, true, $3, $5, $6); }
	| WHILE cond items END			{ $$ = ast_while(P, @$, $2, $3); }
	| FOR '(' IDENT ',' expr ',' expr ')' items END
		{ $$ = ast_for(P, @$, $3, $5, $7, NULL, $9); }
	| FOR '(' IDENT ',' expr ',' expr ',' expr ')' items END
		{ $$ = ast_for(P, @$, $3, $5, $7, $9, $11); }
	| SWITCH cond clauses END		{ $$ = ast_switch(P, @$, $2, $3, NULL); }
	| BREAK					{ $$ = ast_break(P, @$); }
	| MACRO IDENT '(' params ')' items END
		{ $$ = ast_macro(P, @$, $2, $4, $6); }
	| MACRO IDENT '(' params ')' MACRO_TOKENS END
		{ $$ = ast_macro_tokens(P, @$, $2, $4, @6); }
	| INCLUDE arith %prec ITEM
		{ $$ = ast_directive(P, @$, AST_INCLUDE, $2); }
	| VERSION arith opt_semi
		{ $$ = ast_directive(P, @$, AST_VERSION, $2); }
	| DEFAULT '{' items '}'			{ $$ = ast_default(P, @$, $3); }
	| DEBUG arith %prec ITEM			{ $$ = ast_message(P, @$, MSG_DEBUG, $2); }
	| WARNING arith %prec ITEM		{ $$ = ast_message(P, @$, MSG_WARNING, $2); }
	| ERROR arith %prec ITEM			{ $$ = ast_message(P, @$, MSG_ERROR, $2); }
	// file directives (ev_file.c): the handle's name, the file and its
	// mode, or the items of #read and #write, the handle first
	| FOPEN IDENT arith word
		{ $$ = ast_file(P, @$, KW_DIR_FOPEN, $2, $3, ast_string(P, @4, $4), NULL); }
	| FCLOSE IDENT
		{ $$ = ast_file(P, @$, KW_DIR_FCLOSE, $2, NULL, NULL, NULL); }
	| READ '(' items ')'
		{ $$ = ast_file(P, @$, KW_DIR_READ, NULL, NULL, NULL, $3); }
	| WRITE '(' items ')'
		{ $$ = ast_file(P, @$, KW_DIR_WRITE, NULL, NULL, NULL, $3); }
	;

// #fopen's mode: read, write or append
word:
	  IDENT					{ $$ = $1; }
	| KEYWORD				{ $$ = kw_name($1); }
	;

// #declare deprecated [once] "message" Name = ...
deprecation:
	  STRING				{ $$ = ast_string(P, @$, $1); }
	| KEYWORD STRING			{ $$ = ast_once(P, @1, $1, ast_string(P, @2, $2)); }
	;

opt_semi:
	  %empty %prec ITEM
	| ';'
	;

indices:
	  %empty				{ $$ = NULL; }
	| indices lbracket expr ']'		{ $$ = ast_list_append(P, $1, $3); }
	;

lbracket:
	  '['
	| INDEX
	;

// The value of #declare and #local: an expression or a block, or a
// directive that leaves one ("#declare S = #ifdef (D) A #else B #end",
// "#declare M = #include F", as POV-Ray's token-level directives allow).
value:
	  arith %prec ITEM
	| block
	// "#declare T2 = transform T": a transform's name needs no braces
	| KEYWORD postfix %prec ITEM		{ $$ = ast_bare_block(P, @$, $1, $2); }
	| IF cond items else_part END		{ $$ = ast_if(P, @$, $2, $3, $4); }
	| IFDEF '(' name_ref ')' items else_part END
		{ $$ = ast_ifdef(P, @$, false, $3, $5, $6); }
	| IFNDEF '(' name_ref ')' items else_part END
		{ $$ = ast_ifdef(P, @$, true, $3, $5, $6); }
	| INCLUDE arith %prec ITEM
		{ $$ = ast_directive(P, @$, AST_INCLUDE, $2); }
	;

// Conditions require their parentheses, as in POV-Ray.
cond:
	  '(' expr ')'				{ $$ = $2; }
	;

name_ref:
	  IDENT					{ $$ = ast_ident(P, @$, $1); }
	| name_ref lbracket expr ']'		{ $$ = ast_index(P, @$, $1, $3); }
	;

else_part:
	  %empty				{ $$ = NULL; }
	| ELSE items				{ $$ = $2; }
	| ELSEIF cond items else_part		{ $$ = ast_elseif(P, @$, $2, $3, $4); }
	;

// As in POV-Ray, #else may stand between clauses, but not first: it runs
// when no clause before it matched, and falls through as they do.
clauses:
	  %empty				{ $$ = ast_list_new(P); }
	| case_list
	;

case_list:
	  clause				{ $$ = ast_list_append(P, NULL, $1); }
	| case_list clause			{ $$ = ast_list_append(P, $1, $2); }
	| case_list ELSE items			{ $$ = ast_list_append(P, $1, ast_else(P, @2, $3)); }
	;

clause:
	  CASE cond items			{ $$ = ast_case(P, @$, $2, NULL, $3); }
	| RANGE '(' expr ',' expr ')' items	{ $$ = ast_case(P, @$, $3, $5, $7); }
	;

// Commas as POV-Ray takes them: one may end the list (shapes3.inc's
// Rounded_Tube) or be left out (its Half_Hollowed_Rounded_Cylinder2).
params:
	  %empty				{ $$ = ast_list_new(P); }
	| param_list
	| param_list ','
	;

param_list:
	  IDENT					{ $$ = ast_param(P, NULL, @1, $1); }
	| param_list ',' IDENT			{ $$ = ast_param(P, $1, @3, $3); }
	| param_list IDENT			{ $$ = ast_param(P, $1, @2, $2); }
	;

//////////////////////////// Expressions ///////////////////////////////
// Full expressions, with conditional, logical and relational operators:
// inside parentheses, indices and arguments.
expr:
	  expr '?' expr ':' expr		{ $$ = ast_ternary(P, @$, $1, $3, $5); }
	| expr '|' expr				{ $$ = ast_binary(P, @$, '|', $1, $3); }
	| expr '&' expr				{ $$ = ast_binary(P, @$, '&', $1, $3); }
	| expr '<' expr				{ $$ = ast_binary(P, @$, '<', $1, $3); }
	| expr LE expr				{ $$ = ast_binary(P, @$, OP_LE, $1, $3); }
	| expr '=' expr				{ $$ = ast_binary(P, @$, '=', $1, $3); }
	| expr GE expr				{ $$ = ast_binary(P, @$, OP_GE, $1, $3); }
	| expr '>' expr				{ $$ = ast_binary(P, @$, '>', $1, $3); }
	| expr NE expr				{ $$ = ast_binary(P, @$, OP_NE, $1, $3); }
	| arith %prec ITEM
	;

// Arithmetic: items, #declare values, vector components.
arith:
	  arith '+' arith			{ $$ = ast_binary(P, @$, '+', $1, $3); }
	| arith '-' arith			{ $$ = ast_binary(P, @$, '-', $1, $3); }
	| arith '*' arith			{ $$ = ast_binary(P, @$, '*', $1, $3); }
	| arith '/' arith			{ $$ = ast_binary(P, @$, '/', $1, $3); }
	| '-' arith %prec UNARY			{ $$ = ast_unary(P, @$, '-', $2); }
	| '+' arith %prec UNARY			{ $$ = ast_unary(P, @$, '+', $2); }
	| '!' arith %prec UNARY			{ $$ = ast_unary(P, @$, '!', $2); }
	| colour %prec ITEM
	| postfix %prec ITEM
	;

// rgb <1,0,0>*0.5 is rgb (<1,0,0>*0.5); components after a colour belong
// to it: color Red filter 0.5, color red 1 green 0.5.
colour:
	  COLOUR_OP arith %prec COMPONENT	{ $$ = ast_colour(P, @$, $1, $2); }
	| COLOR arith %prec COMPONENT		{ $$ = ast_colour(P, @$, $1, $2); }
	| COLOR COMPONENT arith
		{ $$ = ast_colour_part(P, @$, NULL, @2, $2, $3); }
	| colour COMPONENT arith
		{ $$ = ast_colour_part(P, @$, $1, @2, $2, $3); }
	;

postfix:
	  primary
	| postfix '.' IDENT			{ $$ = ast_member(P, @$, $1, $3); }
	| postfix '.' COMPONENT			{ $$ = ast_member_component(P, @$, $1, $3); }
	| postfix INDEX expr ']'		{ $$ = ast_index(P, @$, $1, $3); }
	;

primary:
	  NUMBER				{ $$ = ast_number(P, @$, $1); }
	| STRING				{ $$ = ast_string(P, @$, $1); }
	| IDENT %prec ITEM			{ $$ = ast_ident(P, @$, $1); }
	| BUILTIN '(' args ')'			{ $$ = ast_call(P, @$, $1, $3); }
	| IDENT '(' margs ')'			{ $$ = ast_call(P, @$, $1, $3); }
	| '(' expr ')'				{ $$ = $2; }
	// math.inc's "(#if (M) A #else #local X = 1; B #end)": the branch
	// run must leave one value
	| '(' IF cond items else_part END ')'	{ $$ = ast_if(P, @$, $3, $4, $5); }
	| '<' vcomps '>'			{ $$ = ast_vector(P, @$, $2); }
	| '<' vcomps ',' '>'			{ $$ = ast_vector(P, @$, $2); }	// float4.pov's <0.2,0.1,0.5,>
	| ARRAY dims %prec ITEM			{ $$ = ast_array(P, @$, $2, NULL); }
	| ARRAY dims init			{ $$ = ast_array(P, @$, $2, $3); }
	;

// Commas between components may be left out, as in POV-Ray, where
// "< -1 0 0 >" is a 3-vector and, expressions being greedy, "<1 -1 0>" is
// the 2-vector <1-1, 0>.
vcomps:
	  arith %prec ITEM			{ $$ = ast_list_append(P, NULL, $1); }
	| vcomps ',' arith %prec ITEM		{ $$ = ast_list_append(P, $1, $3); }
	| vcomps arith %prec ITEM		{ $$ = ast_list_append(P, $1, $2); }
	;

args:
	  %empty				{ $$ = ast_list_new(P); }
	| arglist
	;

arglist:
	  arg					{ $$ = ast_list_append(P, NULL, $1); }
	| arglist ',' arg			{ $$ = ast_list_append(P, $1, $3); }
	;

arg:
	  expr
	| block
	;

// A macro's arguments, as POV-Ray reads them: arithmetic (a comparison
// needs parentheses, so "M(off <1,2>)" passes off and a vector), commas
// optional, blocks allowed: Frame(texture { T }).
margs:
	  %empty				{ $$ = ast_list_new(P); }
	| marglist
	;

marglist:
	  marg					{ $$ = ast_list_append(P, NULL, $1); }
	| marglist ',' marg			{ $$ = ast_list_append(P, $1, $3); }
	| marglist marg				{ $$ = ast_list_append(P, $1, $2); }
	;

marg:
	  arith %prec ITEM
	| block
	;

//////////////////////////// Arrays ////////////////////////////////////
dims:
	  lbracket expr ']'			{ $$ = ast_list_append(P, NULL, $2); }
	| dims lbracket expr ']'		{ $$ = ast_list_append(P, $1, $3); }
	;

init:
	  '{' init_elems '}'			{ $$ = ast_init(P, @$, $2); }
	;

init_elems:
	  %empty				{ $$ = ast_list_new(P); }
	| init_list
	| init_list ','
	;

// Commas between elements are optional, as in POV-Ray 3.7 (tiling.pov's
// colour table misses one); expressions being greedy, {1 -1} is {0}.
init_list:
	  init_elem				{ $$ = ast_list_append(P, NULL, $1); }
	| init_list ',' init_elem		{ $$ = ast_list_append(P, $1, $3); }
	| init_list init_elem			{ $$ = ast_list_append(P, $1, $2); }
	;

init_elem:
	  arith %prec ITEM
	| block
	| init
	;
%%
/* bison's half of a syntax error: the names of the unexpected token and of
 * up to PARSE_MAX_EXPECTED expected ones (none if there are more), for
 * parse_syntax_error to phrase. */
static int yyreport_syntax_error(const yypcontext_t *ctx, void *scanner,
				 struct cs_parser *P)
{
	(void)scanner;
	yysymbol_kind_t kinds[PARSE_MAX_EXPECTED];
	const char *expected[PARSE_MAX_EXPECTED];
	int n = yypcontext_expected_tokens(ctx, kinds, PARSE_MAX_EXPECTED);
	for (int i = 0; i < n; i++)
		expected[i] = yysymbol_name(kinds[i]);
	yysymbol_kind_t got = yypcontext_token(ctx);
	parse_syntax_error(P, *yypcontext_location(ctx),
			   got == YYSYMBOL_YYEMPTY ? NULL : yysymbol_name(got),
			   expected, n < 0 ? 0 : n);
	return 0;
}
