/*
 * options.c: argument parsing and the include path.  Nothing here knows
 * about scenes beyond the names it hands to the evaluator.
 */
#include "cscene.h"

#include <errno.h>
#include <getopt.h>
#include <stdarg.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/alloc.h"
#include "base/diag.h"
#include "cli/animation.h"
#include "cli/options.h"
#include "cli/pov_options.h"
#include "lang/schema.h"
#include "render/aov.h"

static const struct option long_options[] = {
	{ "output", required_argument, NULL, 'o' },
	{ "width", required_argument, NULL, 'W' },
	{ "height", required_argument, NULL, 'H' },
	{ "define", required_argument, NULL, 'D' },
	{ "include", required_argument, NULL, 'I' },
	{ "threads", required_argument, NULL, 'j' },
	{ "quiet", no_argument, NULL, 'q' },
	{ "help", no_argument, NULL, 'h' },
	{ "version", no_argument, NULL, 'V' },
	{ "check", no_argument, NULL, OPT_CHECK },
	{ "stats", no_argument, NULL, OPT_STATS },
	{ "samples", required_argument, NULL, OPT_SAMPLES },
	{ "no-aa", no_argument, NULL, OPT_NO_AA },
	{ "aa-threshold", required_argument, NULL, OPT_AA_THRESHOLD },
	{ "aa-depth", required_argument, NULL, OPT_AA_DEPTH },
	{ "no-jitter", no_argument, NULL, OPT_NO_JITTER },
	{ "seed", required_argument, NULL, OPT_SEED },
	{ "progress", no_argument, NULL, OPT_PROGRESS },
	{ "no-progress", no_argument, NULL, OPT_NO_PROGRESS },
	{ "png16", no_argument, NULL, OPT_PNG16 },
	{ "exr-float", no_argument, NULL, OPT_EXR_FLOAT },
	{ "exr-primaries", required_argument, NULL, OPT_EXR_PRIMARIES },
	{ "aov", required_argument, NULL, OPT_AOV },
	{ "clock", required_argument, NULL, OPT_CLOCK },
	{ "allow-read", required_argument, NULL, OPT_ALLOW_READ },
	{ "loop-limit", required_argument, NULL, OPT_LOOP_LIMIT },
	{ "memory-limit", required_argument, NULL, OPT_MEMORY_LIMIT },
	{ "dump-ast", no_argument, NULL, OPT_DUMP_AST },
	{ "dump-scene", no_argument, NULL, OPT_DUMP_SCENE },
	{ "export-pov", required_argument, NULL, OPT_EXPORT_POV },
	{ "list-parameters", no_argument, NULL, OPT_LIST_PARAMETERS },
	{ NULL, 0, NULL, 0 },
};

