/*
 * pov_options.c: one table of POV-Ray 3.7's options, each with its .ini
 * key, its switch letters and what it does in cscene: set the GNU option
 * of the same meaning (through cli_apply, so the limits and messages are
 * the GNU options'), be ignored because it only concerns POV-Ray's display
 * window, console or speed, or be refused because cscene lacks the thing.
 * Switches match their longest letters first (+KFI before +KF before +K)
 * and, as in POV-Ray, without regard to case.
 */
#include "cscene.h"

#include <assert.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "base/diag.h"
#include "cli/options.h"
#include "cli/pov_options.h"

/* How one option is given: a switch (+X, with sign and the letters'
 * remainder as value) or a key (Key=Value, sign 0). */
struct pov_arg {
	const char *name;	/* "+W" or "Width", for messages */
	int sign;		/* +1 '+', -1 '-', 0 a key */
	const char *value;	/* after the letters or the '='; "" if none */
};

struct pov_opt;
typedef bool pov_handler(struct cli_options *o, const struct pov_opt *p,
			 const struct pov_arg *a);

struct pov_opt {
	const char *key;	/* the .ini key; NULL: a switch only */
	const char *sw;		/* the switch's letters; NULL: a key only */
	pov_handler *apply;
	int code;		/* the GNU option, for the handlers that take one */
};

/* ------------------------------------------------------------ values */

/* POV-Ray's booleans; a switch's sign is its value when it has none. */
static bool read_bool(struct cli_options *o, const struct pov_arg *a, bool *out)
{
	static const char *const yes[] = { "on", "true", "yes", "1" };
	static const char *const no[] = { "off", "false", "no", "0" };
	if (a->sign && !*a->value) {
		*out = a->sign > 0;
		return true;
	}
	for (int i = 0; i < 4; i++) {
		if (strcasecmp(a->value, yes[i]) == 0)
			return *out = true, true;
		if (strcasecmp(a->value, no[i]) == 0)
			return *out = false, true;
	}
	cli_error(o, "%s expects On or Off, not '%s'", a->name, a->value);
	return false;
}

static bool read_number(struct cli_options *o, const struct pov_arg *a,
			double *out)
{
	char *end;
	*out = strtod(a->value, &end);
	if (end == a->value || *end || !isfinite(*out)) {
		cli_error(o, "%s expects a finite number, not '%s'", a->name,
			  a->value);
		return false;
	}
	return true;
}

static bool read_frame(struct cli_options *o, const struct pov_arg *a, long *out)
{
	char *end;
	long v = strtol(a->value, &end, 10);
	if (end == a->value || *end || v < 0 || v > 999999999) {
		cli_error(o, "%s expects a frame number from 0 to 999999999, "
			  "not '%s'", a->name, a->value);
		return false;
	}
	*out = v;
	return true;
}

/* ---------------------------------------------------------- handlers */

/* The value is the GNU option's argument, as it is. */
static bool as_gnu(struct cli_options *o, const struct pov_opt *p,
		   const struct pov_arg *a)
{
	return cli_apply(o, p->code, a->value, a->name);
}

/* +O: kept past the .ini file's text, and given Output_File_Type's
 * extension when it has none, as POV-Ray does */
static bool output_file(struct cli_options *o, const struct pov_opt *p,
			const struct pov_arg *a)
{
	(void)p;
	if (!*a->value) {
		cli_error(o, "%s expects a file name", a->name);
		return false;
	}
	o->output = cli_keep(o, a->value);
	o->pov_output = true;
	return true;
}

static bool input_file(struct cli_options *o, const struct pov_opt *p,
		       const struct pov_arg *a)
{
	(void)p;
	if (!*a->value) {
		cli_error(o, "%s expects a file name", a->name);
		return false;
	}
	o->scene = cli_keep(o, a->value);
	return true;
}

static bool ignore(struct cli_options *o, const struct pov_opt *p,
		   const struct pov_arg *a)
{
	(void)o, (void)p, (void)a;
	return true;
}

static bool refuse(struct cli_options *o, const struct pov_opt *p,
		   const struct pov_arg *a)
{
	(void)p;
	cli_error(o, "%s: a POV-Ray option cscene does not have", a->name);
	return false;
}

/* Accepted when off (or, for a command, empty); refused when on. */
static bool refuse_on(struct cli_options *o, const struct pov_opt *p,
		      const struct pov_arg *a)
{
	bool on;
	if (!read_bool(o, a, &on))
		return false;
	return !on || refuse(o, p, a);
}

