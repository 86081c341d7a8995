/*
 * scene.l: the scanner of the scene language.  It turns a source text
 * into tokens with byte spans; words are classified through kw_lookup
 * (keywords.def), so adding a keyword never touches this file.  Comments
 * nest; strings are decoded into the parse arena.  Errors are reported
 * here with their span, and scanning goes on, so the parser sees the
 * rest of the file.  The helpers called below live in src/lang/parse.c.
 */
%top{
#include "cscene.h"
}

%option reentrant bison-bridge bison-locations
%option nodefault noyywrap nounput noinput never-interactive 8bit warn
%option noyyalloc noyyrealloc noyyfree
%option extra-type="struct cs_lexstate *"

%{
#include "base/alloc.h"
#include "lang/parse.h"
#include "lang/parser_state.h"
#include "scene.tab.h"

/* Every match advances the offset and gives the token its span (jq). */
#define YY_USER_ACTION							\
	yylloc->src = yyextra->src;					\
	yylloc->start = yyextra->offset;				\
	yyextra->offset += (uint32_t)yyleng;				\
	yylloc->end = yyextra->offset;					\
	yyextra->unclosed.open = NULL;
%}

DIGIT	[0-9]
EXP	[eE][+-]?{DIGIT}+
WORD	[A-Za-z_][A-Za-z0-9_]*

%x COMMENT SKIP

%%
%{
	if (PARSE_STOPPED(P))
		return lex_eof(P, yylloc);
%}

[ \t\r\n\f\v]+		;
"//"[^\n]*		;
"/*"			{
				yyextra->comment_depth = 1;
				yyextra->comment_start = yylloc->start;
				BEGIN(COMMENT);
			}
<COMMENT>"/*"		{ yyextra->comment_depth++; }
<COMMENT>"*/"		{ if (--yyextra->comment_depth == 0) BEGIN(INITIAL); }
<COMMENT>[^/*]+|[/*]	;
<COMMENT><<EOF>>	{
				lex_unterminated(P, yyextra->comment_start, "comment");
				BEGIN(INITIAL);
				return lex_eof(P, yylloc);
			}

{DIGIT}+("."{DIGIT}*)?{EXP}?|"."{DIGIT}+{EXP}?	{
				yylval->TOK_NUMBER = lex_number(P, *yylloc, yytext);
				return TOK_NUMBER;
			}
{WORD}			{ return lex_word(P, yylval, yytext, (size_t)yyleng); }
"#"[ \t]*{WORD}		{ return lex_directive(P, *yylloc, yytext, (size_t)yyleng); }
\"([^"\\]|\\(.|\n))*\"	{
				yylval->TOK_STRING = lex_string(P, *yylloc, yytext,
								(size_t)yyleng);
				return TOK_STRING;
			}
\"([^"\\]|\\(.|\n))*\\?	{
				lex_unterminated(P, yylloc->start, "string");
				return TOK_YYerror;
			}

"<="			{ return TOK_LE; }
">="			{ return TOK_GE; }
"!="			{ return TOK_NE; }
"{"|"("			{ return lex_open(P, yytext[0], *yylloc); }
"["			{ return lex_bracket(P, *yylloc); }
"}"|")"|"]"		{
				int t = lex_close(P, yytext[0]);
				if (yyextra->skip_from &&
				    yyextra->offset == yyextra->skip_from)
					BEGIN(SKIP);
				return t;
			}
<SKIP>[^#]+|"#"		{
				/* a macro body read as one token (see
				 * try_macro_body), up to its #end */
				uint32_t to = yyextra->skip_to;
				if (yyextra->offset > to) {
					yyless(yyleng - (int)(yyextra->offset - to));
					yyextra->offset = to;
				}
				if (yyextra->offset == to) {
					yylloc->start = yyextra->skip_from;
					yylloc->end = to;
					yyextra->skip_from = yyextra->skip_to = 0;
					BEGIN(INITIAL);
					return TOK_MACRO_TOKENS;
				}
			}
<SKIP><<EOF>>		{ BEGIN(INITIAL); return lex_eof(P, yylloc); }
[<>,;=+\-*/?:&|!.]	{ return yytext[0]; }
[\xc2-\xf4][\x80-\xbf]{1,3}	|
.			{
				lex_bad_char(P, *yylloc, yytext, (size_t)yyleng);
				if (P->nerr >= PARSE_MAX_ERRORS)
					return lex_eof(P, yylloc);
			}
<<EOF>>			{ return lex_eof(P, yylloc); }

%%
/* flex allocates its buffers through the project allocator. */
void *yyalloc(yy_size_t size, yyscan_t scanner)
{
	(void)scanner;
	return cs_malloc(size);
}

void *yyrealloc(void *p, yy_size_t size, yyscan_t scanner)
{
	(void)scanner;
	return cs_realloc(p, size);
}

void yyfree(void *p, yyscan_t scanner)
{
	(void)scanner;
	cs_free(p);
}