void cli_print_usage(FILE *f)
{
	fputs("usage: cscene [options] FILE\n"
	      "Render a POV-Ray-style scene with caustics and dispersion.\n"
	      "\n"
	      "  -o, --output FILE      image to write (.png or .exr);\n"
	      "                         default: FILE's base name with .png\n"
	      "  -W, --width N          image width in pixels (default 320)\n"
	      "  -H, --height N         image height in pixels (default 240)\n"
	      "  -D, --define NAME=VAL  declare NAME before the scene runs\n"
	      "                         (a number if VAL reads as one, else a string)\n"
	      "  -I, --include DIR      search DIR for FILE and #include files\n"
	      "      --allow-read DIR   let the scene read files under DIR too\n"
	      "  -j, --threads N        render threads (default: all cores)\n"
	      "      --samples N        N jittered samples per pixel instead of\n"
	      "                         adaptive anti-aliasing\n"
	      "      --no-aa            one sample per pixel (no adaptive AA)\n"
	      "      --aa-threshold T   adaptive AA: colour difference that splits\n"
	      "                         a pixel (default 0.3, POV-Ray's +A)\n"
	      "      --aa-depth N       adaptive AA: levels of splitting, 1 to 8\n"
	      "                         (default 3, POV-Ray's +R)\n"
	      "      --no-jitter        sample points unjittered (POV-Ray's -J)\n"
	      "      --seed N           base random seed (default 0)\n"
	      "      --clock F          value of the clock identifier (a still)\n"
	      "      --loop-limit N     loop iterations, macro calls and includes\n"
	      "                         the whole evaluation may run (default 1e7)\n"
	      "      --memory-limit MIB memory the evaluation may hold (default 4096)\n"
	      "      --png16            16-bit PNG\n"
	      "      --exr-float        32-bit float EXR (default half)\n"
	      "      --exr-primaries P  EXR colours in rec2020 (default) or rec709\n"
	      "      --aov LIST         EXR layers besides the beauty, e.g.\n"
	      "                         direct,caustics,emission,background,\n"
	      "                         Z,N,albedo,object_id\n"
	      "      --check            parse and evaluate only; write no image\n"
	      "      --stats            print statistics after rendering\n"
	      "      --progress         progress bar even when stderr is no terminal\n"
	      "      --no-progress      no progress bar\n"
	      "      --dump-ast         print the syntax tree and stop\n"
	      "      --dump-scene       print the evaluated scene and stop\n"
	      "      --export-pov OUT   write the evaluated scene as POV-Ray SDL\n"
	      "      --list-parameters  print every block's parameters and stop\n"
	      "  -q, --quiet            no progress bar\n"
	      "  -h, --help             show this help\n"
	      "  -V, --version          show the version\n"
	      "\n"
	      "POV-Ray 3.7's switches (+W640 +A0.3 +KFF24 -D), Key=Value options\n"
	      "(Declare=quality=high) and .ini files (render.ini[Section]) mean\n"
	      "what they do in POV-Ray; cscene(1) lists them.\n"
	      "\n"
	      "FILE and #include files are looked up in the current directory,\n"
	      "the -I directories, $CSCENE_PATH (colon-separated) and the stdlib.\n"
	      "Exit status: 0 success, 1 error in the scene, 2 usage or I/O error.\n",
	      f);
}

static void report(const struct cli_options *o, enum diag_level level,
		   const char *fmt, va_list ap)
{
	if (o->where.src) {
		diag_vat(level, o->where, fmt, ap);
		return;
	}
	char msg[1024];
	vsnprintf(msg, sizeof msg, fmt, ap);
	diag_plain(level, "%s", msg);
}

void cli_error(const struct cli_options *o, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(o, DIAG_ERROR, fmt, ap);
	va_end(ap);
}

void cli_warning(const struct cli_options *o, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(o, DIAG_WARNING, fmt, ap);
	va_end(ap);
}

void cli_add_include(struct cli_options *o, const char *dir)
{
	CS_GROW(o->include_dirs, o->include_cap, o->ninclude_dirs + 1);
	o->include_dirs[o->ninclude_dirs++] = cs_strdup(dir);
}

const char *cli_keep(struct cli_options *o, const char *s)
{
	CS_GROW(o->kept, o->kept_cap, o->nkept + 1);
	return o->kept[o->nkept++] = cs_strdup(s);
}

#define SHORT_OPTIONS "o:W:H:D:I:j:qhV"

bool cli_takes_value(const char *arg)
{
	if (arg[0] != '-' || !arg[1])
		return false;
	if (arg[1] == '-') {
		for (const struct option *l = long_options; l->name; l++)
			if (strcmp(arg + 2, l->name) == 0)
				return l->has_arg == required_argument;
		return false;
	}
	for (const char *c = arg + 1; *c; c++) {
		const char *s = *c != ':' ? strchr(SHORT_OPTIONS, *c) : NULL;
		if (!s)
			return false;
		if (s[1] == ':')
			return c[1] == '\0';
	}
	return false;
}

static void add_read_dir(struct cli_options *o, const char *dir)
{
	CS_GROW(o->read_dirs, o->read_cap, o->nread_dirs + 1);
	o->read_dirs[o->nread_dirs++] = cs_strdup(dir);
}

