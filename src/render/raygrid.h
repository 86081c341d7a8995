/*
 * raygrid: a light's ray grid whose density varies across the light
 * (issue 22).  Each item buffer pixel column x of a face is cut into its
 * own number of cells, and so is each pixel row y: a tensor grid, fine
 * along the columns and rows whose seen pixels ask for many rays, coarse
 * elsewhere.  The grid stays a grid: every ray keeps its four neighbours
 * at +-1 cell (wavefront.c needs no other notion of neighbour), and the
 * bilinear tents of a tensor grid add up to one whatever its spacings,
 * provided each ray carries the flux of its dual cell (between the
 * midpoints to its neighbours' centres).  So refined and coarse regions
 * join without a seam, which separate grids meeting edge to edge cannot
 * do (their edge rays have no neighbours across the seam: a ~25 % dip).
 * Neighbouring pixels' cell counts differ by at most a factor 2, so no
 * tent is much longer on one side than on the other.
 */
#ifndef CSCENE_RAYGRID_H
#define CSCENE_RAYGRID_H

#include "cscene.h"

#include "render/itembuf.h"

/* Cube faces at most (a beam has one). */
#define RG_MAX_FACES 6

/* One axis of one face: its cells, each in one item buffer pixel. */
struct rg_axis {
	int32_t ncells;
	int32_t *pixel;		/* the pixel of each cell */
	double *edge;		/* ncells + 1 edges, in pixels from the start */
};

struct rg_grid {
	int nfaces;
	struct rg_axis axis[RG_MAX_FACES][2];	/* along u, along v */
	int max_cells;		/* per pixel side, the most of any pixel */
};

/*
 * The ask of every pixel: want[2 * ((f * res_v + y) * res_u + x) + a] is
 * the cells along axis a (0: u, 1: v) pixel (x, y) of face f asks for;
 * negative where it asks nothing (unseen, or unmarked).  A column gets
 * the most any of its pixels asks along u, a row the most along v, each
 * no more than clip and at least one.
 */
struct rg_grid *rg_build(const struct itembuf *ib, const float *want,
			 double clip);
void rg_free(struct rg_grid *g);

/* The rays of one wavefront of rg_build(ib, want, clip) over the marked
 * pixels, without building it. */
double rg_rays(const struct itembuf *ib, const float *want, double clip);

/* The largest clip in [1, clip_max] whose grid shoots at most rays
 * (1 when even that is more). */
double rg_clip_for(const struct itembuf *ib, const float *want,
		   double clip_max, double rays);

/* Cell c's extent along axis a of face f, in pixels from the face's
 * start: the cell itself (lo, hi) and its dual (dlo, dhi), between the
 * midpoints to its neighbours' centres (the cell's own edge at the
 * grid's ends). */
void rg_cell(const struct rg_grid *g, int f, int a, int32_t c, double *lo,
	     double *hi, double *dlo, double *dhi);

#endif