static bool refuse_command(struct cli_options *o, const struct pov_opt *p,
			   const struct pov_arg *a)
{
	if (!*a->value)
		return true;
	cli_error(o, "%s: cscene runs no shell commands", a->name);
	(void)p;
	return false;
}

/* +GA, +GD...: a console stream on or off is ignored; into a file it is
 * refused. */
static bool console_stream(struct cli_options *o, const struct pov_opt *p,
			   const struct pov_arg *a)
{
	if (a->sign ? strlen(a->value) <= 1 : (strcasecmp(a->value, "off") == 0 ||
					       strcasecmp(a->value, "false") == 0 ||
					       !*a->value))
		return true;
	return refuse(o, p, a);
}

static bool antialias(struct cli_options *o, const struct pov_opt *p,
		      const struct pov_arg *a)
{
	(void)p;
	if (a->sign == 0) {
		bool on;
		if (!read_bool(o, a, &on))
			return false;
		o->render.adaptive_aa = on;
		return true;
	}
	/* +A0.3: on with that threshold; -A0.3 sets it and stays off */
	o->render.adaptive_aa = a->sign > 0;
	return !*a->value || cli_apply(o, OPT_AA_THRESHOLD, a->value, a->name);
}

static bool sampling_method(struct cli_options *o, const struct pov_opt *p,
			    const struct pov_arg *a)
{
	(void)p;
	if (strcmp(a->value, "2") == 0)
		return true;
	cli_error(o, "%s%s: cscene's adaptive anti-aliasing is POV-Ray's "
		  "method 2 (+AM2) only", a->name, a->sign ? a->value : "");
	return false;
}

static bool antialias_gamma(struct cli_options *o, const struct pov_opt *p,
			    const struct pov_arg *a)
{
	double g;
	if (!read_number(o, a, &g))
		return false;
	if (g == 2.5)
		return true;
	(void)p;
	cli_error(o, "%s: cscene compares anti-aliasing's colours at POV-Ray's "
		  "default gamma 2.5 only, not %s", a->name, a->value);
	return false;
}

static bool jitter_amount(struct cli_options *o, const struct pov_arg *a)
{
	double v;
	if (!read_number(o, a, &v))
		return false;
	if (v == 1)
		return true;
	cli_error(o, "%s: cscene jitters over the whole sub-pixel (POV-Ray's "
		  "amount 1.0) only, not %s", a->name, a->value);
	return false;
}

static bool jitter(struct cli_options *o, const struct pov_opt *p,
		   const struct pov_arg *a)
{
	(void)p;
	if (a->sign == 0) {
		bool on;
		if (!read_bool(o, a, &on))
			return false;
		o->render.aa_jitter = on;
		return true;
	}
	o->render.aa_jitter = a->sign > 0;
	return !*a->value || jitter_amount(o, a);
}

static bool jitter_amount_key(struct cli_options *o, const struct pov_opt *p,
			      const struct pov_arg *a)
{
	(void)p;
	return jitter_amount(o, a);
}

/* cscene has one quality, all that POV-Ray's 9 computes, and radiosity
 * (POV-Ray's 10 and 11) whenever the scene asks for it.  A lower quality is a request for a quicker preview, and a
 * full-quality image still answers it: a warning, not an error. */
static bool quality(struct cli_options *o, const struct pov_opt *p,
		    const struct pov_arg *a)
{
	(void)p;
	char *end;
	long q = strtol(a->value, &end, 10);
	if (end == a->value || *end || q < 0 || q > 11) {
		cli_error(o, "%s expects a quality from 0 to 11, not '%s'",
			  a->name, a->value);
		return false;
	}
	if (q < 9)
		cli_warning(o, "%s%s: cscene has no reduced qualities and renders "
			    "everything (POV-Ray's 9)", a->name,
			    a->sign ? a->value : "");
	return true;
}

static bool frame(struct cli_options *o, const struct pov_opt *p,
		  const struct pov_arg *a)
{
	struct cli_animation *an = &o->anim;
	switch (p->code) {
	case 'i': return read_frame(o, a, &an->initial_frame);
	case 'f': return read_frame(o, a, &an->final_frame);
	case 's': an->has_subset_start = true;
		  return read_frame(o, a, &an->subset_start);
	case 'e': an->has_subset_end = true;
		  return read_frame(o, a, &an->subset_end);
	}
	assert(!"unknown frame setting");
	return false;
}

static bool anim_clock(struct cli_options *o, const struct pov_opt *p,
		       const struct pov_arg *a)
{
	double v;
	if (!read_number(o, a, &v))
		return false;
	*(p->code == 'i' ? &o->anim.initial_clock : &o->anim.final_clock) = v;
	return true;
}

