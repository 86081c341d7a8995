/*
 * render: runs the light pass when the scene has caustic casters, then the
 * eye pass over tiles of the film, a tile per job of base/parallel.  Each pixel's value depends only on the seed and
 * its own film position (sampler.h), so the image is the same bytes for any
 * thread count.
 *
 * Pixels are sampled either by jittered supersampling (render_options
 * samples, stratified over the pixel; one sample goes through the centre)
 * or, with adaptive_aa, by POV-Ray 3.7's adaptive method 2
 * (tracetask.cpp AdaptiveSupersamplingM2): rays through the pixel corners,
 * and a pixel is split into quarters, recursively, while its corners
 * differ by aa_threshold or more, up to aa_depth - 1 times.
 */
#include "cscene.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "base/alloc.h"
#include "base/clock.h"
#include "base/parallel.h"
#include "render/aov.h"
#include "render/camera.h"
#include "render/progress.h"
#include "render/render.h"
#include "render/trace.h"
#include "render/viewgrid.h"

#define TILE_SIZE 16
#define MAX_AA_DEPTH 8
/* Worker threads recurse up to max_trace_level deep */
#define WORKER_STACK_BYTES (16u << 20)
/* How often the drawing thread looks at the progress counter */
#define PROGRESS_POLL_NS 100000000L
/* Adaptive AA compares colours gamma-encoded, as POV-Ray does (its
 * antialias_gamma, whose default is 2.5) */
#define AA_GAMMA 2.5
/* Marks sub-pixel sample keys apart from per-pixel ones */
#define AA_KEY_TAG 0x41414141ULL

static atomic_bool stop_requested;

struct job {
	const struct sc_scene *scene;
	const struct trace_scene *ts;
	struct film *film;
	struct camera cam;
	struct trace_media camera_media;
	uint64_t seed;
	int width, height;
	int samples;		/* jittered mode */
	bool adaptive;
	int aa_levels;		/* subdivisions per pixel at most */
	int aa_grid;		/* 2^aa_levels: sub-pixel steps per pixel */
	cs_real aa_threshold;
	bool aa_jitter;
	cs_real gamma;		/* the scene's assumed_gamma */
	int tiles_x, ntiles;
	atomic_uint_least64_t done_pixels;
	unsigned aov;		/* render_options aov */
	struct film_layer *layer[AOV_COUNT];	/* NULL: not asked for */
	struct aov_ids ids;
};

struct worker {
	struct job *job;
	struct tracer tracer;
	uint64_t supersampled;
	struct col3 *aa_buf;	/* (aa_grid+1)^2 sub-pixel samples */
	bool *aa_have;
	struct col3 *corners;	/* (TILE_SIZE+1)^2 pixel corners */
	double *aa_weight;	/* (aa_grid+1)^2: AOV layers' sample weights */
};

void render_options_default(struct render_options *o)
{
	memset(o, 0, sizeof *o);
	o->width = 320;
	o->height = 240;
	o->threads = 1;
	o->samples = 0;
	o->adaptive_aa = true;
	o->aa_threshold = 0.3;
	o->aa_depth = 3;
	o->aa_jitter = true;
	o->progress = false;
	o->seed = 0;
}

void render_request_stop(void)
{
	atomic_store(&stop_requested, true);
}

bool render_stop_requested(void)
{
	return atomic_load(&stop_requested);
}

/* ------------------------------------------------------------ samples */

/* One camera sample through film position (fx, fy). */
static struct col3 sample_at(struct worker *w, cs_real fx, cs_real fy,
			     struct sampler smp)
{
	struct job *job = w->job;
	struct ray r;
	if (!camera_ray(&job->cam, fx, fy, &r))
		return (struct col3){ 0, 0, 0 };
	struct trace_media m = job->camera_media;
	/* orthographic rays start all over the film plane */
	if (camera_moves_origin(&job->cam) && job->ts->any_interior)
		trace_media_at(job->ts, r.org, &m);
	return trace_camera_ray(&w->tracer, &r, &m, &smp);
}

static uint64_t pixel_key(const struct job *job, int x, int y)
{
	return (uint64_t)y * (uint64_t)job->width + (uint64_t)x;
}

/* Jittered supersampling: samples stratified over an nx x ny grid of the
 * pixel (at the strata's centres without jitter); a single sample goes
 * through the centre as in POV-Ray. */
