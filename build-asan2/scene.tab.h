/* A Bison parser, made by GNU Bison 3.8.2.  */

/* Bison interface for Yacc-like parsers in C

   Copyright (C) 1984, 1989-1990, 2000-2015, 2018-2021 Free Software Foundation,
   Inc.

   This program is free software: you can redistribute it and/or modify
   it under the terms of the GNU General Public License as published by
   the Free Software Foundation, either version 3 of the License, or
   (at your option) any later version.

   This program is distributed in the hope that it will be useful,
   but WITHOUT ANY WARRANTY; without even the implied warranty of
   MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE.  See the
   GNU General Public License for more details.

   You should have received a copy of the GNU General Public License
   along with this program.  If not, see <https://www.gnu.org/licenses/>.  */

/* As a special exception, you may create a larger work that contains
   part or all of the Bison parser skeleton and distribute that work
   under terms of your choice, so long as that work isn't itself a
   parser generator using the skeleton or a modified version thereof
   as a parser skeleton.  Alternatively, if you modify or redistribute
   the parser skeleton itself, you may (at your option) remove this
   special exception, which will cause the skeleton and the resulting
   Bison output files to be licensed under the GNU General Public
   License without this special exception.

   This special exception was added by the Free Software Foundation in
   version 2.2 of Bison.  */

/* DO NOT RELY ON FEATURES THAT ARE NOT DOCUMENTED in the manual,
   especially those whose name start with YY_ or yy_.  They are
   private implementation details that can be changed or removed.  */

#ifndef YY_YY_BUILD_ASAN2_SCENE_TAB_H_INCLUDED
# define YY_YY_BUILD_ASAN2_SCENE_TAB_H_INCLUDED
/* Debug traces.  */
#ifndef YYDEBUG
# define YYDEBUG 0
#endif
#if YYDEBUG
extern int yydebug;
#endif
/* "%code requires" blocks.  */
#line 30 "grammar/scene.y"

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

#line 74 "build-asan2/scene.tab.h"

/* Token kinds.  */
#ifndef YYTOKENTYPE
# define YYTOKENTYPE
  enum yytokentype
  {
    TOK_YYEMPTY = -2,
    TOK_YYEOF = 0,                 /* "end of file"  */
    TOK_YYerror = 256,             /* error  */
    TOK_YYUNDEF = 257,             /* "invalid token"  */
    TOK_NUMBER = 258,              /* "number"  */
    TOK_STRING = 259,              /* "string"  */
    TOK_IDENT = 260,               /* "identifier"  */
    TOK_KEYWORD = 261,             /* "keyword"  */
    TOK_COLOR = 262,               /* "colour keyword"  */
    TOK_COMPONENT = 263,           /* "colour component"  */
    TOK_COLOUR_OP = 264,           /* "colour operator"  */
    TOK_BUILTIN = 265,             /* "builtin function"  */
    TOK_ARRAY = 266,               /* "'array'"  */
    TOK_FUNCTION = 267,            /* "'function'"  */
    TOK_DEPRECATED = 268,          /* "'deprecated'"  */
    TOK_MACRO_TOKENS = 269,        /* "macro body"  */
    TOK_INDEX = 270,               /* "'['"  */
    TOK_LE = 271,                  /* "'<='"  */
    TOK_GE = 272,                  /* "'>='"  */
    TOK_NE = 273,                  /* "'!='"  */
    TOK_DECLARE = 274,             /* "'#declare'"  */
    TOK_LOCAL = 275,               /* "'#local'"  */
    TOK_UNDEF = 276,               /* "'#undef'"  */
    TOK_IF = 277,                  /* "'#if'"  */
    TOK_IFDEF = 278,               /* "'#ifdef'"  */
    TOK_IFNDEF = 279,              /* "'#ifndef'"  */
    TOK_ELSEIF = 280,              /* "'#elseif'"  */
    TOK_ELSE = 281,                /* "'#else'"  */
    TOK_END = 282,                 /* "'#end'"  */
    TOK_SWITCH = 283,              /* "'#switch'"  */
    TOK_CASE = 284,                /* "'#case'"  */
    TOK_RANGE = 285,               /* "'#range'"  */
    TOK_BREAK = 286,               /* "'#break'"  */
    TOK_WHILE = 287,               /* "'#while'"  */
    TOK_FOR = 288,                 /* "'#for'"  */
    TOK_MACRO = 289,               /* "'#macro'"  */
    TOK_INCLUDE = 290,             /* "'#include'"  */
    TOK_VERSION = 291,             /* "'#version'"  */
    TOK_DEFAULT = 292,             /* "'#default'"  */
    TOK_DEBUG = 293,               /* "'#debug'"  */
    TOK_WARNING = 294,             /* "'#warning'"  */
    TOK_ERROR = 295,               /* "'#error'"  */
    TOK_FOPEN = 296,               /* "'#fopen'"  */
    TOK_FCLOSE = 297,              /* "'#fclose'"  */
    TOK_READ = 298,                /* "'#read'"  */
    TOK_WRITE = 299,               /* "'#write'"  */
    TOK_ITEM = 300,                /* ITEM  */
    TOK_UNARY = 301                /* UNARY  */
  };
  typedef enum yytokentype yytoken_kind_t;