static bool cyclic(struct cli_options *o, const struct pov_opt *p,
		   const struct pov_arg *a)
{
	(void)p;
	return read_bool(o, a, &o->anim.cyclic);
}

/* +FN, +FN16, +FE, Output_File_Type=N: PNG (8 or 16 bits) or OpenEXR;
 * -F (no file, only POV-Ray's display) is refused. */
static bool file_type(struct cli_options *o, const struct pov_opt *p,
		      const struct pov_arg *a)
{
	if (a->sign < 0) {
		cli_error(o, "%s: cscene has no display and always writes the "
			  "image", a->name);
		return false;
	}
	const char *v = a->value;
	if (!*v)
		return true;	/* +F: to a file, as always */
	long bits = 0;
	if (v[1]) {
		char *end;
		bits = strtol(v + 1, &end, 10);
		if (*end)
			bits = -1;
	}
	if ((*v == 'n' || *v == 'N') && (bits == 0 || bits == 8 || bits == 16)) {
		o->pov_extension = ".png";
		o->image.png_bits = bits == 16 ? 16 : 8;
		return true;
	}
	if ((*v == 'e' || *v == 'E') && bits == 0) {
		o->pov_extension = ".exr";
		return true;
	}
	(void)p;
	cli_error(o, "%s%s: cscene writes PNG (N, N8, N16) and OpenEXR (E) "
		  "only", a->name, a->sign ? v : "");
	return false;
}

static bool output_to_file(struct cli_options *o, const struct pov_opt *p,
			   const struct pov_arg *a)
{
	bool on;
	if (!read_bool(o, a, &on))
		return false;
	struct pov_arg off = { a->name, -1, "" };
	return on || file_type(o, p, &off);
}

static bool bits_per_color(struct cli_options *o, const struct pov_opt *p,
			   const struct pov_arg *a)
{
	(void)p;
	if (strcmp(a->value, "8") == 0 || strcmp(a->value, "16") == 0) {
		o->image.png_bits = atoi(a->value);
		return true;
	}
	cli_error(o, "%s expects 8 or 16, not '%s'", a->name, a->value);
	return false;
}

/* ------------------------------------------------------------- table */

