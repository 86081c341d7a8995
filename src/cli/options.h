/*
 * options: the command line (GNU getopt_long conventions) and the include
 * path it implies: -I directories, then $CSCENE_PATH, then the stdlib
 * beside the binary (a build tree) or the installed one.
 */
#ifndef CSCENE_OPTIONS_H
#define CSCENE_OPTIONS_H

#include "cscene.h"

#include "image/film.h"
#include "lang/eval.h"
#include "render/render.h"

enum cli_action { ACT_RENDER, ACT_CHECK, ACT_DUMP_AST, ACT_DUMP_SCENE,
		  ACT_HELP, ACT_VERSION, ACT_LIST_PARAMETERS };

struct cli_options {
	enum cli_action action;
	const char *scene;		/* FILE as given */
	const char *output;		/* -o; NULL: SCENE-basename.png */
	const char *export_pov;		/* --export-pov OUT; NULL: none */
	bool stats, quiet;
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
};

/* Parses argv.  Returns 0 to go on, 2 after a usage error (reported), or
 * -1 when --help or --version was answered and the program should exit 0. */
int cli_parse(int argc, char **argv, struct cli_options *o);
void cli_options_fini(struct cli_options *o);
void cli_print_usage(FILE *f);

#endif