#endif

/* Value type.  */
#if ! defined YYSTYPE && ! defined YYSTYPE_IS_DECLARED
union YYSTYPE
{
  const char * TOK_STRING;                 /* "string"  */
  const char * TOK_IDENT;                  /* "identifier"  */
  const char * TOK_BUILTIN;                /* "builtin function"  */
  const char * TOK_word;                   /* word  */
  double TOK_NUMBER;                       /* "number"  */
  enum kw TOK_KEYWORD;                     /* "keyword"  */
  enum kw TOK_COLOR;                       /* "colour keyword"  */
  enum kw TOK_COMPONENT;                   /* "colour component"  */
  enum kw TOK_COLOUR_OP;                   /* "colour operator"  */
  struct ast * TOK_item;                   /* item  */
  struct ast * TOK_block;                  /* block  */
  struct ast * TOK_fbody;                  /* fbody  */
  struct ast * TOK_bracket;                /* bracket  */
  struct ast * TOK_directive;              /* directive  */
  struct ast * TOK_deprecation;            /* deprecation  */
  struct ast * TOK_value;                  /* value  */
  struct ast * TOK_cond;                   /* cond  */
  struct ast * TOK_name_ref;               /* name_ref  */
  struct ast * TOK_clause;                 /* clause  */
  struct ast * TOK_expr;                   /* expr  */
  struct ast * TOK_arith;                  /* arith  */
  struct ast * TOK_colour;                 /* colour  */
  struct ast * TOK_postfix;                /* postfix  */
  struct ast * TOK_primary;                /* primary  */
  struct ast * TOK_arg;                    /* arg  */
  struct ast * TOK_marg;                   /* marg  */
  struct ast * TOK_init;                   /* init  */
  struct ast * TOK_init_elem;              /* init_elem  */
  struct ast_list * TOK_items;             /* items  */
  struct ast_list * TOK_indices;           /* indices  */
  struct ast_list * TOK_else_part;         /* else_part  */
  struct ast_list * TOK_clauses;           /* clauses  */
  struct ast_list * TOK_case_list;         /* case_list  */
  struct ast_list * TOK_params;            /* params  */
  struct ast_list * TOK_param_list;        /* param_list  */
  struct ast_list * TOK_vcomps;            /* vcomps  */
  struct ast_list * TOK_args;              /* args  */
  struct ast_list * TOK_arglist;           /* arglist  */
  struct ast_list * TOK_margs;             /* margs  */
  struct ast_list * TOK_marglist;          /* marglist  */
  struct ast_list * TOK_dims;              /* dims  */
  struct ast_list * TOK_init_elems;        /* init_elems  */
  struct ast_list * TOK_init_list;         /* init_list  */

#line 181 "build-asan2/scene.tab.h"

};
typedef union YYSTYPE YYSTYPE;
# define YYSTYPE_IS_TRIVIAL 1
# define YYSTYPE_IS_DECLARED 1
#endif

/* Location type.  */
typedef struct cs_span YYLTYPE;




int yyparse (void *scanner, struct cs_parser *P);

/* "%code provides" blocks.  */
#line 55 "grammar/scene.y"

/* One prototype for both sides, so they cannot drift (bison reccalc). */
#define YY_DECL int yylex(YYSTYPE *yylval_param, YYLTYPE *yylloc_param, \
			  void *yyscanner, struct cs_parser *P)
YY_DECL;
void yyerror(YYLTYPE *loc, void *scanner, struct cs_parser *P,
	     const char *msg);

#line 207 "build-asan2/scene.tab.h"

#endif /* !YY_YY_BUILD_ASAN2_SCENE_TAB_H_INCLUDED  */