static bool is_directory(const char *path)
{
	return access(path, X_OK) == 0;
}

/* The stdlib beside the executable (a build tree: BIN/stdlib or
 * BIN/../stdlib), else an install relative to it (BIN/../share/cscene, so
 * a DESTDIR or moved install works), else the configured DATADIR. */
static void add_stdlib_dirs(struct cli_options *o)
{
	static const char *const beside_exe[] = { "/stdlib", "/../stdlib",
						  "/../share/cscene" };
	char exe[PATH_MAX];
	ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
	char *slash = n > 0 ? (exe[n] = '\0', strrchr(exe, '/')) : NULL;
	if (slash) {
		*slash = '\0';
		for (size_t i = 0; i < sizeof beside_exe / sizeof *beside_exe; i++) {
			char dir[PATH_MAX + 32];
			snprintf(dir, sizeof dir, "%s%s", exe, beside_exe[i]);
			if (is_directory(dir)) {
				cli_add_include(o, dir);
				return;
			}
		}
	}
	cli_add_include(o, CSCENE_DATADIR);
}

static void add_env_path(struct cli_options *o)
{
	const char *env = getenv("CSCENE_PATH");
	if (!env)
		return;
	char *copy = cs_strdup(env), *save = NULL;
	for (char *d = strtok_r(copy, ":", &save); d; d = strtok_r(NULL, ":", &save))
		cli_add_include(o, d);
	cs_free(copy);
}

static bool add_define(struct cli_options *o, const char *arg, const char *opt)
{
	const char *eq = strchr(arg, '=');
	if (!eq || eq == arg) {
		cli_error(o, "%s expects NAME=VALUE, not '%s'", opt, arg);
		return false;
	}
	char *name = cs_strdup(arg);
	name[eq - arg] = '\0';
	if (!eval_is_declarable(name)) {
		cli_error(o, "%s %s: not a name a scene can declare", opt,
			  name);
		cs_free(name);
		return false;
	}
	/* "nan", "inf" or 1e999 read as numbers, and no such number may
	 * enter a scene */
	char *end;
	const char *value = eq + 1;
	double f = strtod(value, &end);
	if (*value && !*end && !isfinite(f)) {
		cli_error(o, "%s %s: '%s' is not a finite number", opt,
			  name, value);
		cs_free(name);
		return false;
	}
	CS_GROW(o->defines, o->define_cap, o->ndefines + 1);
	o->defines[o->ndefines++] = (struct eval_define){ name, name + (eq - arg) + 1 };
	return true;
}

static bool parse_long(const struct cli_options *o, const char *opt,
		       const char *s, long lo, long hi, long *out)
{
	char *end;
	errno = 0;
	long v = strtol(s, &end, 10);
	if (errno || end == s || *end || v < lo || v > hi) {
		cli_error(o, "%s expects a whole number from %ld to %ld, not '%s'",
			  opt, lo, hi, s);
		return false;
	}
	*out = v;
	return true;
}

/* POV-Ray's +A: a difference in 0..1 colour units (3 is every channel). */
static bool parse_threshold(const struct cli_options *o, const char *opt,
			    const char *s, cs_real *out)
{
	char *end;
	double v = strtod(s, &end);
	if (end == s || *end || !(v >= 0 && v <= 3)) {
		cli_error(o, "%s expects a number from 0 to 3, not '%s'", opt, s);
		return false;
	}
	*out = v;
	return true;
}

static int online_cores(void)
{
	long n = sysconf(_SC_NPROCESSORS_ONLN);
	return n > 0 ? (int)n : 1;
}

static void set_defaults(struct cli_options *o)
{
	memset(o, 0, sizeof *o);
	render_options_default(&o->render);
	o->render.width = 320;
	o->render.height = 240;
	o->render.threads = online_cores();
	o->render.progress = isatty(STDERR_FILENO);
	o->image.png_bits = 8;
	o->image.exr_half = true;
	o->anim.initial_frame = o->anim.final_frame = 1;
	o->anim.final_clock = 1;
}