static struct col3 pixel_jittered(struct worker *w, int x, int y)
{
	struct job *job = w->job;
	uint64_t key = pixel_key(job, x, y);
	int n = job->samples;
	if (n == 1)
		return sample_at(w, x + 0.5, y + 0.5, sampler_start(job->seed, key, 0));
	int nx = (int)ceil(sqrt((double)n));
	int ny = (n + nx - 1) / nx;
	struct col3 sum = { 0, 0, 0 };
	for (int j = 0; j < n; j++) {
		struct sampler smp = sampler_start(job->seed, key, (uint64_t)j);
		cs_real jx = sampler_next(&smp), jy = sampler_next(&smp);
		if (!job->aa_jitter)
			jx = jy = 0.5;
		cs_real fx = x + (j % nx + jx) / nx, fy = y + (j / nx + jy) / ny;
		sum = col3_add(sum, sample_at(w, fx, fy, smp));
	}
	return col3_scale(sum, 1.0 / n);
}

/* The sample at sub-pixel grid point (gx, gy) (aa_grid steps per pixel),
 * the same for every pixel and tile that asks: pixel corners unjittered,
 * the points between jittered by up to half of POV-Ray's jitter scale,
 * 1/(2^aa_depth + 1) pixel. */
static struct col3 grid_sample(struct worker *w, int gx, int gy)
{
	struct job *job = w->job;
	uint64_t key = (uint64_t)gy * ((uint64_t)job->width * job->aa_grid + 1) +
		       (uint64_t)gx;
	struct sampler smp = sampler_start(job->seed, key, AA_KEY_TAG);
	cs_real fx = (cs_real)gx / job->aa_grid, fy = (cs_real)gy / job->aa_grid;
	if (job->aa_jitter && (gx % job->aa_grid != 0 || gy % job->aa_grid != 0)) {
		cs_real scale = 1.0 / (2 * job->aa_grid + 1);
		fx += (sampler_next(&smp) - 0.5) * scale;
		fy += (sampler_next(&smp) - 0.5) * scale;
	}
	return sample_at(w, fx, fy, smp);
}

static struct col3 gamma_encoded(struct col3 c)
{
	return col3(pow(fmax(c.r, 0.0), 1 / AA_GAMMA),
		    pow(fmax(c.g, 0.0), 1 / AA_GAMMA),
		    pow(fmax(c.b, 0.0), 1 / AA_GAMMA));
}

static bool differ(const struct job *job, struct col3 a, struct col3 b,
		   struct col3 c, struct col3 d)
{
	struct col3 e[4] = { gamma_encoded(a), gamma_encoded(b),
			     gamma_encoded(c), gamma_encoded(d) };
	for (int i = 0; i < 4; i++)
		for (int j = i + 1; j < 4; j++)
			if (col3_distance(e[i], e[j]) >= job->aa_threshold)
				return true;
	return false;
}

/* One pixel's sub-pixel buffer. */
struct aa_pixel {
	int x, y;
};

static struct col3 *aa_at(struct worker *w, const struct aa_pixel *px, int bx,
			  int by)
{
	int stride = w->job->aa_grid + 1;
	struct col3 *c = &w->aa_buf[by * stride + bx];
	bool *have = &w->aa_have[by * stride + bx];
	if (!*have) {
		*c = grid_sample(w, px->x * w->job->aa_grid + bx,
				 px->y * w->job->aa_grid + by);
		*have = true;
	}
	return c;
}

/* POV-Ray's SubdivideOnePixel over the square of side step at (bx, by). */
static struct col3 aa_subdivide(struct worker *w, const struct aa_pixel *px,
				int bx, int by, int step, int level)
{
	struct col3 c00 = *aa_at(w, px, bx, by), c02 = *aa_at(w, px, bx, by + step);
	struct col3 c20 = *aa_at(w, px, bx + step, by);
	struct col3 c22 = *aa_at(w, px, bx + step, by + step);
	if (level <= 0 || !differ(w->job, c00, c02, c20, c22))
		return col3_scale(col3_add(col3_add(c00, c02), col3_add(c20, c22)),
				  0.25);
	int h = step / 2;
	struct col3 sum = aa_subdivide(w, px, bx, by, h, level - 1);
	sum = col3_add(sum, aa_subdivide(w, px, bx, by + h, h, level - 1));
	sum = col3_add(sum, aa_subdivide(w, px, bx + h, by, h, level - 1));
	sum = col3_add(sum, aa_subdivide(w, px, bx + h, by + h, h, level - 1));
	return col3_scale(sum, 0.25);
}

