/*
 * caustics: the light pass (paper sections 3 and 4.1).  Rays are shot from
 * each light on a regular grid of directions where the light's item buffer
 * sees a caustic caster, traced through specular surfaces, and their power
 * is deposited as footprint-shaped splats in sparse illumination maps on
 * the diffuse surfaces they reach.  The eye pass then reads the
 * irradiance there.  A splat is a tent reaching exactly to the ray's grid
 * neighbours' hits (splat.h), so that where the wavefront's spacing grows
 * fast (toward the horizon, where each ray's cell is several times its
 * inner neighbour's and carries as much more power) no ray lays its power
 * over its narrower neighbours' ground; gaussians (paper 3.2.2) take the
 * splats a tent cannot shape: sub-texel ones, folds, and rays through
 * dispersion, which spread over their band of wavelengths too.
 *
 * Casters: when any object of the scene has photons { target } (POV-Ray's
 * flag; a target CSG makes all its leaves targets), exactly those objects.
 * Otherwise every object whose interior refracts (ior != 1 or a glass)
 * under a pigment that lets light through (filter or transmit), and every
 * object with a reflective finish that may focus light: not a flat one
 * (box, plane, disc, polygon, flat triangle) nor a convex one seen from
 * outside (sphere, closed cylinder or cone), which can only spread the
 * light they mirror (casters.c says why).  Receivers: every other surface with
 * finish diffuse > 0.  Rays end on a receiver, past max_depth specular
 * events, below min_power of their starting power, or when absorbed.
 *
 * A caster's photons { target M } multiplies the ray spacing toward it by
 * M (POV-Ray's spacing_mult; a CSG's M holds for its leaves): casters
 * of each distinct M are shot as their own wavefront, at 1 / M^2 of the
 * light's density, from an item buffer of the directions where they are
 * the first thing seen.
 *
 * Area lights shoot from up to 5 x 5 points of their grid (POV-Ray's
 * corner-to-corner layout, circular and orient as the eye pass has them;
 * orient turns toward the casters' centre), each with its share of the
 * power and of the rays: the caustic is the sum of the points' sharp
 * ones, blurred as the area's shadows are (a lens's focus spreads over
 * the image of the light).  Jitter is not applied.
 *
 * Limits.  A receiver's chart is
 * one primitive face: each triangle of a mesh is its own chart, so a
 * wavefront landing on a mesh breaks at the triangle edges (the rays
 * there take edge footprints, which keep their power but not the
 * wavefront's shape).  A sphere's chart (longitude and colatitude times
 * the radius) is not area-true: wavefront.c measures distances and areas
 * in its metric and caustics_irradiance converts per chart area to per
 * world area (lp_chart_stretch); where the colatitude's sine is below
 * 1e-3 (the poles) the chart is taken as singular.
 *
 * Units, so that the eye pass and the maps agree.  POV-Ray's lights have
 * no inverse-square falloff: a light of colour C gives a surface it meets
 * directly the irradiance E = C * cos(theta) * fade(d) * profile (fade is
 * 2 / (1 + (d/fade_distance)^fade_power) or 1, profile the spotlight or
 * cylinder attenuation), and the eye pass shades a diffuse surface with
 * radiance diffuse * pigment * E (POV-Ray's units absorb the 1/pi of
 * rho E / pi).  The light pass gives each ray the power that makes its
 * flux, where it first meets a surface, equal that direct irradiance over
 * the ray's cross-section (C * fade(D) * profile * D^2 * d_omega for a
 * point light with first hit at distance D, C * profile * dA for parallel
 * and cylinder beams); from there power travels physically (Fresnel,
 * pigment filter, interior fade, spreading).  caustics_irradiance returns
 * E in the same units: the eye pass adds diffuse * pigment * E from it
 * exactly as it adds direct light.  So a pass-through caster (ior 1,
 * transmit 1) under a parallel light deposits exactly the direct
 * irradiance, and under a point light C * cos * fade(D) * (D/d)^2 at
 * distance d behind its surface at D (the spreading of a real point
 * source from there on; POV-Ray's photons behave the same).
 *
 * Shadows.  Ordinarily (caustics { negative_shadows off }) the eye pass
 * must treat casters as opaque to its shadow rays for the lights the
 * pass carried through them (caustics_covers; as POV-Ray does for photon
 * targets): the light they let through arrives as caustics,
 * and counting it twice would brighten the shadow.  With
 * negative_shadows on (paper 3.3), the eye pass must instead ignore
 * those casters in its shadow tests, and the light pass
 * adds, for each ray that meets a caster, a negative-power ray along the
 * unbent path that removes, on the receiver where it lands, exactly the
 * direct light the eye pass gave there (one achromatic ray for all
 * wavelengths).  Both give the same shadow within a splat's width at the
 * shadow's edge.  As POV-Ray's lights do not fall off, the power a
 * shadow takes is the direct light over the shadow's area, which can far
 * exceed the power the caster intercepted (a spotlight skimming a floor
 * casts a shadow to the horizon); the stats give it apart from the
 * caustics' power.
 */
#ifndef CSCENE_CAUSTICS_H
#define CSCENE_CAUSTICS_H

#include "cscene.h"

#include <stdio.h>

#include "accel/world.h"
#include "scene/scene.h"

/* Rays per light when the scene sets no density: enough for smooth maps
 * on a typical scene (1e5..1e6 useful rays), a few seconds of tracing.
 * The POV-Ray export derives its photon count from it. */
#define DEFAULT_RAYS_PER_LIGHT 3.0e5

