/*
 * viewgrid: the finest illumination-map detail the image can show, and the
 * light pass's accumulation of splats below it.  The camera's pixel
 * footprint at a receiver point bounds what the eye pass resolves there;
 * a map finer than that is read back by point samples of a peak that the
 * pixels cannot integrate (a lens's focus: rays from a quarter of the
 * aperture land within a texel of the finest level, and the eye pass's
 * few samples per pixel weigh that texel by where they happen to fall).
 * So a splat whose whole kernel fits in one view texel (a power-of-two
 * side, no more than the pixel footprint) is not rasterised as a kernel:
 * its power goes bilinearly to the four view texels around its centre,
 * summed per block into bins, which the maps add up as one texel each.
 * Power is kept exactly; the map there is as fine as the pixels and no
 * finer, and a stack of a thousand sub-texel splats costs four bins.
 *
 * The eye pass reads a map bilinearly, a tent as wide as its texel; put
 * bilinearly into the texels around it, a point is a second tent on top
 * of the first, and a sub-pixel focus came out over 3 x 3 pixels, its own
 * with a third of its power, whatever the density (issue 19).  The
 * pixel's own box is what the light tracer gives, but adaptive
 * anti-aliasing needs the read-back to reach the pixel's corners, which
 * it samples first and splits only where they differ.  So a focused point
 * whose kernel fits a finer texel goes there, up to VG_FINER_MAX levels
 * and no finer than a pixel over VG_SPREAD_MAX / VG_CORNER_REACH, and at
 * the block's end each of those bins is spread by a tent of half-width
 * VG_CORNER_REACH pixels sampled at its texels (vg_bins_finish): read
 * back, a point is that tent blurred by the finer texel's two, which
 * shrink with the rays' kernels (with the density) down to that floor.
 *
 * A view texel side is unit * 2^k, k = vg_level at the point: the
 * largest such length not above VG_PIXEL_FRACTION times the geometric
 * mean side of the pixel footprint seen straight from the camera, across
 * the view ray (rays seen
 * through glass or a mirror magnify it differently: their caustic comes
 * out at the direct view's resolution).
 */
#ifndef CSCENE_VIEWGRID_H
#define CSCENE_VIEWGRID_H

#include "cscene.h"

#include "base/table.h"
#include "base/vec.h"
#include "render/casters.h"
#include "scene/scene.h"

/* View texel per pixel footprint, at most (the texel is this down to half
 * of it). */
#define VG_PIXEL_FRACTION 1.0
/* Rays focused less than VG_FOCUS times (unperturbed footprint over
 * footprint) go VG_UNFOCUSED_FINER levels finer (wavefront.c): they light
 * no brighter than the direct light, so the eye pass samples them well at
 * any grain, and a shadow's edge keeps half a pixel's sharpness. */
#define VG_FOCUS 2.0
#define VG_UNFOCUSED_FINER 1
/* Depth below which the view's grain stops shrinking, per radius of the
 * casters' bounds (vg_view_near): a camera on a receiver or inside a
 * caster would otherwise ask for texels of no size there (and of 1e-300
 * pixels at the casters' centre, the unit), which no splat fits and no
 * map can hold. */
#define VG_NEAR_PER_RADIUS 0.125
/* Levels a focused point may go below its view texel's. */
#define VG_FINER_MAX 3
/* The spread's half-width in pixels: the half pixel each way from any
 * point of a pixel to its nearest corner, so that the corner sees a
 * focus anywhere but at the pixel's very centre, where VG_REACH_CHART's
 * maps show it (wider blurs a sub-pixel focus more: 0.75 left the
 * stdlib prism's 8.8 of the light tracer's 11.3, 0.5 10.1).  0.25, the
 * default anti-aliasing's finest step, sharpened the bench's prism (48 x
 * 36 at density x 0.25: focus 12.4 and its neighbour 0.62 of the light
 * tracer's 11.3 and 0.55, against 10.7 and 1.28; caustic mrse 0.025
 * against 0.039), but the ball lens's power at 300 x 300 under adaptive
 * anti-aliasing then grew with the density (+0.35, +0.52 % within r =
 * 0.25 at S = 0.008, 0.004): the corners of squares left whole overrate
 * a sharper halo. */