/* An adaptive pixel whose corners come from the tile's corner grid. */
static struct col3 pixel_adaptive(struct worker *w, int x, int y,
				  const struct col3 corner[4])
{
	int g = w->job->aa_grid;
	memset(w->aa_have, 0, (size_t)(g + 1) * (size_t)(g + 1) * sizeof *w->aa_have);
	int at[4][2] = { { 0, 0 }, { g, 0 }, { 0, g }, { g, g } };
	for (int i = 0; i < 4; i++) {
		w->aa_buf[at[i][1] * (g + 1) + at[i][0]] = corner[i];
		w->aa_have[at[i][1] * (g + 1) + at[i][0]] = true;
	}
	struct aa_pixel px = { x, y };
	if (w->job->aa_levels > 0 &&
	    differ(w->job, corner[0], corner[1], corner[2], corner[3]))
		w->supersampled++;
	return aa_subdivide(w, &px, 0, 0, g, w->job->aa_levels);
}

/* ------------------------------------------------------------ AOV layers */

/* Each sub-pixel point's weight in the adaptive pixel whose samples aa_buf
 * holds: aa_subdivide's recursion replayed on them (nothing is traced, as
 * every point it visits is cached). */
static void aa_weights(struct worker *w, int bx, int by, int step, int level,
		       double weight)
{
	int stride = w->job->aa_grid + 1;
	const struct col3 *b = w->aa_buf;
	int at[4] = { by * stride + bx, (by + step) * stride + bx,
		      by * stride + bx + step, (by + step) * stride + bx + step };
	if (level <= 0 || !differ(w->job, b[at[0]], b[at[1]], b[at[2]], b[at[3]])) {
		for (int i = 0; i < 4; i++)
			w->aa_weight[at[i]] += 0.25 * weight;
		return;
	}
	int h = step / 2;
	aa_weights(w, bx, by, h, level - 1, 0.25 * weight);
	aa_weights(w, bx, by + h, h, level - 1, 0.25 * weight);
	aa_weights(w, bx + h, by, h, level - 1, 0.25 * weight);
	aa_weights(w, bx + h, by + h, h, level - 1, 0.25 * weight);
}

/* The adaptive pixel (x, y) again, at the beauty's points and weights. */
static struct col3 pixel_weighted(struct worker *w, int x, int y)
{
	int g = w->job->aa_grid;
	struct col3 sum = { 0, 0, 0 };
	for (int by = 0; by <= g; by++)
		for (int bx = 0; bx <= g; bx++) {
			double wt = w->aa_weight[by * (g + 1) + bx];
			if (wt > 0)
				sum = col3_add(sum, col3_scale(grid_sample(
					w, x * g + bx, y * g + by), wt));
		}
	return sum;
}

/* Converts c to what the film holds, as store does: with assumed_gamma g
 * a layer is scaled channel by channel as the beauty was, by
 * |beauty|^(g - 1), so the layers still add up to the beauty. */
static void put_layer(const struct job *job, struct film_layer *l, int x,
		      int y, struct col3 beauty, struct col3 c)
{
	if (job->gamma != 1) {
		cs_real g = job->gamma;
		c = col3(beauty.r != 0 ? c.r * pow(fabs(beauty.r), g - 1) : 0,
			 beauty.g != 0 ? c.g * pow(fabs(beauty.g), g - 1) : 0,
			 beauty.b != 0 ? c.b * pow(fabs(beauty.b), g - 1) : 0);
	}
	float *p = l->data + ((size_t)y * (size_t)job->width + (size_t)x) * 3;
	p[0] = (float)c.r;
	p[1] = (float)c.g;
	p[2] = (float)c.b;
}

/* The AOV layers of pixel (x, y), right after its beauty: each light
 * layer's term through the same samples, then the data layers. */
static void store_aovs(struct worker *w, int x, int y, struct col3 beauty)
{
	struct job *job = w->job;
	if (job->adaptive) {
		size_t g = (size_t)job->aa_grid + 1;
		memset(w->aa_weight, 0, g * g * sizeof *w->aa_weight);
		aa_weights(w, 0, 0, job->aa_grid, job->aa_levels, 1);
	}
	bool data = false;
	for (int k = 0; k < AOV_COUNT; k++) {
		if (!job->layer[k] || !aov_table[k].term) {
			data |= job->layer[k] != NULL;
			continue;
		}
		w->tracer.terms = aov_table[k].term;
		struct col3 c = job->adaptive ? pixel_weighted(w, x, y)
					      : pixel_jittered(w, x, y);
		w->tracer.terms = TRACE_TERM_ALL;
		put_layer(job, job->layer[k], x, y, beauty, c);
	}
	if (data)
		aov_data_pixel(job->ts, &job->ids, &job->cam, job->layer, x, y,
			       job->width);
}

/* ------------------------------------------------------------ tiles */

