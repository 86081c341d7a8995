/* A Bison parser, made by GNU Bison 3.8.2.  */

/* Bison implementation for Yacc-like parsers in C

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

/* C LALR(1) parser skeleton written by Richard Stallman, by
   simplifying the original so-called "semantic" parser.  */

/* DO NOT RELY ON FEATURES THAT ARE NOT DOCUMENTED in the manual,
   especially those whose name start with YY_ or yy_.  They are
   private implementation details that can be changed or removed.  */

/* All symbols defined below should begin with yy or YY, to avoid
   infringing on user name space.  This should be done even for local
   variables, as they might otherwise be expanded by user macros.
   There are some unavoidable exceptions within include files to
   define necessary library symbols; they are noted "INFRINGES ON
   USER NAME SPACE" below.  */

/* Identify Bison output, and Bison version.  */
#define YYBISON 30802

/* Bison version string.  */
#define YYBISON_VERSION "3.8.2"

/* Skeleton name.  */
#define YYSKELETON_NAME "yacc.c"

/* Pure parsers.  */
#define YYPURE 2

/* Push parsers.  */
#define YYPUSH 0

/* Pull parsers.  */
#define YYPULL 1





# ifndef YY_CAST
#  ifdef __cplusplus
#   define YY_CAST(Type, Val) static_cast<Type> (Val)
#   define YY_REINTERPRET_CAST(Type, Val) reinterpret_cast<Type> (Val)
#  else
#   define YY_CAST(Type, Val) ((Type) (Val))
#   define YY_REINTERPRET_CAST(Type, Val) ((Type) (Val))
#  endif
# endif
# ifndef YY_NULLPTR
#  if defined __cplusplus
#   if 201103L <= __cplusplus
#    define YY_NULLPTR nullptr
#   else
#    define YY_NULLPTR 0
#   endif
#  else
#   define YY_NULLPTR ((void*)0)
#  endif
# endif

#include "scene.tab.h"
/* Symbol kind.  */
enum yysymbol_kind_t
{
  YYSYMBOL_YYEMPTY = -2,
  YYSYMBOL_YYEOF = 0,                      /* "end of file"  */
  YYSYMBOL_YYerror = 1,                    /* error  */
  YYSYMBOL_YYUNDEF = 2,                    /* "invalid token"  */
  YYSYMBOL_NUMBER = 3,                     /* "number"  */
  YYSYMBOL_STRING = 4,                     /* "string"  */
  YYSYMBOL_IDENT = 5,                      /* "identifier"  */
  YYSYMBOL_KEYWORD = 6,                    /* "keyword"  */
  YYSYMBOL_COLOR = 7,                      /* "colour keyword"  */
  YYSYMBOL_COMPONENT = 8,                  /* "colour component"  */
  YYSYMBOL_COLOUR_OP = 9,                  /* "colour operator"  */
  YYSYMBOL_BUILTIN = 10,                   /* "builtin function"  */
  YYSYMBOL_ARRAY = 11,                     /* "'array'"  */
  YYSYMBOL_FUNCTION = 12,                  /* "'function'"  */
  YYSYMBOL_DEPRECATED = 13,                /* "'deprecated'"  */
  YYSYMBOL_MACRO_TOKENS = 14,              /* "macro body"  */
  YYSYMBOL_INDEX = 15,                     /* "'['"  */
  YYSYMBOL_LE = 16,                        /* "'<='"  */
  YYSYMBOL_GE = 17,                        /* "'>='"  */
  YYSYMBOL_NE = 18,                        /* "'!='"  */
  YYSYMBOL_DECLARE = 19,                   /* "'#declare'"  */
  YYSYMBOL_LOCAL = 20,                     /* "'#local'"  */
  YYSYMBOL_UNDEF = 21,                     /* "'#undef'"  */
  YYSYMBOL_IF = 22,                        /* "'#if'"  */
  YYSYMBOL_IFDEF = 23,                     /* "'#ifdef'"  */
  YYSYMBOL_IFNDEF = 24,                    /* "'#ifndef'"  */
  YYSYMBOL_ELSEIF = 25,                    /* "'#elseif'"  */
  YYSYMBOL_ELSE = 26,                      /* "'#else'"  */
  YYSYMBOL_END = 27,                       /* "'#end'"  */
  YYSYMBOL_SWITCH = 28,                    /* "'#switch'"  */
  YYSYMBOL_CASE = 29,                      /* "'#case'"  */
  YYSYMBOL_RANGE = 30,                     /* "'#range'"  */
  YYSYMBOL_BREAK = 31,                     /* "'#break'"  */
  YYSYMBOL_WHILE = 32,                     /* "'#while'"  */
  YYSYMBOL_FOR = 33,                       /* "'#for'"  */
  YYSYMBOL_MACRO = 34,                     /* "'#macro'"  */
  YYSYMBOL_INCLUDE = 35,                   /* "'#include'"  */
  YYSYMBOL_VERSION = 36,                   /* "'#version'"  */
  YYSYMBOL_DEFAULT = 37,                   /* "'#default'"  */
  YYSYMBOL_DEBUG = 38,                     /* "'#debug'"  */
  YYSYMBOL_WARNING = 39,                   /* "'#warning'"  */
  YYSYMBOL_ERROR = 40,                     /* "'#error'"  */
  YYSYMBOL_FOPEN = 41,                     /* "'#fopen'"  */
  YYSYMBOL_FCLOSE = 42,                    /* "'#fclose'"  */
  YYSYMBOL_READ = 43,                      /* "'#read'"  */
  YYSYMBOL_WRITE = 44,                     /* "'#write'"  */
  YYSYMBOL_ITEM = 45,                      /* ITEM  */
  YYSYMBOL_46_ = 46,                       /* ';'  */
  YYSYMBOL_47_ = 47,                       /* '?'  */
  YYSYMBOL_48_ = 48,                       /* ':'  */
  YYSYMBOL_49_ = 49,                       /* '|'  */
  YYSYMBOL_50_ = 50,                       /* '&'  */
  YYSYMBOL_51_ = 51,                       /* '<'  */
  YYSYMBOL_52_ = 52,                       /* '='  */
  YYSYMBOL_53_ = 53,                       /* '>'  */
  YYSYMBOL_54_ = 54,                       /* '+'  */
  YYSYMBOL_55_ = 55,                       /* '-'  */
  YYSYMBOL_56_ = 56,                       /* '*'  */
  YYSYMBOL_57_ = 57,                       /* '/'  */
  YYSYMBOL_UNARY = 58,                     /* UNARY  */
  YYSYMBOL_59_ = 59,                       /* '('  */
  YYSYMBOL_60_ = 60,                       /* '['  */
  YYSYMBOL_61_ = 61,                       /* '{'  */
  YYSYMBOL_62_ = 62,                       /* ','  */
  YYSYMBOL_63_ = 63,                       /* '}'  */
  YYSYMBOL_64_ = 64,                       /* ')'  */
  YYSYMBOL_65_ = 65,                       /* ']'  */
  YYSYMBOL_66_ = 66,                       /* '!'  */
  YYSYMBOL_67_ = 67,                       /* '.'  */
  YYSYMBOL_YYACCEPT = 68,                  /* $accept  */
  YYSYMBOL_file = 69,                      /* file  */
  YYSYMBOL_items = 70,                     /* items  */
  YYSYMBOL_item = 71,                      /* item  */
  YYSYMBOL_block = 72,                     /* block  */
  YYSYMBOL_fbody = 73,                     /* fbody  */
  YYSYMBOL_bracket = 74,                   /* bracket  */
  YYSYMBOL_directive = 75,                 /* directive  */
  YYSYMBOL_word = 76,                      /* word  */
  YYSYMBOL_deprecation = 77,               /* deprecation  */
  YYSYMBOL_opt_semi = 78,                  /* opt_semi  */
  YYSYMBOL_indices = 79,                   /* indices  */
  YYSYMBOL_lbracket = 80,                  /* lbracket  */
  YYSYMBOL_value = 81,                     /* value  */
  YYSYMBOL_cond = 82,                      /* cond  */
  YYSYMBOL_name_ref = 83,                  /* name_ref  */
  YYSYMBOL_else_part = 84,                 /* else_part  */
  YYSYMBOL_clauses = 85,                   /* clauses  */
  YYSYMBOL_case_list = 86,                 /* case_list  */
  YYSYMBOL_clause = 87,                    /* clause  */
  YYSYMBOL_params = 88,                    /* params  */
  YYSYMBOL_param_list = 89,                /* param_list  */
  YYSYMBOL_expr = 90,                      /* expr  */
  YYSYMBOL_arith = 91,                     /* arith  */
  YYSYMBOL_colour = 92,                    /* colour  */
  YYSYMBOL_postfix = 93,                   /* postfix  */
  YYSYMBOL_primary = 94,                   /* primary  */
  YYSYMBOL_vcomps = 95,                    /* vcomps  */
  YYSYMBOL_args = 96,                      /* args  */
  YYSYMBOL_arglist = 97,                   /* arglist  */
  YYSYMBOL_arg = 98,                       /* arg  */
  YYSYMBOL_margs = 99,                     /* margs  */
  YYSYMBOL_marglist = 100,                 /* marglist  */
  YYSYMBOL_marg = 101,                     /* marg  */
  YYSYMBOL_dims = 102,                     /* dims  */
  YYSYMBOL_init = 103,                     /* init  */
  YYSYMBOL_init_elems = 104,               /* init_elems  */
  YYSYMBOL_init_list = 105,                /* init_list  */
  YYSYMBOL_init_elem = 106                 /* init_elem  */
};
typedef enum yysymbol_kind_t yysymbol_kind_t;




#ifdef short
# undef short
#endif

/* On compilers that do not define __PTRDIFF_MAX__ etc., make sure
   <limits.h> and (if available) <stdint.h> are included
   so that the code can choose integer types of a good width.  */

#ifndef __PTRDIFF_MAX__
# include <limits.h> /* INFRINGES ON USER NAME SPACE */
# if defined __STDC_VERSION__ && 199901 <= __STDC_VERSION__
#  include <stdint.h> /* INFRINGES ON USER NAME SPACE */
#  define YY_STDINT_H
# endif
#endif

/* Narrow types that promote to a signed type and that can represent a
   signed or unsigned integer of at least N bits.  In tables they can
   save space and decrease cache pressure.  Promoting to a signed type
   helps avoid bugs in integer arithmetic.  */

#ifdef __INT_LEAST8_MAX__
typedef __INT_LEAST8_TYPE__ yytype_int8;
#elif defined YY_STDINT_H
typedef int_least8_t yytype_int8;
#else
typedef signed char yytype_int8;
#endif

#ifdef __INT_LEAST16_MAX__
typedef __INT_LEAST16_TYPE__ yytype_int16;
#elif defined YY_STDINT_H
typedef int_least16_t yytype_int16;
#else
typedef short yytype_int16;
#endif

/* Work around bug in HP-UX 11.23, which defines these macros
   incorrectly for preprocessor constants.  This workaround can likely
   be removed in 2023, as HPE has promised support for HP-UX 11.23
   (aka HP-UX 11i v2) only through the end of 2022; see Table 2 of
   <https://h20195.www2.hpe.com/V2/getpdf.aspx/4AA4-7673ENW.pdf>.  */
#ifdef __hpux
# undef UINT_LEAST8_MAX
# undef UINT_LEAST16_MAX
# define UINT_LEAST8_MAX 255
# define UINT_LEAST16_MAX 65535
#endif

#if defined __UINT_LEAST8_MAX__ && __UINT_LEAST8_MAX__ <= __INT_MAX__
typedef __UINT_LEAST8_TYPE__ yytype_uint8;
#elif (!defined __UINT_LEAST8_MAX__ && defined YY_STDINT_H \
       && UINT_LEAST8_MAX <= INT_MAX)
typedef uint_least8_t yytype_uint8;
#elif !defined __UINT_LEAST8_MAX__ && UCHAR_MAX <= INT_MAX
typedef unsigned char yytype_uint8;
#else
typedef short yytype_uint8;
#endif

#if defined __UINT_LEAST16_MAX__ && __UINT_LEAST16_MAX__ <= __INT_MAX__
typedef __UINT_LEAST16_TYPE__ yytype_uint16;
#elif (!defined __UINT_LEAST16_MAX__ && defined YY_STDINT_H \
       && UINT_LEAST16_MAX <= INT_MAX)
typedef uint_least16_t yytype_uint16;
#elif !defined __UINT_LEAST16_MAX__ && USHRT_MAX <= INT_MAX
typedef unsigned short yytype_uint16;
#else
typedef int yytype_uint16;
#endif

#ifndef YYPTRDIFF_T
# if defined __PTRDIFF_TYPE__ && defined __PTRDIFF_MAX__
#  define YYPTRDIFF_T __PTRDIFF_TYPE__
#  define YYPTRDIFF_MAXIMUM __PTRDIFF_MAX__
# elif defined PTRDIFF_MAX
#  ifndef ptrdiff_t
#   include <stddef.h> /* INFRINGES ON USER NAME SPACE */
#  endif
#  define YYPTRDIFF_T ptrdiff_t
#  define YYPTRDIFF_MAXIMUM PTRDIFF_MAX
# else
#  define YYPTRDIFF_T long
#  define YYPTRDIFF_MAXIMUM LONG_MAX
# endif
#endif

#ifndef YYSIZE_T
# ifdef __SIZE_TYPE__
#  define YYSIZE_T __SIZE_TYPE__
# elif defined size_t
#  define YYSIZE_T size_t
# elif defined __STDC_VERSION__ && 199901 <= __STDC_VERSION__
#  include <stddef.h> /* INFRINGES ON USER NAME SPACE */
#  define YYSIZE_T size_t
# else
#  define YYSIZE_T unsigned
# endif
#endif

#define YYSIZE_MAXIMUM                                  \
  YY_CAST (YYPTRDIFF_T,                                 \
           (YYPTRDIFF_MAXIMUM < YY_CAST (YYSIZE_T, -1)  \
            ? YYPTRDIFF_MAXIMUM                         \
            : YY_CAST (YYSIZE_T, -1)))

#define YYSIZEOF(X) YY_CAST (YYPTRDIFF_T, sizeof (X))


/* Stored state numbers (used for stacks). */
typedef yytype_int16 yy_state_t;

/* State numbers in computations.  */
typedef int yy_state_fast_t;

#ifndef YY_
# if defined YYENABLE_NLS && YYENABLE_NLS
#  if ENABLE_NLS
#   include <libintl.h> /* INFRINGES ON USER NAME SPACE */
#   define YY_(Msgid) dgettext ("bison-runtime", Msgid)
#  endif
# endif
# ifndef YY_
#  define YY_(Msgid) Msgid
# endif
#endif


#ifndef YY_ATTRIBUTE_PURE
# if defined __GNUC__ && 2 < __GNUC__ + (96 <= __GNUC_MINOR__)
#  define YY_ATTRIBUTE_PURE __attribute__ ((__pure__))
# else
#  define YY_ATTRIBUTE_PURE
# endif
#endif

#ifndef YY_ATTRIBUTE_UNUSED
# if defined __GNUC__ && 2 < __GNUC__ + (7 <= __GNUC_MINOR__)
#  define YY_ATTRIBUTE_UNUSED __attribute__ ((__unused__))
# else
#  define YY_ATTRIBUTE_UNUSED
# endif
#endif

/* Suppress unused-variable warnings by "using" E.  */
#if ! defined lint || defined __GNUC__
# define YY_USE(E) ((void) (E))
#else
# define YY_USE(E) /* empty */
#endif

/* Suppress an incorrect diagnostic about yylval being uninitialized.  */
#if defined __GNUC__ && ! defined __ICC && 406 <= __GNUC__ * 100 + __GNUC_MINOR__
# if __GNUC__ * 100 + __GNUC_MINOR__ < 407
#  define YY_IGNORE_MAYBE_UNINITIALIZED_BEGIN                           \
    _Pragma ("GCC diagnostic push")                                     \
    _Pragma ("GCC diagnostic ignored \"-Wuninitialized\"")
# else
#  define YY_IGNORE_MAYBE_UNINITIALIZED_BEGIN                           \
    _Pragma ("GCC diagnostic push")                                     \
    _Pragma ("GCC diagnostic ignored \"-Wuninitialized\"")              \
    _Pragma ("GCC diagnostic ignored \"-Wmaybe-uninitialized\"")
# endif
# define YY_IGNORE_MAYBE_UNINITIALIZED_END      \
    _Pragma ("GCC diagnostic pop")
#else
# define YY_INITIAL_VALUE(Value) Value
#endif
#ifndef YY_IGNORE_MAYBE_UNINITIALIZED_BEGIN
# define YY_IGNORE_MAYBE_UNINITIALIZED_BEGIN
# define YY_IGNORE_MAYBE_UNINITIALIZED_END
#endif
#ifndef YY_INITIAL_VALUE
# define YY_INITIAL_VALUE(Value) /* Nothing. */
#endif

#if defined __cplusplus && defined __GNUC__ && ! defined __ICC && 6 <= __GNUC__
# define YY_IGNORE_USELESS_CAST_BEGIN                          \
    _Pragma ("GCC diagnostic push")                            \
    _Pragma ("GCC diagnostic ignored \"-Wuseless-cast\"")
# define YY_IGNORE_USELESS_CAST_END            \
    _Pragma ("GCC diagnostic pop")
#endif
#ifndef YY_IGNORE_USELESS_CAST_BEGIN
# define YY_IGNORE_USELESS_CAST_BEGIN
# define YY_IGNORE_USELESS_CAST_END
#endif


#define YY_ASSERT(E) ((void) (0 && (E)))

#if 1

/* The parser invokes alloca or malloc; define the necessary symbols.  */

# ifdef YYSTACK_ALLOC
   /* Pacify GCC's 'empty if-body' warning.  */
#  define YYSTACK_FREE(Ptr) do { /* empty */; } while (0)
#  ifndef YYSTACK_ALLOC_MAXIMUM
    /* The OS might guarantee only one guard page at the bottom of the stack,
       and a page size can be as small as 4096 bytes.  So we cannot safely
       invoke alloca (N) if N exceeds 4096.  Use a slightly smaller number
       to allow for a few compiler-allocated temporary stack slots.  */
#   define YYSTACK_ALLOC_MAXIMUM 4032 /* reasonable circa 2006 */
#  endif
# else
#  define YYSTACK_ALLOC YYMALLOC
#  define YYSTACK_FREE YYFREE
#  ifndef YYSTACK_ALLOC_MAXIMUM
#   define YYSTACK_ALLOC_MAXIMUM YYSIZE_MAXIMUM
#  endif
#  if (defined __cplusplus && ! defined EXIT_SUCCESS \
       && ! ((defined YYMALLOC || defined malloc) \
             && (defined YYFREE || defined free)))
