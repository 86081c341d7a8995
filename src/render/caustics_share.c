/*
 * caustics_share.c: a batch of the light pass's jobs across the ranks of
 * a cluster (base/cluster.h, issue 17), and the maps built from them.
 * The ranks draw chunks of the batch from one counter, so a slower rank
 * takes fewer, and each traces its chunks on its threads.  The maps are
 * divided too: each band of texel rows of each map has one owner
 * (caustics_maps_band_owner), and a traced splat or view bin goes only
 * to the ranks that own a band it reaches, which deposit it there in job
 * order, as one process does.  After the last batch every rank sends its
 * finished bands to every rank, so each holds all the maps for its share
 * of the eye pass, texel for texel one process's.  The beams a chunk
 * makes go to every rank whole, their media named by number
 * (bm_list_write), and join the pass's in job order.
 *
 * What a splat's bands are follows from its chart's unit, which one
 * process takes from the chart's first batch of splats: the ranks first
 * pool those splats' areas (caustics_maps_set_unit).  And a chart's
 * irradiance sums its maps in the order they were made: the ranks pool
 * the levels each batch uses, so that every rank makes them in one
 * process's order (caustics_maps_map).
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "base/cluster.h"
#include "base/hash.h"
#include "base/table.h"
#include "render/beams.h"
#include "render/caustics_pass.h"
#include "render/imap.h"
#include "render/render.h"
#include "render/viewgrid.h"

/* Jobs drawn at a time: a batch of 256 in 16 draws, enough for a slow
 * rank to take fewer, few enough that the counter costs nothing. */
#define CHUNK 16

struct bytes {
	char *p;
	size_t n, cap;
};

static void put(struct bytes *b, const void *p, size_t n)
{
	if (!n)
		return;	/* p may be NULL */
	cs_grow((void **)&b->p, &b->cap, b->n + n, 1);
	memcpy(b->p + b->n, p, n);
	b->n += n;
}

static const char *take(const char *at, void *p, size_t n)
{
	memcpy(p, at, n);
	return at + n;
}

/* Every rank's b, in rank order, into *all (to cs_free) and sizes (of
 * ranks, to cs_free); adds what this rank sent to *sent. */
static void allgather(const struct bytes *b, void **all, size_t **sizes,
		      uint64_t *sent)
{
	*sizes = cs_calloc((size_t)cluster_size(), sizeof **sizes);
	cluster_allgather(b->p, b->n, all, *sizes);
	*sent += b->n * (size_t)(cluster_size() - 1);
}

/* ---- the stats ---- */

/* What a rank's part of a batch adds to the stats. */
struct counts {
	uint64_t rays_shot, rays_to_casters, splats, points, bins;
	double power_carried, power_sent, power_shadow;
};

/* Every rank's part into st, in rank order (the sums do not depend on
 * which rank came first to the counter). */
static void add_counts(struct caustics_stats *st,
		       const struct caustics_stats *part)
{
	struct counts c = { part->rays_shot, part->rays_to_casters,
			    part->splats, part->points, part->bins,
			    part->power_carried, part->power_sent,
			    part->power_shadow };
	struct bytes mine = { (char *)&c, sizeof c, 0 };
	void *all;
	size_t *sizes;
	uint64_t ignored = 0;
	allgather(&mine, &all, &sizes, &ignored);
	for (int r = 0; r < cluster_size(); r++) {
		memcpy(&c, (char *)all + (size_t)r * sizeof c, sizeof c);
		st->rays_shot += c.rays_shot;
		st->rays_to_casters += c.rays_to_casters;
		st->splats += c.splats;
		st->points += c.points;
		st->bins += c.bins;
		st->power_carried += c.power_carried;
		st->power_sent += c.power_sent;
		st->power_shadow += c.power_shadow;
		if (r < CAUSTICS_RANK_STATS)
			st->rank_rays[r] += c.rays_shot;
	}
	cs_free(sizes);
	cs_free(all);
}

/* ---- the units of new charts ---- */

/* A chart without a unit, and its splats' areas and extent. */
struct new_chart {
	uint64_t key;
	uint64_t n;
	double ulo, uhi;
	float *areas;
	size_t cap;
};

