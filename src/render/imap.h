/*
 * imap: one illumination map (Arvo 1986; paper section 3), the power that
 * the light pass deposited on one receiving surface chart, stored as linear
 * RGB power per texel in sparse square tiles: only tiles that were reserved
 * (because a splat reaches them) take memory.  Texel (x, y) covers chart
 * coordinates [x*texel, (x+1)*texel) x [y*texel, (y+1)*texel), so its
 * centre is at ((x + 0.5)*texel, (y + 0.5)*texel).  Dividing a texel's
 * power by its area gives irradiance; lookups filter bilinearly between
 * texel centres.
 *
 * Reserving tiles is single-threaded; after that, threads may write
 * disjoint texels through imap_row, and lookups are read-only.
 */
#ifndef CSCENE_IMAP_H
#define CSCENE_IMAP_H

#include "cscene.h"

/* Texels per tile side. */
#define IMAP_TILE 16

struct imap;

/* An empty map whose texels are texel_size chart units on a side. */
struct imap *imap_new(double texel_size);
void imap_free(struct imap *m);
double imap_texel_size(const struct imap *m);

/* Allocates, zeroed, every missing tile holding a texel of the inclusive
 * texel rectangle [x0, x1] x [y0, y1]. */
void imap_reserve(struct imap *m, int32_t x0, int32_t y0, int32_t x1,
		  int32_t y1);

/* The RGB floats of texel (x, y), followed in memory by the rest of its
 * tile row: *run is the number of texels from x to the end of that row.
 * NULL (and *run = 1) where the tile was never reserved. */
float *imap_row(struct imap *m, int32_t x, int32_t y, int *run);
const float *imap_texel(const struct imap *m, int32_t x, int32_t y);

/* Irradiance (power per chart area) at chart point (u, v), bilinear
 * between the four nearest texel centres; texels never reserved are 0. */
void imap_irradiance(const struct imap *m, double u, double v,
		     cs_real rgb[3]);

/* Power summed over every texel, per channel. */
void imap_total_power(const struct imap *m, double rgb[3]);

size_t imap_ntiles(const struct imap *m);
/* Tile i's coordinates (texel x / IMAP_TILE, y / IMAP_TILE) and its
 * IMAP_TILE^2 RGB floats, rows of texels one after another, for i <
 * imap_ntiles (tiles in the order reserved). */
const float *imap_tile(const struct imap *m, size_t i, int32_t *tx,
		       int32_t *ty);
/* Reserves tile (tx, ty), which must be missing, and copies rgb into it
 * (another process's finished tile, caustics_share.c). */
void imap_put_tile(struct imap *m, int32_t tx, int32_t ty, const float *rgb);
/* Chart rectangle covered by its tiles (lo > hi when it has none). */
void imap_bounds(const struct imap *m, double lo[2], double hi[2]);
/* Bytes the sparse map holds (tiles and index) and bytes a dense map over
 * the bounding rectangle of its tiles would hold. */
size_t imap_bytes(const struct imap *m);
size_t imap_dense_bytes(const struct imap *m);

#endif