#   include <stdlib.h> /* INFRINGES ON USER NAME SPACE */
#   ifndef EXIT_SUCCESS
#    define EXIT_SUCCESS 0
#   endif
#  endif
#  ifndef YYMALLOC
#   define YYMALLOC malloc
#   if ! defined malloc && ! defined EXIT_SUCCESS
void *malloc (YYSIZE_T); /* INFRINGES ON USER NAME SPACE */
#   endif
#  endif
#  ifndef YYFREE
#   define YYFREE free
#   if ! defined free && ! defined EXIT_SUCCESS
void free (void *); /* INFRINGES ON USER NAME SPACE */
#   endif
#  endif
# endif
# define YYCOPY_NEEDED 1
#endif /* 1 */

#if (! defined yyoverflow \
     && (! defined __cplusplus \
         || (defined YYLTYPE_IS_TRIVIAL && YYLTYPE_IS_TRIVIAL \
             && defined YYSTYPE_IS_TRIVIAL && YYSTYPE_IS_TRIVIAL)))

/* A type that is properly aligned for any stack member.  */
union yyalloc
{
  yy_state_t yyss_alloc;
  YYSTYPE yyvs_alloc;
  YYLTYPE yyls_alloc;
};

/* The size of the maximum gap between one aligned stack and the next.  */
# define YYSTACK_GAP_MAXIMUM (YYSIZEOF (union yyalloc) - 1)

/* The size of an array large to enough to hold all stacks, each with
   N elements.  */
# define YYSTACK_BYTES(N) \
     ((N) * (YYSIZEOF (yy_state_t) + YYSIZEOF (YYSTYPE) \
             + YYSIZEOF (YYLTYPE)) \
      + 2 * YYSTACK_GAP_MAXIMUM)

# define YYCOPY_NEEDED 1

/* Relocate STACK from its old location to the new one.  The
   local variables YYSIZE and YYSTACKSIZE give the old and new number of
   elements in the stack, and YYPTR gives the new location of the
   stack.  Advance YYPTR to a properly aligned location for the next
   stack.  */
# define YYSTACK_RELOCATE(Stack_alloc, Stack)                           \
    do                                                                  \
      {                                                                 \
        YYPTRDIFF_T yynewbytes;                                         \
        YYCOPY (&yyptr->Stack_alloc, Stack, yysize);                    \
        Stack = &yyptr->Stack_alloc;                                    \
        yynewbytes = yystacksize * YYSIZEOF (*Stack) + YYSTACK_GAP_MAXIMUM; \
        yyptr += yynewbytes / YYSIZEOF (*yyptr);                        \
      }                                                                 \
    while (0)

#endif

#if defined YYCOPY_NEEDED && YYCOPY_NEEDED
/* Copy COUNT objects from SRC to DST.  The source and destination do
   not overlap.  */
# ifndef YYCOPY
#  if defined __GNUC__ && 1 < __GNUC__
#   define YYCOPY(Dst, Src, Count) \
      __builtin_memcpy (Dst, Src, YY_CAST (YYSIZE_T, (Count)) * sizeof (*(Src)))
#  else
#   define YYCOPY(Dst, Src, Count)              \
      do                                        \
        {                                       \
          YYPTRDIFF_T yyi;                      \
          for (yyi = 0; yyi < (Count); yyi++)   \
            (Dst)[yyi] = (Src)[yyi];            \
        }                                       \
      while (0)
#  endif
# endif
#endif /* !YYCOPY_NEEDED */

/* YYFINAL -- State number of the termination state.  */
#define YYFINAL  3
/* YYLAST -- Last index in YYTABLE.  */
#define YYLAST   2018

/* YYNTOKENS -- Number of terminals.  */
#define YYNTOKENS  68
/* YYNNTS -- Number of nonterminals.  */
#define YYNNTS  39
/* YYNRULES -- Number of rules.  */
#define YYNRULES  149
/* YYNSTATES -- Number of states.  */
#define YYNSTATES  342

/* YYMAXUTOK -- Last valid token kind.  */
#define YYMAXUTOK   301


/* YYTRANSLATE(TOKEN-NUM) -- Symbol number corresponding to TOKEN-NUM
   as returned by yylex, with out-of-bounds checking.  */
#define YYTRANSLATE(YYX)                                \
  (0 <= (YYX) && (YYX) <= YYMAXUTOK                     \
   ? YY_CAST (yysymbol_kind_t, yytranslate[YYX])        \
   : YYSYMBOL_YYUNDEF)

/* YYTRANSLATE[TOKEN-NUM] -- Symbol number corresponding to TOKEN-NUM
   as returned by yylex.  */
static const yytype_int8 yytranslate[] =
{
       0,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,    66,     2,     2,     2,     2,    50,     2,
      59,    64,    56,    54,    62,    55,    67,    57,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,    48,    46,
      51,    52,    53,    47,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,    60,     2,    65,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,    61,    49,    63,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     2,     2,     2,     2,
       2,     2,     2,     2,     2,     2,     1,     2,     3,     4,
       5,     6,     7,     8,     9,    10,    11,    12,    13,    14,
      15,    16,    17,    18,    19,    20,    21,    22,    23,    24,
      25,    26,    27,    28,    29,    30,    31,    32,    33,    34,
      35,    36,    37,    38,    39,    40,    41,    42,    43,    44,
      45,    58
};

#if YYDEBUG
/* YYRLINE[YYN] -- Source line where rule number YYN was defined.  */
static const yytype_int16 yyrline[] =
{
       0,   114,   114,   118,   119,   120,   121,   122,   126,   127,
     128,   129,   130,   131,   135,   136,   138,   140,   141,   147,
     148,   153,   154,   159,   161,   163,   165,   167,   168,   172,
     174,   176,   178,   179,   181,   183,   184,   185,   187,   189,
     191,   193,   194,   195,   196,   199,   201,   203,   205,   211,
     212,   217,   218,   222,   223,   227,   228,   232,   233,   240,
     241,   242,   243,   245,   247,   253,   257,   258,   262,   263,
     264,   270,   271,   275,   276,   277,   281,   282,   288,   289,
     290,   294,   295,   296,   303,   304,   305,   306,   307,   308,
     309,   310,   311,   312,   317,   318,   319,   320,   321,   322,
     323,   324,   325,   331,   332,   333,   335,   340,   341,   342,
     343,   347,   348,   349,   350,   351,   352,   355,   356,   357,
     358,   359,   366,   367,   368,   372,   373,   377,   378,   382,
     383,   390,   391,   395,   396,   397,   401,   402,   407,   408,
     412,   416,   417,   418,   424,   425,   426,   430,   431,   432
};
#endif

/** Accessing symbol of state STATE.  */
#define YY_ACCESSING_SYMBOL(State) YY_CAST (yysymbol_kind_t, yystos[State])

#if 1
/* The user-facing name of the symbol whose (internal) number is
   YYSYMBOL.  No bounds checking.  */
static const char *yysymbol_name (yysymbol_kind_t yysymbol) YY_ATTRIBUTE_UNUSED;

static const char *
yysymbol_name (yysymbol_kind_t yysymbol)
{
  static const char *const yy_sname[] =
  {
  "end of file", "error", "invalid token", "number", "string",
  "identifier", "keyword", "colour keyword", "colour component",
  "colour operator", "builtin function", "'array'", "'function'",
  "'deprecated'", "macro body", "'['", "'<='", "'>='", "'!='",
  "'#declare'", "'#local'", "'#undef'", "'#if'", "'#ifdef'", "'#ifndef'",
  "'#elseif'", "'#else'", "'#end'", "'#switch'", "'#case'", "'#range'",
  "'#break'", "'#while'", "'#for'", "'#macro'", "'#include'", "'#version'",
  "'#default'", "'#debug'", "'#warning'", "'#error'", "'#fopen'",
  "'#fclose'", "'#read'", "'#write'", "ITEM", "';'", "'?'", "':'", "'|'",
  "'&'", "'<'", "'='", "'>'", "'+'", "'-'", "'*'", "'/'", "UNARY", "'('",
  "'['", "'{'", "','", "'}'", "')'", "']'", "'!'", "'.'", "$accept",
  "file", "items", "item", "block", "fbody", "bracket", "directive",
  "word", "deprecation", "opt_semi", "indices", "lbracket", "value",
  "cond", "name_ref", "else_part", "clauses", "case_list", "clause",
  "params", "param_list", "expr", "arith", "colour", "postfix", "primary",
  "vcomps", "args", "arglist", "arg", "margs", "marglist", "marg", "dims",
  "init", "init_elems", "init_list", "init_elem", YY_NULLPTR
  };
  return yy_sname[yysymbol];
}
#endif

#define YYPACT_NINF (-225)

#define yypact_value_is_default(Yyn) \
  ((Yyn) == YYPACT_NINF)

#define YYTABLE_NINF (-78)

#define yytable_value_is_error(Yyn) \
  0

/* YYPACT[STATE-NUM] -- Index in YYTABLE of the portion describing
   STATE-NUM.  */
static const yytype_int16 yypact[] =
{
    -225,    27,   403,  -225,  -225,  -225,  -225,   -38,   -23,   329,
    -225,  1825,   -39,    94,     4,  -225,    -2,    12,    44,   -13,
      17,    33,   -13,  -225,   -13,    45,    52,  1825,  1825,    49,
    1825,  1825,  1825,   107,   109,    57,    72,  -225,  1825,  1825,
    1825,  1789,  -225,  -225,  1825,  -225,  -225,  -225,  -225,   184,
     122,     3,  -225,  1759,  -225,  -225,    74,  1825,   184,   184,
    1759,  -225,  -225,  1825,    38,    76,   131,  1759,   801,  -225,
      24,  -225,    24,  -225,  1825,  -225,   135,   135,    67,  -225,
     145,    89,   184,   -22,  -225,   184,   184,   184,  1825,  -225,
    -225,  -225,   184,   316,  -225,  -225,   -13,   313,   184,   867,
    -225,  1825,  1825,  1825,  1825,  1825,  1825,     1,   -23,  -225,
     184,    93,  1723,  -225,   933,   997,   184,  -225,  1965,    95,
      96,  -225,   235,  1736,  1825,  -225,  1825,  -225,    99,     5,
    -225,   101,  1965,  -225,    29,  -225,   163,   174,   100,   176,
    1905,   673,  -225,    41,    47,   -13,   123,   165,    10,  -225,
    1061,   106,   131,  -225,  -225,  1125,    63,  1189,  1253,  -225,
    1812,   184,  -225,  1825,  1825,  1825,  1825,  1825,  1825,  1825,
    1825,  1825,  -225,  -225,    71,    71,  -225,  -225,   184,  1836,
    -225,  -225,  -225,  1759,  -225,  -225,  -225,  -225,  1759,  -225,
    -225,   184,  -225,   147,   166,  -225,  1843,   143,   151,  -225,
     213,  -225,  1701,  1825,  -225,  -225,  1701,  -225,  -225,   172,
     -13,  -225,   208,  -225,  1825,  -225,  -225,  1825,  -225,  -225,
    -225,  -225,  1825,   179,  -225,  -225,  -225,  -225,  -225,  -225,
    -225,   184,   737,  -225,  -225,  -225,  1954,   178,   178,  -225,
    -225,  -225,  -225,  -225,  -225,  -225,  1736,  -225,  -225,  -225,
    1759,  -225,   -13,   177,   189,  1825,  -225,   209,   184,  1881,
     114,   209,   141,   228,  -225,  1317,  -225,   737,  1888,   737,
     481,   340,   545,  1669,   242,   231,  1825,  -225,  1381,   196,
    -225,   135,   135,   184,  -225,  -225,  1701,  -225,  1701,   254,
     737,   234,  -225,   236,  1825,  1825,   238,  1445,   198,  1965,
    -225,  -225,   737,    85,    91,   209,   209,   206,  -225,  -225,
    -225,  1926,  1898,  -225,  -225,  -225,   241,  -225,  -225,  -225,
    -225,   244,  -225,  1825,  -225,  -225,   737,   737,  -225,   609,
    1947,  1509,   245,   246,  1573,  -225,  -225,  -225,  -225,  -225,
    1637,  -225
};

/* YYDEFACT[STATE-NUM] -- Default reduction number in state STATE-NUM.
   Performed when YYTABLE does not specify something else to do.  Zero
   means the default is an error.  */
static const yytype_uint8 yydefact[] =
{
       3,     0,     0,     1,     7,   111,   112,   113,     9,     0,
      10,     0,     0,     0,     0,     3,     0,     0,     0,     0,
       0,     0,     0,    36,     0,     0,     0,     0,     0,     0,
       0,     0,     0,     0,     0,     0,     0,     6,     0,     0,
       0,     0,     3,     5,     0,     4,    11,    12,    13,     8,
     101,   102,   107,   131,     3,     3,   113,     0,   104,   103,
     125,    58,    57,     0,   120,     0,    78,     0,     0,    55,
       0,    55,     0,    27,     0,     3,     0,     0,    71,     3,
       0,     0,    39,    53,     3,    42,    43,    44,     0,    46,
       3,     3,   122,     0,    99,    98,     0,     0,    93,     0,
     100,     0,     0,     0,     0,     0,     0,     0,     0,   137,
     136,     0,   132,   133,     0,     0,   105,   130,   129,     0,
     126,   127,     0,   141,     0,   121,     0,    81,     0,    79,
      20,     0,    19,    22,     0,    51,     0,     0,     0,     0,
       0,     0,    66,     0,     0,     0,     0,     0,    72,    73,
       0,     0,    78,    54,    40,     0,     0,     0,     0,   118,
       0,   124,     3,     0,     0,     0,     0,     0,     0,     0,
       0,     0,   116,    21,    94,    95,    96,    97,   106,     0,
     108,   109,   115,     0,   135,    15,    14,   114,     0,   138,
     148,   147,   149,     0,   142,   144,     0,     0,     0,    83,
      80,    17,     0,     0,    52,    55,     0,    55,    65,     9,
       0,     3,     0,     3,     0,     3,     3,     0,    35,     3,
      74,    32,     0,     0,    41,    49,    50,    45,    47,    48,
     119,   123,     0,    88,    90,    92,     0,    85,    86,    87,
      89,    91,   110,   134,   128,   140,   143,   146,   139,     3,
       0,    82,     0,     0,     0,     0,    60,    53,    59,     0,
       0,    53,     0,     3,     3,     0,    28,     0,     0,     0,
       0,     0,     0,     0,     3,     0,     0,   145,     0,     0,
       3,     0,     0,    64,    23,    56,     0,    24,     0,     0,
       0,     0,    67,     0,     0,     0,     0,     0,     0,    84,
      16,    18,     0,     0,     0,    53,    53,     0,    70,    30,
      31,     0,     0,    38,    37,   117,     0,     3,     3,    25,
      26,     0,     3,     0,     3,    61,     0,     0,     3,     0,
       0,     0,     0,     0,     0,     3,    33,    62,    63,    29,
       0,    34
};

/* YYPGOTO[NTERM-NUM].  */
static const yytype_int16 yypgoto[] =
{
    -225,  -225,     0,  -225,   -41,    19,  -225,  -225,  -225,   204,
    -220,   -66,    -9,  -193,    -8,   -75,  -224,  -225,  -225,   129,
     126,  -225,   183,    20,  -225,  -225,  -225,  -225,  -225,  -225,
     102,  -225,  -225,  -111,  -225,   215,  -225,  -225,  -172
};

/* YYDEFGOTO[NTERM-NUM].  */
static const yytype_int16 yydefgoto[] =
{
       0,     1,   115,    45,    46,   131,    47,    48,   227,   137,
     154,   134,   203,   257,    75,   143,   212,   147,   148,   149,
     128,   129,   118,    49,    50,    51,    52,    93,   119,   120,
     121,   111,   112,   113,    64,   192,   193,   194,   195
};

/* YYTABLE[YYPACT[STATE-NUM]] -- What to do in state STATE-NUM.  If
   positive, shift that token.  If negative, reduce the rule whose
   number is the opposite.  If YYTABLE_NINF, syntax error.  */