/* Value of a table entry for a chart that has its unit. */
#define HAS_UNIT (TABLE_NONE - 1)

/* The record of chart key in nc (index), made if new; NULL when the
 * chart has its unit (checked in mb only if not indexed yet). */
static struct new_chart *new_chart(struct table *index, struct new_chart **nc,
				   size_t *n, size_t *cap,
				   struct map_build *mb, uint64_t key)
{
	uint32_t i = table_find(index, hash_mix64(key), NULL, NULL);
	if (i == TABLE_NONE) {
		i = mb && caustics_maps_has_unit(mb, key) ? HAS_UNIT
							 : (uint32_t)*n;
		table_insert(index, hash_mix64(key), NULL, NULL, i);
		if (i != HAS_UNIT) {
			CS_GROW(*nc, *cap, *n + 1);
			(*nc)[(*n)++] = (struct new_chart){ key, 0, HUGE_VAL,
							    -HUGE_VAL, NULL, 0 };
		}
	}
	return i == HAS_UNIT ? NULL : &(*nc)[i];
}

static void add_area(struct new_chart *c, float area, double ulo, double uhi)
{
	CS_GROW(c->areas, c->cap, c->n + 1);
	c->areas[c->n++] = area;
	c->ulo = fmin(c->ulo, ulo);
	c->uhi = fmax(c->uhi, uhi);
}

/* Sets the unit of every chart that gets its first splats in this batch
 * on any rank, from all ranks' splats of it (jobs mine[0 .. nmine) of
 * res are this rank's). */
static void settle_units(struct map_build *mb, const struct lp_result *res,
			 const size_t *mine, size_t nmine, uint64_t *sent)
{
	struct table index;
	table_init(&index);
	struct new_chart *nc = NULL;
	size_t n = 0, cap = 0;
	for (size_t m = 0; m < nmine; m++) {
		const struct lp_result *r = &res[mine[m]];
		for (size_t i = 0; i < r->nsplats; i++) {
			const struct lp_splat *sp = &r->splats[i];
			struct new_chart *c = new_chart(&index, &nc, &n, &cap,
							mb, sp->chart);
			if (c)
				add_area(c, sp->area, fmin(sp->u, sp->v),
					 fmax(sp->u, sp->v));
		}
	}
	struct bytes b = { 0 };
	for (size_t i = 0; i < n; i++) {
		put(&b, &nc[i], offsetof(struct new_chart, areas));
		put(&b, nc[i].areas, nc[i].n * sizeof *nc[i].areas);
		cs_free(nc[i].areas);
	}
	void *all;
	size_t *sizes, total = 0;
	allgather(&b, &all, &sizes, sent);
	cs_free(b.p);
	for (int r = 0; r < cluster_size(); r++)
		total += sizes[r];
	/* every rank's records, merged per chart in rank order */
	table_clear(&index);
	n = 0;
	for (const char *at = all; at < (const char *)all + total;) {
		struct new_chart got;
		at = take(at, &got, offsetof(struct new_chart, areas));
		struct new_chart *c = new_chart(&index, &nc, &n, &cap, NULL,
						got.key);
		for (uint64_t i = 0; i < got.n; i++) {
			float area;
			at = take(at, &area, sizeof area);
			add_area(c, area, got.ulo, got.uhi);
		}
	}
	for (size_t i = 0; i < n; i++) {
		caustics_maps_set_unit(mb, nc[i].key, nc[i].areas, nc[i].n,
				       nc[i].ulo, nc[i].uhi);
		cs_free(nc[i].areas);
	}
	cs_free(nc);
	cs_free(all);
	cs_free(sizes);
	table_fini(&index);
}

/* ---- where each splat goes ---- */

/* A splat's map and the bands its kernel reaches. */
struct route {
	double texel;
	int32_t band0, band1;
	bool ok;
};

struct route_ctx {
	const struct map_build *mb;
	const struct lp_result *res;
	const size_t *mine;
	struct route **routes;
};

