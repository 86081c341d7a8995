/*
 * caustics_lights.c: the lights the light pass shoots and their ray
 * grids.  Every light (every point of an area light's grid, and per
 * spacing group of casters) gets an item buffer of the directions where
 * it sees casters, a ray density from the scene's caustics {} or POV-Ray
 * photons {} settings, its wavefronts (one per wavelength through
 * dispersion), its share of the ray budget, and its grid's blocks as
 * the pass's jobs.
 */
#include "cscene.h"

#include <math.h>

#include "base/alloc.h"
#include "render/casters.h"
#include "render/caustics_pass.h"
#include "render/importance.h"
#include "render/itembuf.h"
#include "render/light.h"
#include "render/raygrid.h"
#include "render/viewgrid.h"
#include "render/wavefront.h"
#include "scene/query.h"
#include "spectral/spectrum.h"

/* Item buffer pixels per cube face side, and along a beam's longer side;
 * a density too low for one ray per pixel coarsens them, down to MIN_RES
 * (the density then rules, not the buffer). */
#define CUBE_RES 64
#define BEAM_RES 128
#define MIN_RES 16

struct probe_ctx {
	const struct world *w;
	const struct casters *c;
	int group;		/* of the casters sought; -1: any */
};

static bool probe_sees_caster(void *ctx, struct vec3 org, struct vec3 dir,
			      double *dist)
{
	const struct probe_ctx *p = ctx;
	struct ray r = { org, dir, 0, HUGE_VAL, 0 };
	struct hit h;
	if (!world_intersect(p->w, &r, &h) || casters_id(p->c, h.obj) < 0 ||
	    (p->group >= 0 && casters_group(p->c, h.obj) != p->group))
		return false;
	*dist = h.t;
	return true;
}

static bool is_beam(const struct sc_light *l)
{
	return l->kind == LIGHT_PARALLEL || l->kind == LIGHT_CYLINDER;
}

/* Two unit vectors completing unit d to a frame. */
static void frame_of(struct vec3 d, struct vec3 *u, struct vec3 *v)
{
	struct vec3 t = fabs(d.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0);
	*u = v3_normalize(v3_cross(d, t));
	*v = v3_cross(d, *u);
}

/* The beam's cross-section that covers the casters: their boxes (the
 * unbounded ones cut to the scene's bounded objects) projected onto the
 * light's plane, cut to a cylinder light's falloff radius. */
static struct itembuf *beam_buffer(const struct sc_scene *scene,
				   const struct sc_light *l,
				   const struct itembuf_probe *probe,
				   const struct itembuf_bound *bounds,
				   size_t nbounds, int res)
{
	struct vec3 dir = v3_normalize(v3_sub(l->point_at, l->location)), u, v;
	frame_of(dir, &u, &v);
	struct aabb clip = casters_scene_box(scene);
	double lo[2] = { HUGE_VAL, HUGE_VAL }, hi[2] = { -HUGE_VAL, -HUGE_VAL };
	for (size_t i = 0; i < nbounds; i++) {
		struct aabb b = aabb_around(bounds[i].centre, bounds[i].radius);
		if (!isfinite(bounds[i].radius))
			b = clip;
		if (!sc_bounds_finite(b))
			continue;
		for (int k = 0; k < 8; k++) {
			struct vec3 p = v3(k & 1 ? b.hi.x : b.lo.x,
					   k & 2 ? b.hi.y : b.lo.y,
					   k & 4 ? b.hi.z : b.lo.z);
			struct vec3 rel = v3_sub(p, l->location);
			double s = v3_dot(rel, u), t = v3_dot(rel, v);
			lo[0] = fmin(lo[0], s); hi[0] = fmax(hi[0], s);
			lo[1] = fmin(lo[1], t); hi[1] = fmax(hi[1], t);
		}
	}
	if (l->kind == LIGHT_CYLINDER)
		for (int k = 0; k < 2; k++) {
			lo[k] = fmax(lo[k], -l->falloff);
			hi[k] = fmin(hi[k], l->falloff);
		}
	if (!(hi[0] > lo[0] && hi[1] > lo[1]))
		return NULL;
	struct vec3 org = v3_add(l->location, v3_add(v3_scale(u, lo[0]),
						      v3_scale(v, lo[1])));
	return itembuf_beam(probe, org, u, v, hi[0] - lo[0], hi[1] - lo[1], dir,
			    res, bounds, nbounds);
}

