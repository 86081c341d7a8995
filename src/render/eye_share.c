/*
 * eye_share.c: the eye pass's tiles across a cluster (eye_share.h).  A
 * rank sends rank 0 the pixels of the tiles it drew, in tile order, the
 * beauty's and then each --aov layer's; rank 0 knows which tiles those
 * are from the same counter's record, sent first.
 */
#include "cscene.h"

#include <string.h>

#include "base/alloc.h"
#include "base/cluster.h"
#include "render/eye_share.h"

void eye_share_begin(struct eye_share *s, size_t ntiles, int tile_size,
		     int tiles_x)
{
	s->counter = cluster_counter_open();
	s->mine = cs_calloc(ntiles ? ntiles : 1, 1);
	s->ntiles = ntiles;
	s->tile_size = tile_size;
	s->tiles_x = tiles_x;
}

uint64_t eye_share_claim(void *share)
{
	struct eye_share *s = share;
	uint64_t tile = cluster_counter_next(s->counter);
	if (tile < s->ntiles)
		s->mine[tile] = 1;	/* each tile is drawn once: no race */
	return tile;
}

/* Calls fn on each row of tile t in the beauty and then in each layer
 * (--aov): the row's first float and its length. */
static void tile_rows(const struct eye_share *s, struct film *f, size_t t,
		      void (*fn)(float *row, size_t floats, void *ctx), void *ctx)
{
	int x0 = (int)(t % (size_t)s->tiles_x) * s->tile_size;
	int y0 = (int)(t / (size_t)s->tiles_x) * s->tile_size;
	int x1 = x0 + s->tile_size < f->width ? x0 + s->tile_size : f->width;
	int y1 = y0 + s->tile_size < f->height ? y0 + s->tile_size : f->height;
	for (int i = -1; i < f->nlayers; i++) {
		float *data = i < 0 ? f->rgba : f->layer[i].data;
		size_t ch = i < 0 ? 4 : (size_t)film_layer_channels(&f->layer[i]);
		for (int y = y0; y < y1; y++)
			fn(data + ((size_t)y * (size_t)f->width + (size_t)x0) * ch,
			   (size_t)(x1 - x0) * ch, ctx);
	}
}

struct cursor {
	float *at;
};

static void pack_row(float *row, size_t n, void *ctx)
{
	struct cursor *c = ctx;
	memcpy(c->at, row, n * sizeof *row);
	c->at += n;
}

static void unpack_row(float *row, size_t n, void *ctx)
{
	struct cursor *c = ctx;
	memcpy(row, c->at, n * sizeof *row);
	c->at += n;
}

static size_t floats_of(const struct eye_share *s, struct film *f,
			const uint8_t *tiles)
{
	size_t n = 0, ch = 4;
	for (int i = 0; i < f->nlayers; i++)
		ch += (size_t)film_layer_channels(&f->layer[i]);
	int ts = s->tile_size;
	for (size_t t = 0; t < s->ntiles; t++) {
		if (!tiles[t])
			continue;
		int x0 = (int)(t % (size_t)s->tiles_x) * ts;
		int y0 = (int)(t / (size_t)s->tiles_x) * ts;
		int w = x0 + ts < f->width ? ts : f->width - x0;
		int h = y0 + ts < f->height ? ts : f->height - y0;
		n += (size_t)w * (size_t)h * ch;
	}
	return n;
}

void eye_share_end(struct eye_share *s, struct film *film,
		   uint64_t *done_pixels, uint64_t rays, uint64_t *rays_by_rank)
{
	int ranks = cluster_size(), rank = cluster_rank();
	cluster_counter_close(s->counter);
	if (ranks > 1) {
		size_t *sizes = cs_calloc((size_t)ranks, sizeof *sizes);
		/* which tiles each rank drew */
		void *all_mine;
		cluster_gather(s->mine, s->ntiles, &all_mine, sizes);
		/* their pixels */
		float *packed = cs_malloc(floats_of(s, film, s->mine) * sizeof *packed + 1);
		struct cursor c = { packed };
		for (size_t t = 0; t < s->ntiles; t++)
			if (s->mine[t])
				tile_rows(s, film, t, pack_row, &c);
		void *all_pixels;
		cluster_gather(packed, (size_t)(c.at - packed) * sizeof *packed,
			       &all_pixels, sizes);
		if (rank == 0) {
			/* rank 0's own tiles come first: they are in place */
			struct cursor u = { (float *)all_pixels + sizes[0] / sizeof(float) };
			const uint8_t *marks = all_mine;
			for (int r = 1; r < ranks; r++)
				for (size_t t = 0; t < s->ntiles; t++)
					if (marks[(size_t)r * s->ntiles + t])
						tile_rows(s, film, t, unpack_row, &u);
		}
		cs_free(all_mine);
		cs_free(all_pixels);
		cs_free(packed);
		cs_free(sizes);
	}
	uint64_t *each = cs_calloc((size_t)ranks, sizeof *each);
	each[rank] = rays;
	cluster_sum(each, (size_t)ranks);
	if (rays_by_rank)
		memcpy(rays_by_rank, each, (size_t)ranks * sizeof *each);
	cs_free(each);
	cluster_sum(done_pixels, 1);
	cs_free(s->mine);
	s->mine = NULL;
}