static const struct pov_opt options[] = {
	{ "Width", "W", as_gnu, 'W' },
	{ "Height", "H", as_gnu, 'H' },
	{ "Work_Threads", "WT", as_gnu, 'j' },
	{ "Input_File_Name", "I", input_file, 0 },
	{ "Output_File_Name", "O", output_file, 0 },
	{ "Library_Path", "L", as_gnu, 'I' },
	{ "Declare", NULL, as_gnu, 'D' },
	{ "Antialias", "A", antialias, 0 },
	{ "Antialias_Threshold", NULL, as_gnu, OPT_AA_THRESHOLD },
	{ "Antialias_Depth", "R", as_gnu, OPT_AA_DEPTH },
	{ "Sampling_Method", "AM", sampling_method, 0 },
	{ "Antialias_Gamma", "AG", antialias_gamma, 0 },
	{ "Jitter", "J", jitter, 0 },
	{ "Jitter_Amount", NULL, jitter_amount_key, 0 },
	{ "Quality", "Q", quality, 0 },
	{ "Clock", "K", as_gnu, OPT_CLOCK },
	{ "Initial_Frame", "KFI", frame, 'i' },
	{ "Final_Frame", "KFF", frame, 'f' },
	{ "Initial_Clock", "KI", anim_clock, 'i' },
	{ "Final_Clock", "KF", anim_clock, 'f' },
	{ "Subset_Start_Frame", "SF", frame, 's' },
	{ "Subset_End_Frame", "EF", frame, 'e' },
	{ "Cyclic_Animation", "KC", cyclic, 0 },
	{ "Output_File_Type", "F", file_type, 0 },
	{ "Output_To_File", NULL, output_to_file, 0 },
	{ "Bits_Per_Color", NULL, bits_per_color, 0 },
	/* POV-Ray's window, console and speed: no change to the image */
	{ "Display", "D", ignore, 0 },
	{ "Verbose", "V", ignore, 0 },
	{ "Pause_When_Done", "P", ignore, 0 },
	{ "Test_Abort", "X", ignore, 0 },
	{ "Test_Abort_Count", NULL, ignore, 0 },
	{ "Draw_Vistas", "UD", ignore, 0 },
	{ "Preview_Start_Size", "SP", ignore, 0 },
	{ "Preview_End_Size", "EP", ignore, 0 },
	{ "Display_Gamma", NULL, ignore, 0 },
	{ "Palette", NULL, ignore, 0 },
	{ "Bounding", NULL, ignore, 0 },
	{ "Bounding_Threshold", "MB", ignore, 0 },
	{ "Light_Buffer", "UL", ignore, 0 },
	{ "Vista_Buffer", "UV", ignore, 0 },
	{ "Remove_Bounds", "UR", ignore, 0 },
	{ "Split_Unions", "SU", ignore, 0 },
	{ "Buffer_Output", "B", ignore, 0 },
	{ "Buffer_Size", NULL, ignore, 0 },
	{ "Render_Block_Size", "BS", ignore, 0 },
	{ "Warning_Level", "WL", ignore, 0 },
	{ "All_Console", NULL, ignore, 0 },
	{ "Debug_Console", NULL, ignore, 0 },
	{ "Fatal_Console", NULL, ignore, 0 },
	{ "Render_Console", NULL, ignore, 0 },
	{ "Statistic_Console", NULL, ignore, 0 },
	{ "Warning_Console", NULL, ignore, 0 },
	{ NULL, "G", console_stream, 0 },
	{ "All_File", NULL, console_stream, 0 },
	{ "Debug_File", NULL, console_stream, 0 },
	{ "Fatal_File", NULL, console_stream, 0 },
	{ "Render_File", NULL, console_stream, 0 },
	{ "Statistic_File", NULL, console_stream, 0 },
	{ "Warning_File", NULL, console_stream, 0 },
	/* what only matters with a command, which is refused */
	{ "Pre_Scene_Return", NULL, ignore, 0 },
	{ "Pre_Frame_Return", NULL, ignore, 0 },
	{ "Post_Frame_Return", NULL, ignore, 0 },
	{ "Post_Scene_Return", NULL, ignore, 0 },
	{ "User_Abort_Return", NULL, ignore, 0 },
	{ "Fatal_Error_Return", NULL, ignore, 0 },
	/* what cscene does not have */
	{ "Pre_Scene_Command", NULL, refuse_command, 0 },
	{ "Pre_Frame_Command", NULL, refuse_command, 0 },
	{ "Post_Frame_Command", NULL, refuse_command, 0 },
	{ "Post_Scene_Command", NULL, refuse_command, 0 },
	{ "User_Abort_Command", NULL, refuse_command, 0 },
	{ "Fatal_Error_Command", NULL, refuse_command, 0 },
	{ "Continue_Trace", "C", refuse_on, 0 },
	{ "Create_Ini", NULL, refuse, 0 },
	{ "Field_Render", "UF", refuse_on, 0 },
	{ "Odd_Field", "UO", refuse_on, 0 },
	{ "Output_Alpha", "UA", refuse_on, 0 },
	{ "Start_Row", "SR", refuse, 0 },
	{ "End_Row", "ER", refuse, 0 },
	{ "Start_Column", "SC", refuse, 0 },
	{ "End_Column", "EC", refuse, 0 },
	{ "Version", "MV", refuse, 0 },
	{ "Histogram_Type", "HT", refuse, 0 },
	{ "Histogram_Name", "HN", refuse, 0 },
	{ "Histogram_Grid_Size", "HS", refuse, 0 },
	{ "Radiosity_File_Name", NULL, refuse, 0 },
	{ "Radiosity_From_File", NULL, refuse, 0 },
	{ "Radiosity_To_File", NULL, refuse, 0 },
	{ "Radiosity_Vain_Pretrace", NULL, refuse, 0 },
	{ "Include_Header", "HI", refuse, 0 },
	{ "Stochastic_Seed", NULL, refuse, 0 },
};

#define NOPTIONS (sizeof options / sizeof options[0])

bool pov_is_key(const char *key)
{
	for (size_t i = 0; i < NOPTIONS; i++)
		if (options[i].key && strcasecmp(options[i].key, key) == 0)
			return true;
	return false;
}

bool pov_apply_key(struct cli_options *o, const char *key, const char *value)
{
	for (size_t i = 0; i < NOPTIONS; i++) {
		if (options[i].key && strcasecmp(options[i].key, key) == 0) {
			struct pov_arg a = { options[i].key, 0, value };
			return options[i].apply(o, &options[i], &a);
		}
	}
	cli_error(o, "'%s' is not an option of POV-Ray that cscene knows", key);
	return false;
}

