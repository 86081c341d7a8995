/*
 * imap.c: sparse tiled illumination maps.  Tiles live in one growable
 * array, found through base/table from their tile coordinates (hash_mix64
 * of the packed pair, a bijection: the hash is the key).  Pointers into
 * tiles stay valid once reservation is over, which is when writers start.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <string.h>

#include "base/alloc.h"
#include "base/hash.h"
#include "base/table.h"
#include "render/imap.h"

#define TILE_TEXELS (IMAP_TILE * IMAP_TILE)

struct tile {
	float rgb[TILE_TEXELS * 3];
};

struct imap {
	double texel, inv_texel;
	struct tile *tiles;
	int32_t (*coords)[2];	/* of each tile: its tile x and y */
	size_t ntiles, cap_tiles, cap_coords;
	struct table index;	/* tile_hash -> index into tiles */
	int32_t tx_lo, ty_lo, tx_hi, ty_hi;	/* bounds of the tiles */
};

/* Floor division, so texel -1 lies in tile -1. */
static int32_t tile_of(int32_t x)
{
	return x >= 0 ? x / IMAP_TILE : -((-x - 1) / IMAP_TILE) - 1;
}

static uint64_t tile_hash(int32_t tx, int32_t ty)
{
	return hash_mix64((uint64_t)(uint32_t)tx << 32 | (uint32_t)ty);
}

struct imap *imap_new(double texel_size)
{
	struct imap *m = cs_calloc(1, sizeof *m);
	m->texel = texel_size;
	m->inv_texel = 1 / texel_size;
	table_init(&m->index);
	m->tx_lo = m->ty_lo = INT32_MAX;
	m->tx_hi = m->ty_hi = INT32_MIN;
	return m;
}

void imap_free(struct imap *m)
{
	if (!m)
		return;
	cs_free(m->tiles);
	cs_free(m->coords);
	table_fini(&m->index);
	cs_free(m);
}

double imap_texel_size(const struct imap *m)
{
	return m->texel;
}

/* Tile (tx, ty), made (zeroed) if missing; *made says which. */
static struct tile *add_tile(struct imap *m, int32_t tx, int32_t ty,
			     bool *made)
{
	uint32_t i = table_insert(&m->index, tile_hash(tx, ty), NULL, NULL,
				  (uint32_t)m->ntiles);
	*made = i == TABLE_NONE;
	if (!*made)
		return &m->tiles[i];
	CS_GROW(m->tiles, m->cap_tiles, m->ntiles + 1);
	CS_GROW(m->coords, m->cap_coords, m->ntiles + 1);
	memset(&m->tiles[m->ntiles], 0, sizeof m->tiles[0]);
	m->coords[m->ntiles][0] = tx;
	m->coords[m->ntiles][1] = ty;
	m->ntiles++;
	if (tx < m->tx_lo) m->tx_lo = tx;
	if (tx > m->tx_hi) m->tx_hi = tx;
	if (ty < m->ty_lo) m->ty_lo = ty;
	if (ty > m->ty_hi) m->ty_hi = ty;
	return &m->tiles[m->ntiles - 1];
}

void imap_reserve(struct imap *m, int32_t x0, int32_t y0, int32_t x1,
		  int32_t y1)
{
	for (int32_t ty = tile_of(y0); ty <= tile_of(y1); ty++)
		for (int32_t tx = tile_of(x0); tx <= tile_of(x1); tx++) {
			bool made;
			add_tile(m, tx, ty, &made);
		}
}

const float *imap_tile(const struct imap *m, size_t i, int32_t *tx,
		       int32_t *ty)
{
	assert(i < m->ntiles);
	*tx = m->coords[i][0];
	*ty = m->coords[i][1];
	return m->tiles[i].rgb;
}

void imap_put_tile(struct imap *m, int32_t tx, int32_t ty, const float *rgb)
{
	bool made;
	struct tile *t = add_tile(m, tx, ty, &made);
	assert(made);
	memcpy(t->rgb, rgb, sizeof t->rgb);
}