static void store(struct job *job, int x, int y, struct col3 c)
{
	if (job->gamma != 1) {
		/* a scene with assumed_gamma g means its colours are g-encoded:
		 * the film holds linear light */
		c = col3(copysign(pow(fabs(c.r), job->gamma), c.r),
			 copysign(pow(fabs(c.g), job->gamma), c.g),
			 copysign(pow(fabs(c.b), job->gamma), c.b));
	}
	float *p = film_pixel(job->film, x, y);
	p[0] = (float)c.r;
	p[1] = (float)c.g;
	p[2] = (float)c.b;
	p[3] = 1.0f;
}

static void tile_jittered(struct worker *w, int x0, int y0, int x1, int y1)
{
	for (int y = y0; y < y1; y++)
		for (int x = x0; x < x1; x++) {
			struct col3 c = pixel_jittered(w, x, y);
			store(w->job, x, y, c);
			if (w->job->aov)
				store_aovs(w, x, y, c);
		}
}

static void tile_adaptive(struct worker *w, int x0, int y0, int x1, int y1)
{
	int g = w->job->aa_grid, cw = x1 - x0 + 1;
	for (int y = y0; y <= y1; y++)
		for (int x = x0; x <= x1; x++)
			w->corners[(y - y0) * cw + (x - x0)] = grid_sample(w, x * g, y * g);
	for (int y = y0; y < y1; y++) {
		for (int x = x0; x < x1; x++) {
			const struct col3 *c = &w->corners[(y - y0) * cw + (x - x0)];
			struct col3 corner[4] = { c[0], c[1], c[cw], c[cw + 1] };
			struct col3 px = pixel_adaptive(w, x, y, corner);
			store(w->job, x, y, px);
			if (w->job->aov)
				store_aovs(w, x, y, px);
		}
	}
}

static void render_tile(struct worker *w, int tile)
{
	struct job *job = w->job;
	int x0 = tile % job->tiles_x * TILE_SIZE, y0 = tile / job->tiles_x * TILE_SIZE;
	int x1 = x0 + TILE_SIZE < job->width ? x0 + TILE_SIZE : job->width;
	int y1 = y0 + TILE_SIZE < job->height ? y0 + TILE_SIZE : job->height;
	if (job->adaptive)
		tile_adaptive(w, x0, y0, x1, y1);
	else
		tile_jittered(w, x0, y0, x1, y1);
	atomic_fetch_add(&job->done_pixels, (uint64_t)(x1 - x0) * (uint64_t)(y1 - y0));
}

/* What parallel_for's jobs (tiles) and its watch share. */
struct eye {
	struct job *job;
	struct worker *workers;
	struct progress bar;
	bool show;
};

static void tile_job(void *ctx, size_t tile, int worker)
{
	struct eye *e = ctx;
	render_tile(&e->workers[worker], (int)tile);
}

/* ------------------------------------------------------------ the pass */

static void job_init(struct job *job, const struct sc_scene *scene,
		     const struct trace_scene *ts,
		     const struct render_options *o, struct film *film)
{
	memset(job, 0, sizeof *job);
	job->scene = scene;
	job->ts = ts;
	job->film = film;
	job->width = film->width;
	job->height = film->height;
	camera_init(&job->cam, &scene->camera, film->width, film->height);
	trace_media_at(ts, scene->camera.location, &job->camera_media);
	job->seed = o->seed;
	job->samples = o->samples > 0 ? o->samples : 1;
	job->adaptive = o->adaptive_aa;
	int depth = o->aa_depth < 1 ? 1 : o->aa_depth > MAX_AA_DEPTH ? MAX_AA_DEPTH
								  : o->aa_depth;
	job->aa_levels = depth - 1;
	job->aa_grid = 1 << job->aa_levels;
	job->aa_threshold = o->aa_threshold;
	job->aa_jitter = o->aa_jitter;
	job->gamma = scene->global.assumed_gamma > 0 ? scene->global.assumed_gamma : 1;
	job->tiles_x = (film->width + TILE_SIZE - 1) / TILE_SIZE;
	job->ntiles = job->tiles_x * ((film->height + TILE_SIZE - 1) / TILE_SIZE);
	atomic_init(&job->done_pixels, 0);
}

static void worker_init(struct worker *w, struct job *job)
{
	memset(w, 0, sizeof *w);
	w->job = job;
	tracer_init(&w->tracer, job->ts);
	size_t g = (size_t)job->aa_grid + 1;
	w->aa_buf = cs_calloc(g * g, sizeof *w->aa_buf);
	w->aa_have = cs_calloc(g * g, sizeof *w->aa_have);
	w->corners = cs_calloc((TILE_SIZE + 1) * (TILE_SIZE + 1), sizeof *w->corners);
	w->aa_weight = cs_calloc(g * g, sizeof *w->aa_weight);
}

