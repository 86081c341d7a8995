/*
 * main.c: the cscene command.  Runs the pipeline of DESIGN.md one stage
 * after the other (parse and evaluate, build the world, render, write) and
 * turns the worst diagnostic into the exit status: 0 ok, 1 scene error,
 * 2 usage or I/O error.
 */
#include "cscene.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "accel/world.h"
#include "base/afile.h"
#include "base/alloc.h"
#include "base/clock.h"
#include "base/diag.h"
#include "cli/export_pov.h"
#include "cli/options.h"
#include "image/film.h"
#include "lang/eval.h"
#include "lang/parse.h"
#include "render/render.h"
#include "scene/dump.h"
#include "scene/scene.h"

enum { EXIT_SCENE = 1, EXIT_USAGE = 2 };

/* SCENE's base name with its extension replaced by .png, in the current
 * directory (as POV-Ray names its output).  Returns a malloc'd string. */
static char *default_output_name(const char *scene)
{
	const char *base = strrchr(scene, '/');
	base = base ? base + 1 : scene;
	const char *dot = strrchr(base, '.');
	size_t n = dot && dot != base ? (size_t)(dot - base) : strlen(base);
	char *out = cs_malloc(n + 5);
	memcpy(out, base, n);
	memcpy(out + n, ".png", 5);
	return out;
}

/* An unreadable scene is an I/O error (status 2), told apart here before
 * the evaluator, for which every failure is a scene error.  O_NONBLOCK:
 * opening a FIFO must not wait for a writer.  false with why set. */
static bool is_readable_file(const char *path, const char **why)
{
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
	if (fd < 0) {
		*why = strerror(errno);
		return false;
	}
	struct stat st;
	*why = fstat(fd, &st) != 0 ? strerror(errno)
	     : S_ISDIR(st.st_mode) ? "it is a directory"
	     : !S_ISREG(st.st_mode) ? "it is not a regular file (a device, "
				      "a FIFO or a socket)"
	     : (uint64_t)st.st_size > SOURCE_MAX_BYTES
		     ? "it is larger than a scene may be (2 GiB)"
	     : NULL;
	close(fd);
	return *why == NULL;
}