static const yytype_int16 yytable[] =
{
       2,   184,   144,    69,    63,   138,   180,    65,   275,   181,
     199,    70,   109,   261,    78,    68,    79,    71,   106,   117,
      60,    53,   247,    54,   153,    72,   130,     3,   135,    58,
     136,    59,   101,   102,   103,   104,   219,   284,    55,   145,
     146,   287,    99,   291,    61,   293,    74,    82,    83,    73,
      85,    86,    87,    61,   114,   124,    61,    81,    92,    94,
      95,    98,    61,    66,   100,    67,   308,   200,   225,   226,
     107,   109,   243,   110,   277,   141,    76,   116,   316,   150,
      98,   202,   190,    98,   155,   319,   320,    98,   162,    62,
     157,   158,    77,   305,    98,   306,   145,   146,    62,   123,
      61,    62,   332,   333,    80,   213,    61,    62,   156,    61,
      84,   215,    88,   161,    89,    61,    90,   101,   102,   103,
     104,   174,   175,   176,   177,   178,    98,   103,   104,    61,
     105,    91,   110,    53,   214,   214,   127,   216,   126,   260,
     142,   262,   109,   191,    98,    62,   197,   117,   152,   317,
     151,    62,   206,   190,    62,   318,    61,   182,   188,   187,
      62,   256,   232,   198,   201,   256,   286,   204,   222,     5,
       6,     7,   108,     9,    62,    11,    12,    13,    14,   205,
     231,   207,   217,    98,    98,    98,    98,    98,    98,    98,
      98,    98,   218,   288,   163,   164,   165,   101,   102,   103,
     104,    62,   264,   110,   249,   190,   303,   304,    98,   130,
     245,   265,   250,   267,   191,   269,   270,    38,   251,   272,
      39,    40,   258,    98,    97,    41,   258,   123,   246,   169,
     170,   171,    44,   263,    98,   266,   281,    98,   101,   102,
     103,   104,    98,   274,   280,   256,   122,   256,   282,   278,
     132,   163,   164,   165,   289,   153,   296,   140,   298,   301,
     307,   309,   315,   310,   290,   313,   191,   321,   325,   279,
      98,   328,   337,   338,   297,   283,   139,   220,   223,   125,
     302,     0,   166,     0,   167,   168,   169,   170,   171,   179,
     244,     0,     0,     0,   214,   214,    98,     0,     0,     0,
     189,     0,     0,     0,     0,     0,   258,   196,   258,     0,
       0,     0,     0,     0,    98,    98,     0,   326,   327,     5,
       6,    56,   329,     9,   331,    11,    12,    13,   334,   163,
     164,   165,     5,     6,    56,   340,     9,    57,    11,    12,
      13,     0,     0,    98,     0,     0,   233,   234,   235,   236,
     237,   238,   239,   240,   241,     0,   163,   164,   165,     0,
     166,     0,   167,   168,   169,   170,   171,    38,     0,   159,
      39,    40,     0,     0,     0,    41,     0,   172,   160,     0,
      38,     0,    44,    39,    40,     0,   259,   166,    41,   167,
     168,   169,   170,   171,     0,    44,     0,   268,     0,     0,
     271,     0,   294,    -2,     4,   273,     5,     6,     7,     8,
       9,    10,    11,    12,    13,    14,     0,     0,    15,     0,
       0,     0,    16,    17,    18,    19,    20,    21,     0,     0,
       0,    22,     0,   132,    23,    24,    25,    26,    27,    28,
      29,    30,    31,    32,    33,    34,    35,    36,     0,    37,
       0,     0,     0,     0,    38,     0,     0,    39,    40,   299,
       0,     0,    41,    42,     0,    43,     0,     0,     0,    44,
       0,     0,     0,     0,     0,     0,     0,   311,   312,     0,
       0,     0,     4,     0,     5,     6,     7,     8,     9,    10,
      11,    12,    13,    14,     0,     0,    15,     0,     0,     0,
      16,    17,    18,    19,    20,    21,   330,   -76,   -76,    22,
     -76,   -76,    23,    24,    25,    26,    27,    28,    29,    30,
      31,    32,    33,    34,    35,    36,     0,    37,     0,     0,
       0,     0,    38,     0,     0,    39,    40,     0,     0,     0,
      41,    42,     0,    43,     0,     0,     4,    44,     5,     6,
       7,     8,     9,    10,    11,    12,    13,    14,     0,     0,
      15,     0,     0,     0,    16,    17,    18,    19,    20,    21,
       0,   -75,   -75,    22,   -75,   -75,    23,    24,    25,    26,
      27,    28,    29,    30,    31,    32,    33,    34,    35,    36,
       0,    37,     0,     0,     0,     0,    38,     0,     0,    39,
      40,     0,     0,     0,    41,    42,     0,    43,     0,     0,
       4,    44,     5,     6,     7,     8,     9,    10,    11,    12,
      13,    14,     0,     0,    15,     0,     0,     0,    16,    17,
      18,    19,    20,    21,     0,   -77,   -77,    22,   -77,   -77,
      23,    24,    25,    26,    27,    28,    29,    30,    31,    32,
      33,    34,    35,    36,     0,    37,     0,     0,     0,     0,
      38,     0,     0,    39,    40,     0,     0,     0,    41,    42,
       0,    43,     0,     0,     4,    44,     5,     6,     7,   209,
       9,    10,    11,    12,    13,    14,     0,     0,    15,     0,
       0,     0,    16,    17,    18,    19,    20,    21,   210,   211,
     -68,    22,     0,     0,    23,    24,    25,    26,    27,    28,
      29,    30,    31,    32,    33,    34,    35,    36,     0,    37,
       0,     0,     0,     0,    38,     0,     0,    39,    40,     0,
       0,     0,    41,    42,     0,    43,     0,     0,     4,    44,
       5,     6,     7,     8,     9,    10,    11,    12,    13,    14,
       0,     0,    15,     0,     0,     0,    16,    17,    18,    19,
      20,    21,   210,   211,   -68,    22,     0,     0,    23,    24,
      25,    26,    27,    28,    29,    30,    31,    32,    33,    34,
      35,    36,     0,    37,     0,     0,     0,     0,    38,     0,
       0,    39,    40,     0,     0,     0,    41,    42,     0,    43,
       0,     0,     4,    44,     5,     6,     7,     8,     9,    10,
      11,    12,    13,    14,     0,     0,    15,     0,     0,     0,
      16,    17,    18,    19,    20,    21,     0,     0,     0,    22,
       0,     0,    23,    24,    25,    26,    27,    28,    29,    30,
      31,    32,    33,    34,    35,    36,     0,    37,     0,     0,
       0,     0,    38,     0,     0,    39,    40,     0,     0,     0,
      41,    42,     0,    43,     0,     0,   133,    44,     4,     0,
       5,     6,     7,     8,     9,    10,    11,    12,    13,    14,
       0,     0,    15,     0,     0,     0,    16,    17,    18,    19,
      20,    21,     0,     0,     0,    22,     0,     0,    23,    24,
      25,    26,    27,    28,    29,    30,    31,    32,    33,    34,
      35,    36,     0,    37,     0,     0,     0,     0,    38,     0,
       0,    39,    40,     0,     0,     0,    41,    42,     0,    43,
       0,     0,   173,    44,     4,     0,     5,     6,     7,     8,
       9,    10,    11,    12,    13,    14,     0,     0,    15,     0,
       0,     0,    16,    17,    18,    19,    20,    21,     0,     0,
       0,    22,     0,     0,    23,    24,    25,    26,    27,    28,
      29,    30,    31,    32,    33,    34,    35,    36,     0,    37,
       0,     0,     0,     0,    38,     0,     0,    39,    40,     0,
       0,     0,    41,    42,     0,    43,   185,     0,     4,    44,
       5,     6,     7,     8,     9,    10,    11,    12,    13,    14,
       0,     0,    15,     0,     0,     0,    16,    17,    18,    19,
      20,    21,     0,     0,     0,    22,     0,     0,    23,    24,
      25,    26,    27,    28,    29,    30,    31,    32,    33,    34,
      35,    36,     0,    37,     0,     0,     0,     0,    38,     0,
       0,    39,    40,     0,     0,     0,    41,    42,     0,    43,
     186,     0,     4,    44,     5,     6,     7,     8,     9,    10,
      11,    12,    13,    14,     0,     0,    15,     0,     0,     0,
      16,    17,    18,    19,    20,    21,     0,     0,   221,    22,
       0,     0,    23,    24,    25,    26,    27,    28,    29,    30,
      31,    32,    33,    34,    35,    36,     0,    37,     0,     0,
       0,     0,    38,     0,     0,    39,    40,     0,     0,     0,
      41,    42,     0,    43,     0,     0,     4,    44,     5,     6,
       7,     8,     9,    10,    11,    12,    13,    14,     0,     0,
      15,     0,     0,     0,    16,    17,    18,    19,    20,    21,
       0,     0,     0,    22,     0,     0,    23,    24,    25,    26,
      27,    28,    29,    30,    31,    32,    33,    34,    35,    36,
       0,    37,     0,     0,     0,     0,    38,     0,     0,    39,
      40,     0,     0,     0,    41,    42,     0,    43,   224,     0,
       4,    44,     5,     6,     7,     8,     9,    10,    11,    12,
      13,    14,     0,     0,    15,     0,     0,     0,    16,    17,
      18,    19,    20,    21,     0,     0,     0,    22,     0,     0,
      23,    24,    25,    26,    27,    28,    29,    30,    31,    32,
      33,    34,    35,    36,     0,    37,     0,     0,     0,     0,
      38,     0,     0,    39,    40,     0,     0,     0,    41,    42,
       0,    43,     0,   228,     4,    44,     5,     6,     7,     8,
       9,    10,    11,    12,    13,    14,     0,     0,    15,     0,
       0,     0,    16,    17,    18,    19,    20,    21,     0,     0,
       0,    22,     0,     0,    23,    24,    25,    26,    27,    28,
      29,    30,    31,    32,    33,    34,    35,    36,     0,    37,
       0,     0,     0,     0,    38,     0,     0,    39,    40,     0,
       0,     0,    41,    42,     0,    43,     0,   229,     4,    44,
       5,     6,     7,     8,     9,    10,    11,    12,    13,    14,
       0,     0,    15,     0,     0,     0,    16,    17,    18,    19,
      20,    21,     0,     0,   -69,    22,     0,     0,    23,    24,
      25,    26,    27,    28,    29,    30,    31,    32,    33,    34,
      35,    36,     0,    37,     0,     0,     0,     0,    38,     0,
       0,    39,    40,     0,     0,     0,    41,    42,     0,    43,
       0,     0,     4,    44,     5,     6,     7,     8,     9,    10,
      11,    12,    13,    14,     0,     0,    15,     0,     0,     0,
      16,    17,    18,    19,    20,    21,     0,     0,     0,    22,
       0,     0,    23,    24,    25,    26,    27,    28,    29,    30,
      31,    32,    33,    34,    35,    36,     0,    37,     0,     0,
       0,     0,    38,     0,     0,    39,    40,     0,     0,     0,
      41,    42,     0,    43,   300,     0,     4,    44,     5,     6,
       7,     8,     9,    10,    11,    12,    13,    14,     0,     0,
      15,     0,     0,     0,    16,    17,    18,    19,    20,    21,
       0,     0,   314,    22,     0,     0,    23,    24,    25,    26,
      27,    28,    29,    30,    31,    32,    33,    34,    35,    36,
       0,    37,     0,     0,     0,     0,    38,     0,     0,    39,
      40,     0,     0,     0,    41,    42,     0,    43,     0,     0,
       4,    44,     5,     6,     7,     8,     9,    10,    11,    12,
      13,    14,     0,     0,    15,     0,     0,     0,    16,    17,
      18,    19,    20,    21,     0,     0,   336,    22,     0,     0,
      23,    24,    25,    26,    27,    28,    29,    30,    31,    32,
      33,    34,    35,    36,     0,    37,     0,     0,     0,     0,
      38,     0,     0,    39,    40,     0,     0,     0,    41,    42,
       0,    43,     0,     0,     4,    44,     5,     6,     7,     8,
       9,    10,    11,    12,    13,    14,     0,     0,    15,     0,
       0,     0,    16,    17,    18,    19,    20,    21,     0,     0,
       0,    22,     0,     0,    23,    24,    25,    26,    27,    28,
      29,    30,    31,    32,    33,    34,    35,    36,     0,    37,
       0,     0,     0,     0,    38,     0,     0,    39,    40,     0,
       0,     0,    41,    42,     0,    43,   339,     0,     4,    44,
       5,     6,     7,     8,     9,    10,    11,    12,    13,    14,
       0,     0,    15,     0,     0,     0,    16,    17,    18,    19,
      20,    21,     0,     0,   341,    22,     0,     0,    23,    24,
      25,    26,    27,    28,    29,    30,    31,    32,    33,    34,
      35,    36,     0,    37,     0,   163,   164,   165,    38,     0,
       0,    39,    40,     0,     0,     0,    41,    42,     0,    43,
       0,     0,     0,    44,     5,     6,     7,   108,     9,     0,
      11,    12,    13,    14,     0,     0,   166,     0,   167,   168,
     169,   170,   171,   252,   253,   254,     5,     6,     7,   108,
       9,   295,    11,    12,    13,    14,   255,     0,     0,     5,
       6,     7,   108,     9,     0,    11,    12,    13,    14,     0,
       0,     0,    38,     0,     0,    39,    40,     0,     0,     0,
      41,     0,     5,     6,     7,   108,     9,    44,    11,    12,
      13,    14,     0,     0,    38,     0,     0,    39,    40,     0,
       0,     0,    41,     0,     0,   183,     0,    38,     0,    44,
      39,    40,     5,     6,    56,    41,     9,   123,    11,    12,
      13,     0,    44,     0,     0,     0,     0,     0,     0,     0,
      38,    96,     0,    39,    40,     5,     6,    56,    41,     9,
       0,    11,    12,    13,     0,    44,     0,     0,     5,     6,
      56,     0,     9,     0,    11,    12,    13,     0,     0,     0,
      38,     0,     0,    39,    40,     0,     0,     0,    41,     0,
       0,     0,   163,   164,   165,    44,     0,     0,     0,   163,
     164,   165,     0,    38,     0,   230,    39,    40,     0,     0,
       0,    41,     0,     0,     0,     0,    38,     0,    44,    39,
      40,     0,     0,   166,    41,   167,   168,   169,   170,   171,
     166,    44,   167,   168,   169,   170,   171,   163,   164,   165,
       0,   242,     0,     0,   163,   164,   165,     0,   248,     0,
       0,     0,     0,     0,   163,   164,   165,     0,     0,     0,
       0,   163,   164,   165,     0,     0,     0,     0,   166,     0,
     167,   168,   169,   170,   171,   166,     0,   167,   168,   169,
     170,   171,   163,   164,   165,   166,   285,   167,   168,   169,
     170,   171,   166,   292,   167,   168,   169,   170,   171,     0,
     323,     0,   324,   163,   164,   165,     0,     0,     0,   208,
     163,   164,   165,   166,     0,   167,   168,   169,   170,   171,
       0,   163,   164,   165,     0,     0,     0,     0,     0,     0,
     322,     0,     0,     0,   166,     0,   167,   168,   169,   170,
     171,   166,   276,   167,   168,   169,   170,   171,     0,     0,
       0,   335,   166,     0,   167,   168,   169,   170,   171
};