/* Rays per steradian (cube) or per unit area (beam) for this light. */
static double light_density(const struct sc_caustics *cs,
			    const struct lp_light *L, size_t nlights)
{
	const struct itembuf *ib = L->ib;
	double d = ib->caster_distance > 0 ? ib->caster_distance : 1;
	double k = L->share * L->density_mult;
	if (cs->density > 0)
		return k * (ib->beam ? cs->density / (d * d) : cs->density);
	if (cs->photon_spacing > 0) {
		double s = cs->photon_spacing;
		return k * (ib->beam ? 1 / (s * s) : (d / s) * (d / s));
	}
	/* a count is split over all the points shot */
	double rays = cs->photon_count > 0 ?
		      L->density_mult * (double)cs->photon_count / (double)nlights :
		      k * DEFAULT_RAYS_PER_LIGHT;
	return rays / ib->marked_measure;
}

/* Ray cells per item buffer pixel side that the density asks for. */
static double raw_cells_per_pixel(const struct itembuf *ib, double density)
{
	if (ib->beam)
		return ib->width / ib->res_u * sqrt(density);
	/* a face's mean cell solid angle is (2 pi / 3) / N^2 */
	return sqrt(density * 2 * CS_PI / 3) / ib->res_u;
}

/* Ray cells per item buffer pixel side at density, no more than the
 * view asks for (view_cells; HUGE_VAL: no view), at least one. */
static double cells_asked(const struct itembuf *ib, double density,
			  double view_cells)
{
	return ceil(fmax(fmin(raw_cells_per_pixel(ib, density), view_cells), 1));
}

/* The ray grid: cells per item buffer pixel from the density, at most
 * what the light's budget of ray traces (cells times wavefronts) allows,
 * and at least one (a budget below one cell a pixel gets that coarsest
 * grid, not the density's); true when the budget cut it. */
static bool choose_grid(struct lp_light *L, double density,
			double view_cells, double budget)
{
	const struct itembuf *ib = L->ib;
	double pixel = ib->beam ? ib->width / ib->res_u : 2.0 / ib->res_u;
	double cap = floor(sqrt(budget / L->nwaves /
				(double)(ib->nmarked ? ib->nmarked : 1)));
	double s = cells_asked(ib, density, view_cells);
	bool capped = s > cap;
	s = capped ? fmax(cap, 1) : s;
	L->cells_per_pixel = (int)s;
	L->cell = pixel / s;
	return capped;
}

/* Ray traces light L asks for at density. */
static double traces_asked(const struct lp_light *L, double density,
			   double view_cells)
{
	double s = cells_asked(L->ib, density, view_cells);
	return s * s * (double)L->ib->nmarked * L->nwaves;
}

/* The wavefronts: one RGB one, or through dispersion one per stratified
 * wavelength carrying the light's spectrum over its stratum as RGB, the
 * shares rescaled per channel to add up to the light's colour exactly (so
 * a white light through non-dispersive glass stays exactly white;
 * lp_spectral_parts). */
static void choose_waves(struct lp_light *L, const struct sc_scene *scene,
			 bool dispersive)
{
	const cs_real c[3] = { L->light->colour.r, L->light->colour.g,
			       L->light->colour.b };
	int n = scene->global.spectral_samples;
	n = !dispersive || n < 1 ? 1 : n > LP_MAX_WAVES ? LP_MAX_WAVES : n;
	L->nwaves = n;
	L->nsub = 0;
	if (n == 1) {
		L->lambda_nm[0] = 0;
		for (int k = 0; k < 3; k++)
			L->wave_rgb[0][k] = c[k];
		return;
	}
	double u[LP_MAX_WAVES];
	for (int i = 0; i < n; i++)
		u[i] = 0.5;
	spec_stratified_wavelengths(n, u, L->lambda_nm);
	lp_spectral_parts(L, c);
}

static void light_media(const struct world *w, struct lp_light *L)
{
	const struct sc_object *in[LP_MAX_MEDIA];
	size_t n = world_solids_containing(w, L->light->location, in,
					   LP_MAX_MEDIA);
	L->nmedia = 0;
	for (size_t i = 0; i < n; i++)
		if (in[i]->interior)
			L->media[L->nmedia++] = in[i]->interior;
}