static void route_job(void *ctx, size_t m, int worker)
{
	(void)worker;
	struct route_ctx *c = ctx;
	const struct lp_result *r = &c->res[c->mine[m]];
	struct route *rt = cs_malloc((r->nsplats + 1) * sizeof *rt);
	for (size_t i = 0; i < r->nsplats; i++)
		rt[i].ok = caustics_maps_splat_bands(c->mb, &r->splats[i],
						     &rt[i].texel, &rt[i].band0,
						     &rt[i].band1);
	c->routes[m] = rt;
}

/* ---- the maps' order ---- */

/* A map a batch uses: a splat's level (kind 0), or a view bin's (kind 1)
 * first used by bin idx of job. */
struct use {
	uint64_t key;
	double texel;
	uint32_t kind, job, idx, pad;
};

static int cmp_u64(uint64_t a, uint64_t b)
{
	return (a > b) - (a < b);
}

/* Per chart, its splats' maps from the finest, then its bins' in the
 * order of their first bins: one process's order of making them. */
static int cmp_made(const void *pa, const void *pb)
{
	const struct use *a = pa, *b = pb;
	int c = cmp_u64(a->key, b->key);
	if (!c)
		c = cmp_u64(a->kind, b->kind);
	if (!c && a->kind == 0)
		c = (a->texel > b->texel) - (a->texel < b->texel);
	if (!c)
		c = cmp_u64(a->job, b->job);
	return c ? c : cmp_u64(a->idx, b->idx);
}

/* The same, but each map's uses next to each other, the first first. */
static int cmp_map(const void *pa, const void *pb)
{
	const struct use *a = pa, *b = pb;
	int c = cmp_u64(a->key, b->key);
	if (!c)
		c = cmp_u64(a->kind, b->kind);
	if (!c)
		c = (a->texel > b->texel) - (a->texel < b->texel);
	if (!c)
		c = cmp_u64(a->job, b->job);
	return c ? c : cmp_u64(a->idx, b->idx);
}

static void add_use(struct use **u, size_t *n, size_t *cap, struct use x)
{
	if (*n && (*u)[*n - 1].key == x.key && (*u)[*n - 1].texel == x.texel &&
	    (*u)[*n - 1].kind == x.kind)
		return;	/* neighbouring rays mostly share their map */
	CS_GROW(*u, *cap, *n + 1);
	(*u)[(*n)++] = x;
}

/* Makes, on every rank and in one process's order, the maps that the
 * batch's splats and bins land in (this rank's: jobs mine[] of res). */
static void make_maps(struct map_build *mb, const struct lp_result *res,
		      const size_t *mine, size_t nmine, struct route **routes,
		      uint64_t *sent)
{
	struct use *u = NULL;
	size_t n = 0, cap = 0;
	for (size_t m = 0; m < nmine; m++) {
		const struct lp_result *r = &res[mine[m]];
		for (size_t i = 0; i < r->nsplats; i++)
			add_use(&u, &n, &cap, (struct use){ r->splats[i].chart,
				routes[m][i].texel, 0, (uint32_t)mine[m],
				(uint32_t)i, 0 });
		for (size_t i = 0; i < r->nbins; i++)
			add_use(&u, &n, &cap, (struct use){ r->bins[i].chart,
				caustics_maps_bin_texel(mb, &r->bins[i]), 1,
				(uint32_t)mine[m], (uint32_t)i, 0 });
	}
	if (n > 1)
		qsort(u, n, sizeof *u, cmp_map);
	size_t k = 0;
	for (size_t i = 0; i < n; i++)
		if (!k || u[i].key != u[k - 1].key ||
		    u[i].texel != u[k - 1].texel || u[i].kind != u[k - 1].kind)
			u[k++] = u[i];
	struct bytes b = { (char *)u, k * sizeof *u, 0 };
	void *all;
	size_t *sizes, total = 0;
	allgather(&b, &all, &sizes, sent);
	cs_free(u);
	for (int r = 0; r < cluster_size(); r++)
		total += sizes[r];
	struct use *every = all;
	n = total / sizeof *every;
	if (n > 1)
		qsort(every, n, sizeof *every, cmp_made);
	for (size_t i = 0; i < n; i++)
		caustics_maps_map(mb, every[i].key, every[i].texel);
	cs_free(all);
	cs_free(sizes);
}

/* ---- the splats and bins to their bands' ranks ---- */