static const yytype_int16 yycheck[] =
{
       0,   112,    77,     5,    13,    71,     5,     3,   232,     8,
       5,    13,    53,   206,    22,    15,    24,     5,    15,    60,
      59,    59,   194,    61,    46,    13,    67,     0,     4,     9,
       6,    11,    54,    55,    56,    57,    26,   257,    61,    29,
      30,   261,    42,   267,    15,   269,    59,    27,    28,     5,
      30,    31,    32,    15,    54,    64,    15,     5,    38,    39,
      40,    41,    15,    59,    44,    61,   290,    62,     5,     6,
      67,   112,   183,    53,   246,    75,    59,    57,   302,    79,
      60,    52,   123,    63,    84,   305,   306,    67,    96,    60,
      90,    91,    59,   286,    74,   288,    29,    30,    60,    61,
      15,    60,   326,   327,    59,    64,    15,    60,    88,    15,
      61,    64,     5,    93,     5,    15,    59,    54,    55,    56,
      57,   101,   102,   103,   104,   105,   106,    56,    57,    15,
       8,    59,   112,    59,   143,   144,     5,   145,    62,   205,
       5,   207,   183,   123,   124,    60,   126,   188,    59,    64,
       5,    60,    52,   194,    60,    64,    15,    64,    62,    64,
      60,   202,   162,    64,    63,   206,    52,     4,    62,     3,
       4,     5,     6,     7,    60,     9,    10,    11,    12,     5,
     160,     5,    59,   163,   164,   165,   166,   167,   168,   169,
     170,   171,    27,    52,    16,    17,    18,    54,    55,    56,
      57,    60,   210,   183,    61,   246,   281,   282,   188,   250,
      63,   211,    61,   213,   194,   215,   216,    51,     5,   219,
      54,    55,   202,   203,    41,    59,   206,    61,    62,    51,
      52,    53,    66,    61,   214,    27,    59,   217,    54,    55,
      56,    57,   222,    64,   252,   286,    63,   288,    59,   249,
      67,    16,    17,    18,    26,    46,    14,    74,    27,    63,
       6,    27,    64,    27,   264,    27,   246,    61,    27,   250,
     250,    27,    27,    27,   274,   255,    72,   148,   152,    64,
     280,    -1,    47,    -1,    49,    50,    51,    52,    53,   106,
     188,    -1,    -1,    -1,   303,   304,   276,    -1,    -1,    -1,
      65,    -1,    -1,    -1,    -1,    -1,   286,   124,   288,    -1,
      -1,    -1,    -1,    -1,   294,   295,    -1,   317,   318,     3,
       4,     5,   322,     7,   324,     9,    10,    11,   328,    16,
      17,    18,     3,     4,     5,   335,     7,     8,     9,    10,
      11,    -1,    -1,   323,    -1,    -1,   163,   164,   165,   166,
     167,   168,   169,   170,   171,    -1,    16,    17,    18,    -1,
      47,    -1,    49,    50,    51,    52,    53,    51,    -1,    53,
      54,    55,    -1,    -1,    -1,    59,    -1,    64,    62,    -1,
      51,    -1,    66,    54,    55,    -1,   203,    47,    59,    49,
      50,    51,    52,    53,    -1,    66,    -1,   214,    -1,    -1,
     217,    -1,    62,     0,     1,   222,     3,     4,     5,     6,
       7,     8,     9,    10,    11,    12,    -1,    -1,    15,    -1,
      -1,    -1,    19,    20,    21,    22,    23,    24,    -1,    -1,
      -1,    28,    -1,   250,    31,    32,    33,    34,    35,    36,
      37,    38,    39,    40,    41,    42,    43,    44,    -1,    46,
      -1,    -1,    -1,    -1,    51,    -1,    -1,    54,    55,   276,
      -1,    -1,    59,    60,    -1,    62,    -1,    -1,    -1,    66,
      -1,    -1,    -1,    -1,    -1,    -1,    -1,   294,   295,    -1,
      -1,    -1,     1,    -1,     3,     4,     5,     6,     7,     8,
       9,    10,    11,    12,    -1,    -1,    15,    -1,    -1,    -1,
      19,    20,    21,    22,    23,    24,   323,    26,    27,    28,
      29,    30,    31,    32,    33,    34,    35,    36,    37,    38,
      39,    40,    41,    42,    43,    44,    -1,    46,    -1,    -1,
      -1,    -1,    51,    -1,    -1,    54,    55,    -1,    -1,    -1,
      59,    60,    -1,    62,    -1,    -1,     1,    66,     3,     4,
       5,     6,     7,     8,     9,    10,    11,    12,    -1,    -1,
      15,    -1,    -1,    -1,    19,    20,    21,    22,    23,    24,
      -1,    26,    27,    28,    29,    30,    31,    32,    33,    34,
      35,    36,    37,    38,    39,    40,    41,    42,    43,    44,
      -1,    46,    -1,    -1,    -1,    -1,    51,    -1,    -1,    54,
      55,    -1,    -1,    -1,    59,    60,    -1,    62,    -1,    -1,
       1,    66,     3,     4,     5,     6,     7,     8,     9,    10,
      11,    12,    -1,    -1,    15,    -1,    -1,    -1,    19,    20,
      21,    22,    23,    24,    -1,    26,    27,    28,    29,    30,
      31,    32,    33,    34,    35,    36,    37,    38,    39,    40,
      41,    42,    43,    44,    -1,    46,    -1,    -1,    -1,    -1,
      51,    -1,    -1,    54,    55,    -1,    -1,    -1,    59,    60,
      -1,    62,    -1,    -1,     1,    66,     3,     4,     5,     6,
       7,     8,     9,    10,    11,    12,    -1,    -1,    15,    -1,
      -1,    -1,    19,    20,    21,    22,    23,    24,    25,    26,
      27,    28,    -1,    -1,    31,    32,    33,    34,    35,    36,
      37,    38,    39,    40,    41,    42,    43,    44,    -1,    46,
      -1,    -1,    -1,    -1,    51,    -1,    -1,    54,    55,    -1,
      -1,    -1,    59,    60,    -1,    62,    -1,    -1,     1,    66,
       3,     4,     5,     6,     7,     8,     9,    10,    11,    12,
      -1,    -1,    15,    -1,    -1,    -1,    19,    20,    21,    22,
      23,    24,    25,    26,    27,    28,    -1,    -1,    31,    32,
      33,    34,    35,    36,    37,    38,    39,    40,    41,    42,
      43,    44,    -1,    46,    -1,    -1,    -1,    -1,    51,    -1,
      -1,    54,    55,    -1,    -1,    -1,    59,    60,    -1,    62,
      -1,    -1,     1,    66,     3,     4,     5,     6,     7,     8,
       9,    10,    11,    12,    -1,    -1,    15,    -1,    -1,    -1,
      19,    20,    21,    22,    23,    24,    -1,    -1,    -1,    28,
      -1,    -1,    31,    32,    33,    34,    35,    36,    37,    38,
      39,    40,    41,    42,    43,    44,    -1,    46,    -1,    -1,
      -1,    -1,    51,    -1,    -1,    54,    55,    -1,    -1,    -1,
      59,    60,    -1,    62,    -1,    -1,    65,    66,     1,    -1,
       3,     4,     5,     6,     7,     8,     9,    10,    11,    12,
      -1,    -1,    15,    -1,    -1,    -1,    19,    20,    21,    22,
      23,    24,    -1,    -1,    -1,    28,    -1,    -1,    31,    32,
      33,    34,    35,    36,    37,    38,    39,    40,    41,    42,
      43,    44,    -1,    46,    -1,    -1,    -1,    -1,    51,    -1,
      -1,    54,    55,    -1,    -1,    -1,    59,    60,    -1,    62,
      -1,    -1,    65,    66,     1,    -1,     3,     4,     5,     6,
       7,     8,     9,    10,    11,    12,    -1,    -1,    15,    -1,
      -1,    -1,    19,    20,    21,    22,    23,    24,    -1,    -1,
      -1,    28,    -1,    -1,    31,    32,    33,    34,    35,    36,
      37,    38,    39,    40,    41,    42,    43,    44,    -1,    46,
      -1,    -1,    -1,    -1,    51,    -1,    -1,    54,    55,    -1,
      -1,    -1,    59,    60,    -1,    62,    63,    -1,     1,    66,
       3,     4,     5,     6,     7,     8,     9,    10,    11,    12,
      -1,    -1,    15,    -1,    -1,    -1,    19,    20,    21,    22,
      23,    24,    -1,    -1,    -1,    28,    -1,    -1,    31,    32,
      33,    34,    35,    36,    37,    38,    39,    40,    41,    42,
      43,    44,    -1,    46,    -1,    -1,    -1,    -1,    51,    -1,
      -1,    54,    55,    -1,    -1,    -1,    59,    60,    -1,    62,
      63,    -1,     1,    66,     3,     4,     5,     6,     7,     8,
       9,    10,    11,    12,    -1,    -1,    15,    -1,    -1,    -1,
      19,    20,    21,    22,    23,    24,    -1,    -1,    27,    28,
      -1,    -1,    31,    32,    33,    34,    35,    36,    37,    38,
      39,    40,    41,    42,    43,    44,    -1,    46,    -1,    -1,
      -1,    -1,    51,    -1,    -1,    54,    55,    -1,    -1,    -1,
      59,    60,    -1,    62,    -1,    -1,     1,    66,     3,     4,
       5,     6,     7,     8,     9,    10,    11,    12,    -1,    -1,
      15,    -1,    -1,    -1,    19,    20,    21,    22,    23,    24,
      -1,    -1,    -1,    28,    -1,    -1,    31,    32,    33,    34,
      35,    36,    37,    38,    39,    40,    41,    42,    43,    44,
      -1,    46,    -1,    -1,    -1,    -1,    51,    -1,    -1,    54,
      55,    -1,    -1,    -1,    59,    60,    -1,    62,    63,    -1,
       1,    66,     3,     4,     5,     6,     7,     8,     9,    10,
      11,    12,    -1,    -1,    15,    -1,    -1,    -1,    19,    20,
      21,    22,    23,    24,    -1,    -1,    -1,    28,    -1,    -1,
      31,    32,    33,    34,    35,    36,    37,    38,    39,    40,
      41,    42,    43,    44,    -1,    46,    -1,    -1,    -1,    -1,
      51,    -1,    -1,    54,    55,    -1,    -1,    -1,    59,    60,
      -1,    62,    -1,    64,     1,    66,     3,     4,     5,     6,
       7,     8,     9,    10,    11,    12,    -1,    -1,    15,    -1,
      -1,    -1,    19,    20,    21,    22,    23,    24,    -1,    -1,
      -1,    28,    -1,    -1,    31,    32,    33,    34,    35,    36,
      37,    38,    39,    40,    41,    42,    43,    44,    -1,    46,
      -1,    -1,    -1,    -1,    51,    -1,    -1,    54,    55,    -1,
      -1,    -1,    59,    60,    -1,    62,    -1,    64,     1,    66,
       3,     4,     5,     6,     7,     8,     9,    10,    11,    12,
      -1,    -1,    15,    -1,    -1,    -1,    19,    20,    21,    22,
      23,    24,    -1,    -1,    27,    28,    -1,    -1,    31,    32,
      33,    34,    35,    36,    37,    38,    39,    40,    41,    42,
      43,    44,    -1,    46,    -1,    -1,    -1,    -1,    51,    -1,
      -1,    54,    55,    -1,    -1,    -1,    59,    60,    -1,    62,
      -1,    -1,     1,    66,     3,     4,     5,     6,     7,     8,
       9,    10,    11,    12,    -1,    -1,    15,    -1,    -1,    -1,
      19,    20,    21,    22,    23,    24,    -1,    -1,    -1,    28,
      -1,    -1,    31,    32,    33,    34,    35,    36,    37,    38,
      39,    40,    41,    42,    43,    44,    -1,    46,    -1,    -1,
      -1,    -1,    51,    -1,    -1,    54,    55,    -1,    -1,    -1,
      59,    60,    -1,    62,    63,    -1,     1,    66,     3,     4,
       5,     6,     7,     8,     9,    10,    11,    12,    -1,    -1,
      15,    -1,    -1,    -1,    19,    20,    21,    22,    23,    24,
      -1,    -1,    27,    28,    -1,    -1,    31,    32,    33,    34,
      35,    36,    37,    38,    39,    40,    41,    42,    43,    44,
      -1,    46,    -1,    -1,    -1,    -1,    51,    -1,    -1,    54,
      55,    -1,    -1,    -1,    59,    60,    -1,    62,    -1,    -1,
       1,    66,     3,     4,     5,     6,     7,     8,     9,    10,
      11,    12,    -1,    -1,    15,    -1,    -1,    -1,    19,    20,
      21,    22,    23,    24,    -1,    -1,    27,    28,    -1,    -1,
      31,    32,    33,    34,    35,    36,    37,    38,    39,    40,
      41,    42,    43,    44,    -1,    46,    -1,    -1,    -1,    -1,
      51,    -1,    -1,    54,    55,    -1,    -1,    -1,    59,    60,
      -1,    62,    -1,    -1,     1,    66,     3,     4,     5,     6,
       7,     8,     9,    10,    11,    12,    -1,    -1,    15,    -1,
      -1,    -1,    19,    20,    21,    22,    23,    24,    -1,    -1,
      -1,    28,    -1,    -1,    31,    32,    33,    34,    35,    36,
      37,    38,    39,    40,    41,    42,    43,    44,    -1,    46,
      -1,    -1,    -1,    -1,    51,    -1,    -1,    54,    55,    -1,
      -1,    -1,    59,    60,    -1,    62,    63,    -1,     1,    66,
       3,     4,     5,     6,     7,     8,     9,    10,    11,    12,
      -1,    -1,    15,    -1,    -1,    -1,    19,    20,    21,    22,
      23,    24,    -1,    -1,    27,    28,    -1,    -1,    31,    32,
      33,    34,    35,    36,    37,    38,    39,    40,    41,    42,
      43,    44,    -1,    46,    -1,    16,    17,    18,    51,    -1,
      -1,    54,    55,    -1,    -1,    -1,    59,    60,    -1,    62,
      -1,    -1,    -1,    66,     3,     4,     5,     6,     7,    -1,
       9,    10,    11,    12,    -1,    -1,    47,    -1,    49,    50,
      51,    52,    53,    22,    23,    24,     3,     4,     5,     6,
       7,    62,     9,    10,    11,    12,    35,    -1,    -1,     3,
       4,     5,     6,     7,    -1,     9,    10,    11,    12,    -1,
      -1,    -1,    51,    -1,    -1,    54,    55,    -1,    -1,    -1,
      59,    -1,     3,     4,     5,     6,     7,    66,     9,    10,
      11,    12,    -1,    -1,    51,    -1,    -1,    54,    55,    -1,
      -1,    -1,    59,    -1,    -1,    62,    -1,    51,    -1,    66,
      54,    55,     3,     4,     5,    59,     7,    61,     9,    10,
      11,    -1,    66,    -1,    -1,    -1,    -1,    -1,    -1,    -1,
      51,    22,    -1,    54,    55,     3,     4,     5,    59,     7,
      -1,     9,    10,    11,    -1,    66,    -1,    -1,     3,     4,
       5,    -1,     7,    -1,     9,    10,    11,    -1,    -1,    -1,
      51,    -1,    -1,    54,    55,    -1,    -1,    -1,    59,    -1,
      -1,    -1,    16,    17,    18,    66,    -1,    -1,    -1,    16,
      17,    18,    -1,    51,    -1,    53,    54,    55,    -1,    -1,
      -1,    59,    -1,    -1,    -1,    -1,    51,    -1,    66,    54,
      55,    -1,    -1,    47,    59,    49,    50,    51,    52,    53,
      47,    66,    49,    50,    51,    52,    53,    16,    17,    18,
      -1,    65,    -1,    -1,    16,    17,    18,    -1,    65,    -1,
      -1,    -1,    -1,    -1,    16,    17,    18,    -1,    -1,    -1,
      -1,    16,    17,    18,    -1,    -1,    -1,    -1,    47,    -1,
      49,    50,    51,    52,    53,    47,    -1,    49,    50,    51,
      52,    53,    16,    17,    18,    47,    65,    49,    50,    51,
      52,    53,    47,    65,    49,    50,    51,    52,    53,    -1,
      62,    -1,    64,    16,    17,    18,    -1,    -1,    -1,    64,
      16,    17,    18,    47,    -1,    49,    50,    51,    52,    53,
      -1,    16,    17,    18,    -1,    -1,    -1,    -1,    -1,    -1,
      64,    -1,    -1,    -1,    47,    -1,    49,    50,    51,    52,
      53,    47,    48,    49,    50,    51,    52,    53,    -1,    -1,
      -1,    64,    47,    -1,    49,    50,    51,    52,    53
};

/* YYSTOS[STATE-NUM] -- The symbol kind of the accessing symbol of
   state STATE-NUM.  */
static const yytype_int8 yystos[] =
{
       0,    69,    70,     0,     1,     3,     4,     5,     6,     7,
       8,     9,    10,    11,    12,    15,    19,    20,    21,    22,
      23,    24,    28,    31,    32,    33,    34,    35,    36,    37,
      38,    39,    40,    41,    42,    43,    44,    46,    51,    54,
      55,    59,    60,    62,    66,    71,    72,    74,    75,    91,
      92,    93,    94,    59,    61,    61,     5,     8,    91,    91,
      59,    15,    60,    80,   102,     3,    59,    61,    70,     5,
      13,     5,    13,     5,    59,    82,    59,    59,    82,    82,
      59,     5,    91,    91,    61,    91,    91,    91,     5,     5,
      59,    59,    91,    95,    91,    91,    22,    90,    91,    70,
      91,    54,    55,    56,    57,     8,    15,    67,     6,    72,
      91,    99,   100,   101,    70,    70,    91,    72,    90,    96,
      97,    98,    90,    61,    80,   103,    62,     5,    88,    89,
      72,    73,    90,    65,    79,     4,     6,    77,    79,    77,
      90,    70,     5,    83,    83,    29,    30,    85,    86,    87,
      70,     5,    59,    46,    78,    70,    91,    70,    70,    53,
      62,    91,    82,    16,    17,    18,    47,    49,    50,    51,
      52,    53,    64,    65,    91,    91,    91,    91,    91,    90,
       5,     8,    64,    62,   101,    63,    63,    64,    62,    65,
      72,    91,   103,   104,   105,   106,    90,    91,    64,     5,
      62,    63,    52,    80,     4,     5,    52,     5,    64,     6,
      25,    26,    84,    64,    80,    64,    82,    59,    27,    26,
      87,    27,    62,    88,    63,     5,     6,    76,    64,    64,
      53,    91,    70,    90,    90,    90,    90,    90,    90,    90,
      90,    90,    65,   101,    98,    63,    62,   106,    65,    61,
      61,     5,    22,    23,    24,    35,    72,    81,    91,    90,
      79,    81,    79,    61,    82,    70,    27,    70,    90,    70,
      70,    90,    70,    90,    64,    84,    48,   106,    70,    73,
      82,    59,    59,    91,    78,    65,    52,    78,    52,    26,
      70,    84,    65,    84,    62,    62,    14,    70,    27,    90,
      63,    63,    70,    83,    83,    81,    81,     6,    84,    27,
      27,    90,    90,    27,    27,    64,    84,    64,    64,    78,
      78,    61,    64,    62,    64,    27,    70,    70,    27,    70,
      90,    70,    84,    84,    70,    64,    27,    27,    27,    63,
      70,    27
};

/* YYR1[RULE-NUM] -- Symbol kind of the left-hand side of rule RULE-NUM.  */
static const yytype_int8 yyr1[] =
{
       0,    68,    69,    70,    70,    70,    70,    70,    71,    71,
      71,    71,    71,    71,    72,    72,    72,    72,    72,    73,
      73,    74,    74,    75,    75,    75,    75,    75,    75,    75,
      75,    75,    75,    75,    75,    75,    75,    75,    75,    75,
      75,    75,    75,    75,    75,    75,    75,    75,    75,    76,
      76,    77,    77,    78,    78,    79,    79,    80,    80,    81,
      81,    81,    81,    81,    81,    82,    83,    83,    84,    84,
      84,    85,    85,    86,    86,    86,    87,    87,    88,    88,
      88,    89,    89,    89,    90,    90,    90,    90,    90,    90,
      90,    90,    90,    90,    91,    91,    91,    91,    91,    91,
      91,    91,    91,    92,    92,    92,    92,    93,    93,    93,
      93,    94,    94,    94,    94,    94,    94,    94,    94,    94,
      94,    94,    95,    95,    95,    96,    96,    97,    97,    98,
      98,    99,    99,   100,   100,   100,   101,   101,   102,   102,
     103,   104,   104,   104,   105,   105,   105,   106,   106,   106
};

/* YYR2[RULE-NUM] -- Number of symbols on the right-hand side of rule RULE-NUM.  */
static const yytype_int8 yyr2[] =
{
       0,     2,     1,     0,     2,     2,     2,     2,     1,     1,
       1,     1,     1,     1,     4,     4,     7,     4,     7,     1,
       1,     3,     3,     6,     6,     8,     8,     2,     5,    11,
       7,     7,     4,    10,    12,     4,     1,     7,     7,     2,
       3,     4,     2,     2,     2,     4,     2,     4,     4,     1,
       1,     1,     2,     0,     1,     0,     4,     1,     1,     1,
       1,     5,     7,     7,     2,     3,     1,     4,     0,     2,
       4,     0,     1,     1,     2,     3,     3,     7,     0,     1,
       2,     1,     3,     2,     5,     3,     3,     3,     3,     3,
       3,     3,     3,     1,     3,     3,     3,     3,     2,     2,
       2,     1,     1,     2,     2,     3,     3,     1,     3,     3,
       4,     1,     1,     1,     4,     4,     3,     7,     3,     4,
       2,     3,     1,     3,     2,     0,     1,     1,     3,     1,
       1,     0,     1,     1,     3,     2,     1,     1,     3,     4,
       3,     0,     1,     2,     1,     3,     2,     1,     1,     1
};


enum { YYENOMEM = -2 };

#define yyerrok         (yyerrstatus = 0)
#define yyclearin       (yychar = TOK_YYEMPTY)

#define YYACCEPT        goto yyacceptlab
#define YYABORT         goto yyabortlab
#define YYERROR         goto yyerrorlab
#define YYNOMEM         goto yyexhaustedlab


#define YYRECOVERING()  (!!yyerrstatus)

#define YYBACKUP(Token, Value)                                    \
  do                                                              \
    if (yychar == TOK_YYEMPTY)                                        \
      {                                                           \
        yychar = (Token);                                         \
        yylval = (Value);                                         \
        YYPOPSTACK (yylen);                                       \
        yystate = *yyssp;                                         \
        YY_LAC_DISCARD ("YYBACKUP");                              \
        goto yybackup;                                            \
      }                                                           \
    else                                                          \
      {                                                           \
        yyerror (&yylloc, scanner, P, YY_("syntax error: cannot back up")); \
        YYERROR;                                                  \
      }                                                           \
  while (0)

/* Backward compatibility with an undocumented macro.
   Use TOK_YYerror or TOK_YYUNDEF. */
#define YYERRCODE TOK_YYUNDEF

/* YYLLOC_DEFAULT -- Set CURRENT to span from RHS[1] to RHS[N].
   If N is 0, then set CURRENT to the empty location which ends
   the previous symbol: RHS[0] (always defined).  */

#ifndef YYLLOC_DEFAULT
# define YYLLOC_DEFAULT(Current, Rhs, N)                                \
    do                                                                  \
      if (N)                                                            \
        {                                                               \
          (Current).first_line   = YYRHSLOC (Rhs, 1).first_line;        \
          (Current).first_column = YYRHSLOC (Rhs, 1).first_column;      \
          (Current).last_line    = YYRHSLOC (Rhs, N).last_line;         \
          (Current).last_column  = YYRHSLOC (Rhs, N).last_column;       \
        }                                                               \
      else                                                              \
        {                                                               \
          (Current).first_line   = (Current).last_line   =              \
            YYRHSLOC (Rhs, 0).last_line;                                \
          (Current).first_column = (Current).last_column =              \
            YYRHSLOC (Rhs, 0).last_column;                              \
        }                                                               \
    while (0)