/* Light l's item buffer for the casters of group (-1: all). */
static struct itembuf *light_buffer(const struct pass *P,
				    const struct sc_light *l, int res,
				    int group)
{
	const struct casters *c = P->casters;
	struct probe_ctx pc = { P->w, c, group };
	struct itembuf_probe probe = { probe_sees_caster, &pc };
	struct itembuf_bound *b = cs_malloc((c->nbounds ? c->nbounds : 1) *
					    sizeof *b);
	size_t n = 0;
	for (size_t i = 0; i < c->nbounds; i++)
		if (group < 0 || c->bound_group[i] == group)
			b[n++] = c->bounds[i];
	struct itembuf *ib = is_beam(l) ?
		beam_buffer(P->scene, l, &probe, b, n, res) :
		itembuf_cube(&probe, l->location, res, b, n);
	cs_free(b);
	return ib;
}

/* Points an area light shoots from, per axis at most: its caustics are
 * the sum of as many sharp ones, each from one point of its grid with its
 * share of the power and of the rays, which blurs them as the area's
 * penumbra blurs its shadows.  (Beams shoot from their whole cross-section
 * already.) */
#define AREA_POINTS 5

static int area_points(const struct sc_light *l, int axis)
{
	int n = axis ? l->area_size2 : l->area_size1;
	if (is_beam(l) || l->area_size1 <= 0 || l->area_size2 <= 0)
		return 1;
	return n < AREA_POINTS ? n : AREA_POINTS;
}

/* The view texels' unit (viewgrid.h): the pixel footprint at the centre
 * of the casters' bounded boxes (1 where they have none). */
double caustics_view_unit(const struct casters *c, const struct vg_view *view)
{
	struct vec3 centre;
	if (!casters_centre(c, &centre))
		return 1;
	double u = vg_pixel_at(view, centre) * VG_PIXEL_FRACTION;
	return u > 0 && isfinite(u) ? u : 1;
}

/* Light l as the point lights the pass shoots (appended to P->points):
 * itself, or its area grid's points. */
static void split_light(struct pass *P, const struct sc_light *l)
{
	int m1 = area_points(l, 0), m2 = area_points(l, 1);
	struct light shape;
	light_prepare(&shape, l);
	struct vec3 a1 = l->area_axis1, a2 = l->area_axis2, centre;
	if (l->orient && casters_centre(P->casters, &centre)) {
		struct vec3 dir;
		cs_real dist;
		light_toward(&shape, v3(0, 0, 0), centre, &dir, &dist);
		light_area_axes(&shape, dir, &a1, &a2);
	}
	double share = 1.0 / (m1 * m2);
	for (int j = 0; j < m2; j++)
		for (int i = 0; i < m1; i++) {
			struct sc_light *p = &P->points[P->npoints++];
			*p = *l;
			if (m1 * m2 == 1)
				continue;
			/* POV-Ray's grid spans the axes corner to corner;
			 * with jitter its points fill the cells around them */
			cs_real u = m1 > 1 ? i * (l->area_size1 - 1.0) / (m1 - 1) : 0;
			cs_real v = m2 > 1 ? j * (l->area_size2 - 1.0) / (m2 - 1) : 0;
			if (l->jitter)
				light_area_jittered(l, i, j, m1, m2,
					(unsigned)(l - P->scene->lights), &u, &v);
			struct vec3 o = light_area_offset(&shape, a1, a2, u, v);
			p->location = v3_add(l->location, o);
			p->point_at = v3_add(l->point_at, o);	/* spots aim parallel */
			p->colour.r *= share;
			p->colour.g *= share;
			p->colour.b *= share;
			p->area_size1 = p->area_size2 = 0;
		}
}

/* Item buffers for every light (every point of an area light); lights
 * that see no caster are dropped. */