static void worker_fini(struct worker *w)
{
	tracer_fini(&w->tracer);
	cs_free(w->aa_buf);
	cs_free(w->aa_have);
	cs_free(w->corners);
	cs_free(w->aa_weight);
}

static void add_counts(struct render_stats *s, const struct worker *w)
{
	const struct trace_counters *c = &w->tracer.count;
	s->camera_rays += c->camera;
	s->shadow_rays += c->shadow;
	s->reflected_rays += c->reflected;
	s->refracted_rays += c->refracted;
	s->transmitted_rays += c->transmitted;
	s->spectral_rays += c->spectral;
	s->nonfinite_samples += c->nonfinite;
	s->pixels_supersampled += w->supersampled;
}

/* Draws progress, on the calling thread, until every worker has finished
 * its last tile. */
static void watch(void *ctx)
{
	struct eye *e = ctx;
	uint64_t total = (uint64_t)e->job->width * (uint64_t)e->job->height;
	if (!e->show)
		return;
	while (atomic_load(&e->job->done_pixels) < total &&
	       !atomic_load(&stop_requested)) {
		struct timespec pause = { 0, PROGRESS_POLL_NS };
		nanosleep(&pause, NULL);
		progress_update(&e->bar, atomic_load(&e->job->done_pixels));
	}
}

/* Runs the eye pass, a tile per job; false when stopped early. */
static bool eye_pass(struct job *job, int nthreads, bool show,
		     struct render_stats *stats)
{
	struct eye e = { .job = job, .show = show };
	e.workers = cs_calloc((size_t)nthreads, sizeof *e.workers);
	for (int i = 0; i < nthreads; i++)
		worker_init(&e.workers[i], job);
	uint64_t total = (uint64_t)job->width * (uint64_t)job->height;
	progress_start(&e.bar, show ? stderr : NULL, "render", total);
	struct parallel par = { .threads = nthreads,
				.stack_bytes = WORKER_STACK_BYTES,
				.stop = render_stop_requested, .watch = watch };
	stats->threads = parallel_for(&par, (size_t)job->ntiles, tile_job, &e);
	progress_finish(&e.bar, atomic_load(&job->done_pixels));
	for (int i = 0; i < nthreads; i++) {
		add_counts(stats, &e.workers[i]);
		worker_fini(&e.workers[i]);
	}
	cs_free(e.workers);
	return atomic_load(&job->done_pixels) == total;
}

static bool scene_may_need_light_pass(const struct sc_scene *scene)
{
	return scene->global.caustics.enabled && scene->nlights > 0;
}

bool render_scene(const struct sc_scene *scene, const struct world *w,
		  const struct render_options *o, struct film *film,
		  struct render_stats *stats)
{
	memset(stats, 0, sizeof *stats);
	struct caustic_maps *maps = NULL;
	int nthreads = o->threads > 0 ? o->threads : 1;
	if (scene_may_need_light_pass(scene) && !atomic_load(&stop_requested)) {
		double t0 = clock_now();
		struct vg_view view;
		vg_view_init(&view, &scene->camera, film->width, film->height);
		maps = caustics_build_viewed(scene, w, &view, nthreads,
					     &stats->caustics);
		stats->light_seconds = clock_now() - t0;
		stats->light_pass = true;
	}
	struct trace_scene ts;
	trace_scene_init(&ts, scene, w, maps);
	struct job job;
	job_init(&job, scene, &ts, o, film);
	if (o->aov) {
		job.aov = o->aov;
		aov_add_layers(film, o->aov, job.layer);
		aov_ids_init(&job.ids, scene);
	}
	stats->spectral = ts.spectral;
	stats->spectral_samples = ts.spectral ? ts.nspectral : 0;
	stats->adaptive_aa = job.adaptive;
	stats->samples = job.adaptive ? 0 : job.samples;
	stats->pixels = (uint64_t)film->width * (uint64_t)film->height;
	/* the CLI turns progress on for a terminal unless told to be quiet */
	bool show = o->progress;
	double t0 = clock_now();
	bool complete = eye_pass(&job, nthreads, show, stats);
	stats->eye_seconds = clock_now() - t0;
	aov_ids_fini(&job.ids);
	trace_scene_fini(&ts);
	caustics_free(maps);
	atomic_store(&stop_requested, false);
	return complete;
}