/* One job's part for one rank: its number and counts, then its splats
 * and bins that reach the rank's bands. */
struct part {
	uint32_t job, nsplats, nbins;
};

struct sender {
	struct bytes *out;	/* per rank */
	size_t *head;		/* where the rank's part of the job starts */
	struct part *parts;	/* per rank */
	size_t *seen;		/* per rank: the splat last sent there, + 1 */
};

static struct part *part_for(struct sender *s, int to, uint32_t job)
{
	struct part *p = &s->parts[to];
	if (s->head[to] == SIZE_MAX) {
		s->head[to] = s->out[to].n;
		*p = (struct part){ job, 0, 0 };
		put(&s->out[to], p, sizeof *p);
	}
	return p;
}

/* Appends job mine[m]'s splats and bins to the parts of the ranks that
 * own a band they reach, then drops them. */
static void send_job(struct sender *s, const struct map_build *mb,
		     struct lp_result *r, uint32_t job,
		     const struct route *rt)
{
	int ranks = cluster_size();
	for (int d = 0; d < ranks; d++)
		s->head[d] = SIZE_MAX, s->seen[d] = 0;
	for (size_t i = 0; i < r->nsplats; i++) {
		if (!rt[i].ok)
			continue;
		for (int32_t band = rt[i].band0; band <= rt[i].band1; band++) {
			int d = caustics_maps_band_owner(r->splats[i].chart,
							 rt[i].texel, band,
							 ranks);
			if (s->seen[d] == i + 1)
				continue;
			s->seen[d] = i + 1;
			part_for(s, d, job)->nsplats++;
			put(&s->out[d], &r->splats[i], sizeof r->splats[i]);
		}
	}
	for (size_t i = 0; i < r->nbins; i++) {
		const struct vg_bin *b = &r->bins[i];
		int d = caustics_maps_band_owner(b->chart,
						 caustics_maps_bin_texel(mb, b),
						 caustics_maps_band(b->y), ranks);
		part_for(s, d, job)->nbins++;
		put(&s->out[d], b, sizeof *b);
	}
	for (int d = 0; d < ranks; d++)
		if (s->head[d] != SIZE_MAX)
			memcpy(s->out[d].p + s->head[d], &s->parts[d],
			       sizeof s->parts[d]);
	lp_result_fini(r);
}

/* The parts other ranks (and this one) sent into res's jobs. */
static void receive_parts(const char *at, const char *end,
			  struct lp_result *res)
{
	while (at < end) {
		struct part p;
		at = take(at, &p, sizeof p);
		struct lp_result *r = &res[p.job];
		assert(!r->nsplats && !r->nbins);
		r->splats = cs_malloc(p.nsplats * sizeof *r->splats + 1);
		at = take(at, r->splats, p.nsplats * sizeof *r->splats);
		r->nsplats = r->cap = p.nsplats;
		r->bins = cs_malloc(p.nbins * sizeof *r->bins + 1);
		at = take(at, r->bins, p.nbins * sizeof *r->bins);
		r->nbins = p.nbins;
	}
}

/* Replaces this rank's traced jobs mine[] in res by the splats and bins
 * of every rank's jobs that reach this rank's bands. */