bool pov_apply_switch(struct cli_options *o, const char *sw)
{
	assert(sw[0] == '+' || sw[0] == '-');
	const struct pov_opt *best = NULL;
	size_t best_len = 0;
	for (size_t i = 0; i < NOPTIONS; i++) {
		const char *letters = options[i].sw;
		size_t n = letters ? strlen(letters) : 0;
		if (n > best_len && strncasecmp(sw + 1, letters, n) == 0)
			best = &options[i], best_len = n;
	}
	if (!best) {
		cli_error(o, "'%s' is not a switch of POV-Ray that cscene knows", sw);
		return false;
	}
	char name[8];
	snprintf(name, sizeof name, "%c%s", sw[0], best->sw);
	struct pov_arg a = { name, sw[0] == '+' ? 1 : -1, sw + 1 + best_len };
	return best->apply(o, best, &a);
}

/* ---------------------------------------------------- the command line */

static bool has_suffix(const char *s, size_t n, const char *suffix)
{
	size_t k = strlen(suffix);
	return n >= k && strncasecmp(s + n - k, suffix, k) == 0;
}

/* FILE.ini or FILE.ini[Section] */
static bool is_ini_name(const char *arg)
{
	size_t n = strlen(arg);
	const char *bracket = strchr(arg, '[');
	if (bracket && n && arg[n - 1] == ']')
		n = (size_t)(bracket - arg);
	return has_suffix(arg, n, ".ini");
}

/* Key=Value (Declare=quality=high): a word of letters, digits and '_'
 * before the '='; pov_apply_key tells an unknown one.  A file name has a
 * '.' or '/' before any '='. */
static bool is_key_value(const char *arg, char *key, size_t cap)
{
	const char *eq = strchr(arg, '=');
	if (!eq || eq == arg || (size_t)(eq - arg) >= cap)
		return false;
	for (const char *c = arg; c < eq; c++)
		if (!isalnum((unsigned char)*c) && *c != '_')
			return false;
	memcpy(key, arg, (size_t)(eq - arg));
	key[eq - arg] = '\0';
	return true;
}

/* A switch of POV-Ray's on the command line: anything after '+', and '-'
 * with a capital letter that is none of the GNU short options -W -H -D
 * -I -V (whose POV-Ray readings pov_parse_args sorts out).  Lower case
 * after '-' stays GNU's (-j 2, -o out.png). */
static bool is_pov_switch(const char *arg)
{
	if (arg[0] == '+')
		return arg[1] != '\0';
	return arg[0] == '-' && arg[1] >= 'A' && arg[1] <= 'Z' &&
	       !strchr("WHDIV", arg[1]);
}

/* -D NAME=VALUE defines.  A -D before no word, an option, or a word
 * without '=' that is a file or the last argument (the scene) is
 * POV-Ray's display off: "-D +WT2", "-D pool.pov".  "-D novalue x.csc"
 * stays a define, to be reported as one. */
static bool is_display_off(int argc, char **argv, int i)
{
	if (i + 1 == argc)
		return true;
	const char *next = argv[i + 1];
	if (strchr(next, '='))
		return false;
	return next[0] == '+' || next[0] == '-' || i + 2 == argc ||
	       access(next, F_OK) == 0;
}

int pov_parse_args(struct cli_options *o, int argc, char **argv,
		   char **gnu_argv)
{
	int n = 0;
	gnu_argv[n++] = argv[0];
	for (int i = 1; i < argc; i++) {
		const char *arg = argv[i];
		char key[64];
		bool ok = true;
		if (strcmp(arg, "--") == 0) {
			while (i < argc)
				gnu_argv[n++] = argv[i++];
			break;
		}
		if (cli_takes_value(arg)) {
			if (strcmp(arg, "-D") == 0 && is_display_off(argc, argv, i))
				continue;
			gnu_argv[n++] = argv[i];
			if (i + 1 < argc)
				gnu_argv[n++] = argv[++i];
			continue;
		}
		if (strcmp(arg, "-V") == 0 && argc > 2)
			continue;	/* POV-Ray's verbose off; alone, --version */
		if (is_pov_switch(arg))
			ok = pov_apply_switch(o, arg);
		else if (arg[0] != '-' && is_ini_name(arg))
			ok = pov_read_ini(o, arg, 0);
		else if (arg[0] != '-' && is_key_value(arg, key, sizeof key))
			ok = pov_apply_key(o, key, strchr(arg, '=') + 1);
		else
			gnu_argv[n++] = argv[i];
		if (!ok)
			return -1;
	}
	gnu_argv[n] = NULL;
	return n;
}
