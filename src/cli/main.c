/*
 * main.c: the cscene command.  Runs the pipeline of DESIGN.md one stage
 * after the other (parse and evaluate, build the world, render, write) and
 * turns the worst diagnostic into the exit status: 0 ok, 1 scene error,
 * 2 usage or I/O error.
 */
#include "cscene.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "accel/bvh.h"
#include "accel/world.h"
#include "base/afile.h"
#include "base/alloc.h"
#include "base/clock.h"
#include "base/cluster.h"
#include "base/diag.h"
#include "cli/animation.h"
#include "cli/export_pov.h"
#include "cli/options.h"
#include "cli/stats.h"
#include "image/film.h"
#include "lang/eval.h"
#include "lang/parse.h"
#include "render/render.h"
#include "scene/dump.h"
#include "scene/scene.h"

enum { EXIT_SCENE = 1, EXIT_USAGE = 2 };

/* DIR followed by SCENE's base name with its extension replaced by ext
 * (as POV-Ray names its output).  Returns a malloc'd string. */
static char *default_output_name(const char *dir, const char *scene,
				 const char *ext)
{
	const char *base = strrchr(scene, '/');
	base = base ? base + 1 : scene;
	const char *dot = strrchr(base, '.');
	int n = (int)(dot && dot != base ? (size_t)(dot - base) : strlen(base));
	size_t size = strlen(dir) + (size_t)n + strlen(ext) + 1;
	char *out = cs_malloc(size);
	snprintf(out, size, "%s%.*s%s", dir, n, base, ext);
	return out;
}

/* The image a frame writes: -o's name; +O's, with Output_File_Type's
 * extension when it has none and the scene's name in it when it is a
 * directory (ends with '/'), as POV-Ray; else the scene's base name.  In
 * an animation, numbered.  Returns a malloc'd string. */