#endif

#define YYRHSLOC(Rhs, K) ((Rhs)[K])


/* Enable debugging if requested.  */
#if YYDEBUG

# ifndef YYFPRINTF
#  include <stdio.h> /* INFRINGES ON USER NAME SPACE */
#  define YYFPRINTF fprintf
# endif

# define YYDPRINTF(Args)                        \
do {                                            \
  if (yydebug)                                  \
    YYFPRINTF Args;                             \
} while (0)


/* YYLOCATION_PRINT -- Print the location on the stream.
   This macro was not mandated originally: define only if we know
   we won't break user code: when these are the locations we know.  */

# ifndef YYLOCATION_PRINT

#  if defined YY_LOCATION_PRINT

   /* Temporary convenience wrapper in case some people defined the
      undocumented and private YY_LOCATION_PRINT macros.  */
#   define YYLOCATION_PRINT(File, Loc)  YY_LOCATION_PRINT(File, *(Loc))

#  elif defined YYLTYPE_IS_TRIVIAL && YYLTYPE_IS_TRIVIAL

/* Print *YYLOCP on YYO.  Private, do not rely on its existence. */

YY_ATTRIBUTE_UNUSED
static int
yy_location_print_ (FILE *yyo, YYLTYPE const * const yylocp)
{
  int res = 0;
  int end_col = 0 != yylocp->last_column ? yylocp->last_column - 1 : 0;
  if (0 <= yylocp->first_line)
    {
      res += YYFPRINTF (yyo, "%d", yylocp->first_line);
      if (0 <= yylocp->first_column)
        res += YYFPRINTF (yyo, ".%d", yylocp->first_column);
    }
  if (0 <= yylocp->last_line)
    {
      if (yylocp->first_line < yylocp->last_line)
        {
          res += YYFPRINTF (yyo, "-%d", yylocp->last_line);
          if (0 <= end_col)
            res += YYFPRINTF (yyo, ".%d", end_col);
        }
      else if (0 <= end_col && yylocp->first_column < end_col)
        res += YYFPRINTF (yyo, "-%d", end_col);
    }
  return res;
}

#   define YYLOCATION_PRINT  yy_location_print_

    /* Temporary convenience wrapper in case some people defined the
       undocumented and private YY_LOCATION_PRINT macros.  */
#   define YY_LOCATION_PRINT(File, Loc)  YYLOCATION_PRINT(File, &(Loc))

#  else

#   define YYLOCATION_PRINT(File, Loc) ((void) 0)
    /* Temporary convenience wrapper in case some people defined the
       undocumented and private YY_LOCATION_PRINT macros.  */
#   define YY_LOCATION_PRINT  YYLOCATION_PRINT

#  endif
# endif /* !defined YYLOCATION_PRINT */


# define YY_SYMBOL_PRINT(Title, Kind, Value, Location)                    \
do {                                                                      \
  if (yydebug)                                                            \
    {                                                                     \
      YYFPRINTF (stderr, "%s ", Title);                                   \
      yy_symbol_print (stderr,                                            \
                  Kind, Value, Location, scanner, P); \
      YYFPRINTF (stderr, "\n");                                           \
    }                                                                     \
} while (0)


/*-----------------------------------.
| Print this symbol's value on YYO.  |
`-----------------------------------*/

static void
yy_symbol_value_print (FILE *yyo,
                       yysymbol_kind_t yykind, YYSTYPE const * const yyvaluep, YYLTYPE const * const yylocationp, void *scanner, struct cs_parser *P)
{
  FILE *yyoutput = yyo;
  YY_USE (yyoutput);
  YY_USE (yylocationp);
  YY_USE (scanner);
  YY_USE (P);
  if (!yyvaluep)
    return;
  YY_IGNORE_MAYBE_UNINITIALIZED_BEGIN
  YY_USE (yykind);
  YY_IGNORE_MAYBE_UNINITIALIZED_END
}


/*---------------------------.
| Print this symbol on YYO.  |
`---------------------------*/

static void
yy_symbol_print (FILE *yyo,
                 yysymbol_kind_t yykind, YYSTYPE const * const yyvaluep, YYLTYPE const * const yylocationp, void *scanner, struct cs_parser *P)
{
  YYFPRINTF (yyo, "%s %s (",
             yykind < YYNTOKENS ? "token" : "nterm", yysymbol_name (yykind));

  YYLOCATION_PRINT (yyo, yylocationp);
  YYFPRINTF (yyo, ": ");
  yy_symbol_value_print (yyo, yykind, yyvaluep, yylocationp, scanner, P);
  YYFPRINTF (yyo, ")");
}

/*------------------------------------------------------------------.
| yy_stack_print -- Print the state stack from its BOTTOM up to its |
| TOP (included).                                                   |
`------------------------------------------------------------------*/

static void
yy_stack_print (yy_state_t *yybottom, yy_state_t *yytop)
{
  YYFPRINTF (stderr, "Stack now");
  for (; yybottom <= yytop; yybottom++)
    {
      int yybot = *yybottom;
      YYFPRINTF (stderr, " %d", yybot);
    }
  YYFPRINTF (stderr, "\n");
}

# define YY_STACK_PRINT(Bottom, Top)                            \
do {                                                            \
  if (yydebug)                                                  \
    yy_stack_print ((Bottom), (Top));                           \
} while (0)


/*------------------------------------------------.
| Report that the YYRULE is going to be reduced.  |
`------------------------------------------------*/

static void
yy_reduce_print (yy_state_t *yyssp, YYSTYPE *yyvsp, YYLTYPE *yylsp,
                 int yyrule, void *scanner, struct cs_parser *P)
{
  int yylno = yyrline[yyrule];
  int yynrhs = yyr2[yyrule];
  int yyi;
  YYFPRINTF (stderr, "Reducing stack by rule %d (line %d):\n",
             yyrule - 1, yylno);
  /* The symbols being reduced.  */
  for (yyi = 0; yyi < yynrhs; yyi++)
    {
      YYFPRINTF (stderr, "   $%d = ", yyi + 1);
      yy_symbol_print (stderr,
                       YY_ACCESSING_SYMBOL (+yyssp[yyi + 1 - yynrhs]),
                       &yyvsp[(yyi + 1) - (yynrhs)],
                       &(yylsp[(yyi + 1) - (yynrhs)]), scanner, P);
      YYFPRINTF (stderr, "\n");
    }
}

# define YY_REDUCE_PRINT(Rule)          \
do {                                    \
  if (yydebug)                          \
    yy_reduce_print (yyssp, yyvsp, yylsp, Rule, scanner, P); \
} while (0)

/* Nonzero means print parse trace.  It is left uninitialized so that
   multiple parsers can coexist.  */
int yydebug;
#else /* !YYDEBUG */
# define YYDPRINTF(Args) ((void) 0)
# define YY_SYMBOL_PRINT(Title, Kind, Value, Location)
# define YY_STACK_PRINT(Bottom, Top)
# define YY_REDUCE_PRINT(Rule)
#endif /* !YYDEBUG */


/* YYINITDEPTH -- initial size of the parser's stacks.  */
#ifndef YYINITDEPTH
# define YYINITDEPTH 200
#endif

/* YYMAXDEPTH -- maximum size the stacks can grow to (effective only
   if the built-in stack extension method is used).

   Do not make this value too large; the results are undefined if
   YYSTACK_ALLOC_MAXIMUM < YYSTACK_BYTES (YYMAXDEPTH)
   evaluated with infinite-precision integer arithmetic.  */

#ifndef YYMAXDEPTH
# define YYMAXDEPTH 10000
#endif


/* Given a state stack such that *YYBOTTOM is its bottom, such that
   *YYTOP is either its top or is YYTOP_EMPTY to indicate an empty
   stack, and such that *YYCAPACITY is the maximum number of elements it
   can hold without a reallocation, make sure there is enough room to
   store YYADD more elements.  If not, allocate a new stack using
   YYSTACK_ALLOC, copy the existing elements, and adjust *YYBOTTOM,
   *YYTOP, and *YYCAPACITY to reflect the new capacity and memory
   location.  If *YYBOTTOM != YYBOTTOM_NO_FREE, then free the old stack
   using YYSTACK_FREE.  Return 0 if successful or if no reallocation is
   required.  Return YYENOMEM if memory is exhausted.  */
static int
yy_lac_stack_realloc (YYPTRDIFF_T *yycapacity, YYPTRDIFF_T yyadd,
#if YYDEBUG
                      char const *yydebug_prefix,
                      char const *yydebug_suffix,
#endif
                      yy_state_t **yybottom,
                      yy_state_t *yybottom_no_free,
                      yy_state_t **yytop, yy_state_t *yytop_empty)
{
  YYPTRDIFF_T yysize_old =
    *yytop == yytop_empty ? 0 : *yytop - *yybottom + 1;
  YYPTRDIFF_T yysize_new = yysize_old + yyadd;
  if (*yycapacity < yysize_new)
    {
      YYPTRDIFF_T yyalloc = 2 * yysize_new;
      yy_state_t *yybottom_new;
      /* Use YYMAXDEPTH for maximum stack size given that the stack
         should never need to grow larger than the main state stack
         needs to grow without LAC.  */
      if (YYMAXDEPTH < yysize_new)
        {
          YYDPRINTF ((stderr, "%smax size exceeded%s", yydebug_prefix,
                      yydebug_suffix));
          return YYENOMEM;
        }
      if (YYMAXDEPTH < yyalloc)
        yyalloc = YYMAXDEPTH;
      yybottom_new =
        YY_CAST (yy_state_t *,
                 YYSTACK_ALLOC (YY_CAST (YYSIZE_T,
                                         yyalloc * YYSIZEOF (*yybottom_new))));
      if (!yybottom_new)
        {
          YYDPRINTF ((stderr, "%srealloc failed%s", yydebug_prefix,
                      yydebug_suffix));
          return YYENOMEM;
        }
      if (*yytop != yytop_empty)
        {
          YYCOPY (yybottom_new, *yybottom, yysize_old);
          *yytop = yybottom_new + (yysize_old - 1);
        }
      if (*yybottom != yybottom_no_free)
        YYSTACK_FREE (*yybottom);
      *yybottom = yybottom_new;
      *yycapacity = yyalloc;
    }
  return 0;
}

/* Establish the initial context for the current lookahead if no initial
   context is currently established.

   We define a context as a snapshot of the parser stacks.  We define
   the initial context for a lookahead as the context in which the
   parser initially examines that lookahead in order to select a
   syntactic action.  Thus, if the lookahead eventually proves
   syntactically unacceptable (possibly in a later context reached via a
   series of reductions), the initial context can be used to determine
   the exact set of tokens that would be syntactically acceptable in the
   lookahead's place.  Moreover, it is the context after which any
   further semantic actions would be erroneous because they would be
   determined by a syntactically unacceptable token.

   YY_LAC_ESTABLISH should be invoked when a reduction is about to be
   performed in an inconsistent state (which, for the purposes of LAC,
   includes consistent states that don't know they're consistent because
   their default reductions have been disabled).  Iff there is a
   lookahead token, it should also be invoked before reporting a syntax
   error.  This latter case is for the sake of the debugging output.

   For parse.lac=full, the implementation of YY_LAC_ESTABLISH is as
   follows.  If no initial context is currently established for the
   current lookahead, then check if that lookahead can eventually be
   shifted if syntactic actions continue from the current context.
   Report a syntax error if it cannot.  */
#define YY_LAC_ESTABLISH                                                \
do {                                                                    \
  if (!yy_lac_established)                                              \
    {                                                                   \
      YYDPRINTF ((stderr,                                               \
                  "LAC: initial context established for %s\n",          \
                  yysymbol_name (yytoken)));                            \
      yy_lac_established = 1;                                           \
      switch (yy_lac (yyesa, &yyes, &yyes_capacity, yyssp, yytoken))    \
        {                                                               \
        case YYENOMEM:                                                  \
          YYNOMEM;                                                      \
        case 1:                                                         \
          goto yyerrlab;                                                \
        }                                                               \
    }                                                                   \
} while (0)

/* Discard any previous initial lookahead context because of Event,
   which may be a lookahead change or an invalidation of the currently
   established initial context for the current lookahead.

   The most common example of a lookahead change is a shift.  An example
   of both cases is syntax error recovery.  That is, a syntax error
   occurs when the lookahead is syntactically erroneous for the
   currently established initial context, so error recovery manipulates
   the parser stacks to try to find a new initial context in which the
   current lookahead is syntactically acceptable.  If it fails to find
   such a context, it discards the lookahead.  */
#if YYDEBUG
# define YY_LAC_DISCARD(Event)                                           \
do {                                                                     \
  if (yy_lac_established)                                                \
    {                                                                    \
      YYDPRINTF ((stderr, "LAC: initial context discarded due to "       \
                  Event "\n"));                                          \
      yy_lac_established = 0;                                            \
    }                                                                    \
} while (0)
#else
# define YY_LAC_DISCARD(Event) yy_lac_established = 0
#endif

/* Given the stack whose top is *YYSSP, return 0 iff YYTOKEN can
   eventually (after perhaps some reductions) be shifted, return 1 if
   not, or return YYENOMEM if memory is exhausted.  As preconditions and
   postconditions: *YYES_CAPACITY is the allocated size of the array to
   which *YYES points, and either *YYES = YYESA or *YYES points to an
   array allocated with YYSTACK_ALLOC.  yy_lac may overwrite the
   contents of either array, alter *YYES and *YYES_CAPACITY, and free
   any old *YYES other than YYESA.  */
static int
yy_lac (yy_state_t *yyesa, yy_state_t **yyes,
        YYPTRDIFF_T *yyes_capacity, yy_state_t *yyssp, yysymbol_kind_t yytoken)
{
  yy_state_t *yyes_prev = yyssp;
  yy_state_t *yyesp = yyes_prev;
  /* Reduce until we encounter a shift and thereby accept the token.  */
  YYDPRINTF ((stderr, "LAC: checking lookahead %s:", yysymbol_name (yytoken)));
  if (yytoken == YYSYMBOL_YYUNDEF)
    {
      YYDPRINTF ((stderr, " Always Err\n"));
      return 1;
    }
  while (1)
    {
      int yyrule = yypact[+*yyesp];
      if (yypact_value_is_default (yyrule)
          || (yyrule += yytoken) < 0 || YYLAST < yyrule
          || yycheck[yyrule] != yytoken)
        {
          /* Use the default action.  */
          yyrule = yydefact[+*yyesp];
          if (yyrule == 0)
            {
              YYDPRINTF ((stderr, " Err\n"));
              return 1;
            }
        }
      else
        {
          /* Use the action from yytable.  */
          yyrule = yytable[yyrule];
          if (yytable_value_is_error (yyrule))
            {
              YYDPRINTF ((stderr, " Err\n"));
              return 1;
            }
          if (0 < yyrule)
            {
              YYDPRINTF ((stderr, " S%d\n", yyrule));
              return 0;
            }
          yyrule = -yyrule;
        }
      /* By now we know we have to simulate a reduce.  */
      YYDPRINTF ((stderr, " R%d", yyrule - 1));
      {
        /* Pop the corresponding number of values from the stack.  */
        YYPTRDIFF_T yylen = yyr2[yyrule];
        /* First pop from the LAC stack as many tokens as possible.  */
        if (yyesp != yyes_prev)
          {
            YYPTRDIFF_T yysize = yyesp - *yyes + 1;
            if (yylen < yysize)
              {
                yyesp -= yylen;
                yylen = 0;
              }
            else
              {
                yyesp = yyes_prev;
                yylen -= yysize;
              }
          }
        /* Only afterwards look at the main stack.  */
        if (yylen)
          yyesp = yyes_prev -= yylen;
      }
      /* Push the resulting state of the reduction.  */
      {
        yy_state_fast_t yystate;
        {
          const int yylhs = yyr1[yyrule] - YYNTOKENS;
          const int yyi = yypgoto[yylhs] + *yyesp;
          yystate = (0 <= yyi && yyi <= YYLAST && yycheck[yyi] == *yyesp
                     ? yytable[yyi]
                     : yydefgoto[yylhs]);
        }
        if (yyesp == yyes_prev)
          {
            yyesp = *yyes;
            YY_IGNORE_USELESS_CAST_BEGIN
            *yyesp = YY_CAST (yy_state_t, yystate);
            YY_IGNORE_USELESS_CAST_END
          }
        else
          {
            if (yy_lac_stack_realloc (yyes_capacity, 1,
#if YYDEBUG
                                      " (", ")",
#endif
                                      yyes, yyesa, &yyesp, yyes_prev))
              {
                YYDPRINTF ((stderr, "\n"));
                return YYENOMEM;
              }
            YY_IGNORE_USELESS_CAST_BEGIN
            *++yyesp = YY_CAST (yy_state_t, yystate);
            YY_IGNORE_USELESS_CAST_END
          }
        YYDPRINTF ((stderr, " G%d", yystate));
      }
    }
}

/* Context of a parse error.  */
typedef struct
{
  yy_state_t *yyssp;
  yy_state_t *yyesa;
  yy_state_t **yyes;
  YYPTRDIFF_T *yyes_capacity;
  yysymbol_kind_t yytoken;
  YYLTYPE *yylloc;
} yypcontext_t;

/* Put in YYARG at most YYARGN of the expected tokens given the
   current YYCTX, and return the number of tokens stored in YYARG.  If
   YYARG is null, return the number of expected tokens (guaranteed to
   be less than YYNTOKENS).  Return YYENOMEM on memory exhaustion.
   Return 0 if there are more than YYARGN expected tokens, yet fill
   YYARG up to YYARGN. */
static int
yypcontext_expected_tokens (const yypcontext_t *yyctx,
                            yysymbol_kind_t yyarg[], int yyargn)
{
  /* Actual size of YYARG. */
  int yycount = 0;

  int yyx;
  for (yyx = 0; yyx < YYNTOKENS; ++yyx)
    {
      yysymbol_kind_t yysym = YY_CAST (yysymbol_kind_t, yyx);
      if (yysym != YYSYMBOL_YYerror && yysym != YYSYMBOL_YYUNDEF)
        switch (yy_lac (yyctx->yyesa, yyctx->yyes, yyctx->yyes_capacity, yyctx->yyssp, yysym))
          {
          case YYENOMEM:
            return YYENOMEM;
          case 1:
            continue;
          default:
            if (!yyarg)
              ++yycount;
            else if (yycount == yyargn)
              return 0;
            else
              yyarg[yycount++] = yysym;
          }
    }
  if (yyarg && yycount == 0 && 0 < yyargn)
    yyarg[0] = YYSYMBOL_YYEMPTY;
  return yycount;
}