void caustics_setup_lights(struct pass *P, struct caustics_stats *st)
{
	const struct sc_scene *sc = P->scene;
	size_t n = 0;
	for (size_t i = 0; i < sc->nlights; i++)
		n += (size_t)(area_points(&sc->lights[i], 0) *
			      area_points(&sc->lights[i], 1));
	P->points = cs_calloc(n ? n : 1, sizeof *P->points);
	size_t ng = (size_t)P->casters->ngroups;
	P->lights = cs_calloc(n * (ng > 1 ? ng : 1) + 1, sizeof *P->lights);
	for (size_t i = 0; i < sc->nlights; i++) {
		const struct sc_light *src = &sc->lights[i];
		if (!src->photons_refraction && !src->photons_reflection)
			continue;	/* POV-Ray: this light shoots no photons */
		size_t first = P->npoints;
		split_light(P, src);
		bool shot = false;
		for (size_t k = first; k < P->npoints; k++)
			for (size_t gi = 0; gi < (ng > 1 ? ng : 1); gi++) {
				int g = ng > 1 ? (int)gi : -1;
				const struct sc_light *l = &P->points[k];
				struct itembuf *ib = light_buffer(P, l,
					is_beam(l) ? BEAM_RES : CUBE_RES, g);
				if (!ib || !ib->nmarked) {
					itembuf_free(ib);
					continue;
				}
				double m = P->casters->mult[g < 0 ? 0 : g];
				struct lp_light *L = &P->lights[P->nlights++];
				*L = (struct lp_light){ .light = l, .source = src,
					.ib = ib, .group = g,
					.share = 1.0 / (double)(P->npoints - first),
					.density_mult = 1 / (m * m),
					.reflect = l->photons_reflection,
					.refract = l->photons_refraction };
				light_prepare(&L->shape, l);
				st->sphere_fraction_sampled += ib->marked_measure /
							       ib->total_measure;
				shot = true;
			}
		st->nlights_shot += shot;
	}
	if (P->nlights)
		st->sphere_fraction_sampled /= (double)P->nlights;
}

/* Where the density asks for fewer rays than the buffer has pixels, a
 * coarser buffer, so that the density is what is shot. */
static void coarsen_buffer(const struct pass *P, struct lp_light *L,
			   double density)
{
	double raw = raw_cells_per_pixel(L->ib, density);
	if (raw >= 1 || L->ib->res_u <= MIN_RES)
		return;
	int res = (int)ceil(L->ib->res_u * raw);
	struct itembuf *ib = light_buffer(P, L->light, res < MIN_RES ? MIN_RES
								      : res, L->group);
	if (!ib || !ib->nmarked) {
		itembuf_free(ib);
		return;
	}
	itembuf_free((struct itembuf *)L->ib);
	L->ib = ib;
}

/* The cap on the ray traces of the whole pass (cells times wavefronts over
 * all lights), caustics { max_rays }, whatever the density asks: the
 * default 4e6 is a few tens of seconds on 2 cores (the memory follows
 * the runs of caustics_passes.c, not max_rays).  A scene's density suits its main light; a lamp seeing the same
 * casters over a wide angle would ask for far more, and gets what the
 * others leave.  Shared by water-filling: lights asking less than an
 * equal share get what they ask, the rest split what remains. */
static void share_budget(const struct pass *P, const double *asked,
			 double *budget)
{
	size_t n = P->nlights, left = n;
	double remaining = (double)P->scene->global.caustics.max_rays;
	bool *done = cs_calloc(n ? n : 1, sizeof *done);
	for (bool changed = true; changed && left;) {
		changed = false;
		for (size_t i = 0; i < n; i++)
			if (!done[i] && asked[i] <= remaining / (double)left) {
				budget[i] = asked[i];
				remaining -= asked[i];
				done[i] = true;
				left--;
				changed = true;
			}
	}
	for (size_t i = 0; i < n; i++)
		if (!done[i])
			budget[i] = remaining / (double)left;
	cs_free(done);
}

/* A pixel's cells per side may reach VIEW_REACH times the density's. */
#define VIEW_REACH 4.0

/*
 * The most cells per side a pixel of L gets with a view.  For a dispersed
 * light what the seen pixels ask is the target and the density an upper
 * bound on its rays, its uniform grid over the pixels kept: each pixel
 * gets what it asks, clipped to the largest clip whose grid keeps to that
 * bound and to VIEW_REACH times the density's cells (the stdlib prism at
 * medium: its slit beam asks 30 cells against the density's 10, and gets
 * them, mae 2.19e-4 -> 1.20e-4 against a uniform render at 4 times the
 * density).  Other lights' pixels get no more than the density's cells:
 * the slab of tests/cli/caustics_view_point, its edges given up to 4
 * times those, shot 21 % more rays at twice the error (mae 1.07e-3 ->
 * 2.26e-3, the far floor's tents noisier), not yet understood.
 */