/* Whether a and b name one existing file (links and hard links too). */
static bool same_file(const char *a, const char *b)
{
	struct stat sa, sb;
	return stat(a, &sa) == 0 && stat(b, &sb) == 0 &&
	       sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

/* An output must never replace the scene it is made from ('cscene s.png'
 * with a scene named s.png, -o or --export-pov naming the scene), nor
 * one output the other.  Checked before any work. */
static bool outputs_are_safe(const struct cli_options *o, const char *scene,
			     const char *image)
{
	const char *outs[2] = { image, o->export_pov };
	for (int i = 0; i < 2; i++) {
		if (outs[i] && same_file(outs[i], scene)) {
			diag_plain(DIAG_ERROR, "the output '%s' is the scene file "
				   "'%s': choose another name", outs[i], scene);
			return false;
		}
	}
	if (image && o->export_pov && (strcmp(image, o->export_pov) == 0 ||
				       same_file(image, o->export_pov))) {
		diag_plain(DIAG_ERROR, "-o and --export-pov name the same file "
			   "'%s'", image);
		return false;
	}
	return true;
}

static int dump_ast(const char *path)
{
	struct arena arena;
	arena_init(&arena);
	const struct cs_source *src = source_from_file(&arena, path, NULL, 0);
	int status = 0;
	if (!src) {
		diag_plain(DIAG_ERROR, "cannot read '%s': %s", path, strerror(errno));
		status = EXIT_USAGE;
	} else {
		int nerr = 0;
		struct ast_list *items = parse_source(&arena, src, &nerr);
		if (nerr)
			status = EXIT_SCENE;
		else
			ast_dump(stdout, items);
	}
	arena_fini(&arena);
	return status;
}

static void print_scene_stats(const struct sc_scene *s, double seconds)
{
	fprintf(stderr, "parse+eval: %.3f s, %zu objects, %zu lights, %zu KiB scene arena\n",
		seconds, s->nobjects, s->nlights, s->arena.used_bytes / 1024);
}

static void print_world_stats(const struct world_stats *ws)
{
	fprintf(stderr,
		"world: %zu primitives (%zu bounded, %zu unbounded, %zu triangles), "
		"BVH %zu nodes, %zu KiB, built in %.3f s\n",
		ws->nprims, ws->nbounded, ws->nunbounded, ws->ntriangles,
		ws->bvh_nodes, ws->bvh_bytes / 1024, ws->build_seconds);
}

/* Builds the world, renders and writes the image. */
static int render_and_write(const struct cli_options *o, const struct sc_scene *scene)
{
	char *fallback = o->output ? NULL : default_output_name(o->scene);
	const char *out = o->output ? o->output : fallback;
	int status = 0;
	if (image_format_from_name(out) == IMG_UNKNOWN) {
		diag_plain(DIAG_ERROR, "cannot tell the image format of '%s': "
			   "use a .png or .exr name", out);
		cs_free(fallback);
		return EXIT_USAGE;
	}
	struct world_stats ws;
	memset(&ws, 0, sizeof ws);
	struct world *w = world_build(scene, &ws);
	struct film film;
	if (!film_init(&film, o->render.width, o->render.height)) {
		diag_plain(DIAG_ERROR, "an image of %d x %d pixels is too large",
			   o->render.width, o->render.height);
		world_free(w);
		cs_free(fallback);
		return EXIT_USAGE;
	}
	struct render_stats rs;
	memset(&rs, 0, sizeof rs);
	if (!render_scene(scene, w, &o->render, &film, &rs)) {
		diag_plain(DIAG_ERROR, "interrupted: no image written");
		status = EXIT_USAGE;
	}
	else if (!image_write(&film, out, &o->image))
		status = EXIT_USAGE;
	if (o->stats) {
		print_world_stats(&ws);
		render_print_stats(stderr, &rs);
		fprintf(stderr, "peak memory: %.1f MiB\n",
			(double)cs_peak_rss_bytes() / (1024.0 * 1024.0));
	}
	film_fini(&film);
	world_free(w);
	cs_free(fallback);
	return status;
}

/* The image run() would write, or NULL when it renders none. */
static const char *image_name(const struct cli_options *o, char **fallback)
{
	*fallback = NULL;
	if (o->action != ACT_RENDER || (!o->output && o->export_pov))
		return NULL;
	if (o->output)
		return o->output;
	return *fallback = default_output_name(o->scene);
}

static int run(const struct cli_options *o)
{
	char *path = eval_find_file(&o->eval, o->scene);
	if (!path) {
		diag_plain(DIAG_ERROR, "cannot find scene file '%s'", o->scene);
		return EXIT_USAGE;
	}
	const char *why;
	if (!is_readable_file(path, &why)) {
		diag_plain(DIAG_ERROR, "cannot read '%s': %s", path, why);
		cs_free(path);
		return EXIT_USAGE;
	}
	char *fallback;
	bool safe = outputs_are_safe(o, path, image_name(o, &fallback));
	cs_free(fallback);
	if (!safe) {
		cs_free(path);
		return EXIT_USAGE;
	}
	if (o->action == ACT_DUMP_AST) {
		int status = dump_ast(path);
		cs_free(path);
		return status;
	}
	struct sc_scene scene;
	sc_scene_init(&scene);
	double t0 = clock_now();
	bool ok = eval_scene_file(path, &o->eval, &scene);
	double eval_seconds = clock_now() - t0;
	cs_free(path);
	int status = 0;
	if (diag_stop_requested())
		status = EXIT_USAGE;	/* "interrupted", at the place it was */
	else if (!ok || diag_worst() >= DIAG_ERROR)
		status = EXIT_SCENE;
	else if (o->stats)
		print_scene_stats(&scene, eval_seconds);
	if (status == 0 && o->action == ACT_DUMP_SCENE)
		sc_scene_dump(stdout, &scene);
	if (status == 0 && o->export_pov &&
	    !export_pov_write(&scene, o->export_pov, &o->render))
		status = EXIT_USAGE;
	/* --export-pov alone exports; with -o it renders too */
	if (status == 0 && o->action == ACT_RENDER && (o->output || !o->export_pov))
		status = render_and_write(o, &scene);
	sc_scene_fini(&scene);
	return status;
}

/* Ctrl-C, kill, a hang-up, an alarm or SIGUSR1 stop whatever runs (the
 * evaluation, the render, the write) cleanly: no image is written, the old
 * one stays, no temporary is left. */
static void on_interrupt(int sig)
{
	(void)sig;
	render_request_stop();
	diag_request_stop();
}

static void catch_interrupts(void)
{
	static const int stops[] = { SIGINT, SIGTERM, SIGHUP, SIGALRM,
				     SIGUSR1, SIGUSR2 };
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_interrupt;
	sigemptyset(&sa.sa_mask);
	for (size_t i = 0; i < sizeof stops / sizeof stops[0]; i++)
		sigaction(stops[i], &sa, NULL);
	/* A write past ulimit -f, or to a pipe whose reader went, fails with
	 * EFBIG or EPIPE and is reported, instead of killing the process with
	 * its temporary left behind. */
	signal(SIGXFSZ, SIG_IGN);
	signal(SIGPIPE, SIG_IGN);
}

int main(int argc, char **argv)
{
	catch_interrupts();
	cs_set_oom_hook(afile_remove_pending);
	struct cli_options o;
	int status = cli_parse(argc, argv, &o);
	if (status == 0)
		status = run(&o);
	else if (status < 0)
		status = 0;
	cli_options_fini(&o);
	/* a dump or --help lost on a full disk or a closed stdout is an I/O
	 * error, as a lost image is (issue 18) */
	if (fflush(stdout) != 0 || ferror(stdout)) {
		diag_plain(DIAG_ERROR, "cannot write standard output: %s",
			   strerror(errno));
		status = EXIT_USAGE;
	}
	return status;
}