/* The kind of the lookahead of this context.  */
static yysymbol_kind_t
yypcontext_token (const yypcontext_t *yyctx) YY_ATTRIBUTE_UNUSED;

static yysymbol_kind_t
yypcontext_token (const yypcontext_t *yyctx)
{
  return yyctx->yytoken;
}

/* The location of the lookahead of this context.  */
static YYLTYPE *
yypcontext_location (const yypcontext_t *yyctx) YY_ATTRIBUTE_UNUSED;

static YYLTYPE *
yypcontext_location (const yypcontext_t *yyctx)
{
  return yyctx->yylloc;
}

/* User defined function to report a syntax error.  */
static int
yyreport_syntax_error (const yypcontext_t *yyctx, void *scanner, struct cs_parser *P);

/*-----------------------------------------------.
| Release the memory associated to this symbol.  |
`-----------------------------------------------*/

static void
yydestruct (const char *yymsg,
            yysymbol_kind_t yykind, YYSTYPE *yyvaluep, YYLTYPE *yylocationp, void *scanner, struct cs_parser *P)
{
  YY_USE (yyvaluep);
  YY_USE (yylocationp);
  YY_USE (scanner);
  YY_USE (P);
  if (!yymsg)
    yymsg = "Deleting";
  YY_SYMBOL_PRINT (yymsg, yykind, yyvaluep, yylocationp);

  YY_IGNORE_MAYBE_UNINITIALIZED_BEGIN
  YY_USE (yykind);
  YY_IGNORE_MAYBE_UNINITIALIZED_END
}






/*----------.
| yyparse.  |
`----------*/

