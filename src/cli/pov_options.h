/*
 * pov_options: POV-Ray 3.7's command line beside the GNU one: switches
 * (+W640 +A0.3 -D +KFF24), Key=Value options (Declare=quality=high,
 * Width=640) and .ini files (render.ini, render.ini[Section]), each
 * mapped to the GNU option of the same meaning.  Options cscene does not
 * have are usage errors naming the option; display and console options,
 * which change no image, are accepted and ignored.
 */
#ifndef CSCENE_POV_OPTIONS_H
#define CSCENE_POV_OPTIONS_H

#include "cscene.h"

#include "cli/options.h"

/* Applies argv's POV-Ray arguments to o in their order and copies the
 * others into gnu_argv (argv[0] first; room for argc).  Returns how many
 * it copied, or -1 after a reported usage error. */
int pov_parse_args(struct cli_options *o, int argc, char **argv,
		   char **gnu_argv);

/* One switch ("+W640", "-A"), as on the command line or a line of an
 * .ini file.  false after a reported usage error (at o->where). */
bool pov_apply_switch(struct cli_options *o, const char *sw);

/* One Key=Value option (key matched without regard to case). */
bool pov_apply_key(struct cli_options *o, const char *key, const char *value);

/* Whether key is one of POV-Ray's option keys that this file knows. */
bool pov_is_key(const char *key);

/* Reads FILE.ini or FILE.ini[Section] (ini.c); depth counts the .ini
 * files that named this one. */
bool pov_read_ini(struct cli_options *o, const char *arg, int depth);

#endif