static char *output_name(const struct cli_options *o, long frame)
{
	const char *ext = o->pov_extension ? o->pov_extension : ".png";
	const char *out = o->output;
	size_t n = out ? strlen(out) : 0;
	char *name;
	if (!out)
		name = default_output_name("", o->scene, ext);
	else if (o->pov_output && out[n - 1] == '/')
		name = default_output_name(out, o->scene, ext);
	else if (o->pov_output && image_format_from_name(out) == IMG_UNKNOWN) {
		name = cs_malloc(n + strlen(ext) + 1);
		memcpy(name, out, n);
		strcpy(name + n, ext);
	} else
		name = cs_strdup(out);
	if (!anim_is_animation(&o->anim))
		return name;
	char *numbered = anim_frame_name(&o->anim, name, frame);
	cs_free(name);
	return numbered;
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

/* Builds the world, renders and writes the image out. */
static int render_and_write(const struct cli_options *o, const struct sc_scene *scene,
			    const char *out)
{
	int status = 0;
	if (image_format_from_name(out) == IMG_UNKNOWN) {
		diag_plain(DIAG_ERROR, "cannot tell the image format of '%s': "
			   "use a .png or .exr name", out);
		return EXIT_USAGE;
	}
	if (o->render.aov && image_format_from_name(out) != IMG_EXR) {
		diag_plain(DIAG_ERROR, "--aov writes its layers into OpenEXR "
			   "only: '%s' is not an .exr name", out);
		return EXIT_USAGE;
	}
	struct world_stats ws;
	memset(&ws, 0, sizeof ws);
	bvh_build_threads(o->render.threads);
	struct world *w = world_build(scene, &ws);
	struct film film;
	if (!film_init(&film, o->render.width, o->render.height)) {
		diag_plain(DIAG_ERROR, "an image of %d x %d pixels is too large",
			   o->render.width, o->render.height);
		world_free(w);
		return EXIT_USAGE;
	}
	struct render_stats rs;
	memset(&rs, 0, sizeof rs);
	if (!render_scene(scene, w, &o->render, &film, &rs)) {
		diag_plain(DIAG_ERROR, "interrupted: no image written");
		status = EXIT_USAGE;
	}
	else if (cluster_rank() == 0 && !image_write(&film, out, &o->image))
		status = EXIT_USAGE;	/* rank 0 holds the image (eye_share.h) */
	if (o->stats && cluster_rank() == 0) {
		print_world_stats(&ws);
		stats_print(stderr, &rs);
		fprintf(stderr, "peak memory: %.1f MiB\n",
			(double)cs_peak_rss_bytes() / (1024.0 * 1024.0));
	}
	film_fini(&film);
	world_free(w);
	return status;
}

/* Whether a stop was asked for: here or, while the ranks of mpirun share
 * frames, on any of them; then every rank takes the stop as its own.  A
 * signal mpirun passes on reaches each rank at its own moment, and the
 * ranks must go into a frame's collectives together or not at all.
 * Collective (a copy for a cluster of one). */
static bool stop_agreed(void)
{
	if (cluster_all(!diag_stop_requested()))
		return false;
	diag_request_stop();
	render_request_stop();
	return true;
}

/* Whether frame's run renders an image: --export-pov alone exports, and
 * with -o it renders too. */
static bool renders_image(const struct cli_options *o)
{
	return o->action == ACT_RENDER && (o->output || !o->export_pov);
}

/* One frame (a still is one): evaluates the scene with the frame's clock,
 * then dumps, exports or renders it. */
static int run_frame(const struct cli_options *o, const char *path, long frame)
{
	bool animation = anim_is_animation(&o->anim);
	char *image = renders_image(o) ? output_name(o, frame) : NULL;
	char *export = !o->export_pov ? NULL : animation
		? anim_frame_name(&o->anim, o->export_pov, frame)
		: cs_strdup(o->export_pov);
	struct cli_options frame_options = *o;
	frame_options.export_pov = export;
	int status = 0;
	if (!outputs_are_safe(&frame_options, path, image))
		status = EXIT_USAGE;
	struct eval_options eval = o->eval;
	anim_set_frame(&o->anim, frame, &eval);
	if (status == 0 && animation && !o->quiet)
		diag_plain(DIAG_NOTE, "frame %ld (%ld to %ld), clock %g", frame,
			   anim_first_frame(&o->anim), anim_last_frame(&o->anim),
			   eval.clock);
	struct sc_scene scene;
	sc_scene_init(&scene);
	if (status == 0) {
		double t0 = clock_now();
		bool ok = eval_scene_file(path, &eval, &scene);
		double eval_seconds = clock_now() - t0;
		if (diag_stop_requested())
			status = EXIT_USAGE;	/* "interrupted", at the place it was */
		else if (!ok || diag_worst() >= DIAG_ERROR)
			status = EXIT_SCENE;
		else if (o->stats)
			print_scene_stats(&scene, eval_seconds);
	}
	bool speaks = cluster_rank() == 0;	/* for the cluster */
	if (status == 0 && o->action == ACT_DUMP_SCENE && speaks) {
		if (animation)
			printf("frame %ld\n", frame);
		sc_scene_dump(stdout, &scene);
	}
	if (status == 0 && export && speaks &&
	    !export_pov_write(&scene, export, &o->render))
		status = EXIT_USAGE;
	/* every rank evaluates; a stop during it on one stops all */
	if (image && stop_agreed() && status == 0) {
		diag_plain(DIAG_ERROR, "interrupted: no image written");
		status = EXIT_USAGE;
	}
	if (status == 0 && image)
		status = render_and_write(o, &scene, image);
	sc_scene_fini(&scene);
	cs_free(image);
	cs_free(export);
	return status;
}

/* Where the ranks other than 0 send their messages, which rank 0's say
 * too: the same scene gives each rank the same ones. */
static FILE *quiet_stream(void)
{
	static FILE *null;
	if (!null)
		null = fopen("/dev/null", "w");
	return null;	/* NULL: stderr after all */
}

static int run(const struct cli_options *o)
{
	char *path = eval_find_file(&o->eval, o->scene);
	if (!path) {
		diag_plain(DIAG_ERROR, "cannot find scene file '%s'", o->scene);
		return EXIT_USAGE;
	}
	const char *why;
	int status = 0;
	if (!is_readable_file(path, &why)) {
		diag_plain(DIAG_ERROR, "cannot read '%s': %s", path, why);
		status = EXIT_USAGE;
	} else if (o->action == ACT_DUMP_AST) {
		status = outputs_are_safe(o, path, NULL) ? dump_ast(path) : EXIT_USAGE;
	} else {
		long first = anim_first_frame(&o->anim), last = anim_last_frame(&o->anim);
		/* under mpirun, more frames than ranks go to the ranks in turn,
		 * each rendering its own alone; else every frame is shared */
		int ranks = cluster_size(), mine = 0;
		if (ranks > 1 && last - first + 1 > ranks)
			mine = cluster_go_solo();
		else if (cluster_rank() != 0)
			diag_set_stream(quiet_stream());	/* rank 0 speaks for all */
		/* consecutive frames of this process share a light pass
		 * where nothing it reads changes (render/lp_reuse.h) */
		struct cli_options each = *o;
		if (anim_is_animation(&o->anim))
			each.render.reuse = lp_reuse_new();
		for (long f = first; status == 0 && f <= last; f++) {
			if (cluster_size() == 1 && ranks > 1 && (f - first) % ranks != mine)
				continue;
			/* a stop between two frames: the frames done stay */
			if (stop_agreed()) {
				diag_plain(DIAG_ERROR, "interrupted before frame %ld: "
					   "no image written for it or later ones", f);
				status = EXIT_USAGE;
			} else {
				status = run_frame(&each, path, f);
			}
		}
		lp_reuse_free(each.render.reuse);
	}
	cs_free(path);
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

/* The evaluator recurses as deep as the scene nests (its budgets: 1000
 * AST levels, 4 MiB of macro frames), which fits the usual 8 MiB stack;
 * under a smaller ulimit -s (256 KiB on some systems) the run gets a
 * thread with a stack of that size instead.  Only then: a thread's stack
 * is address space reserved whole, which ulimit -v counts. */
#define RUN_STACK_BYTES (8u << 20)

struct run_call {
	const struct cli_options *o;
	int status;
};

static void *run_thread(void *arg)
{
	struct run_call *c = arg;
	c->status = run(c->o);
	return NULL;
}

static bool stack_is_small(void)
{
	struct rlimit r;
	return getrlimit(RLIMIT_STACK, &r) == 0 && r.rlim_cur != RLIM_INFINITY &&
	       r.rlim_cur < RUN_STACK_BYTES;
}

static int run_on_own_stack(const struct cli_options *o)
{
	if (!stack_is_small())
		return run(o);
	struct run_call c = { o, 0 };
	pthread_attr_t attr;
	pthread_t tid;
	pthread_attr_init(&attr);
	pthread_attr_setstacksize(&attr, RUN_STACK_BYTES);
	bool started = pthread_create(&tid, &attr, run_thread, &c) == 0;
	pthread_attr_destroy(&attr);
	if (!started)
		return run(o);	/* no thread to be had: the stack we have */
	pthread_join(tid, NULL);
	return c.status;
}

int main(int argc, char **argv)
{
	cluster_begin(&argc, &argv);
	catch_interrupts();
	cs_set_oom_hook(afile_remove_pending);
	struct cli_options o;
	int status = cli_parse(argc, argv, &o);
	if (cluster_rank() != 0)
		o.render.progress = false;	/* one bar, rank 0's */
	if (status == 0)
		status = run_on_own_stack(&o);
	else if (status < 0)
		status = 0;
	cli_options_fini(&o);
	cluster_end();
	/* a dump or --help lost on a full disk or a closed stdout is an I/O
	 * error, as a lost image is (issue 18) */
	if (fflush(stdout) != 0 || ferror(stdout)) {
		diag_plain(DIAG_ERROR, "cannot write standard output: %s",
			   strerror(errno));
		status = EXIT_USAGE;
	}
	return status;
}