/* Powers are means of the three RGB channels, in the units above. */
#define CAUSTICS_RANK_STATS 64

struct caustics_stats {
	uint64_t rays_shot, rays_to_casters, splats;
	uint64_t points, bins;	/* splats within one view texel, and the
				 * view texel bins they went to */
	double sphere_fraction_sampled;	/* of all directions, per light mean */
	size_t map_bytes;
	size_t dense_map_bytes;	/* the pyramid's levels dense over their
				 * tiles' bounding rectangles */
	size_t nmaps;
	size_t nbeams, beam_bytes;	/* volumetric caustics (beams.h) */
	double seconds;
	double power_sent, power_deposited;	/* watts, summed over lights */
	bool skipped;		/* no caster seen from any light */
	/* what the pass did besides */
	double power_carried;	/* arriving at receivers (the splats) */
	double power_shadow;	/* of it, the negative shadows' (<= 0) */
	double energy_error;	/* |deposited - carried| / |carried| */
	size_t nlights, nlights_shot;	/* lights, lights that saw casters */
	size_t ncasters;
	int waves;		/* wavefronts per light (spectral samples) */
	bool capped;		/* the density asked for more than the budget */
	double traces_asked;	/* ray traces the density asks, all lights */
	double traces_planned;	/* of them, those max_rays allows */
	size_t runs;		/* of jobs traced and splatted in turn */
	size_t run_bytes;	/* the most splats and bins one run held */
	/* item buffer pixels probed against the view's importance, and
	 * those kept (seen, or next to seen; caustics { view_density }) */
	size_t view_pixels, view_kept;
	/* the jobs (blocks), and those splatted again from the last frame's
	 * traced rays, and the bytes of traced rays kept for the next
	 * (lp_keep.h) */
	size_t blocks, blocks_kept, kept_bytes;
	double view_most_cells;	/* per pixel side, the most one of them asks */
	double trace_seconds, splat_seconds;	/* wall */
	double trace_cpu_seconds, splat_cpu_seconds;	/* all threads */
	/* under mpirun: the ranks that shared the pass, and the rays that
	 * each of the first CAUSTICS_RANK_STATS shot */
	int ranks;
	uint64_t rank_rays[CAUSTICS_RANK_STATS];
	/* the splats and bins each rank sent to the owners of their bands
	 * (and the beams, to all), and the finished maps each sent to every
	 * other rank, summed over the ranks */
	uint64_t shared_bytes, shared_map_bytes;
};

struct caustic_maps;

/* Runs the light pass.  Returns NULL when the scene needs none (no caustic
 * casters, or caustics off); stats->skipped says so. */
struct caustic_maps *caustics_build(const struct sc_scene *scene,
				    const struct world *w, int threads,
				    struct caustics_stats *stats);
/* The same, for an image through view (render/viewgrid.h): the maps are
 * no finer than its pixels (NULL: as fine as the rays make them); a
 * progress bar of its blocks on progress_out (NULL: none). */
struct vg_view;
struct caustic_maps *caustics_build_viewed(const struct sc_scene *scene,
					   const struct world *w,
					   const struct vg_view *view,
					   int threads, FILE *progress_out,
					   struct caustics_stats *stats);
/* The same, splatting again the blocks keep holds from the last pass
 * where they fit, and keeping this pass's for the next (lp_keep.h; keep
 * NULL: caustics_build_viewed). */
struct lp_keep;
struct caustic_maps *caustics_build_kept(const struct sc_scene *scene,
					 const struct world *w,
					 const struct vg_view *view,
					 int threads, FILE *progress_out,
					 struct lp_keep *keep,
					 struct caustics_stats *stats);
void caustics_free(struct caustic_maps *m);

/* Irradiance in linear RGB arriving by specular paths at the diffuse
 * point h (filtered from the maps of surface h->prim_id, h->face); zero
 * where nothing was deposited.  Each side of a surface has its own map:
 * caustics_irradiance_facing reads the side that a ray along dir (the
 * eye ray's direction) meets, caustics_irradiance the sum of both (what
 * a surface seen from both sides would get; one map per surface gave
 * that to either side).  foci (NULL: not asked) gets the part of rgb
 * from foci finer than the view's pixels (foci[0]) and the same foci's
 * irradiance over their view texels around h (foci[1], not in rgb;
 * viewgrid.h VG_REACH_CHART): where the two differ by what the image
 * shows, h's pixel holds a focus that its corners cannot integrate. */
void caustics_irradiance(const struct caustic_maps *m, const struct hit *h,
			 cs_real rgb[3]);
void caustics_irradiance_facing(const struct caustic_maps *m,
				const struct hit *h, struct vec3 dir,
				cs_real rgb[3], cs_real foci[2][3]);

/* Whether obj is a caustic caster of this light pass (false for m NULL). */
bool caustics_is_caster(const struct caustic_maps *m,
			const struct sc_object *obj);
/* Whether the light pass carried light l's light through obj: l was shot
 * (it sees casters and its photons {} lets refraction on) and obj is a
 * caster.  Then, and only then, the eye pass's shadow rays from l treat
 * obj as opaque, or as absent when caustics_negative_shadows(m); for
 * other lights obj shadows as any object does (POV-Ray: a photons
 * target shadows fully only for lights that refract photons). */
bool caustics_covers(const struct caustic_maps *m, const struct sc_light *l,
		     const struct sc_object *obj);
bool caustics_negative_shadows(const struct caustic_maps *m);

#endif
