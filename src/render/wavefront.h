/*
 * wavefront: tracing the wavefront of one light (paper 3.1, 3.2).  Rays
 * leave on a regular grid, ray_cells_per_pixel^2 cells in each marked
 * item buffer pixel, so every ray knows its four grid neighbours.  Each
 * ray's tree is followed through the casters (Fresnel split: reflected and
 * refracted branches both, while their power stays above min_power of the
 * ray's and depth below max_depth) to the diffuse receivers it reaches.
 * A branch's path signature (the surfaces and events of its ray-tree
 * path, plus the receiving chart) says which hits of neighbouring rays
 * belong to the same wavefront; from those the footprint of the ray on the
 * receiver is estimated, and the ray becomes one splat: power, chart
 * position, the fan of offsets to its neighbours' hits and the footprint
 * covariance; or, where the scene's view is given and the kernel fits in
 * half a view texel, a point added to the block's view texel bins
 * (viewgrid.h).  Rasterising splats into maps is the caller's
 * (caustics_maps.c).
 *
 * Work is cut into blocks of LP_BLOCK x LP_BLOCK cells; a block traces a
 * one-cell apron around itself for its neighbours, so blocks are
 * independent and their results depend on nothing but the block.
 */
#ifndef CSCENE_WAVEFRONT_H
#define CSCENE_WAVEFRONT_H

#include "cscene.h"

#include "accel/world.h"
#include "base/vec.h"
#include "render/beams.h"
#include "render/itembuf.h"
#include "render/light.h"
#include "render/raygrid.h"
#include "render/viewgrid.h"
#include "scene/scene.h"

#define LP_BLOCK 32
#define LP_MAX_WAVES 32
#define LP_MAX_MEDIA 8
/* Parts of the spectrum the wavefronts' splats sweep at least (the
 * picture of so many wavelengths from fewer traced), and at most. */
#define LP_SPECTRAL_PARTS 32
#define LP_MAX_PARTS 64
/* Splat standard deviation per ray spacing on the receiver: 0.7 keeps the
 * sum of a regular wavefront's splats flat to 0.35 % (t_splat). */
#define LP_SIGMA_PER_SPACING 0.7

struct mesh_atlases;

/* What the light pass needs to know of the scene beyond the world. */
struct lp_scene {
	const struct world *w;
	/* A stable index of caster o (scene order), or -1: not a caster. */
	int (*caster_id)(const void *ctx, const struct sc_object *o);
	/* The spacing group of caster o (casters.c). */
	int (*caster_group)(const void *ctx, const struct sc_object *o);
	const void *ctx;
	int max_depth;
	double min_power;	/* of a ray's starting power */
	bool negative_shadows;	/* paper 3.3 */
	/* the camera's view (viewgrid.h): splats that fit in one view
	 * texel are binned as points; NULL: every ray is a splat */
	const struct vg_view *view;
	/* the scene's media (beams.h): stretches in media are dimmed and,
	 * where they scatter, become beams; NULL: no media */
	const struct bm_config *beams;
	/* the receiving meshes' charts (mesh_atlas.h); NULL: each face
	 * is its own */
	const struct mesh_atlases *atlases;
};