static double view_clip(const struct lp_light *L, double density)
{
	double cells = ceil(fmax(raw_cells_per_pixel(L->ib, density), 1));
	if (L->nwaves == 1)
		return fmax(raw_cells_per_pixel(L->ib, density), 1);
	return rg_clip_for(L->ib, L->view_want, VIEW_REACH * cells,
			   cells * cells * (double)L->ib->nmarked);
}

void caustics_setup_grids(struct pass *P, struct caustics_stats *st)
{
	const struct sc_caustics *cs = &P->scene->global.caustics;
	double *density = cs_malloc(P->nlights * 5 * sizeof *density);
	double *asked = density + P->nlights, *budget = asked + P->nlights;
	double *view_cells = budget + P->nlights, *clip = view_cells + P->nlights;
	struct imp_map *im = P->view && cs->view_density ?
		imp_build(P->scene, P->w, P->view, cs->max_depth) : NULL;
	for (size_t i = 0; i < P->nlights; i++) {
		struct lp_light *L = &P->lights[i];
		choose_waves(L, P->scene, P->casters->dispersive);
		coarsen_buffer(P, L, light_density(cs, L, P->nlights));
		density[i] = light_density(cs, L, P->nlights);
		view_cells[i] = im ? caustics_view_cells(P, L, im, st) :
				    HUGE_VAL;
		clip[i] = L->view_want ? view_clip(L, density[i]) : 0;
		asked[i] = L->view_want ? L->nwaves * caustics_view_rays(L,
			clip[i]) : traces_asked(L, density[i], view_cells[i]);
	}
	imp_free(im);
	share_budget(P, asked, budget);
	for (size_t i = 0; i < P->nlights; i++) {
		struct lp_light *L = &P->lights[i];
		st->traces_asked += asked[i];
		st->traces_planned += fmin(asked[i], budget[i]);
		/* with a view, each column and row of pixels as dense as
		 * its seen pixels ask (raygrid.h) */
		st->capped |= L->view_want ? caustics_view_grid(L, clip[i],
			budget[i] / L->nwaves) :
			choose_grid(L, density[i], view_cells[i], budget[i]);
		light_media(P->w, L);
		struct lp_block *blocks;
		size_t nb = lp_blocks(L, &blocks);
		CS_GROW(P->jobs, P->cap_jobs, P->njobs + nb);
		for (size_t b = 0; b < nb; b++)
			P->jobs[P->njobs++] = (struct job){ i, blocks[b] };
		cs_free(blocks);
	}
	cs_free(density);
}

/*
 * Maps and splats hold power as float, and a ray's power C D^2 d_omega
 * spans the range of double with the light's colour and the scene's
 * scale (issue 6): at 1e-38 floats turn denormal.  The light pass
 * therefore carries power relative to a scene-wide reference, the
 * largest light's colour times the square of its farthest reach to a
 * bounded caster, and only the stats and caustics_irradiance multiply it
 * back, in double.
 */
double caustics_power_reference(const struct pass *P)
{
	double ref = 0;
	for (size_t i = 0; i < P->nlights; i++) {
		const struct lp_light *L = &P->lights[i];
		double c = (fabs(L->light->colour.r) + fabs(L->light->colour.g) +
			    fabs(L->light->colour.b)) / 3, d = 0;
		for (size_t b = 0; b < P->casters->nbounds; b++) {
			const struct itembuf_bound *bd = &P->casters->bounds[b];
			if (isfinite(bd->radius))
				d = fmax(d, v3_length(v3_sub(bd->centre,
					L->light->location)) + bd->radius);
		}
		ref = fmax(ref, c * (d > 0 && isfinite(d) ? d * d : 1));
	}
	/* a power of two, so that scaling rounds nothing */
	return ref > 0 && isfinite(ref) ? ldexp(1, ilogb(ref)) : 1;
}

void caustics_scale_lights(struct pass *P, double ref)
{
	for (size_t i = 0; i < P->nlights; i++)
		for (int w = 0; w < P->lights[i].nwaves; w++)
			for (int k = 0; k < 3; k++)
				P->lights[i].wave_rgb[w][k] /= ref;
}
