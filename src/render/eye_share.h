/*
 * eye_share: the eye pass's tiles shared among the ranks of a cluster
 * (base/cluster.h, issue 17).  Every rank draws tiles from one counter, so
 * a slow rank takes fewer; at the end rank 0 collects the others' tiles
 * into its film, the beauty and its layers.  A pixel's colour depends only on the seed and the pixel,
 * so the image is the same bytes whoever renders which tile.  With one
 * rank it costs a counter and nothing else.
 */
#ifndef CSCENE_EYE_SHARE_H
#define CSCENE_EYE_SHARE_H

#include "cscene.h"

#include "image/film.h"

struct cluster_counter;

struct eye_share {
	struct cluster_counter *counter;
	uint8_t *mine;		/* by tile: drawn by this rank */
	size_t ntiles;
	int tile_size, tiles_x;
};

/* Collective.  Tiles are tile_size squares, tiles_x to a row. */
void eye_share_begin(struct eye_share *s, size_t ntiles, int tile_size,
		     int tiles_x);
/* parallel_for's claim: the next tile of the whole cluster */
uint64_t eye_share_claim(void *share);
/* Collective: rank 0's film gets every rank's tiles; *done_pixels (this
 * rank's) becomes the cluster's; *rays (this rank's) stays and rays_by_rank
 * (cluster_size() of them, rank 0 only) gets each rank's. */
void eye_share_end(struct eye_share *s, struct film *film,
		   uint64_t *done_pixels, uint64_t rays, uint64_t *rays_by_rank);

#endif