static struct tile *tile_at(const struct imap *m, int32_t tx, int32_t ty)
{
	uint32_t i = table_find(&m->index, tile_hash(tx, ty), NULL, NULL);
	if (i == TABLE_NONE)
		return NULL;
	assert(i < m->ntiles && tx >= m->tx_lo && tx <= m->tx_hi &&
	       ty >= m->ty_lo && ty <= m->ty_hi);
	return &m->tiles[i];
}

/* Texel (x, y)'s offset into the RGB floats of its tile (tx, ty). */
static int texel_offset(int32_t x, int32_t y, int32_t tx, int32_t ty)
{
	int lx = x - tx * IMAP_TILE, ly = y - ty * IMAP_TILE;
	assert(lx >= 0 && lx < IMAP_TILE && ly >= 0 && ly < IMAP_TILE);
	return (ly * IMAP_TILE + lx) * 3;
}

float *imap_row(struct imap *m, int32_t x, int32_t y, int *run)
{
	int32_t tx = tile_of(x), ty = tile_of(y);
	struct tile *t = tile_at(m, tx, ty);
	*run = t ? IMAP_TILE - (x - tx * IMAP_TILE) : 1;
	return t ? &t->rgb[texel_offset(x, y, tx, ty)] : NULL;
}

const float *imap_texel(const struct imap *m, int32_t x, int32_t y)
{
	int32_t tx = tile_of(x), ty = tile_of(y);
	const struct tile *t = tile_at(m, tx, ty);
	return t ? &t->rgb[texel_offset(x, y, tx, ty)] : NULL;
}

/* Texel coordinates beyond this are treated as empty: they cannot have
 * been reserved (int32 tiles) and keep the conversion defined. */
#define COORD_LIMIT 2.0e9

void imap_irradiance(const struct imap *m, double u, double v,
		     cs_real rgb[3])
{
	rgb[0] = rgb[1] = rgb[2] = 0;
	double fx = u * m->inv_texel - 0.5, fy = v * m->inv_texel - 0.5;
	if (!(fabs(fx) < COORD_LIMIT && fabs(fy) < COORD_LIMIT) || !m->ntiles)
		return;
	double x0 = floor(fx), y0 = floor(fy);
	double wx = fx - x0, wy = fy - y0;
	double w[4] = { (1 - wx) * (1 - wy), wx * (1 - wy), (1 - wx) * wy,
			wx * wy };
	double per_area = m->inv_texel * m->inv_texel;
	for (int k = 0; k < 4; k++) {
		const float *t = imap_texel(m, (int32_t)x0 + (k & 1),
					    (int32_t)y0 + (k >> 1));
		if (!t)
			continue;
		for (int c = 0; c < 3; c++)
			rgb[c] += w[k] * (double)t[c] * per_area;
	}
}

void imap_total_power(const struct imap *m, double rgb[3])
{
	rgb[0] = rgb[1] = rgb[2] = 0;
	for (size_t i = 0; i < m->ntiles; i++)
		for (int j = 0; j < TILE_TEXELS; j++)
			for (int c = 0; c < 3; c++)
				rgb[c] += (double)m->tiles[i].rgb[j * 3 + c];
}

size_t imap_ntiles(const struct imap *m)
{
	return m->ntiles;
}

void imap_bounds(const struct imap *m, double lo[2], double hi[2])
{
	double side = m->texel * IMAP_TILE;
	lo[0] = m->ntiles ? m->tx_lo * side : HUGE_VAL;
	lo[1] = m->ntiles ? m->ty_lo * side : HUGE_VAL;
	hi[0] = m->ntiles ? (m->tx_hi + 1.0) * side : -HUGE_VAL;
	hi[1] = m->ntiles ? (m->ty_hi + 1.0) * side : -HUGE_VAL;
}

size_t imap_bytes(const struct imap *m)
{
	return sizeof *m + m->ntiles * (sizeof(struct tile) + sizeof *m->coords) +
	       m->index.cap * sizeof *m->index.slots;
}

size_t imap_dense_bytes(const struct imap *m)
{
	if (!m->ntiles)
		return 0;
	size_t w = (size_t)((int64_t)m->tx_hi - m->tx_lo + 1);
	size_t h = (size_t)((int64_t)m->ty_hi - m->ty_lo + 1);
	return w * h * sizeof(struct tile);
}