int
yyparse (void *scanner, struct cs_parser *P)
{
/* Lookahead token kind.  */
int yychar;


/* The semantic value of the lookahead symbol.  */
/* Default value used for initialization, for pacifying older GCCs
   or non-GCC compilers.  */
YY_INITIAL_VALUE (static YYSTYPE yyval_default;)
YYSTYPE yylval YY_INITIAL_VALUE (= yyval_default);

/* Location data for the lookahead symbol.  */
static YYLTYPE yyloc_default
# if defined YYLTYPE_IS_TRIVIAL && YYLTYPE_IS_TRIVIAL
  = { 1, 1, 1, 1 }
# endif
;
YYLTYPE yylloc = yyloc_default;

    /* Number of syntax errors so far.  */
    int yynerrs = 0;

    yy_state_fast_t yystate = 0;
    /* Number of tokens to shift before error messages enabled.  */
    int yyerrstatus = 0;

    /* Refer to the stacks through separate pointers, to allow yyoverflow
       to reallocate them elsewhere.  */

    /* Their size.  */
    YYPTRDIFF_T yystacksize = YYINITDEPTH;

    /* The state stack: array, bottom, top.  */
    yy_state_t yyssa[YYINITDEPTH];
    yy_state_t *yyss = yyssa;
    yy_state_t *yyssp = yyss;

    /* The semantic value stack: array, bottom, top.  */
    YYSTYPE yyvsa[YYINITDEPTH];
    YYSTYPE *yyvs = yyvsa;
    YYSTYPE *yyvsp = yyvs;

    /* The location stack: array, bottom, top.  */
    YYLTYPE yylsa[YYINITDEPTH];
    YYLTYPE *yyls = yylsa;
    YYLTYPE *yylsp = yyls;

    yy_state_t yyesa[20];
    yy_state_t *yyes = yyesa;
    YYPTRDIFF_T yyes_capacity = 20 < YYMAXDEPTH ? 20 : YYMAXDEPTH;

  /* Whether LAC context is established.  A Boolean.  */
  int yy_lac_established = 0;
  int yyn;
  /* The return value of yyparse.  */
  int yyresult;
  /* Lookahead symbol kind.  */
  yysymbol_kind_t yytoken = YYSYMBOL_YYEMPTY;
  /* The variables used to return semantic value and location from the
     action routines.  */
  YYSTYPE yyval;
  YYLTYPE yyloc;

  /* The locations where the error started and ended.  */
  YYLTYPE yyerror_range[3];



#define YYPOPSTACK(N)   (yyvsp -= (N), yyssp -= (N), yylsp -= (N))

  /* The number of symbols on the RHS of the reduced rule.
     Keep to zero when no symbol should be popped.  */
  int yylen = 0;

  YYDPRINTF ((stderr, "Starting parse\n"));

  yychar = TOK_YYEMPTY; /* Cause a token to be read.  */


/* User initialization code.  */
#line 64 "grammar/scene.y"
{ yylloc = (struct cs_span){ P->src, 0, 0 }; }

#line 1938 "build-asan2/scene.tab.c"

  yylsp[0] = yylloc;
  goto yysetstate;


/*------------------------------------------------------------.
| yynewstate -- push a new state, which is found in yystate.  |
`------------------------------------------------------------*/
yynewstate:
  /* In all cases, when you get here, the value and location stacks
     have just been pushed.  So pushing a state here evens the stacks.  */
  yyssp++;


/*--------------------------------------------------------------------.
| yysetstate -- set current state (the top of the stack) to yystate.  |
`--------------------------------------------------------------------*/
yysetstate:
  YYDPRINTF ((stderr, "Entering state %d\n", yystate));
  YY_ASSERT (0 <= yystate && yystate < YYNSTATES);
  YY_IGNORE_USELESS_CAST_BEGIN
  *yyssp = YY_CAST (yy_state_t, yystate);
  YY_IGNORE_USELESS_CAST_END
  YY_STACK_PRINT (yyss, yyssp);

  if (yyss + yystacksize - 1 <= yyssp)
#if !defined yyoverflow && !defined YYSTACK_RELOCATE
    YYNOMEM;
#else
    {
      /* Get the current used size of the three stacks, in elements.  */
      YYPTRDIFF_T yysize = yyssp - yyss + 1;

# if defined yyoverflow
      {
        /* Give user a chance to reallocate the stack.  Use copies of
           these so that the &'s don't force the real ones into
           memory.  */
        yy_state_t *yyss1 = yyss;
        YYSTYPE *yyvs1 = yyvs;
        YYLTYPE *yyls1 = yyls;

        /* Each stack pointer address is followed by the size of the
           data in use in that stack, in bytes.  This used to be a
           conditional around just the two extra args, but that might
           be undefined if yyoverflow is a macro.  */
        yyoverflow (YY_("memory exhausted"),
                    &yyss1, yysize * YYSIZEOF (*yyssp),
                    &yyvs1, yysize * YYSIZEOF (*yyvsp),
                    &yyls1, yysize * YYSIZEOF (*yylsp),
                    &yystacksize);
        yyss = yyss1;
        yyvs = yyvs1;
        yyls = yyls1;
      }
# else /* defined YYSTACK_RELOCATE */
      /* Extend the stack our own way.  */
      if (YYMAXDEPTH <= yystacksize)
        YYNOMEM;
      yystacksize *= 2;
      if (YYMAXDEPTH < yystacksize)
        yystacksize = YYMAXDEPTH;

      {
        yy_state_t *yyss1 = yyss;
        union yyalloc *yyptr =
          YY_CAST (union yyalloc *,
                   YYSTACK_ALLOC (YY_CAST (YYSIZE_T, YYSTACK_BYTES (yystacksize))));
        if (! yyptr)
          YYNOMEM;
        YYSTACK_RELOCATE (yyss_alloc, yyss);
        YYSTACK_RELOCATE (yyvs_alloc, yyvs);
        YYSTACK_RELOCATE (yyls_alloc, yyls);
#  undef YYSTACK_RELOCATE
        if (yyss1 != yyssa)
          YYSTACK_FREE (yyss1);
      }
# endif

      yyssp = yyss + yysize - 1;
      yyvsp = yyvs + yysize - 1;
      yylsp = yyls + yysize - 1;

      YY_IGNORE_USELESS_CAST_BEGIN
      YYDPRINTF ((stderr, "Stack size increased to %ld\n",
                  YY_CAST (long, yystacksize)));
      YY_IGNORE_USELESS_CAST_END

      if (yyss + yystacksize - 1 <= yyssp)
        YYABORT;
    }
#endif /* !defined yyoverflow && !defined YYSTACK_RELOCATE */


  if (yystate == YYFINAL)
    YYACCEPT;

  goto yybackup;


/*-----------.
| yybackup.  |
`-----------*/
yybackup:
  /* Do appropriate processing given the current state.  Read a
     lookahead token if we need one and don't already have one.  */

  /* First try to decide what to do without reference to lookahead token.  */
  yyn = yypact[yystate];
  if (yypact_value_is_default (yyn))
    goto yydefault;

  /* Not known => get a lookahead token if don't already have one.  */

  /* YYCHAR is either empty, or end-of-input, or a valid lookahead.  */
  if (yychar == TOK_YYEMPTY)
    {
      YYDPRINTF ((stderr, "Reading a token\n"));
      yychar = yylex (&yylval, &yylloc, scanner, P);
    }

  if (yychar <= TOK_YYEOF)
    {
      yychar = TOK_YYEOF;
      yytoken = YYSYMBOL_YYEOF;
      YYDPRINTF ((stderr, "Now at end of input.\n"));
    }
  else if (yychar == TOK_YYerror)
    {
      /* The scanner already issued an error message, process directly
         to error recovery.  But do not keep the error token as
         lookahead, it is too special and may lead us to an endless
         loop in error recovery. */
      yychar = TOK_YYUNDEF;
      yytoken = YYSYMBOL_YYerror;
      yyerror_range[1] = yylloc;
      goto yyerrlab1;
    }
  else
    {
      yytoken = YYTRANSLATE (yychar);
      YY_SYMBOL_PRINT ("Next token is", yytoken, &yylval, &yylloc);
    }

  /* If the proper action on seeing token YYTOKEN is to reduce or to
     detect an error, take that action.  */
  yyn += yytoken;
  if (yyn < 0 || YYLAST < yyn || yycheck[yyn] != yytoken)
    {
      YY_LAC_ESTABLISH;
      goto yydefault;
    }
  yyn = yytable[yyn];
  if (yyn <= 0)
    {
      if (yytable_value_is_error (yyn))
        goto yyerrlab;
      yyn = -yyn;
      YY_LAC_ESTABLISH;
      goto yyreduce;
    }

  /* Count tokens shifted since error; after three, turn off error
     status.  */
  if (yyerrstatus)
    yyerrstatus--;

  /* Shift the lookahead token.  */
  YY_SYMBOL_PRINT ("Shifting", yytoken, &yylval, &yylloc);
  yystate = yyn;
  YY_IGNORE_MAYBE_UNINITIALIZED_BEGIN
  *++yyvsp = yylval;
  YY_IGNORE_MAYBE_UNINITIALIZED_END
  *++yylsp = yylloc;

  /* Discard the shifted token.  */
  yychar = TOK_YYEMPTY;
  YY_LAC_DISCARD ("shift");
  goto yynewstate;


/*-----------------------------------------------------------.
| yydefault -- do the default action for the current state.  |
`-----------------------------------------------------------*/
yydefault:
  yyn = yydefact[yystate];
  if (yyn == 0)
    goto yyerrlab;
  goto yyreduce;


/*-----------------------------.
| yyreduce -- do a reduction.  |
`-----------------------------*/
yyreduce:
  /* yyn is the number of a rule to reduce with.  */
  yylen = yyr2[yyn];

  /* If YYLEN is nonzero, implement the default value of the action:
     '$$ = $1'.

     Otherwise, the following line sets YYVAL to garbage.
     This behavior is undocumented and Bison
     users should not rely upon it.  Assigning to YYVAL
     unconditionally makes the parser a bit smaller, and it avoids a
     GCC warning that YYVAL may be used uninitialized.  */
  yyval = yyvsp[1-yylen];

  /* Default location. */
  YYLLOC_DEFAULT (yyloc, (yylsp - yylen), yylen);
  yyerror_range[1] = yyloc;
  YY_REDUCE_PRINT (yyn);
  {
    int yychar_backup = yychar;
    switch (yyn)
      {
  case 2: /* file: items  */
#line 114 "grammar/scene.y"
                                                { P->items = (yyvsp[0].TOK_items); }
#line 2158 "build-asan2/scene.tab.c"
    break;

  case 3: /* items: %empty  */
#line 118 "grammar/scene.y"
                                                { (yyval.TOK_items) = ast_list_new(P); }
#line 2164 "build-asan2/scene.tab.c"
    break;

  case 4: /* items: items item  */
#line 119 "grammar/scene.y"
                                                { (yyval.TOK_items) = ast_list_append(P, (yyvsp[-1].TOK_items), (yyvsp[0].TOK_item)); }
#line 2170 "build-asan2/scene.tab.c"
    break;

  case 5: /* items: items ','  */
#line 120 "grammar/scene.y"
                                                { (yyval.TOK_items) = (yyvsp[-1].TOK_items); }
#line 2176 "build-asan2/scene.tab.c"
    break;

  case 6: /* items: items ';'  */
#line 121 "grammar/scene.y"
                                                { (yyval.TOK_items) = (yyvsp[-1].TOK_items); }
#line 2182 "build-asan2/scene.tab.c"
    break;

  case 7: /* items: items error  */
#line 122 "grammar/scene.y"
                                                { (yyval.TOK_items) = ast_error_item(P, (yyvsp[-1].TOK_items), (yylsp[0])); }
#line 2188 "build-asan2/scene.tab.c"
    break;

  case 9: /* item: "keyword"  */
#line 127 "grammar/scene.y"
                                                { (yyval.TOK_item) = ast_keyword(P, (yyloc), (yyvsp[0].TOK_KEYWORD)); }
#line 2194 "build-asan2/scene.tab.c"
    break;

  case 10: /* item: "colour component"  */
#line 128 "grammar/scene.y"
                                                { (yyval.TOK_item) = ast_keyword(P, (yyloc), (yyvsp[0].TOK_COMPONENT)); }
#line 2200 "build-asan2/scene.tab.c"
    break;

  case 14: /* block: "keyword" '{' items '}'  */
#line 135 "grammar/scene.y"
                                                { (yyval.TOK_block) = ast_block(P, (yyloc), (yyvsp[-3].TOK_KEYWORD), (yyvsp[-1].TOK_items)); }
#line 2206 "build-asan2/scene.tab.c"
    break;

  case 15: /* block: "identifier" '{' items '}'  */
#line 136 "grammar/scene.y"
                                                { (yyval.TOK_block) = ast_unknown_block(P, (yylsp[-3]), (yyvsp[-3].TOK_IDENT)); }
#line 2212 "build-asan2/scene.tab.c"
    break;

  case 16: /* block: "'function'" "number" ',' arith '{' items '}'  */
#line 139 "grammar/scene.y"
                { (yyval.TOK_block) = ast_function_image(P, (yyloc), ast_number(P, (yylsp[-5]), (yyvsp[-5].TOK_NUMBER)), (yyvsp[-3].TOK_arith), (yyvsp[-1].TOK_items)); }
#line 2218 "build-asan2/scene.tab.c"
    break;

  case 17: /* block: "'function'" '{' fbody '}'  */
#line 140 "grammar/scene.y"
                                                { (yyval.TOK_block) = ast_function(P, (yyloc), NULL, (yyvsp[-1].TOK_fbody)); }
#line 2224 "build-asan2/scene.tab.c"
    break;

  case 18: /* block: "'function'" '(' params ')' '{' fbody '}'  */
#line 141 "grammar/scene.y"
                                                { (yyval.TOK_block) = ast_function(P, (yyloc), (yyvsp[-4].TOK_params), (yyvsp[-1].TOK_fbody)); }
#line 2230 "build-asan2/scene.tab.c"
    break;

  case 21: /* bracket: '[' items ']'  */
#line 153 "grammar/scene.y"
                                                { (yyval.TOK_bracket) = ast_bracket(P, (yyloc), (yyvsp[-1].TOK_items)); }
#line 2236 "build-asan2/scene.tab.c"
    break;

  case 22: /* bracket: "'['" items ']'  */
#line 154 "grammar/scene.y"
                                                { (yyval.TOK_bracket) = ast_bracket(P, (yyloc), (yyvsp[-1].TOK_items)); }
#line 2242 "build-asan2/scene.tab.c"
    break;

  case 23: /* directive: "'#declare'" "identifier" indices '=' value opt_semi  */
#line 160 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_declare(P, (yyloc), false, (yyvsp[-4].TOK_IDENT), (yyvsp[-3].TOK_indices), (yyvsp[-1].TOK_value)); }
#line 2248 "build-asan2/scene.tab.c"
    break;

  case 24: /* directive: "'#local'" "identifier" indices '=' value opt_semi  */
#line 162 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_declare(P, (yyloc), true, (yyvsp[-4].TOK_IDENT), (yyvsp[-3].TOK_indices), (yyvsp[-1].TOK_value)); }
#line 2254 "build-asan2/scene.tab.c"
    break;

  case 25: /* directive: "'#declare'" "'deprecated'" deprecation "identifier" indices '=' value opt_semi  */
#line 164 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_deprecated(P, (yyloc), false, (yyvsp[-5].TOK_deprecation), (yyvsp[-4].TOK_IDENT), (yyvsp[-3].TOK_indices), (yyvsp[-1].TOK_value)); }
#line 2260 "build-asan2/scene.tab.c"
    break;

  case 26: /* directive: "'#local'" "'deprecated'" deprecation "identifier" indices '=' value opt_semi  */
#line 166 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_deprecated(P, (yyloc), true, (yyvsp[-5].TOK_deprecation), (yyvsp[-4].TOK_IDENT), (yyvsp[-3].TOK_indices), (yyvsp[-1].TOK_value)); }
#line 2266 "build-asan2/scene.tab.c"
    break;

  case 27: /* directive: "'#undef'" "identifier"  */
#line 167 "grammar/scene.y"
                                                { (yyval.TOK_directive) = ast_undef(P, (yyloc), (yyvsp[0].TOK_IDENT)); }
#line 2272 "build-asan2/scene.tab.c"
    break;

  case 28: /* directive: "'#if'" cond items else_part "'#end'"  */
#line 168 "grammar/scene.y"
                                                { (yyval.TOK_directive) = ast_if(P, (yyloc), (yyvsp[-3].TOK_cond), (yyvsp[-2].TOK_items), (yyvsp[-1].TOK_else_part)); }
#line 2278 "build-asan2/scene.tab.c"
    break;

  case 29: /* directive: "'#if'" cond items "keyword" '{' "'#else'" "keyword" '{' "'#end'" items '}'  */
#line 173 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_if_split(P, (yyloc), (yyvsp[-9].TOK_cond), (yyvsp[-8].TOK_items), (yylsp[-7]), (yyvsp[-7].TOK_KEYWORD), (yylsp[-4]), (yyvsp[-4].TOK_KEYWORD), (yyvsp[-1].TOK_items)); }
#line 2284 "build-asan2/scene.tab.c"
    break;

  case 30: /* directive: "'#ifdef'" '(' name_ref ')' items else_part "'#end'"  */
#line 175 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_ifdef(P, (yyloc), false, (yyvsp[-4].TOK_name_ref), (yyvsp[-2].TOK_items), (yyvsp[-1].TOK_else_part)); }
#line 2290 "build-asan2/scene.tab.c"
    break;

  case 31: /* directive: "'#ifndef'" '(' name_ref ')' items else_part "'#end'"  */
#line 177 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_ifdef(P, (yyloc), true, (yyvsp[-4].TOK_name_ref), (yyvsp[-2].TOK_items), (yyvsp[-1].TOK_else_part)); }
#line 2296 "build-asan2/scene.tab.c"
    break;

  case 32: /* directive: "'#while'" cond items "'#end'"  */
#line 178 "grammar/scene.y"
                                                { (yyval.TOK_directive) = ast_while(P, (yyloc), (yyvsp[-2].TOK_cond), (yyvsp[-1].TOK_items)); }
#line 2302 "build-asan2/scene.tab.c"
    break;

  case 33: /* directive: "'#for'" '(' "identifier" ',' expr ',' expr ')' items "'#end'"  */
#line 180 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_for(P, (yyloc), (yyvsp[-7].TOK_IDENT), (yyvsp[-5].TOK_expr), (yyvsp[-3].TOK_expr), NULL, (yyvsp[-1].TOK_items)); }
#line 2308 "build-asan2/scene.tab.c"
    break;

  case 34: /* directive: "'#for'" '(' "identifier" ',' expr ',' expr ',' expr ')' items "'#end'"  */
#line 182 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_for(P, (yyloc), (yyvsp[-9].TOK_IDENT), (yyvsp[-7].TOK_expr), (yyvsp[-5].TOK_expr), (yyvsp[-3].TOK_expr), (yyvsp[-1].TOK_items)); }
#line 2314 "build-asan2/scene.tab.c"
    break;

  case 35: /* directive: "'#switch'" cond clauses "'#end'"  */
#line 183 "grammar/scene.y"
                                                { (yyval.TOK_directive) = ast_switch(P, (yyloc), (yyvsp[-2].TOK_cond), (yyvsp[-1].TOK_clauses), NULL); }
#line 2320 "build-asan2/scene.tab.c"
    break;

  case 36: /* directive: "'#break'"  */
#line 184 "grammar/scene.y"
                                                { (yyval.TOK_directive) = ast_break(P, (yyloc)); }
#line 2326 "build-asan2/scene.tab.c"
    break;

  case 37: /* directive: "'#macro'" "identifier" '(' params ')' items "'#end'"  */
#line 186 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_macro(P, (yyloc), (yyvsp[-5].TOK_IDENT), (yyvsp[-3].TOK_params), (yyvsp[-1].TOK_items)); }
#line 2332 "build-asan2/scene.tab.c"
    break;

  case 38: /* directive: "'#macro'" "identifier" '(' params ')' "macro body" "'#end'"  */
#line 188 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_macro_tokens(P, (yyloc), (yyvsp[-5].TOK_IDENT), (yyvsp[-3].TOK_params), (yylsp[-1])); }
#line 2338 "build-asan2/scene.tab.c"
    break;

  case 39: /* directive: "'#include'" arith  */
#line 190 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_directive(P, (yyloc), AST_INCLUDE, (yyvsp[0].TOK_arith)); }
#line 2344 "build-asan2/scene.tab.c"
    break;

  case 40: /* directive: "'#version'" arith opt_semi  */
#line 192 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_directive(P, (yyloc), AST_VERSION, (yyvsp[-1].TOK_arith)); }
#line 2350 "build-asan2/scene.tab.c"
    break;

  case 41: /* directive: "'#default'" '{' items '}'  */
#line 193 "grammar/scene.y"
                                                { (yyval.TOK_directive) = ast_default(P, (yyloc), (yyvsp[-1].TOK_items)); }
#line 2356 "build-asan2/scene.tab.c"
    break;

  case 42: /* directive: "'#debug'" arith  */
#line 194 "grammar/scene.y"
                                                        { (yyval.TOK_directive) = ast_message(P, (yyloc), MSG_DEBUG, (yyvsp[0].TOK_arith)); }
#line 2362 "build-asan2/scene.tab.c"
    break;

  case 43: /* directive: "'#warning'" arith  */
#line 195 "grammar/scene.y"
                                                { (yyval.TOK_directive) = ast_message(P, (yyloc), MSG_WARNING, (yyvsp[0].TOK_arith)); }
#line 2368 "build-asan2/scene.tab.c"
    break;

  case 44: /* directive: "'#error'" arith  */
#line 196 "grammar/scene.y"
                                                        { (yyval.TOK_directive) = ast_message(P, (yyloc), MSG_ERROR, (yyvsp[0].TOK_arith)); }
#line 2374 "build-asan2/scene.tab.c"
    break;

  case 45: /* directive: "'#fopen'" "identifier" arith word  */
#line 200 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_file(P, (yyloc), KW_DIR_FOPEN, (yyvsp[-2].TOK_IDENT), (yyvsp[-1].TOK_arith), ast_string(P, (yylsp[0]), (yyvsp[0].TOK_word)), NULL); }
#line 2380 "build-asan2/scene.tab.c"
    break;

  case 46: /* directive: "'#fclose'" "identifier"  */
#line 202 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_file(P, (yyloc), KW_DIR_FCLOSE, (yyvsp[0].TOK_IDENT), NULL, NULL, NULL); }
#line 2386 "build-asan2/scene.tab.c"
    break;

  case 47: /* directive: "'#read'" '(' items ')'  */
#line 204 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_file(P, (yyloc), KW_DIR_READ, NULL, NULL, NULL, (yyvsp[-1].TOK_items)); }
#line 2392 "build-asan2/scene.tab.c"
    break;

  case 48: /* directive: "'#write'" '(' items ')'  */
#line 206 "grammar/scene.y"
                { (yyval.TOK_directive) = ast_file(P, (yyloc), KW_DIR_WRITE, NULL, NULL, NULL, (yyvsp[-1].TOK_items)); }
#line 2398 "build-asan2/scene.tab.c"
    break;

  case 49: /* word: "identifier"  */
#line 211 "grammar/scene.y"
                                                { (yyval.TOK_word) = (yyvsp[0].TOK_IDENT); }
#line 2404 "build-asan2/scene.tab.c"
    break;

  case 50: /* word: "keyword"  */
#line 212 "grammar/scene.y"
                                                { (yyval.TOK_word) = kw_name((yyvsp[0].TOK_KEYWORD)); }
#line 2410 "build-asan2/scene.tab.c"
    break;

  case 51: /* deprecation: "string"  */
#line 217 "grammar/scene.y"
                                                { (yyval.TOK_deprecation) = ast_string(P, (yyloc), (yyvsp[0].TOK_STRING)); }
#line 2416 "build-asan2/scene.tab.c"
    break;

  case 52: /* deprecation: "keyword" "string"  */
#line 218 "grammar/scene.y"
                                                { (yyval.TOK_deprecation) = ast_once(P, (yylsp[-1]), (yyvsp[-1].TOK_KEYWORD), ast_string(P, (yylsp[0]), (yyvsp[0].TOK_STRING))); }
#line 2422 "build-asan2/scene.tab.c"
    break;

  case 55: /* indices: %empty  */
#line 227 "grammar/scene.y"
                                                { (yyval.TOK_indices) = NULL; }
#line 2428 "build-asan2/scene.tab.c"
    break;

  case 56: /* indices: indices lbracket expr ']'  */
#line 228 "grammar/scene.y"
                                                { (yyval.TOK_indices) = ast_list_append(P, (yyvsp[-3].TOK_indices), (yyvsp[-1].TOK_expr)); }
#line 2434 "build-asan2/scene.tab.c"
    break;

  case 61: /* value: "'#if'" cond items else_part "'#end'"  */
#line 242 "grammar/scene.y"
                                                { (yyval.TOK_value) = ast_if(P, (yyloc), (yyvsp[-3].TOK_cond), (yyvsp[-2].TOK_items), (yyvsp[-1].TOK_else_part)); }
#line 2440 "build-asan2/scene.tab.c"
    break;

  case 62: /* value: "'#ifdef'" '(' name_ref ')' items else_part "'#end'"  */
#line 244 "grammar/scene.y"
                { (yyval.TOK_value) = ast_ifdef(P, (yyloc), false, (yyvsp[-4].TOK_name_ref), (yyvsp[-2].TOK_items), (yyvsp[-1].TOK_else_part)); }
#line 2446 "build-asan2/scene.tab.c"
    break;

  case 63: /* value: "'#ifndef'" '(' name_ref ')' items else_part "'#end'"  */
#line 246 "grammar/scene.y"
                { (yyval.TOK_value) = ast_ifdef(P, (yyloc), true, (yyvsp[-4].TOK_name_ref), (yyvsp[-2].TOK_items), (yyvsp[-1].TOK_else_part)); }
#line 2452 "build-asan2/scene.tab.c"
    break;

  case 64: /* value: "'#include'" arith  */
#line 248 "grammar/scene.y"
                { (yyval.TOK_value) = ast_directive(P, (yyloc), AST_INCLUDE, (yyvsp[0].TOK_arith)); }
#line 2458 "build-asan2/scene.tab.c"
    break;

  case 65: /* cond: '(' expr ')'  */
#line 253 "grammar/scene.y"
                                                { (yyval.TOK_cond) = (yyvsp[-1].TOK_expr); }
#line 2464 "build-asan2/scene.tab.c"
    break;

  case 66: /* name_ref: "identifier"  */
#line 257 "grammar/scene.y"
                                                { (yyval.TOK_name_ref) = ast_ident(P, (yyloc), (yyvsp[0].TOK_IDENT)); }
#line 2470 "build-asan2/scene.tab.c"
    break;

  case 67: /* name_ref: name_ref lbracket expr ']'  */
#line 258 "grammar/scene.y"
                                                { (yyval.TOK_name_ref) = ast_index(P, (yyloc), (yyvsp[-3].TOK_name_ref), (yyvsp[-1].TOK_expr)); }
#line 2476 "build-asan2/scene.tab.c"
    break;

  case 68: /* else_part: %empty  */
#line 262 "grammar/scene.y"
                                                { (yyval.TOK_else_part) = NULL; }
#line 2482 "build-asan2/scene.tab.c"
    break;

  case 69: /* else_part: "'#else'" items  */
#line 263 "grammar/scene.y"
                                                { (yyval.TOK_else_part) = (yyvsp[0].TOK_items); }
#line 2488 "build-asan2/scene.tab.c"
    break;

  case 70: /* else_part: "'#elseif'" cond items else_part  */
#line 264 "grammar/scene.y"
                                                { (yyval.TOK_else_part) = ast_elseif(P, (yyloc), (yyvsp[-2].TOK_cond), (yyvsp[-1].TOK_items), (yyvsp[0].TOK_else_part)); }
#line 2494 "build-asan2/scene.tab.c"
    break;

  case 71: /* clauses: %empty  */
#line 270 "grammar/scene.y"
                                                { (yyval.TOK_clauses) = ast_list_new(P); }
#line 2500 "build-asan2/scene.tab.c"
    break;

  case 73: /* case_list: clause  */
#line 275 "grammar/scene.y"
                                                { (yyval.TOK_case_list) = ast_list_append(P, NULL, (yyvsp[0].TOK_clause)); }
#line 2506 "build-asan2/scene.tab.c"
    break;

  case 74: /* case_list: case_list clause  */
#line 276 "grammar/scene.y"
                                                { (yyval.TOK_case_list) = ast_list_append(P, (yyvsp[-1].TOK_case_list), (yyvsp[0].TOK_clause)); }
#line 2512 "build-asan2/scene.tab.c"
    break;

  case 75: /* case_list: case_list "'#else'" items  */
#line 277 "grammar/scene.y"
                                                { (yyval.TOK_case_list) = ast_list_append(P, (yyvsp[-2].TOK_case_list), ast_else(P, (yylsp[-1]), (yyvsp[0].TOK_items))); }
#line 2518 "build-asan2/scene.tab.c"
    break;

  case 76: /* clause: "'#case'" cond items  */
#line 281 "grammar/scene.y"
                                                { (yyval.TOK_clause) = ast_case(P, (yyloc), (yyvsp[-1].TOK_cond), NULL, (yyvsp[0].TOK_items)); }
#line 2524 "build-asan2/scene.tab.c"
    break;

  case 77: /* clause: "'#range'" '(' expr ',' expr ')' items  */
#line 282 "grammar/scene.y"
                                                { (yyval.TOK_clause) = ast_case(P, (yyloc), (yyvsp[-4].TOK_expr), (yyvsp[-2].TOK_expr), (yyvsp[0].TOK_items)); }
#line 2530 "build-asan2/scene.tab.c"
    break;

  case 78: /* params: %empty  */
#line 288 "grammar/scene.y"
                                                { (yyval.TOK_params) = ast_list_new(P); }
#line 2536 "build-asan2/scene.tab.c"
    break;

  case 81: /* param_list: "identifier"  */
#line 294 "grammar/scene.y"
                                                { (yyval.TOK_param_list) = ast_param(P, NULL, (yylsp[0]), (yyvsp[0].TOK_IDENT)); }
#line 2542 "build-asan2/scene.tab.c"
    break;

  case 82: /* param_list: param_list ',' "identifier"  */
#line 295 "grammar/scene.y"
                                                { (yyval.TOK_param_list) = ast_param(P, (yyvsp[-2].TOK_param_list), (yylsp[0]), (yyvsp[0].TOK_IDENT)); }
#line 2548 "build-asan2/scene.tab.c"
    break;

  case 83: /* param_list: param_list "identifier"  */
#line 296 "grammar/scene.y"
                                                { (yyval.TOK_param_list) = ast_param(P, (yyvsp[-1].TOK_param_list), (yylsp[0]), (yyvsp[0].TOK_IDENT)); }
#line 2554 "build-asan2/scene.tab.c"
    break;

  case 84: /* expr: expr '?' expr ':' expr  */
#line 303 "grammar/scene.y"
                                                { (yyval.TOK_expr) = ast_ternary(P, (yyloc), (yyvsp[-4].TOK_expr), (yyvsp[-2].TOK_expr), (yyvsp[0].TOK_expr)); }
#line 2560 "build-asan2/scene.tab.c"
    break;

  case 85: /* expr: expr '|' expr  */
#line 304 "grammar/scene.y"
                                                { (yyval.TOK_expr) = ast_binary(P, (yyloc), '|', (yyvsp[-2].TOK_expr), (yyvsp[0].TOK_expr)); }
#line 2566 "build-asan2/scene.tab.c"
    break;

  case 86: /* expr: expr '&' expr  */
#line 305 "grammar/scene.y"
                                                { (yyval.TOK_expr) = ast_binary(P, (yyloc), '&', (yyvsp[-2].TOK_expr), (yyvsp[0].TOK_expr)); }
#line 2572 "build-asan2/scene.tab.c"
    break;

  case 87: /* expr: expr '<' expr  */
#line 306 "grammar/scene.y"
                                                { (yyval.TOK_expr) = ast_binary(P, (yyloc), '<', (yyvsp[-2].TOK_expr), (yyvsp[0].TOK_expr)); }
#line 2578 "build-asan2/scene.tab.c"
    break;

  case 88: /* expr: expr "'<='" expr  */
#line 307 "grammar/scene.y"
                                                { (yyval.TOK_expr) = ast_binary(P, (yyloc), OP_LE, (yyvsp[-2].TOK_expr), (yyvsp[0].TOK_expr)); }
#line 2584 "build-asan2/scene.tab.c"
    break;

  case 89: /* expr: expr '=' expr  */
#line 308 "grammar/scene.y"
                                                { (yyval.TOK_expr) = ast_binary(P, (yyloc), '=', (yyvsp[-2].TOK_expr), (yyvsp[0].TOK_expr)); }
#line 2590 "build-asan2/scene.tab.c"
    break;

  case 90: /* expr: expr "'>='" expr  */
#line 309 "grammar/scene.y"
                                                { (yyval.TOK_expr) = ast_binary(P, (yyloc), OP_GE, (yyvsp[-2].TOK_expr), (yyvsp[0].TOK_expr)); }
#line 2596 "build-asan2/scene.tab.c"
    break;

  case 91: /* expr: expr '>' expr  */
#line 310 "grammar/scene.y"
                                                { (yyval.TOK_expr) = ast_binary(P, (yyloc), '>', (yyvsp[-2].TOK_expr), (yyvsp[0].TOK_expr)); }
#line 2602 "build-asan2/scene.tab.c"
    break;

  case 92: /* expr: expr "'!='" expr  */
#line 311 "grammar/scene.y"
                                                { (yyval.TOK_expr) = ast_binary(P, (yyloc), OP_NE, (yyvsp[-2].TOK_expr), (yyvsp[0].TOK_expr)); }
#line 2608 "build-asan2/scene.tab.c"
    break;

  case 94: /* arith: arith '+' arith  */
#line 317 "grammar/scene.y"
                                                { (yyval.TOK_arith) = ast_binary(P, (yyloc), '+', (yyvsp[-2].TOK_arith), (yyvsp[0].TOK_arith)); }
#line 2614 "build-asan2/scene.tab.c"
    break;

  case 95: /* arith: arith '-' arith  */
#line 318 "grammar/scene.y"
                                                { (yyval.TOK_arith) = ast_binary(P, (yyloc), '-', (yyvsp[-2].TOK_arith), (yyvsp[0].TOK_arith)); }
#line 2620 "build-asan2/scene.tab.c"
    break;

  case 96: /* arith: arith '*' arith  */
#line 319 "grammar/scene.y"
                                                { (yyval.TOK_arith) = ast_binary(P, (yyloc), '*', (yyvsp[-2].TOK_arith), (yyvsp[0].TOK_arith)); }
#line 2626 "build-asan2/scene.tab.c"
    break;

  case 97: /* arith: arith '/' arith  */
#line 320 "grammar/scene.y"
                                                { (yyval.TOK_arith) = ast_binary(P, (yyloc), '/', (yyvsp[-2].TOK_arith), (yyvsp[0].TOK_arith)); }
#line 2632 "build-asan2/scene.tab.c"
    break;

  case 98: /* arith: '-' arith  */
#line 321 "grammar/scene.y"
                                                { (yyval.TOK_arith) = ast_unary(P, (yyloc), '-', (yyvsp[0].TOK_arith)); }
#line 2638 "build-asan2/scene.tab.c"
    break;

  case 99: /* arith: '+' arith  */
#line 322 "grammar/scene.y"
                                                { (yyval.TOK_arith) = ast_unary(P, (yyloc), '+', (yyvsp[0].TOK_arith)); }
#line 2644 "build-asan2/scene.tab.c"
    break;

  case 100: /* arith: '!' arith  */
#line 323 "grammar/scene.y"
                                                { (yyval.TOK_arith) = ast_unary(P, (yyloc), '!', (yyvsp[0].TOK_arith)); }
#line 2650 "build-asan2/scene.tab.c"
    break;

  case 103: /* colour: "colour operator" arith  */
#line 331 "grammar/scene.y"
                                                { (yyval.TOK_colour) = ast_colour(P, (yyloc), (yyvsp[-1].TOK_COLOUR_OP), (yyvsp[0].TOK_arith)); }
#line 2656 "build-asan2/scene.tab.c"
    break;

  case 104: /* colour: "colour keyword" arith  */
#line 332 "grammar/scene.y"
                                                { (yyval.TOK_colour) = ast_colour(P, (yyloc), (yyvsp[-1].TOK_COLOR), (yyvsp[0].TOK_arith)); }
#line 2662 "build-asan2/scene.tab.c"
    break;

  case 105: /* colour: "colour keyword" "colour component" arith  */
#line 334 "grammar/scene.y"
                { (yyval.TOK_colour) = ast_colour_part(P, (yyloc), NULL, (yylsp[-1]), (yyvsp[-1].TOK_COMPONENT), (yyvsp[0].TOK_arith)); }
#line 2668 "build-asan2/scene.tab.c"
    break;

  case 106: /* colour: colour "colour component" arith  */
#line 336 "grammar/scene.y"
                { (yyval.TOK_colour) = ast_colour_part(P, (yyloc), (yyvsp[-2].TOK_colour), (yylsp[-1]), (yyvsp[-1].TOK_COMPONENT), (yyvsp[0].TOK_arith)); }
#line 2674 "build-asan2/scene.tab.c"
    break;

  case 108: /* postfix: postfix '.' "identifier"  */
#line 341 "grammar/scene.y"
                                                { (yyval.TOK_postfix) = ast_member(P, (yyloc), (yyvsp[-2].TOK_postfix), (yyvsp[0].TOK_IDENT)); }
#line 2680 "build-asan2/scene.tab.c"
    break;

  case 109: /* postfix: postfix '.' "colour component"  */
#line 342 "grammar/scene.y"
                                                { (yyval.TOK_postfix) = ast_member_component(P, (yyloc), (yyvsp[-2].TOK_postfix), (yyvsp[0].TOK_COMPONENT)); }
#line 2686 "build-asan2/scene.tab.c"
    break;

  case 110: /* postfix: postfix "'['" expr ']'  */
#line 343 "grammar/scene.y"
                                                { (yyval.TOK_postfix) = ast_index(P, (yyloc), (yyvsp[-3].TOK_postfix), (yyvsp[-1].TOK_expr)); }
#line 2692 "build-asan2/scene.tab.c"
    break;

  case 111: /* primary: "number"  */
#line 347 "grammar/scene.y"
                                                { (yyval.TOK_primary) = ast_number(P, (yyloc), (yyvsp[0].TOK_NUMBER)); }
#line 2698 "build-asan2/scene.tab.c"
    break;

  case 112: /* primary: "string"  */
#line 348 "grammar/scene.y"
                                                { (yyval.TOK_primary) = ast_string(P, (yyloc), (yyvsp[0].TOK_STRING)); }
#line 2704 "build-asan2/scene.tab.c"
    break;

  case 113: /* primary: "identifier"  */
#line 349 "grammar/scene.y"
                                                { (yyval.TOK_primary) = ast_ident(P, (yyloc), (yyvsp[0].TOK_IDENT)); }
#line 2710 "build-asan2/scene.tab.c"
    break;

  case 114: /* primary: "builtin function" '(' args ')'  */
#line 350 "grammar/scene.y"
                                                { (yyval.TOK_primary) = ast_call(P, (yyloc), (yyvsp[-3].TOK_BUILTIN), (yyvsp[-1].TOK_args)); }
#line 2716 "build-asan2/scene.tab.c"
    break;

  case 115: /* primary: "identifier" '(' margs ')'  */
#line 351 "grammar/scene.y"
                                                { (yyval.TOK_primary) = ast_call(P, (yyloc), (yyvsp[-3].TOK_IDENT), (yyvsp[-1].TOK_margs)); }
#line 2722 "build-asan2/scene.tab.c"
    break;

  case 116: /* primary: '(' expr ')'  */
#line 352 "grammar/scene.y"
                                                { (yyval.TOK_primary) = (yyvsp[-1].TOK_expr); }
#line 2728 "build-asan2/scene.tab.c"
    break;

  case 117: /* primary: '(' "'#if'" cond items else_part "'#end'" ')'  */
#line 355 "grammar/scene.y"
                                                { (yyval.TOK_primary) = ast_if(P, (yyloc), (yyvsp[-4].TOK_cond), (yyvsp[-3].TOK_items), (yyvsp[-2].TOK_else_part)); }
#line 2734 "build-asan2/scene.tab.c"
    break;

  case 118: /* primary: '<' vcomps '>'  */
#line 356 "grammar/scene.y"
                                                { (yyval.TOK_primary) = ast_vector(P, (yyloc), (yyvsp[-1].TOK_vcomps)); }
#line 2740 "build-asan2/scene.tab.c"
    break;

  case 119: /* primary: '<' vcomps ',' '>'  */
#line 357 "grammar/scene.y"
                                                { (yyval.TOK_primary) = ast_vector(P, (yyloc), (yyvsp[-2].TOK_vcomps)); }
#line 2746 "build-asan2/scene.tab.c"
    break;

  case 120: /* primary: "'array'" dims  */
#line 358 "grammar/scene.y"
                                                { (yyval.TOK_primary) = ast_array(P, (yyloc), (yyvsp[0].TOK_dims), NULL); }
#line 2752 "build-asan2/scene.tab.c"
    break;

  case 121: /* primary: "'array'" dims init  */
#line 359 "grammar/scene.y"
                                                { (yyval.TOK_primary) = ast_array(P, (yyloc), (yyvsp[-1].TOK_dims), (yyvsp[0].TOK_init)); }
#line 2758 "build-asan2/scene.tab.c"
    break;

  case 122: /* vcomps: arith  */
#line 366 "grammar/scene.y"
                                                { (yyval.TOK_vcomps) = ast_list_append(P, NULL, (yyvsp[0].TOK_arith)); }
#line 2764 "build-asan2/scene.tab.c"
    break;

  case 123: /* vcomps: vcomps ',' arith  */
#line 367 "grammar/scene.y"
                                                { (yyval.TOK_vcomps) = ast_list_append(P, (yyvsp[-2].TOK_vcomps), (yyvsp[0].TOK_arith)); }
#line 2770 "build-asan2/scene.tab.c"
    break;

  case 124: /* vcomps: vcomps arith  */
#line 368 "grammar/scene.y"
                                                { (yyval.TOK_vcomps) = ast_list_append(P, (yyvsp[-1].TOK_vcomps), (yyvsp[0].TOK_arith)); }
#line 2776 "build-asan2/scene.tab.c"
    break;

  case 125: /* args: %empty  */
#line 372 "grammar/scene.y"
                                                { (yyval.TOK_args) = ast_list_new(P); }
#line 2782 "build-asan2/scene.tab.c"
    break;

  case 127: /* arglist: arg  */
#line 377 "grammar/scene.y"
                                                { (yyval.TOK_arglist) = ast_list_append(P, NULL, (yyvsp[0].TOK_arg)); }
#line 2788 "build-asan2/scene.tab.c"
    break;

  case 128: /* arglist: arglist ',' arg  */
#line 378 "grammar/scene.y"
                                                { (yyval.TOK_arglist) = ast_list_append(P, (yyvsp[-2].TOK_arglist), (yyvsp[0].TOK_arg)); }
#line 2794 "build-asan2/scene.tab.c"
    break;

  case 131: /* margs: %empty  */
#line 390 "grammar/scene.y"
                                                { (yyval.TOK_margs) = ast_list_new(P); }
#line 2800 "build-asan2/scene.tab.c"
    break;

  case 133: /* marglist: marg  */
#line 395 "grammar/scene.y"
                                                { (yyval.TOK_marglist) = ast_list_append(P, NULL, (yyvsp[0].TOK_marg)); }
#line 2806 "build-asan2/scene.tab.c"
    break;

  case 134: /* marglist: marglist ',' marg  */
#line 396 "grammar/scene.y"
                                                { (yyval.TOK_marglist) = ast_list_append(P, (yyvsp[-2].TOK_marglist), (yyvsp[0].TOK_marg)); }
#line 2812 "build-asan2/scene.tab.c"
    break;

  case 135: /* marglist: marglist marg  */
#line 397 "grammar/scene.y"
                                                { (yyval.TOK_marglist) = ast_list_append(P, (yyvsp[-1].TOK_marglist), (yyvsp[0].TOK_marg)); }
#line 2818 "build-asan2/scene.tab.c"
    break;

  case 138: /* dims: lbracket expr ']'  */
#line 407 "grammar/scene.y"
                                                { (yyval.TOK_dims) = ast_list_append(P, NULL, (yyvsp[-1].TOK_expr)); }
#line 2824 "build-asan2/scene.tab.c"
    break;

  case 139: /* dims: dims lbracket expr ']'  */
#line 408 "grammar/scene.y"
                                                { (yyval.TOK_dims) = ast_list_append(P, (yyvsp[-3].TOK_dims), (yyvsp[-1].TOK_expr)); }
#line 2830 "build-asan2/scene.tab.c"
    break;

  case 140: /* init: '{' init_elems '}'  */
#line 412 "grammar/scene.y"
                                                { (yyval.TOK_init) = ast_init(P, (yyloc), (yyvsp[-1].TOK_init_elems)); }
#line 2836 "build-asan2/scene.tab.c"
    break;

  case 141: /* init_elems: %empty  */
#line 416 "grammar/scene.y"
                                                { (yyval.TOK_init_elems) = ast_list_new(P); }
#line 2842 "build-asan2/scene.tab.c"
    break;

  case 144: /* init_list: init_elem  */
#line 424 "grammar/scene.y"
                                                { (yyval.TOK_init_list) = ast_list_append(P, NULL, (yyvsp[0].TOK_init_elem)); }
#line 2848 "build-asan2/scene.tab.c"
    break;

  case 145: /* init_list: init_list ',' init_elem  */
#line 425 "grammar/scene.y"
                                                { (yyval.TOK_init_list) = ast_list_append(P, (yyvsp[-2].TOK_init_list), (yyvsp[0].TOK_init_elem)); }
#line 2854 "build-asan2/scene.tab.c"
    break;

  case 146: /* init_list: init_list init_elem  */
#line 426 "grammar/scene.y"
                                                { (yyval.TOK_init_list) = ast_list_append(P, (yyvsp[-1].TOK_init_list), (yyvsp[0].TOK_init_elem)); }
#line 2860 "build-asan2/scene.tab.c"
    break;


#line 2864 "build-asan2/scene.tab.c"

        default: break;
      }
    if (yychar_backup != yychar)
      YY_LAC_DISCARD ("yychar change");
  }
  /* User semantic actions sometimes alter yychar, and that requires
     that yytoken be updated with the new translation.  We take the
     approach of translating immediately before every use of yytoken.
     One alternative is translating here after every semantic action,
     but that translation would be missed if the semantic action invokes
     YYABORT, YYACCEPT, or YYERROR immediately after altering yychar or
     if it invokes YYBACKUP.  In the case of YYABORT or YYACCEPT, an
     incorrect destructor might then be invoked immediately.  In the
     case of YYERROR or YYBACKUP, subsequent parser actions might lead
     to an incorrect destructor call or verbose syntax error message
     before the lookahead is translated.  */
  YY_SYMBOL_PRINT ("-> $$ =", YY_CAST (yysymbol_kind_t, yyr1[yyn]), &yyval, &yyloc);

  YYPOPSTACK (yylen);
  yylen = 0;

  *++yyvsp = yyval;
  *++yylsp = yyloc;

  /* Now 'shift' the result of the reduction.  Determine what state
     that goes to, based on the state we popped back to and the rule
     number reduced by.  */
  {
    const int yylhs = yyr1[yyn] - YYNTOKENS;
    const int yyi = yypgoto[yylhs] + *yyssp;
    yystate = (0 <= yyi && yyi <= YYLAST && yycheck[yyi] == *yyssp
               ? yytable[yyi]
               : yydefgoto[yylhs]);
  }

  goto yynewstate;


/*--------------------------------------.
| yyerrlab -- here on detecting error.  |
`--------------------------------------*/
yyerrlab:
  /* Make sure we have latest lookahead translation.  See comments at
     user semantic actions for why this is necessary.  */
  yytoken = yychar == TOK_YYEMPTY ? YYSYMBOL_YYEMPTY : YYTRANSLATE (yychar);
  /* If not already recovering from an error, report this error.  */
  if (!yyerrstatus)
    {
      ++yynerrs;
      {
        yypcontext_t yyctx
          = {yyssp, yyesa, &yyes, &yyes_capacity, yytoken, &yylloc};
        if (yychar != TOK_YYEMPTY)
          YY_LAC_ESTABLISH;
        if (yyreport_syntax_error (&yyctx, scanner, P) == 2)
          YYNOMEM;
      }
    }

  yyerror_range[1] = yylloc;
  if (yyerrstatus == 3)
    {
      /* If just tried and failed to reuse lookahead token after an
         error, discard it.  */

      if (yychar <= TOK_YYEOF)
        {
          /* Return failure if at end of input.  */
          if (yychar == TOK_YYEOF)
            YYABORT;
        }
      else
        {
          yydestruct ("Error: discarding",
                      yytoken, &yylval, &yylloc, scanner, P);
          yychar = TOK_YYEMPTY;
        }
    }

  /* Else will try to reuse lookahead token after shifting the error
     token.  */
  goto yyerrlab1;


/*---------------------------------------------------.
| yyerrorlab -- error raised explicitly by YYERROR.  |
`---------------------------------------------------*/
yyerrorlab:
  /* Pacify compilers when the user code never invokes YYERROR and the
     label yyerrorlab therefore never appears in user code.  */
  if (0)
    YYERROR;
  ++yynerrs;

  /* Do not reclaim the symbols of the rule whose action triggered
     this YYERROR.  */
  YYPOPSTACK (yylen);
  yylen = 0;
  YY_STACK_PRINT (yyss, yyssp);
  yystate = *yyssp;
  goto yyerrlab1;


/*-------------------------------------------------------------.
| yyerrlab1 -- common code for both syntax error and YYERROR.  |
`-------------------------------------------------------------*/
yyerrlab1:
  yyerrstatus = 3;      /* Each real token shifted decrements this.  */

  /* Pop stack until we find a state that shifts the error token.  */
  for (;;)
    {
      yyn = yypact[yystate];
      if (!yypact_value_is_default (yyn))
        {
          yyn += YYSYMBOL_YYerror;
          if (0 <= yyn && yyn <= YYLAST && yycheck[yyn] == YYSYMBOL_YYerror)
            {
              yyn = yytable[yyn];
              if (0 < yyn)
                break;
            }
        }

      /* Pop the current state because it cannot handle the error token.  */
      if (yyssp == yyss)
        YYABORT;

      yyerror_range[1] = *yylsp;
      yydestruct ("Error: popping",
                  YY_ACCESSING_SYMBOL (yystate), yyvsp, yylsp, scanner, P);
      YYPOPSTACK (1);
      yystate = *yyssp;
      YY_STACK_PRINT (yyss, yyssp);
    }

  /* If the stack popping above didn't lose the initial context for the
     current lookahead token, the shift below will for sure.  */
  YY_LAC_DISCARD ("error recovery");

  YY_IGNORE_MAYBE_UNINITIALIZED_BEGIN
  *++yyvsp = yylval;
  YY_IGNORE_MAYBE_UNINITIALIZED_END

  yyerror_range[2] = yylloc;
  ++yylsp;
  YYLLOC_DEFAULT (*yylsp, yyerror_range, 2);

  /* Shift the error token.  */
  YY_SYMBOL_PRINT ("Shifting", YY_ACCESSING_SYMBOL (yyn), yyvsp, yylsp);

  yystate = yyn;
  goto yynewstate;


/*-------------------------------------.
| yyacceptlab -- YYACCEPT comes here.  |
`-------------------------------------*/
yyacceptlab:
  yyresult = 0;
  goto yyreturnlab;


/*-----------------------------------.
| yyabortlab -- YYABORT comes here.  |
`-----------------------------------*/
yyabortlab:
  yyresult = 1;
  goto yyreturnlab;


/*-----------------------------------------------------------.
| yyexhaustedlab -- YYNOMEM (memory exhaustion) comes here.  |
`-----------------------------------------------------------*/
yyexhaustedlab:
  yyerror (&yylloc, scanner, P, YY_("memory exhausted"));
  yyresult = 2;
  goto yyreturnlab;


/*----------------------------------------------------------.
| yyreturnlab -- parsing is finished, clean up and return.  |
`----------------------------------------------------------*/
yyreturnlab:
  if (yychar != TOK_YYEMPTY)
    {
      /* Make sure we have latest lookahead translation.  See comments at
         user semantic actions for why this is necessary.  */
      yytoken = YYTRANSLATE (yychar);
      yydestruct ("Cleanup: discarding lookahead",
                  yytoken, &yylval, &yylloc, scanner, P);
    }
  /* Do not reclaim the symbols of the rule whose action triggered
     this YYABORT or YYACCEPT.  */
  YYPOPSTACK (yylen);
  YY_STACK_PRINT (yyss, yyssp);
  while (yyssp != yyss)
    {
      yydestruct ("Cleanup: popping",
                  YY_ACCESSING_SYMBOL (+*yyssp), yyvsp, yylsp, scanner, P);
      YYPOPSTACK (1);
    }
#ifndef yyoverflow
  if (yyss != yyssa)
    YYSTACK_FREE (yyss);
#endif
  if (yyes != yyesa)
    YYSTACK_FREE (yyes);

  return yyresult;
}

#line 434 "grammar/scene.y"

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
