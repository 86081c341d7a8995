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
 * differ by aa_threshold or more, up to aa_depth - 1 times.  Unlike
 * POV-Ray 3.7, which traces the points on a pixel's edges again for its
 * neighbour, each grid point of a tile is traced once.
 */
#include "cscene.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "base/alloc.h"
#include "base/clock.h"
#include "base/cluster.h"
#include "base/parallel.h"
#include "image/film.h"
#include "render/aov.h"
#include "render/camera.h"
#include "render/eye_share.h"
#include "render/progress.h"
#include "render/radiosity.h"
#include "render/radiosity_pretrace.h"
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
	bool gamma_none;	/* and its gamma mode None (scene.h) */
	int tiles_x, ntiles;
	atomic_uint_least64_t done_pixels;
	unsigned aov;		/* render_options aov */
	struct film_layer *layer[AOV_COUNT];	/* NULL: not asked for */
	struct aov_ids ids;
};

/* An adaptive sample and its colour gamma-encoded, which the corner
 * comparisons read several times; focus: it is near a sub-pixel focus
 * that matters (focus_matters). */
struct aa_sample {
	struct col3 c, e;
	bool focus;
};

struct worker {
	struct job *job;
	struct tracer tracer;
	uint64_t supersampled;
	struct aa_sample *aa_buf;	/* (aa_grid+1)^2 sub-pixel samples */
	bool *aa_have;
	/* The current tile's samples on pixel edges, shared by the two
	 * pixels of an edge (as POV-Ray's method 2 shares them): rows
	 * y = 0..TILE_SIZE of the tile's pixel lines, then its columns,
	 * TILE_SIZE aa_grid + 1 points each; the tile's origin. */
	struct aa_sample *edge_buf;
	bool *edge_have;
	int tile_x0, tile_y0;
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

/* Focal blur: the camera ray r through every lens sample, averaged; the
 * spiral turned by a number of the sample's own. */
static struct col3 lens_samples(struct worker *w, const struct ray *r,
				struct sampler smp)
{
	struct job *job = w->job;
	int n = job->cam.lens_samples;
	cs_real spin = sampler_next(&smp);
	struct col3 sum = { 0, 0, 0 };
	for (int k = 0; k < n; k++) {
		struct ray rk = *r;
		camera_lens_ray(&job->cam, k, n, spin, &rk);
		struct trace_media m = job->camera_media;
		if (job->ts->any_interior)
			trace_media_at(job->ts, rk.org, &m);
		sum = col3_add(sum, trace_camera_ray(&w->tracer, &rk, &m, &smp));
	}
	return col3_scale(sum, 1.0 / n);
}

/* The mesh camera's rays of a pixel: the mean of those it shoots. */
static struct col3 mesh_camera_rays(struct worker *w, cs_real fx, cs_real fy,
				    struct sampler smp)
{
	struct job *job = w->job;
	struct col3 sum = { 0, 0, 0 };
	int shot = 0;
	for (int k = 0; k < job->cam.pixel_rays; k++) {
		struct ray r = { .tmin = 0, .tmax = (cs_real)INFINITY };
		if (!camera_mesh_ray(&job->cam, fx, fy, k, &r))
			continue;
		struct trace_media m = job->camera_media;
		if (job->ts->any_interior)
			trace_media_at(job->ts, r.org, &m);
		sum = col3_add(sum, trace_camera_ray(&w->tracer, &r, &m, &smp));
		shot++;
	}
	return shot ? col3_scale(sum, 1.0 / shot) : sum;
}

/* One camera sample through film position (fx, fy). */
static struct col3 sample_at(struct worker *w, cs_real fx, cs_real fy,
			     struct sampler smp)
{
	struct job *job = w->job;
	struct ray r;
	if (job->cam.pixel_rays > 1)
		return mesh_camera_rays(w, fx, fy, smp);
	if (!camera_ray(&job->cam, fx, fy, &r))
		return (struct col3){ 0, 0, 0 };
	if (job->cam.lens_samples > 1)
		return lens_samples(w, &r, smp);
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
	return col3(pow(cs_fmax(c.r, 0.0), 1 / AA_GAMMA),
		    pow(cs_fmax(c.g, 0.0), 1 / AA_GAMMA),
		    pow(cs_fmax(c.b, 0.0), 1 / AA_GAMMA));
}

/* Whether sample c would change by the threshold or more if it saw the
 * sub-pixel foci around it as their view texels' average, contrast more
 * in the image's grey (trace.h foci_contrast): a focus inside a square
 * of samples, alike at its four corners where it lies at the centre,
 * reaches none of them with its tent (viewgrid.h), so its peak is
 * integrated only if the square is split whatever its corners'
 * differences; where the foci are as bright at the sample as around
 * it, they are a smooth caustic that the corners see. */
static bool focus_matters(const struct job *job, struct col3 c,
			  cs_real contrast)
{
	if (contrast == 0)
		return false;
	double grey = cs_fmax(col3_grey(c), 0.0);
	return fabs(pow(cs_fmax(grey + contrast, 0.0), 1 / AA_GAMMA) -
		    pow(grey, 1 / AA_GAMMA)) >= job->aa_threshold;
}

static bool differ(const struct job *job, const struct aa_sample *a,
		   const struct aa_sample *b, const struct aa_sample *c,
		   const struct aa_sample *d)
{
	if (a->focus || b->focus || c->focus || d->focus)
		return true;
	struct col3 e[4] = { a->e, b->e, c->e, d->e };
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

/* Points on a line of the tile's edge buffer. */
static size_t edge_line(const struct job *job)
{
	return (size_t)TILE_SIZE * (size_t)job->aa_grid + 1;
}

/* Grid point (bx, by) of pixel px (0..aa_grid each way): traced once, a
 * point on the pixel's edge kept in the tile's edge buffer for the
 * neighbour, one inside in the pixel's own.  Each point's sample is the
 * same whoever asks (grid_sample), so sharing changes no value. */
static const struct aa_sample *aa_at(struct worker *w,
				     const struct aa_pixel *px, int bx, int by)
{
	int g = w->job->aa_grid;
	struct aa_sample *c;
	bool *have;
	if (bx % g == 0 || by % g == 0) {
		size_t n = edge_line(w->job);
		size_t lx = (size_t)((px->x - w->tile_x0) * g + bx);
		size_t ly = (size_t)((px->y - w->tile_y0) * g + by);
		size_t i = by % g == 0 ? ly / (size_t)g * n + lx :
			(TILE_SIZE + 1 + lx / (size_t)g) * n + ly;
		c = &w->edge_buf[i];
		have = &w->edge_have[i];
	} else {
		int stride = g + 1;
		c = &w->aa_buf[by * stride + bx];
		have = &w->aa_have[by * stride + bx];
	}
	if (!*have) {
		w->tracer.foci_contrast = 0;
		c->c = grid_sample(w, px->x * g + bx, px->y * g + by);
		c->e = gamma_encoded(c->c);
		c->focus = focus_matters(w->job, c->c, w->tracer.foci_contrast);
		*have = true;
	}
	return c;
}

/* POV-Ray's SubdivideOnePixel over the square of side step at (bx, by). */
static struct col3 aa_subdivide(struct worker *w, const struct aa_pixel *px,
				int bx, int by, int step, int level)
{
	const struct aa_sample *c00 = aa_at(w, px, bx, by);
	const struct aa_sample *c02 = aa_at(w, px, bx, by + step);
	const struct aa_sample *c20 = aa_at(w, px, bx + step, by);
	const struct aa_sample *c22 = aa_at(w, px, bx + step, by + step);
	if (level <= 0 || !differ(w->job, c00, c02, c20, c22))
		return col3_scale(col3_add(col3_add(c00->c, c02->c),
					   col3_add(c20->c, c22->c)), 0.25);
	int h = step / 2;
	struct col3 sum = aa_subdivide(w, px, bx, by, h, level - 1);
	sum = col3_add(sum, aa_subdivide(w, px, bx, by + h, h, level - 1));
	sum = col3_add(sum, aa_subdivide(w, px, bx + h, by, h, level - 1));
	sum = col3_add(sum, aa_subdivide(w, px, bx + h, by + h, h, level - 1));
	return col3_scale(sum, 0.25);
}

/* An adaptive pixel of the current tile. */
static struct col3 pixel_adaptive(struct worker *w, int x, int y)
{
	int g = w->job->aa_grid;
	memset(w->aa_have, 0, (size_t)(g + 1) * (size_t)(g + 1) * sizeof *w->aa_have);
	struct aa_pixel px = { x, y };
	if (w->job->aa_levels > 0 &&
	    differ(w->job, aa_at(w, &px, 0, 0), aa_at(w, &px, g, 0),
		   aa_at(w, &px, 0, g), aa_at(w, &px, g, g)))
		w->supersampled++;
	return aa_subdivide(w, &px, 0, 0, g, w->job->aa_levels);
}

/* ------------------------------------------------------------ AOV layers */

/* Each sub-pixel point's weight in adaptive pixel px, just rendered:
 * aa_subdivide's recursion replayed on its samples (nothing is traced, as
 * every point it visits is still in the pixel's or the tile's edge
 * buffer). */
static void aa_weights(struct worker *w, const struct aa_pixel *px, int bx,
		       int by, int step, int level, double weight)
{
	int stride = w->job->aa_grid + 1;
	int at[4][2] = { { bx, by }, { bx, by + step }, { bx + step, by },
			 { bx + step, by + step } };
	const struct aa_sample *c[4];
	for (int i = 0; i < 4; i++)
		c[i] = aa_at(w, px, at[i][0], at[i][1]);
	if (level <= 0 || !differ(w->job, c[0], c[1], c[2], c[3])) {
		for (int i = 0; i < 4; i++)
			w->aa_weight[at[i][1] * stride + at[i][0]] += 0.25 * weight;
		return;
	}
	int h = step / 2;
	aa_weights(w, px, bx, by, h, level - 1, 0.25 * weight);
	aa_weights(w, px, bx, by + h, h, level - 1, 0.25 * weight);
	aa_weights(w, px, bx + h, by, h, level - 1, 0.25 * weight);
	aa_weights(w, px, bx + h, by + h, h, level - 1, 0.25 * weight);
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

/* The factor store's decoding of a scene colour scales channel v by. */
static cs_real decoded_ratio(cs_real v)
{
	return v != 0 ? image_srgb_decode(fabs(v)) / fabs(v) : 0;
}

/* Converts c to what the film holds, as store does: with assumed_gamma g
 * a layer is scaled channel by channel as the beauty was, by
 * |beauty|^(g - 1) (by decode(|beauty|) / |beauty| with gamma None), so
 * the layers still add up to the beauty. */
static void put_layer(const struct job *job, struct film_layer *l, int x,
		      int y, struct col3 beauty, struct col3 c)
{
	if (job->gamma_none) {
		c = col3(c.r * decoded_ratio(beauty.r),
			 c.g * decoded_ratio(beauty.g),
			 c.b * decoded_ratio(beauty.b));
	} else if (job->gamma != 1) {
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
		struct aa_pixel px = { x, y };
		aa_weights(w, &px, 0, 0, job->aa_grid, job->aa_levels, 1);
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
	if (job->gamma_none) {
		/* the scene's colours are the image's values (gamma_none) */
		c = col3(copysign(image_srgb_decode(fabs(c.r)), c.r),
			 copysign(image_srgb_decode(fabs(c.g)), c.g),
			 copysign(image_srgb_decode(fabs(c.b)), c.b));
	} else if (job->gamma != 1) {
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
	w->tile_x0 = x0;
	w->tile_y0 = y0;
	memset(w->edge_have, 0, 2 * (TILE_SIZE + 1) * edge_line(w->job) *
	       sizeof *w->edge_have);
	for (int y = y0; y < y1; y++)
		for (int x = x0; x < x1; x++) {
			struct col3 px = pixel_adaptive(w, x, y);
			store(w->job, x, y, px);
			if (w->job->aov)
				store_aovs(w, x, y, px);
		}
}

static void render_tile(struct worker *w, int tile)
{
	struct job *job = w->job;
	int x0 = tile % job->tiles_x * TILE_SIZE, y0 = tile / job->tiles_x * TILE_SIZE;
	int x1 = x0 + TILE_SIZE < job->width ? x0 + TILE_SIZE : job->width;
	int y1 = y0 + TILE_SIZE < job->height ? y0 + TILE_SIZE : job->height;
	tracer_begin_tile(&w->tracer);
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
	job->gamma_none = scene->global.gamma_none;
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
	size_t edges = 2 * (TILE_SIZE + 1) * edge_line(job);
	w->edge_buf = cs_calloc(edges, sizeof *w->edge_buf);
	w->edge_have = cs_calloc(edges, sizeof *w->edge_have);
	w->aa_weight = cs_calloc(g * g, sizeof *w->aa_weight);
}

static void worker_fini(struct worker *w)
{
	tracer_fini(&w->tracer);
	cs_free(w->aa_buf);
	cs_free(w->aa_have);
	cs_free(w->edge_buf);
	cs_free(w->edge_have);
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
	if (w->tracer.rad) {
		s->radiosity.lookups += w->tracer.rad->lookups;
		s->radiosity.gathers += w->tracer.rad->gathers;
	}
}

/* The tiles of the other ranks into rank 0's film, and the counts of the
 * cluster into stats (a cluster of one: nothing changes). */
static void sum_over_ranks(struct render_stats *s, struct eye_share *share,
			   struct film *film, uint64_t *done)
{
	uint64_t c[] = { s->camera_rays, s->shadow_rays, s->reflected_rays,
			 s->refracted_rays, s->transmitted_rays, s->spectral_rays,
			 s->nonfinite_samples, s->pixels_supersampled };
	uint64_t rays = c[0] + c[1] + c[2] + c[3] + c[4];
	int ranks = cluster_size();
	uint64_t *each = cs_calloc((size_t)ranks, sizeof *each);
	eye_share_end(share, film, done, rays, each);
	s->ranks = ranks;
	for (int r = 0; r < ranks && r < RENDER_RANK_STATS; r++)
		s->rank_rays[r] = each[r];
	cs_free(each);
	if (ranks == 1)
		return;
	cluster_sum(c, sizeof c / sizeof c[0]);
	s->camera_rays = c[0];
	s->shadow_rays = c[1];
	s->reflected_rays = c[2];
	s->refracted_rays = c[3];
	s->transmitted_rays = c[4];
	s->spectral_rays = c[5];
	s->nonfinite_samples = c[6];
	s->pixels_supersampled = c[7];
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
	struct eye_share share;
	eye_share_begin(&share, (size_t)job->ntiles, TILE_SIZE, job->tiles_x);
	struct parallel par = { .threads = nthreads,
				.stack_bytes = WORKER_STACK_BYTES,
				.stop = render_stop_requested, .watch = watch,
				.claim = eye_share_claim, .claim_ctx = &share };
	stats->threads = parallel_for(&par, (size_t)job->ntiles, tile_job, &e);
	progress_finish(&e.bar, atomic_load(&job->done_pixels));
	for (int i = 0; i < nthreads; i++) {
		add_counts(stats, &e.workers[i]);
		worker_fini(&e.workers[i]);
	}
	cs_free(e.workers);
	uint64_t done = atomic_load(&job->done_pixels);
	sum_over_ranks(stats, &share, job->film, &done);
	return done == total;
}

/* The radiosity pretrace for the beauty and each light layer asked for
 * (their caches are apart: radiosity.h). */
static void pretrace(const struct job *job, int nthreads,
		     struct radiosity_stats *stats)
{
	unsigned terms[1 + AOV_COUNT] = { TRACE_TERM_ALL };
	int n = 1;
	for (int k = 0; k < AOV_COUNT; k++)
		if (job->layer[k] && aov_table[k].term)
			terms[n++] = aov_table[k].term;
	radiosity_pretrace(job->ts, &job->cam, &job->camera_media, job->width,
			   job->height, job->seed, nthreads, terms, n, stats);
}

/* Whether any rank of the cluster was asked to stop; then every rank
 * takes the stop as its own.  A signal mpirun passes on reaches each rank
 * at its own moment, so each decision that leads into or out of the
 * ranks' collectives (the light pass, the image's completeness) is taken
 * here, by all ranks at once.  Collective. */
static bool stop_agreed(void)
{
	if (cluster_all(!atomic_load(&stop_requested)))
		return false;
	atomic_store(&stop_requested, true);
	return true;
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
	bool stopped = stop_agreed();
	if (scene_may_need_light_pass(scene) && !stopped) {
		double t0 = clock_now();
		FILE *bar = o->progress ? stderr : NULL;
		if (o->reuse) {
			maps = lp_reuse_build(o->reuse, scene, w, film->width,
					      film->height, nthreads, bar,
					      &stats->caustics,
					      &stats->light_reused);
		} else {
			struct vg_view view;
			vg_view_init(&view, &scene->camera, film->width,
				     film->height);
			maps = caustics_build_viewed(scene, w, &view, nthreads,
						     bar, &stats->caustics);
		}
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
	if (ts.rad_cache && !atomic_load(&stop_requested))
		pretrace(&job, nthreads, &stats->radiosity);
	double t0 = clock_now();
	bool complete = eye_pass(&job, nthreads, show, stats);
	stats->eye_seconds = clock_now() - t0;
	/* a rank stopped while the others drew its tiles: no image either */
	complete = !stop_agreed() && complete;
	aov_ids_fini(&job.ids);
	trace_scene_fini(&ts);
	if (!o->reuse)
		caustics_free(maps);	/* else the reuse's, for the next frame */
	atomic_store(&stop_requested, false);
	return complete;
}