#define VG_CORNER_REACH 0.5
/* Its half-width in finer texels, at most: (2 n - 1)^2 bins a bin. */
#define VG_SPREAD_MAX 6
/* Set in the chart key of a spread focus's bins (vg_bins_finish): each
 * receiver's foci have maps of their own, which the eye pass reads as
 * part of the caustic.  VG_REACH_CHART's hold the same foci put
 * bilinearly into their view texels, which it reads only to compare:
 * where they differ from the sharp foci by what the image shows, a focus
 * finer than the pixel lies within a view texel, which the pixel's
 * corners cannot integrate (render.c splits there).  Chart keys hold the
 * primitive's index above bit 32, and indices stay under 2^30. */
#define VG_FOCI_CHART ((uint64_t)1 << 63)
#define VG_REACH_CHART ((uint64_t)1 << 62)
/* Levels outside [VG_LEVEL_MIN, VG_LEVEL_MAX] are clamped to them. */
#define VG_LEVEL_MIN (-60)
#define VG_LEVEL_MAX 60

/* What the light pass knows of the camera. */
struct vg_view {
	bool ortho;
	struct vec3 location, axis;	/* axis: unit viewing direction */
	/* pixel side: per unit of depth (perspective) or in world units */
	double pixel;
	/* the length whose powers of two are the view texels: the pixel
	 * footprint at the casters (caustics_lights.c), which the scene scales
	 * with, so that a scene scaled by any factor gets the same maps,
	 * scaled, and a texel there is exactly VG_PIXEL_FRACTION pixels */
	double unit;
	double near;	/* least depth a footprint is taken at (0: none) */
};

/* The view of camera cam on a width x height film (unit 1). */
void vg_view_init(struct vg_view *v, const struct sc_camera *cam, int width,
		  int height);

/* Sets v's least depth from the casters' bounds: VG_NEAR_PER_RADIUS
 * times the radius of their union's box (none without bounds). */
void vg_view_near(struct vg_view *v, const struct casters *c);

/* The pixel footprint across the view ray at world point p. */
double vg_pixel_at(const struct vg_view *v, struct vec3 p);
/* The view texel level at world point p, and a level's texel side. */
int vg_level(const struct vg_view *v, struct vec3 p);
double vg_texel(const struct vg_view *v, int level);

/* One view texel's power from one block of rays. */
struct vg_bin {
	uint64_t chart;
	int32_t x, y, level;
	float power[3];
};

/* A point deposit finer than its view texel, before its spread
 * (vg_bins_finish). */
struct vg_fine {
	struct vg_bin bin;	/* level: the finer texels' */
	int32_t spread;		/* tent half-width, finer texels (1 ..) */
};

/* A block's bins, found through base/table (reset for each block; bins
 * keep the order of their first deposit).  Zeroed is empty. */
struct vg_bins {
	struct vg_bin *bins;
	size_t n, cap;
	struct table index;	/* bin -> its index in bins */
	struct vg_fine *fine;	/* until vg_bins_finish */
	size_t nfine, cap_fine;
	struct table fine_index;
};

void vg_bins_reset(struct vg_bins *b);
void vg_bins_fini(struct vg_bins *b);

/* How many levels finer than its view texel `level` (0 to VG_FINER_MAX)
 * a focused point at world point p of kernel reach `reach` goes: the most
 * whose texel holds its kernel within half a side of its centre and keeps
 * the spread within VG_SPREAD_MAX texels; *spread is then the spread's
 * half-width in those texels (0 with none). */
int vg_finer(const struct vg_view *v, struct vec3 p, int level, double reach,
	     int *spread);

/* Adds power at chart point (u, v) of chart, split bilinearly between the
 * four texel centres around it of the level `finer` levels below `level`
 * (texel side `side` / 2^finer; texel (x, y) has its centre at ((x + 0.5),
 * (y + 0.5)) times that side), to be spread by `spread` of those texels
 * (vg_finer; both 0 for none), and with finer, bilinearly into the view
 * texels of chart | VG_REACH_CHART.  False, adding nothing, where the
 * point lies beyond the range of texel coordinates. */
bool vg_bins_add(struct vg_bins *b, uint64_t chart, int level, int finer,
		 int spread, double side, double u, double v,
		 const double power[3]);

/* Spreads the block's finer deposits into its bins, each by its tent
 * sampled at its own texels (the power kept), on its chart's foci chart
 * (VG_FOCI_CHART); then b->bins are the block's result. */
void vg_bins_finish(struct vg_bins *b);

#endif
