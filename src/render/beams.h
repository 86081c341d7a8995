/*
 * beams: volumetric caustics.  Where the light pass's wavefront runs
 * through a scattering medium after a caster, the tube between a ray and
 * its grid neighbours is a beam: a segment with its power at the start,
 * its decay along it (the medium's extinction, for lights with
 * media_attenuation) and its cross-section at both ends, measured from
 * the neighbours as wavefront.c measures a splat's footprint.  The eye
 * pass gathers from the beams a camera ray crosses the light they
 * scatter toward it (the photon-beam estimator "beam x beam 1D" of
 * Jarosz, Nowrouzezahrai, Sadeghi and Jensen 2011, its kernel the
 * wavefront's tube: a gaussian of LP_SIGMA_PER_SPACING per ray spacing
 * across the beam, whose marginal along the camera ray's closest
 * approach has a closed form).  Units are the surface maps' (caustics.h):
 * a beam of power P and cross-section A lights the medium as a light of
 * colour P / A does.  Beams are kept per medium chart: the innermost
 * interior the light is in, or none (the atmosphere).
 *
 * Light only the lights' direct in-scattering does not already give goes
 * into beams: a wavefront exists only from its first caster on, and the
 * eye pass's shadow rays treat covered casters as opaque (caustics.h).
 */
#ifndef CSCENE_BEAMS_H
#define CSCENE_BEAMS_H

#include "cscene.h"

#include <stddef.h>
#include <stdint.h>

#include "accel/world.h"
#include "base/vec.h"
#include "scene/scene.h"

/* One beam; floats keep a million of them near 130 MB. */
struct bm_beam {
	const struct sc_interior *chart;	/* NULL: the atmosphere */
	float org[3], dir[3];	/* dir is unit */
	float len;
	float power[3];		/* linear RGB at org, negative never */
	float decay[3];		/* per unit length along the beam */
	/* the tube's half-axes at org and at org + len dir, perpendicular to
	 * dir: to the +u and +v grid neighbours and to the next wavelength's
	 * ray (zero without dispersion) */
	float axis0[3][3], axis1[3][3];
	/* the kernel's least standard deviation at both ends (a focus) */
	float min_sigma[2];
};

struct bm_list {
	struct bm_beam *v;
	size_t n, cap;
};

void bm_list_fini(struct bm_list *l);
/* Moves the beams of from to the end of to (from is left empty). */
void bm_list_append(struct bm_list *to, struct bm_list *from);

/* ----------------------------------------------------------- light pass */

/* What the light pass needs to make beams: the scene's media. */
struct bm_config {
	const struct sc_scene *scene;
};

/* Whether the scene has media at all (else no bm_segment is needed but
 * for fogs, which dim the lights with media_attenuation). */
bool bm_scene_has_media(const struct sc_scene *s);

/* One straight stretch of a light-pass ray: from r->org along unit
 * r->dir for len (HUGE_VAL: it left the scene), inside the interiors
 * media[0..nmedia) (innermost last), at unfolded distance from_light of
 * the light, in the grid cell `cell` (wavefront.c's numbering) on path
 * sig; the cell's measure (solid angle, or area for a parallel light)
 * gives its unfocused cross-section.  power is dimmed by the media's
 * extinction (and in the atmosphere the fogs') over the stretch when
 * attenuate (media_attenuation). */
struct bm_stretch {
	const struct ray *r;
	double len, from_light;
	const struct sc_interior *const *media;
	int nmedia;
	int32_t cell;
	uint64_t sig;
	double measure;
	bool parallel, attenuate;
};

struct bm_scratch;
struct bm_scratch *bm_scratch_new(void);
void bm_scratch_free(struct bm_scratch *s);
void bm_scratch_reset(struct bm_scratch *s);

/* Dims power over st and, when s is not NULL and a medium there
 * scatters, remembers the stretch as a beam to be of this block. */
void bm_segment(const struct bm_config *c, struct bm_scratch *s,
		const struct bm_stretch *st, double power[3]);

/* The block's region of cells: w x h cells per wavefront, nwaves
 * wavefronts; its own cells are local [ox0, ox1) x [oy0, oy1). */
struct bm_region {
	int32_t w, h, ox0, oy0, ox1, oy1;
	int nwaves;
};

/* Makes the beams of the block's own cells from the stretches
 * remembered, each measured against its neighbours', onto out. */
void bm_block(struct bm_scratch *s, const struct bm_region *g,
	      struct bm_list *out);

/* ------------------------------------------------------------- eye pass */

/* The beams, indexed for the eye pass (a BVH over their bounds). */
struct bm_store;
/* Takes the beams of l (l is left empty), their powers relative to
 * power_scale (caustics_power_reference); NULL when there are none. */
struct bm_store *bm_store_build(struct bm_list *l, double power_scale);
void bm_store_free(struct bm_store *s);
size_t bm_store_count(const struct bm_store *s);
size_t bm_store_bytes(const struct bm_store *s);
/* The beams of a light pass's maps (caustics.h), NULL for none. */
struct caustic_maps;
const struct bm_store *bm_store_of(const struct caustic_maps *m);

/* A beam a camera ray crosses: where (t along the ray), the beam's unit
 * direction, and its power there times the kernel integrated along the
 * ray: the light the beam adds to the ray is sigma_s * phase * flux,
 * phase the medium's for the angle between -dir and the ray. */
struct bm_crossing {
	cs_real t;
	struct vec3 dir;
	double flux[3];
};

typedef void bm_visit_fn(void *ctx, const struct bm_crossing *x);

/* Calls fn for every beam of chart that the ray from org along unit dir
 * crosses within [0, depth], in a fixed order. */
void bm_gather(const struct bm_store *s, const struct sc_interior *chart,
	       struct vec3 org, struct vec3 dir, cs_real depth,
	       bm_visit_fn *fn, void *ctx);

/* ------------------------------------------- beams as bytes (mpirun) */

/* A beam's medium is an interior of the rank's own scene: between ranks
 * it travels as its number among the scene's interiors, numbered in
 * scene order (objects depth first, CSG children and clips too), which
 * is the same on every rank that read the same scene. */
struct bm_names;
struct bm_names *bm_names_new(const struct sc_scene *s);
void bm_names_free(struct bm_names *nm);

/* The bytes bm_list_write writes for l's beams. */
size_t bm_list_bytes(const struct bm_list *l);
void bm_list_write(const struct bm_list *l, const struct bm_names *nm,
		   void *out);
/* Appends to l the n beams written at in; returns the end of their
 * bytes. */
const void *bm_list_read(struct bm_list *l, const struct bm_names *nm,
			 const void *in, size_t n);

#endif