static void route(struct map_build *mb, int threads, struct lp_result *res,
		  size_t n, const size_t *mine, size_t nmine, uint64_t *sent)
{
	int ranks = cluster_size();
	settle_units(mb, res, mine, nmine, sent);
	struct route **routes = cs_calloc(nmine + 1, sizeof *routes);
	struct route_ctx rc = { mb, res, mine, routes };
	caustics_run_jobs(threads, nmine, false, route_job, &rc);
	make_maps(mb, res, mine, nmine, routes, sent);
	struct sender s = {
		cs_calloc((size_t)ranks, sizeof *s.out),
		cs_calloc((size_t)ranks, sizeof *s.head),
		cs_calloc((size_t)ranks, sizeof *s.parts),
		cs_calloc((size_t)ranks, sizeof *s.seen),
	};
	for (size_t m = 0; m < nmine; m++) {
		send_job(&s, mb, &res[mine[m]], (uint32_t)mine[m], routes[m]);
		cs_free(routes[m]);
	}
	cs_free(routes);
	void **out = cs_malloc((size_t)ranks * sizeof *out);
	size_t *out_sizes = cs_malloc((size_t)ranks * sizeof *out_sizes);
	size_t *in_sizes = cs_malloc((size_t)ranks * sizeof *in_sizes);
	for (int d = 0; d < ranks; d++) {
		out[d] = s.out[d].p;
		out_sizes[d] = s.out[d].n;
		if (d != cluster_rank())
			*sent += s.out[d].n;
	}
	void *in;
	cluster_alltoall(out, out_sizes, &in, in_sizes);
	for (int d = 0; d < ranks; d++)
		cs_free(s.out[d].p);
	for (size_t j = 0; j < n; j++)
		assert(!res[j].nsplats && !res[j].nbins);
	const char *at = in;
	for (int r = 0; r < ranks; r++) {
		receive_parts(at, at + in_sizes[r], res);
		at += in_sizes[r];
	}
	cs_free(in);
	cs_free(in_sizes);
	cs_free(out_sizes);
	cs_free(out);
	cs_free(s.out);
	cs_free(s.head);
	cs_free(s.parts);
	cs_free(s.seen);
}

/* ---- the beams, to every rank ---- */

/* A chunk's beams: its number and count, then the beams (bm_list_write). */
struct chunk_beams {
	uint64_t chunk, n;
};

static void put_beams(struct bytes *b, uint64_t chunk, const struct bm_list *l,
		      const struct bm_names *nm)
{
	struct chunk_beams h = { chunk, l->n };
	put(b, &h, sizeof h);
	size_t k = bm_list_bytes(l);
	cs_grow((void **)&b->p, &b->cap, b->n + k + 1, 1);
	bm_list_write(l, nm, b->p + b->n);
	b->n += k;
}

/* Every rank's chunks' beams (mine) onto P's, in job order, so that
 * every rank holds all of them for the eye pass as one process does. */
static void share_beams(struct pass *P, const struct bytes *mine, size_t n,
			const struct bm_names *nm, uint64_t *sent)
{
	void *all;
	size_t *sizes, total = 0;
	allgather(mine, &all, &sizes, sent);
	for (int r = 0; r < cluster_size(); r++)
		total += sizes[r];
	size_t nchunks = (n + CHUNK - 1) / CHUNK;
	struct bm_list *each = cs_calloc(nchunks + 1, sizeof *each);
	for (const char *at = all; at < (const char *)all + total;) {
		struct chunk_beams h;
		at = take(at, &h, sizeof h);
		assert(h.chunk < nchunks && !each[h.chunk].n);
		at = bm_list_read(&each[h.chunk], nm, at, h.n);
	}
	for (size_t c = 0; c < nchunks; c++)
		bm_list_append(&P->beams, &each[c]);
	cs_free(each);
	cs_free(all);
	cs_free(sizes);
}

/* ---- the pass ---- */

static uint64_t rays_of(const struct lp_result *res, size_t k)
{
	uint64_t rays = 0;
	for (size_t j = 0; j < k; j++)
		rays += res[j].rays_shot;
	return rays;
}