/* One light's ray grids and spectral split. */
struct lp_light {
	const struct sc_light *light;
	/* the scene's light: light itself, or the area light of which light
	 * is one point, carrying share of its power and of its rays */
	const struct sc_light *source;
	double share;
	/* the casters it shoots at: the group of those whose first hit
	 * counts (-1: all), and their density multiplier */
	int group;
	double density_mult;
	struct light shape;	/* the eye pass's attenuation of it */
	bool reflect, refract;	/* the light's photons {} flags */
	const struct itembuf *ib;	/* cube or beam */
	int cells_per_pixel;	/* ray cells per item buffer pixel side */
	double cell;		/* cell side: face units (cube), length (beam) */
	/* where the density varies across the light (raygrid.h), its
	 * grid, which cells_per_pixel and cell then do not describe; NULL:
	 * a uniform grid */
	const struct rg_grid *grid;
	/* what the seen pixels ask (rg_build's want), while the grid is
	 * chosen; NULL: no view, or a light the view does not thin */
	float *view_want;
	/* The wavefronts: one per wavelength through dispersion (lambda
	 * 0 = one RGB wavefront), each with its share of the light's power
	 * as linear RGB; the shares add up to the light's colour. */
	int nwaves;
	cs_real lambda_nm[LP_MAX_WAVES];
	double wave_rgb[LP_MAX_WAVES][3];
	/* Through dispersion (nwaves > 1) each wavefront stands for its
	 * stratum of wavelengths, cut into nsub equal parts: part j of
	 * wavefront i spans sub_nm[i * nsub + j][0 .. 1] and holds
	 * sub_rgb[i * nsub + j] of the light's colour, the parts of a
	 * stratum summing to wave_rgb[i] before caustics_scale_lights
	 * (lp_spectral_parts; splats sweep them, wavefront.c) */
	int nsub;
	double sub_nm[LP_MAX_PARTS][2];
	double sub_rgb[LP_MAX_PARTS][3];
	/* interiors containing the light, innermost last */
	const struct sc_interior *media[LP_MAX_MEDIA];
	int nmedia;
};

struct lp_block {
	int face;
	int32_t x0, y0;		/* first cell */
};

/* The chart a ray along dir meets at h: one per side of each primitive
 * face, so a thin receiver lit from both sides (a wall with a lamp on
 * each) keeps each side's caustic on its own side.  The side is the
 * back one (LP_BACK_SIDE set) where dir runs along the outward normal;
 * face indices stay under 2^31. */
#define LP_BACK_SIDE ((uint64_t)1 << 31)
uint64_t lp_chart_key(const struct hit *h, struct vec3 dir);
/* The same for chart `chart` of the mesh atlas of h's object (chart
 * numbers, as face numbers, stay under 2^31). */
uint64_t lp_atlas_chart_key(const struct hit *h, uint32_t chart,
			    struct vec3 dir);

/* A ray's deposit, before rasterisation, or through dispersion one part
 * of its spectrum's (wavefront.c).  Chart units are world units.  It is
 * a tent over its fan (splat.h) centred on the ray's hit (or the part's
 * landing point), or, where the fan is zero (a part of a spectrum
 * widened along the path its wavelengths land on), a gaussian of
 * covariance cov centred on its footprint. */
struct lp_splat {
	uint64_t chart;		/* lp_chart_key */
	double u, v;		/* chart position */
	float cov[3];		/* footprint covariance xx, xy, yy; the
				 * footprint's area is sqrt(det) / sigma^2
				 * per spacing squared */
	float fan[4][2];	/* lp_fan, or zero */
	float power[3];		/* linear RGB, negative for shadow rays */
	/* the view texel level at the hit (viewgrid.h; 0 without a view):
	 * no finer map than half that texel is needed there */
	int32_t view_level;
	/* sqrt(det cov), from the covariance before it was rounded to float:
	 * for a thin footprint the float's determinant is mostly rounding,
	 * and the levels and texels that follow from it would differ in a
	 * scaled scene */
	float area;
};

struct lp_result {
	struct lp_splat *splats;
	size_t nsplats, cap;
	/* the rays that fit in one view texel, as view texel bins */
	struct vg_bin *bins;
	size_t nbins;
	uint64_t points;	/* rays binned */
	double point_power[3];	/* theirs, each rounded to float as a
				 * splat's is */
	uint64_t rays_shot, rays_to_casters;
	double power_sent[3];	/* leaving toward the casters */
	double power_carried[3];	/* arriving at receivers (splats) */
	double power_shadow[3];	/* of it, taken by shadow rays (<= 0) */
	struct bm_list beams;	/* volumetric caustics (beams.h) */
};

/* The blocks of L's grids that hold a marked cell, in a fixed order;
 * *out is cs_malloc'ed (cs_free it). */