static bool parse_primaries(struct cli_options *o, const char *name,
			    const char *arg)
{
	if (strcmp(arg, "rec2020") == 0)
		o->image.exr_primaries = IMG_REC2020;
	else if (strcmp(arg, "rec709") == 0)
		o->image.exr_primaries = IMG_REC709;
	else
		cli_error(o, "%s expects rec2020 or rec709, not '%s'", name, arg);
	return strcmp(arg, "rec2020") == 0 || strcmp(arg, "rec709") == 0;
}

static bool parse_aov(struct cli_options *o, const char *name, const char *arg)
{
	char bad[AOV_NAME_MAX];
	if (aov_parse(arg, &o->render.aov, bad))
		return true;
	cli_error(o, "%s: unknown layer '%s' (known: %s)", name, bad,
		  aov_known_names());
	return false;
}

/* The option's name in messages: as the user wrote it, or the long name */
#define NAME(gnu) (name ? name : (gnu))

bool cli_apply(struct cli_options *o, int c, const char *arg, const char *name)
{
	long v;
	switch (c) {
	case 'o': o->output = arg; o->pov_output = false; return true;
	case 'W': return parse_long(o, NAME("--width"), arg, 1, 65536, &v) && (o->render.width = (int)v);
	case 'H': return parse_long(o, NAME("--height"), arg, 1, 65536, &v) && (o->render.height = (int)v);
	case 'D': return add_define(o, arg, NAME("-D"));
	case 'I': cli_add_include(o, arg); return true;
	case OPT_ALLOW_READ: add_read_dir(o, arg); return true;
	case 'j': return parse_long(o, NAME("--threads"), arg, 1, 1024, &v) && (o->render.threads = (int)v);
	case 'q': o->quiet = true; o->render.progress = false; return true;
	case 'h': o->action = ACT_HELP; return true;
	case 'V': o->action = ACT_VERSION; return true;
	case OPT_CHECK: o->action = ACT_CHECK; return true;
	case OPT_STATS: o->stats = true; return true;
	case OPT_SAMPLES:
		o->render.adaptive_aa = false;
		return parse_long(o, NAME("--samples"), arg, 1, 65536, &v) && (o->render.samples = (int)v);
	case OPT_NO_AA: o->render.adaptive_aa = false; return true;
	case OPT_AA_THRESHOLD: return parse_threshold(o, NAME("--aa-threshold"), arg, &o->render.aa_threshold);
	case OPT_AA_DEPTH: return parse_long(o, NAME("--aa-depth"), arg, 1, 8, &v) && (o->render.aa_depth = (int)v);
	case OPT_NO_JITTER: o->render.aa_jitter = false; return true;
	case OPT_SEED: return parse_long(o, NAME("--seed"), arg, 0, LONG_MAX, &v) && ((o->render.seed = (uint64_t)v), true);
	case OPT_PROGRESS: o->render.progress = true; return true;
	case OPT_NO_PROGRESS: o->render.progress = false; return true;
	case OPT_PNG16: o->image.png_bits = 16; return true;
	case OPT_EXR_FLOAT: o->image.exr_half = false; return true;
	case OPT_EXR_PRIMARIES: return parse_primaries(o, NAME("--exr-primaries"), arg);
	case OPT_AOV: return parse_aov(o, NAME("--aov"), arg);
	case OPT_LOOP_LIMIT: return parse_long(o, NAME("--loop-limit"), arg, 1, LONG_MAX, &v) && ((o->eval.loop_limit = v), true);
	case OPT_MEMORY_LIMIT: return parse_long(o, NAME("--memory-limit"), arg, 1, 1L << 30, &v) && ((o->eval.memory_limit = (size_t)v << 20), true);
	case OPT_CLOCK: {
		char *end;
		o->eval.clock = strtod(arg, &end);
		if (end == arg || *end || !isfinite(o->eval.clock)) {
			cli_error(o, "%s expects a finite number, not '%s'", NAME("--clock"), arg);
			return false;
		}
		o->anim.clock_given = true;
		return true;
	}
	case OPT_DUMP_AST: o->action = ACT_DUMP_AST; return true;
	case OPT_DUMP_SCENE: o->action = ACT_DUMP_SCENE; return true;
	case OPT_EXPORT_POV: o->export_pov = arg; return true;
	case OPT_LIST_PARAMETERS: o->action = ACT_LIST_PARAMETERS; return true;
	default: return false;	/* getopt already said what was wrong */
	}
}