void caustics_share_trace(struct pass *P, struct map_build *mb, int threads,
			  size_t j0, size_t n, struct lp_result *res,
			  double ref, struct caustics_stats *st)
{
	int ranks = cluster_size(), rank = cluster_rank();
	st->ranks = ranks;
	if (ranks == 1) {
		caustics_trace_jobs(P, threads, j0, n, res, ref, st);
		if (rank < CAUSTICS_RANK_STATS)
			st->rank_rays[rank] += rays_of(res, n);
		return;
	}
	mb->rank = rank;
	mb->ranks = ranks;
	/* the bar follows the whole batch, not the chunks */
	struct progress *bar = P->bar;
	P->bar = NULL;
	size_t done = atomic_load(&P->jobs_done) + n;
	struct caustics_stats part = { 0 };
	size_t *mine = cs_malloc((n + 1) * sizeof *mine), nmine = 0;
	/* the beams a chunk makes go to every rank */
	struct bm_names *names = bm_scene_has_media(P->scene) || P->scene->nfogs ?
				 bm_names_new(P->scene) : NULL;
	struct bm_list held = P->beams;
	struct bytes beams = { 0 };
	struct cluster_counter *counter = cluster_counter_open();
	for (;;) {
		uint64_t chunk = cluster_counter_next(counter);
		if (chunk >= (n + CHUNK - 1) / CHUNK || render_stop_requested())
			break;
		size_t k0 = (size_t)chunk * CHUNK;
		size_t k = n - k0 < CHUNK ? n - k0 : CHUNK;
		P->beams = (struct bm_list){ 0 };
		caustics_trace_jobs(P, threads, j0 + k0, k, res + k0, ref, &part);
		for (size_t j = k0; j < k0 + k; j++)
			mine[nmine++] = j;
		if (names)
			put_beams(&beams, chunk, &P->beams, names);
		bm_list_fini(&P->beams);
	}
	cluster_counter_close(counter);
	P->beams = held;
	if (names)
		share_beams(P, &beams, n, names, &st->shared_bytes);
	cs_free(beams.p);
	bm_names_free(names);
	add_counts(st, &part);
	st->waves = P->nlights ? P->lights[0].nwaves : 0;
	route(mb, threads, res, n, mine, nmine, &st->shared_bytes);
	cs_free(mine);
	P->bar = bar;
	atomic_store(&P->jobs_done, done);
	if (bar)
		progress_update(bar, done);
}

bool caustics_share_stopped(void)
{
	if (cluster_all(!render_stop_requested()))
		return false;
	render_request_stop();	/* the eye pass stops on every rank too */
	return true;
}

/* A map's finished tiles: chart key, texel side, count, then each
 * tile's coordinates and texels. */
struct map_head {
	uint64_t key;
	double texel;
	uint64_t ntiles;
};

static void put_maps(struct bytes *b, const struct caustic_maps *m)
{
	for (size_t c = 0; c < m->ncharts; c++)
		for (size_t i = 0; i < m->charts[c].nmaps; i++) {
			const struct imap *map = m->charts[c].maps[i];
			struct map_head h = { m->charts[c].key,
					      imap_texel_size(map),
					      imap_ntiles(map) };
			if (!h.ntiles)
				continue;
			put(b, &h, sizeof h);
			for (size_t t = 0; t < h.ntiles; t++) {
				int32_t xy[2];
				const float *rgb = imap_tile(map, t, &xy[0], &xy[1]);
				put(b, xy, sizeof xy);
				put(b, rgb, IMAP_TILE * IMAP_TILE * 3 * sizeof *rgb);
			}
		}
}

static void take_maps(struct map_build *mb, const char *at, const char *end)
{
	float *rgb = cs_malloc(IMAP_TILE * IMAP_TILE * 3 * sizeof *rgb);
	while (at < end) {
		struct map_head h;
		at = take(at, &h, sizeof h);
		struct imap *map = caustics_maps_map(mb, h.key, h.texel);
		for (uint64_t t = 0; t < h.ntiles; t++) {
			int32_t xy[2];
			at = take(at, xy, sizeof xy);
			at = take(at, rgb, IMAP_TILE * IMAP_TILE * 3 * sizeof *rgb);
			imap_put_tile(map, xy[0], xy[1], rgb);
		}
	}
	cs_free(rgb);
}

void caustics_share_maps(struct map_build *mb, struct caustics_stats *st)
{
	int ranks = cluster_size();
	if (ranks == 1)
		return;
	uint64_t bytes[2] = { st->shared_bytes, 0 };
	if (mb->ranks > 1 && !caustics_share_stopped()) {
		struct bytes b = { 0 };
		put_maps(&b, mb->m);
		bytes[1] = b.n;
		void *all;
		size_t *sizes;
		uint64_t ignored = 0;	/* b.n is what each rank receives */
		allgather(&b, &all, &sizes, &ignored);
		cs_free(b.p);
		const char *at = all;
		for (int r = 0; r < ranks; r++) {
			if (r != cluster_rank())
				take_maps(mb, at, at + sizes[r]);
			at += sizes[r];
		}
		cs_free(all);
		cs_free(sizes);
	}
	cluster_sum(bytes, 2);
	st->shared_bytes = bytes[0];
	st->shared_map_bytes = bytes[1];
}