size_t lp_blocks(const struct lp_light *L, struct lp_block **out);

/* Per-thread working memory. */
struct lp_scratch;
struct lp_scratch *lp_scratch_new(void);
void lp_scratch_free(struct lp_scratch *s);

/* Traces block b of light L, appending its splats and counts to out. */
void lp_trace_block(const struct lp_scene *S, const struct lp_light *L,
		    const struct lp_block *b, struct lp_scratch *s,
		    struct lp_result *out);
void lp_result_fini(struct lp_result *r);

/* A block's rays as traced, before their splats: what a camera that
 * moves leaves as it was (lp_keep.h).  lp_trace_block_kept is
 * lp_trace_block, and sets *kept to the block's traced rays (NULL with
 * beams).  Where lp_traced_fits (t traced block b of a light whose grid
 * is the same over the block's cells, and so are its marked cells),
 * lp_splat_traced gives out what lp_trace_block would
 * of the same light under S's view, without tracing: the caller answers
 * for the rest of the light (the same scene, waves and powers). */
struct lp_traced;
void lp_trace_block_kept(const struct lp_scene *S, const struct lp_light *L,
			 const struct lp_block *b, struct lp_scratch *s,
			 struct lp_result *out, struct lp_traced **kept);
bool lp_traced_fits(const struct lp_traced *t, const struct lp_light *L,
		    const struct lp_block *b);
void lp_splat_traced(const struct lp_scene *S, const struct lp_light *L,
		     const struct lp_block *b, struct lp_scratch *s,
		     const struct lp_traced *t, struct lp_result *out);
size_t lp_traced_bytes(const struct lp_traced *t);
void lp_traced_free(struct lp_traced *t);

/* Where a ray of the wavefront landed: chart position and world point,
 * and the chart's metric there (lp_chart_stretch). */
struct lp_hitpos {
	double u, v;
	struct vec3 p;
	double stretch;
};

/* World length per chart length along the chart's u axis at h (its v
 * axis is isometric): the sine of the colatitude on a sphere, 1 on the
 * other charts.  A chart area is then stretch times smaller in the
 * world, so irradiance per chart area is divided by it. */
double lp_chart_stretch(const struct hit *h);

/* Sets L's wave_rgb and spectral parts (nsub, sub_nm, sub_rgb) for
 * L->nwaves > 1 wavefronts at the stratified wavelengths L->lambda_nm
 * (one per stratum) and the light's linear RGB colour: each part holds
 * the integral over its wavelengths of the colour's spectrum times the
 * sRGB weights, each wavefront the sum of its parts, rescaled per
 * channel so that the wavefronts add up to colour exactly
 * (wavefront_spectrum.c). */
void lp_spectral_parts(struct lp_light *L, const cs_real colour[3]);

/* The footprint of the ray landing at c, from its grid neighbours' hits on
 * the same wavefront: nb[0], nb[1] at cells +u, -u, nb[2], nb[3] at +v,
 * -v, each NULL where that neighbour took another path, landed on another
 * surface or was not shot.  a0 is the chart area of the footprint the ray
 * would have without focusing (the light's cell spread over the unfolded
 * path, divided by the cosine at the receiver and by c's stretch).  Writes the splat covariance
 * LP_SIGMA_PER_SPACING^2 J J^T, J the chart Jacobian per grid cell, and
 * returns the footprint area |det J|. */
double lp_footprint(const struct lp_hitpos *c, const struct lp_hitpos *nb[4],
		    double a0, double cov[3]);

/* The tent's fan of the ray landing at c (neighbours and a0 as for
 * lp_footprint): the vectors in the chart from c to its neighbours' hits
 * at +u, -u, +v, -v.  A missing neighbour's is its opposite's mirrored;
 * a missing axis is completed as lp_footprint does, so the fan's central
 * Jacobian is lp_footprint's J. */
void lp_fan(const struct lp_hitpos *c, const struct lp_hitpos *nb[4],
	    double a0, double fan[4][2]);

#endif