#undef NAME

static int usage_error(void)
{
	fputs("Try 'cscene --help' for more information.\n", stderr);
	return 2;
}

int cli_parse(int argc, char **argv, struct cli_options *o)
{
	set_defaults(o);
	/* POV-Ray's switches, Key=Value options and .ini files are applied
	 * first, in their order; what is left is parsed the GNU way */
	char **gnu_argv = cs_malloc(sizeof *gnu_argv * ((size_t)argc + 1));
	int gnu_argc = pov_parse_args(o, argc, argv, gnu_argv);
	if (gnu_argc < 0) {
		cs_free(gnu_argv);
		return usage_error();
	}
	/* "-": operands come back in order as code 1, so the scene may sit
	 * anywhere and no argument is moved */
	opterr = 1;
	optind = 1;
	int c;
	const char *operand = NULL;
	int noperands = 0;
	while ((c = getopt_long(gnu_argc, gnu_argv, "-" SHORT_OPTIONS, long_options, NULL)) != -1) {
		if (c == 1) {
			operand = optarg;
			noperands++;
			continue;
		}
		if (!cli_apply(o, c, optarg, NULL)) {
			cs_free(gnu_argv);
			return usage_error();
		}
	}
	for (; optind < gnu_argc; optind++, noperands++)	/* after "--" */
		operand = gnu_argv[optind];
	cs_free(gnu_argv);
	if (o->action == ACT_HELP) {
		cli_print_usage(stdout);
		return -1;
	}
	if (o->action == ACT_VERSION) {
		printf("cscene %s\n", CSCENE_VERSION);
		return -1;
	}
	if (o->action == ACT_LIST_PARAMETERS) {
		sch_print(stdout);
		return -1;
	}
	if (noperands + (o->scene != NULL) != 1) {
		diag_plain(DIAG_ERROR, noperands + (o->scene != NULL) == 0
			   ? "no scene file given" : "only one scene file may be given");
		return usage_error();
	}
	if (operand)
		o->scene = operand;
	if (!*o->scene) {
		diag_plain(DIAG_ERROR, "the scene file name is empty");
		return usage_error();
	}
	if (!anim_check(&o->anim))
		return usage_error();
	add_env_path(o);
	add_stdlib_dirs(o);
	o->eval.include_dirs = o->include_dirs;
	o->eval.ninclude_dirs = o->ninclude_dirs;
	o->eval.read_dirs = o->read_dirs;
	o->eval.nread_dirs = o->nread_dirs;
	o->eval.defines = o->defines;
	o->eval.ndefines = o->ndefines;
	o->eval.image_width = o->render.width;
	o->eval.image_height = o->render.height;
	return 0;
}

void cli_options_fini(struct cli_options *o)
{
	for (size_t i = 0; i < o->ninclude_dirs; i++)
		cs_free((void *)o->include_dirs[i]);
	cs_free(o->include_dirs);
	for (size_t i = 0; i < o->nread_dirs; i++)
		cs_free((void *)o->read_dirs[i]);
	cs_free(o->read_dirs);
	for (size_t i = 0; i < o->ndefines; i++)
		cs_free((void *)o->defines[i].name);
	cs_free(o->defines);
	for (size_t i = 0; i < o->nkept; i++)
		cs_free(o->kept[i]);
	cs_free(o->kept);
}
