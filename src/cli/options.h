/*
 * options: the command line (GNU getopt_long conventions, and POV-Ray's
 * +W640 switches, Key=Value options and .ini files through pov_options.h)
 * and the include path it implies: -I directories, then $CSCENE_PATH,
 * then the stdlib beside the binary (a build tree) or the installed one.
 */
#ifndef CSCENE_OPTIONS_H
#define CSCENE_OPTIONS_H

#include "cscene.h"

#include "image/film.h"
#include "lang/eval.h"
#include "render/render.h"

enum cli_action { ACT_RENDER, ACT_CHECK, ACT_DUMP_AST, ACT_DUMP_SCENE,
		  ACT_HELP, ACT_VERSION, ACT_LIST_PARAMETERS };

/* The GNU options' codes beyond their short letters: what cli_apply
 * takes, so POV-Ray's switches and .ini keys set the same fields. */
enum { OPT_CHECK = 256, OPT_STATS, OPT_WIDTH, OPT_HEIGHT, OPT_DUMP_AST,
       OPT_DUMP_SCENE, OPT_SAMPLES, OPT_SEED, OPT_PROGRESS, OPT_NO_PROGRESS,
       OPT_PNG16, OPT_EXR_FLOAT, OPT_CLOCK, OPT_NO_AA,
       OPT_LOOP_LIMIT, OPT_EXPORT_POV, OPT_AA_THRESHOLD, OPT_AA_DEPTH,
       OPT_NO_JITTER, OPT_MEMORY_LIMIT, OPT_LIST_PARAMETERS,
       OPT_ALLOW_READ, OPT_EXR_PRIMARIES, OPT_AOV };

/* POV-Ray's animation settings (+KFI +KFF +KI +KF +SF +EF +KC), with its
 * defaults: frames 1 to 1, clock 0 to 1.  animation.h turns them into
 * frames. */
struct cli_animation {
	long initial_frame, final_frame;
	long subset_start, subset_end;	/* given only when the has_ flag is */
	bool has_subset_start, has_subset_end;
	cs_real initial_clock, final_clock;
	bool cyclic;
	bool clock_given;		/* --clock or +K: clock_on in a still */
};

struct cli_options {
	enum cli_action action;
	const char *scene;		/* FILE as given */
	const char *output;		/* -o; NULL: SCENE-basename.png */
	const char *export_pov;		/* --export-pov OUT; NULL: none */
	bool stats, quiet;
	/* Output_File_Type's extension (.png, .exr) for an +O name with
	 * none and for the default name; NULL: .png */
	const char *pov_extension;
	bool pov_output;		/* output came from +O: the rule above */
	struct cli_animation anim;
	/* Where the option being applied came from (a line of an .ini file)
	 * for cli_apply's messages; src NULL: the command line */
	struct cs_span where;
	struct eval_options eval;
	struct render_options render;
	struct image_write_options image;
	/* storage behind eval's arrays */
	const char **include_dirs;
	size_t ninclude_dirs, include_cap;
	const char **read_dirs;		/* --allow-read DIR */
	size_t nread_dirs, read_cap;
	struct eval_define *defines;
	size_t ndefines, define_cap;
	char **kept;			/* cli_keep's copies */
	size_t nkept, kept_cap;
};

/* Parses argv.  Returns 0 to go on, 2 after a usage error (reported), or
 * -1 when --help or --version was answered and the program should exit 0. */
int cli_parse(int argc, char **argv, struct cli_options *o);
void cli_options_fini(struct cli_options *o);
/* Applies one GNU option (a short letter or an OPT_ code) with its
 * argument; name is the option as the user wrote it, for messages
 * ("--width", "+W", "Width").  false after a reported usage error. */
bool cli_apply(struct cli_options *o, int code, const char *arg, const char *name);
/* A usage error at o->where, or plain when that is the command line. */
void cli_error(const struct cli_options *o, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
void cli_warning(const struct cli_options *o, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* A copy of s that lives as long as o (names read from an .ini file). */
const char *cli_keep(struct cli_options *o, const char *s);
/* Whether arg is a GNU option whose value is the next argument
 * ("-o", "--width", "-qo"). */
bool cli_takes_value(const char *arg);
/* Adds a directory to the include path (-I, +L, Library_Path). */
void cli_add_include(struct cli_options *o, const char *dir);
void cli_print_usage(FILE *f);

#endif
