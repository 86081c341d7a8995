/*
 * export_pov.c: the evaluated scene written back as POV-Ray 3.7 scene
 * description, so that `povray OUT.pov` renders what cscene renders.
 *
 * Everything comes from final values.  Each object is written in its own
 * space followed by its object-to-world transform as one `matrix`; CSG
 * nodes carry none (their children hold world transforms).  A texture is
 * written before the object's matrix, which POV-Ray composes into it, so a
 * texture's transform is written relative to its object, and a pattern's
 * relative to its texture.  The camera is written as final vectors.
 * Numbers get the fewest of 15 to 17 significant digits that read back as
 * the same double, so the export is exact.
 *
 * Where POV-Ray cannot say the same thing, the export approximates and says
 * so in a comment of the output: cscene's glass curves become POV-Ray's
 * ior + dispersion, the cosine_waves normal a function normal, and the
 * light pass's ray density a photon spacing.  Writing the text is left to
 * one pass over the scene; the file itself is replaced atomically.
 *
 * Interiors.  cscene pushes a CSG's interior down to every leaf, and a
 * leaf's surface where it is subtracted bounds the difference's own
 * solid.  POV-Ray copies a CSG's interior into every child instead, and a
 * subtracted child with it is a solid of that interior too, so a ray
 * crossing into the hole would enter glass again (a goblet's bowl renders
 * filled).  So a difference's interior is written on its first child only:
 * not on the difference, not on the subtracted children that inherited
 * it, and not on a CSG around a difference (POV-Ray would copy it down
 * again); leaves carry their own.  A subtracted child then has POV-Ray's
 * default interior, the air of the hole.  (Read back by cscene, such a
 * child has no interior, so the export is for POV-Ray there.)
 */
#include "cscene.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/afile.h"
#include "base/diag.h"
#include "base/vec.h"
#include "base/xform.h"
#include "cli/export_pov.h"
#include "render/casters.h"
#include "render/caustics.h"
#include "scene/fn.h"
#include "scene/kind.h"
#include "scene/query.h"
#include "spectral/optics.h"

/* POV-Ray 3.7's spectral band (SpectralBand in source/core/render/ray.h):
 * dispersion is n(violet end) / n(red end), and ior holds in the middle. */
#define POV_VIOLET_NM 380.0
#define POV_RED_NM 730.0
#define POV_MIDDLE_NM 555.0

/* POV-Ray's normal for a pattern without a normal of its own adds
 * -5 * amount * (0.02 / accuracy) * sum v_i f(p + accuracy v_i) over the
 * four unit vectors v_i of a tetrahedron (normal.cpp Perturb_Normal); for a
 * smooth f that is -(2/15) * amount * grad f. */
#define POV_SLOPE_GAIN (2.0 / 15.0)
#define POV_ACCURACY 0.02
/* Samples per shortest cosine wave for that difference quotient: the
 * tetrahedron's odd third moment leaves a relative error of about
 * 2 accuracy / wavelength in the tilt, 0.02% here. */
#define COSINE_SAMPLES_PER_WAVE 10000.0

/* POV-Ray's default photon jitter (global_settings photons). */
#define POV_PHOTON_JITTER 0.4
/* A derived spacing never asks POV-Ray for more photons than this: beyond
 * it POV-Ray's photon map outgrows memory and time long before cscene's
 * light pass (which caps its own rays at 8e6). */
#define MAX_POV_PHOTONS 2.0e6

/* A pattern transform this close to the identity moved with its object:
 * what differs is rounding. */
#define NEAR_IDENTITY 1e-12

struct pov {
	FILE *f;
	int depth;
	const struct sc_scene *scene;
	bool targets_only;	/* some object is a photons target */
	bool photons;		/* caustics on and some object casts them */
	int width, height;
	/* the interior of the difference whose subtracted children are being
	 * written: they do not write it (see the head comment) */
	const struct sc_interior *held;
	/* writing clipped_by's objects, which POV-Ray takes bare: no
	 * texture, interior, photons or flags */
	bool in_clip;
};

/* ---------------------------------------------------------------- output */

static void indent(struct pov *p)
{
	for (int i = 0; i < p->depth; i++)
		fputc('\t', p->f);
}

static void put(struct pov *p, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
static void put(struct pov *p, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vfprintf(p->f, fmt, ap);
	va_end(ap);
}

/* One indented line. */
static void line(struct pov *p, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
static void line(struct pov *p, const char *fmt, ...)
{
	va_list ap;
	indent(p);
	va_start(ap, fmt);
	vfprintf(p->f, fmt, ap);
	va_end(ap);
	fputc('\n', p->f);
}

/* The shortest of 15, 16 or 17 significant digits that reads back as the
 * same double (17 always does); -0 is written 0. */
static void put_num(struct pov *p, cs_real x)
{
	char buf[32];
	if (x == 0)
		x = 0;
	for (int digits = 15; digits <= 17; digits++) {
		snprintf(buf, sizeof buf, "%.*g", digits, x);
		if (strtod(buf, NULL) == x)
			break;
	}
	fputs(buf, p->f);
}

static void put_vec(struct pov *p, struct vec3 v)
{
	put(p, "<");
	put_num(p, v.x);
	put(p, ", ");
	put_num(p, v.y);
	put(p, ", ");
	put_num(p, v.z);
	put(p, ">");
}

static void put_vec2(struct pov *p, struct vec2 v)
{
	put(p, "<");
	put_num(p, v.x);
	put(p, ", ");
	put_num(p, v.y);
	put(p, ">");
}

static void put_rgbft(struct pov *p, struct rgbft c)
{
	put(p, "rgbft <");
	const cs_real v[5] = { c.r, c.g, c.b, c.f, c.t };
	for (int i = 0; i < 5; i++) {
		put_num(p, v[i]);
		put(p, i < 4 ? ", " : ">");
	}
}

static void open_block(struct pov *p, const char *word)
{
	line(p, "%s {", word);
	p->depth++;
}

static void close_block(struct pov *p)
{
	p->depth--;
	line(p, "}");
}

static void line_num(struct pov *p, const char *word, cs_real x)
{
	indent(p);
	put(p, "%s ", word);
	put_num(p, x);
	put(p, "\n");
}

static void line_vec(struct pov *p, const char *word, struct vec3 v)
{
	indent(p);
	put(p, "%s ", word);
	put_vec(p, v);
	put(p, "\n");
}

/* Colours keep all five components, even where POV-Ray reads only three,
 * so that the scene reads back the same. */
static void line_colour(struct pov *p, const char *word, struct rgbft c)
{
	indent(p);
	put(p, "%s ", word);
	put_rgbft(p, c);
	put(p, "\n");
}

/* POV-Ray's matrix: the columns of cscene's 3x3 as rows, then the
 * translation (xf_from_pov_matrix reads it back). */
static void line_matrix(struct pov *p, const struct xform *x)
{
	const cs_real(*m)[4] = x->fwd.m;
	indent(p);
	put(p, "matrix <");
	for (int row = 0; row < 4; row++) {
		int col = row < 3 ? row : 3;
		for (int i = 0; i < 3; i++) {
			put_num(p, m[i][col]);
			if (i < 2)
				put(p, ", ");
		}
		if (row < 3) {
			put(p, ",\n");
			indent(p);
			put(p, "\t");
		}
	}
	put(p, ">\n");
}

/* ------------------------------------------------------ caustic casters */

static bool colour_positive(struct rgbft c)
{
	return c.r > 0 || c.g > 0 || c.b > 0;
}

/* As the light pass decides: in a scene with photons { target }, the
 * targets (and the leaves of target CSGs, which the evaluator marks too)
 * cast caustics; in one without, casters_is_caster's leaves. */
static bool casts_caustics_as(const struct pov *p, const struct sc_object *o,
			      bool flipped)
{
	flipped ^= o->inverse;
	if (!sc_is_csg(o))
		return p->targets_only ? o->photons.target :
			casters_is_caster(p->scene, o, flipped);
	for (size_t i = 0; i < o->u.csg.nchildren; i++)
		if (casts_caustics_as(p, o->u.csg.children[i],
				      flipped ^ (o->kind == OBJ_DIFFERENCE && i > 0)))
			return true;
	return false;
}

static bool casts_caustics(const struct pov *p, const struct sc_object *o)
{
	return casts_caustics_as(p, o, false);
}

/* POV-Ray aims photons at a target object as a whole, and looks inside a
 * compound object only when the compound is not a target itself; a union
 * of a glass and a floor is better aimed at the glass alone.  A merge,
 * intersection or difference is one solid and is aimed at whole. */
static bool is_photon_target(const struct pov *p, const struct sc_object *o)
{
	if (o->photons.target)
		return true;
	return o->kind != OBJ_UNION && casts_caustics(p, o);
}

/* World bounds; false for unbounded objects.  Only the photon spacing
 * uses them. */
static bool object_bounds(const struct sc_object *o, struct aabb *out)
{
	*out = sc_object_bounds(o);
	return sc_bounds_finite(*out);
}

/* What the photon spacing is derived from, summed over the pairs of a
 * light and a target with bounds. */
struct photon_pairs {
	cs_real distance;	/* light to the target's centre */
	cs_real area;		/* the targets' cross-sections, pi r^2 */
	int n;
};

static void add_target_pairs(const struct pov *p, const struct sc_object *o,
			     struct photon_pairs *pp)
{
	if (!is_photon_target(p, o)) {
		if (o->kind == OBJ_UNION)
			for (size_t i = 0; i < o->u.csg.nchildren; i++)
				add_target_pairs(p, o->u.csg.children[i], pp);
		return;
	}
	struct aabb b;
	if (!object_bounds(o, &b))
		return;
	struct vec3 centre = v3_scale(v3_add(b.lo, b.hi), 0.5);
	cs_real r = 0.5 * v3_length(v3_sub(b.hi, b.lo));
	for (size_t i = 0; i < p->scene->nlights; i++) {
		pp->distance += v3_length(v3_sub(centre, p->scene->lights[i].location));
		pp->area += CS_PI * r * r;
		pp->n++;
	}
}

/* POV-Ray steps its photons by the angle spacing / distance to a target's
 * centre (photons.cpp computeAnglesAndDeltas), and cscene's light pass
 * reads its density as rays per steradian at the caster's distance for
 * every kind of light (a beam's rays per unit area are density / d^2);
 * so D needs spacing d / sqrt(D).  One global spacing serves all pairs:
 * the mean distance's.  *capped is set when POV-Ray would shoot more than
 * MAX_POV_PHOTONS (a target's cross-section over spacing^2 each pair). */
static cs_real spacing_for_density(const struct pov *p, cs_real density,
				   bool *capped)
{
	struct photon_pairs pp = { 0, 0, 0 };
	for (size_t i = 0; i < p->scene->nobjects; i++)
		add_target_pairs(p, p->scene->objects[i], &pp);
	cs_real spacing = (pp.n > 0 ? pp.distance / pp.n : 1) / sqrt(density);
	cs_real least = sqrt(pp.area / MAX_POV_PHOTONS);
	*capped = spacing < least;
	return *capped ? least : spacing;
}

static bool scene_has_casters(const struct pov *p)
{
	const struct sc_scene *s = p->scene;
	if (!s->global.caustics.enabled || s->nlights == 0)
		return false;
	for (size_t i = 0; i < s->nobjects; i++)
		if (casts_caustics(p, s->objects[i]))
			return true;
	return false;
}

/* ------------------------------------------------- settings and camera */

static void write_photon_settings(struct pov *p)
{
	const struct sc_caustics *c = &p->scene->global.caustics;
	open_block(p, "photons");
	if (c->photon_spacing > 0) {
		line_num(p, "spacing", c->photon_spacing);
	} else if (c->photon_count > 0) {
		line(p, "count %ld", c->photon_count);
	} else if (c->density > 0) {
		bool capped;
		cs_real spacing = spacing_for_density(p, c->density, &capped);
		line(p, "// approximate: cscene's %.6g rays per steradian as one "
		     "spacing for every light and target", c->density);
		if (capped)
			line(p, "// (widened to keep POV-Ray under %.0f photons)",
			     MAX_POV_PHOTONS);
		line_num(p, "spacing", spacing);
	} else {
		line(p, "// cscene's own default: about %.0f rays per light",
		     DEFAULT_RAYS_PER_LIGHT);
		line(p, "count %.0f", DEFAULT_RAYS_PER_LIGHT *
				       (double)p->scene->nlights);
	}
	line(p, "autostop 0");
	line_num(p, "jitter", POV_PHOTON_JITTER);
	/* POV-Ray counts the photon's flight from the light as a level of its
	 * own: a ball lens's two refractions need max_trace_level 3, where
	 * max_depth 2 lets cscene's rays through */
	line(p, "max_trace_level %d", c->max_depth + 1);
	close_block(p);
}

static const char *on_off(bool b)
{
	return b ? "on" : "off";
}

static void write_radiosity(struct pov *p, const struct sc_radiosity *r)
{
	open_block(p, "radiosity");
	line(p, "count %d, %d", r->count, r->count_max);
	line(p, "nearest_count %d, %d", r->nearest_count, r->nearest_min);
	line_num(p, "error_bound", r->error_bound);
	line(p, "recursion_limit %d", r->recursion_limit);
	line_num(p, "low_error_factor", r->low_error_factor);
	line_num(p, "gray_threshold", r->gray_threshold);
	line_num(p, "minimum_reuse", r->minimum_reuse);
	line_num(p, "maximum_reuse", r->maximum_reuse);
	line_num(p, "brightness", r->brightness);
	line_num(p, "adc_bailout", r->adc_bailout);
	line(p, "always_sample %s", on_off(r->always_sample));
	line_num(p, "pretrace_start", r->pretrace_start);
	line_num(p, "pretrace_end", r->pretrace_end);
	if (r->max_sample >= 0)
		line_num(p, "max_sample", r->max_sample);
	line(p, "normal %s", on_off(r->normal));
	line(p, "media %s", on_off(r->media));
	line(p, "subsurface %s", on_off(r->subsurface));
	close_block(p);
}

static void write_global(struct pov *p)
{
	const struct sc_global *g = &p->scene->global;
	open_block(p, "global_settings");
	if (!g->gamma_none)
		line_num(p, "assumed_gamma", g->assumed_gamma);
	line(p, "max_trace_level %d", g->max_trace_level);
	line_num(p, "adc_bailout", g->adc_bailout);
	line_colour(p, "ambient_light", g->ambient_light);
	if (p->photons)
		write_photon_settings(p);
	if (g->radiosity.enabled)
		write_radiosity(p, &g->radiosity);
	close_block(p);
}

static void write_background(struct pov *p)
{
	indent(p);
	put(p, "background { color ");
	put_rgbft(p, p->scene->background);
	put(p, " }\n");
}

static void write_normal(struct pov *p, const struct sc_normal *n,
			 const struct xform *tex_xf);

static void write_object(struct pov *p, const struct sc_object *o,
			 bool may_target, const struct vec3 *shift);

/* mesh_camera's meshes as #declares before the camera: POV-Ray 3.7
 * reads a mesh_camera's mesh2 { } as a mesh { }, so they are written
 * mesh { NAME } there.  Their textures do not matter (the in_clip
 * rule). */
static void declare_camera_meshes(struct pov *p, const struct sc_mesh_camera *mc)
{
	bool was = p->in_clip;
	p->in_clip = true;
	for (size_t i = 0; i < mc->nmeshes; i++) {
		line(p, "#declare Cscene_camera_mesh_%zu =", i);
		write_object(p, mc->meshes[i], false, NULL);
	}
	p->in_clip = was;
}

static void write_mesh_camera(struct pov *p, const struct sc_mesh_camera *mc)
{
	open_block(p, "mesh_camera");
	line(p, "%d %d %.17g", mc->rays_per_pixel, mc->distribution,
	     mc->max_distance);
	for (size_t i = 0; i < mc->nmeshes; i++)
		line(p, "mesh { Cscene_camera_mesh_%zu }", i);
	if (mc->smooth)
		line(p, "smooth");
	close_block(p);
}

static void write_camera(struct pov *p)
{
	const struct sc_camera *c = &p->scene->camera;
	if (c->kind == CAM_MESH)
		declare_camera_meshes(p, c->mesh);
	open_block(p, "camera");
	if (c->kind == CAM_MESH)
		write_mesh_camera(p, c->mesh);
	else
		line(p, "%s", sc_camera_keyword(c->kind));
	line_vec(p, "location", c->location);
	line_vec(p, "direction", c->direction);
	line_vec(p, "right", c->right);
	line_vec(p, "up", c->up);
	line_vec(p, "sky", c->sky);
	/* the curved projections' angles leave the vectors as they are */
	if (c->kind == CAM_SPHERICAL) {
		indent(p);
		put(p, "angle ");
		put_num(p, c->h_angle);
		put(p, ", ");
		put_num(p, c->v_angle);
		put(p, "\n");
	} else if (c->kind != CAM_PERSPECTIVE && c->kind != CAM_ORTHOGRAPHIC &&
		   c->kind != CAM_MESH) {
		line_num(p, "angle", c->angle);
	}
	if (c->normal) {
		struct xform none = xf_identity();
		write_normal(p, c->normal, &none);
	}
	if (c->aperture > 0) {
		line_num(p, "aperture", c->aperture);
		line_vec(p, "focal_point", c->focal_point);
		line(p, "blur_samples %d, %d", c->blur_samples_min,
		     c->blur_samples);
		line_num(p, "confidence", c->confidence);
		line_num(p, "variance", c->variance);
	}
	close_block(p);
}

/* ------------------------------------------------------------- patterns */

/* POV-Ray's name of a pattern written as one word; NULL for those
 * written with arguments or blocks. */
static const char *pattern_word(enum sc_pattern_kind k)
{
	const struct sc_pattern_info *info = sc_pattern_info(k);
	return info->flags & SC_PATF_WORD ? info->name : NULL;
}

/* agate_turb, quilted's and crackle's parameters, which only their
 * patterns take */
static void write_pattern_parameters(struct pov *p,
				     const struct sc_pattern *pat)
{
	if (pat->kind == PAT_AGATE)
		line_num(p, "agate_turb", pat->agate_turb);
	if (pat->kind == PAT_QUILTED) {
		line_num(p, "control0", pat->control0);
		line_num(p, "control1", pat->control1);
	}
	if (pat->kind != PAT_CRACKLE)
		return;
	line_vec(p, "form", pat->crackle_form);
	line_num(p, "metric", pat->crackle_metric);
	line_num(p, "offset", pat->crackle_offset);
	if (pat->crackle_solid)
		line(p, "solid");
}

static void write_brick_size(struct pov *p, const struct sc_pattern *pat)
{
	if (pat->kind != PAT_BRICK)
		return;
	line_vec(p, "brick_size", pat->brick_size);
	line_num(p, "mortar", pat->mortar);
}

/* The wave modifiers, written even at their defaults because POV-Ray's
 * default wave differs between patterns and cscene's value is final. */
static void write_waves(struct pov *p, const struct sc_pattern *pat)
{
	line_num(p, "frequency", pat->frequency);
	line_num(p, "phase", pat->phase);
	switch (pat->wave_type) {
	case WAVE_RAMP:		line(p, "ramp_wave"); break;
	case WAVE_SINE:		line(p, "sine_wave"); break;
	case WAVE_TRIANGLE:	line(p, "triangle_wave"); break;
	case WAVE_SCALLOP:	line(p, "scallop_wave"); break;
	case WAVE_CUBIC:	line(p, "cubic_wave"); break;
	case WAVE_POLY:		line_num(p, "poly_wave", pat->wave_exponent); break;
	}
}

static bool is_near_identity(const struct xform *x);

static void write_warp(struct pov *p, const struct sc_warp *w)
{
	static const char *const names[] = { "turbulence", "repeat",
		"cylindrical", "spherical", "toroidal", "planar" };
	if (!is_near_identity(&w->inner))
		line_matrix(p, &w->inner);
	open_block(p, "warp");
	if (w->kind == WARP_TURBULENCE) {
		line_vec(p, "turbulence", w->turbulence);
		line(p, "octaves %d", w->octaves);
		line_num(p, "omega", w->omega);
		line_num(p, "lambda", w->lambda);
	} else if (w->kind == WARP_REPEAT) {
		struct vec3 r = v3(w->axis == 0 ? w->width : 0,
				   w->axis == 1 ? w->width : 0,
				   w->axis == 2 ? w->width : 0);
		line_vec(p, "repeat", r);
		line_vec(p, "offset", w->offset);
		line_vec(p, "flip", v3(w->flip.x < 0, w->flip.y < 0,
				       w->flip.z < 0));
	} else if (w->kind == WARP_PLANAR) {
		indent(p);
		put(p, "planar ");
		put_vec(p, w->orientation);
		put(p, ", ");
		put_num(p, w->dist_exp);
		put(p, "\n");
	} else {
		line(p, "%s", names[w->kind]);
		line_vec(p, "orientation", w->orientation);
		line_num(p, "dist_exp", w->dist_exp);
		if (w->kind == WARP_TOROIDAL)
			line_num(p, "major_radius", w->major_radius);
	}
	close_block(p);
}

/* The pattern's turbulence and its warps, each after the transforms
 * written before it (the pattern's xf follows them). */
static void write_turbulence(struct pov *p, const struct sc_pattern *pat)
{
	struct vec3 t = pat->turbulence;
	if (t.x != 0 || t.y != 0 || t.z != 0) {
		line_vec(p, "turbulence", t);
		line(p, "octaves %d", pat->octaves);
		line_num(p, "omega", pat->omega);
		line_num(p, "lambda", pat->lambda);
	}
	for (size_t i = 0; i < pat->nwarps; i++)
		write_warp(p, &pat->warps[i]);
}

static bool is_near_identity(const struct xform *x)
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 4; j++)
			if (fabs(x->fwd.m[i][j] - (i == j)) > NEAR_IDENTITY)
				return false;
	return true;
}

/* A transform relative to the space it is written in: from to world, then
 * world back to the enclosing space, which POV-Ray composes with what
 * follows (the texture's matrix, the object's) back into from -> world. */
static void write_relative_xf(struct pov *p, const struct xform *from,
			      const struct xform *enclosing)
{
	struct xform identity = xf_identity();
	if (!enclosing)
		enclosing = &identity;
	struct xform rel = xf_then(*from, xf_inverse(*enclosing));
	if (!is_near_identity(&rel))
		line_matrix(p, &rel);
}

static void write_colour_map(struct pov *p, const struct sc_pattern *pat)
{
	if (!pat->map || pat->nmap == 0)
		return;
	open_block(p, "colour_map");
	for (size_t i = 0; i < pat->nmap; i++) {
		indent(p);
		put(p, "[");
		put_num(p, pat->map[i].value);
		put(p, " color ");
		put_rgbft(p, pat->map[i].colour);
		put(p, "]\n");
	}
	close_block(p);
}

static cs_real cosine_total_amplitude(const struct sc_pattern *pat)
{
	cs_real total = 0;
	for (size_t i = 0; i < pat->nwaves; i++)
		total += fabs(pat->waves[i].amplitude);
	return total;
}

/* bias + gain * h(x, y, z), h = sum a cos(2 pi/wavelength d.p + phase),
 * as a POV-Ray function (cscene's pattern_cosine_height). */
static void write_cosine_function(struct pov *p, const struct sc_pattern *pat,
				  cs_real bias, cs_real gain)
{
	open_block(p, "function");
	indent(p);
	put_num(p, bias);
	put(p, "\n");
	for (size_t i = 0; i < pat->nwaves; i++) {
		const struct sc_cosine_wave *w = &pat->waves[i];
		cs_real k = w->wavelength != 0 ? 2 * CS_PI / w->wavelength : 0;
		indent(p);
		put(p, "+ (");
		put_num(p, gain * w->amplitude);
		put(p, ")*cos((");
		put_num(p, k * w->direction.x);
		put(p, ")*x + (");
		put_num(p, k * w->direction.y);
		put(p, ")*y + (");
		put_num(p, k * w->direction.z);
		put(p, ")*z + (");
		put_num(p, w->phase_radians);
		put(p, "))\n");
	}
	close_block(p);
}

/* ------------------------------------------------------------- pigments */

static void write_list_colours(struct pov *p, const struct sc_pattern *pat)
{
	int n = sc_pattern_cells(pat->kind);
	indent(p);
	put(p, "%s", pattern_word(pat->kind));
	for (int i = 0; i < n; i++) {
		put(p, i ? ", color " : " color ");
		put_rgbft(p, pat->list[i]);
	}
	put(p, "\n");
	write_brick_size(p, pat);
}

/* object { OBJECT colour, colour }: the object pattern's object as it
 * stands in pattern space, outside's colour first. */
static void write_object_pattern(struct pov *p, const struct sc_pattern *pat)
{
	open_block(p, "object");
	write_object(p, pat->object, false, NULL);
	indent(p);
	put(p, "color ");
	put_rgbft(p, pat->list[0]);
	put(p, ", color ");
	put_rgbft(p, pat->list[1]);
	put(p, "\n");
	close_block(p);
}

/* image_map, bump_map, image_pattern { FORMAT "FILE" modifiers }: the
 * file as the scene named it, what the block changed. */
static void write_image(struct pov *p, const char *keyword,
			const struct sc_image *im, cs_real bump_size)
{
	open_block(p, keyword);
	line(p, "%s \"%s\"", im->format, im->name);
	if (im->map_type)
		line(p, "map_type %d", im->map_type);
	if (im->interpolate)
		line(p, "interpolate %d", im->interpolate);
	if (im->once)
		line(p, "once");
	if (im->gamma < 0)
		line(p, "gamma srgb");
	else if (im->gamma > 0)
		line_num(p, "gamma", im->gamma);
	/* as the format has it unless changed (bump_map takes none) */
	if (im->premultiplied != (strcmp(im->format, "exr") == 0))
		line(p, "premultiplied %s", im->premultiplied ? "on" : "off");
	for (int i = 0; im->index && i < im->npalette; i++) {
		if (im->filter[i] != 0)
			line(p, "filter %d, %.9g", i, (double)im->filter[i]);
		line(p, "transmit %d, %.9g", i, (double)im->transmit[i]);
	}
	if (im->has_filter_all)
		line_num(p, "filter all", im->filter_all);
	if (im->has_transmit_all)
		line_num(p, "transmit all", im->transmit_all);
	static const char *const use[] = { NULL, "use_index", "use_color",
					   "use_alpha" };
	if (use[im->use])
		line(p, "%s", use[im->use]);
	if (bump_size != 0)
		line_num(p, "bump_size", bump_size);
	close_block(p);
}

/* The pattern's own words: its name and arguments. */
/* mandel, julia and magnet with their words (ev_fractal.c's) */
static void write_fractal(struct pov *p, const struct sc_pattern *pat)
{
	indent(p);
	if (pat->kind == PAT_MAGNET)
		put(p, "magnet %d %s ", pat->magnet_type,
		    pat->magnet_julia ? "julia" : "mandel");
	else
		put(p, "%s ", pat->kind == PAT_MANDEL ? "mandel" : "julia");
	if (pat->kind == PAT_JULIA || (pat->kind == PAT_MAGNET && pat->magnet_julia)) {
		put(p, "<");
		put_num(p, pat->julia_c.x);
		put(p, ", ");
		put_num(p, pat->julia_c.y);
		put(p, ">, ");
	}
	put(p, "%d\n", pat->max_iterations);
	if (pat->kind != PAT_MAGNET)
		line(p, "exponent %d", pat->fractal_exponent);
	indent(p);
	put(p, "interior %d, ", pat->interior_type);
	put_num(p, pat->interior_factor);
	put(p, "\n");
	indent(p);
	put(p, "exterior %d, ", pat->exterior_type);
	put_num(p, pat->exterior_factor);
	put(p, "\n");
}

static void write_pigment_pattern(struct pov *p, const struct sc_pattern *pat)
{
	if (pat->kind == PAT_IMAGE_MAP || pat->kind == PAT_IMAGE_PATTERN) {
		write_image(p, pat->kind == PAT_IMAGE_MAP ? "image_map"
			    : "image_pattern", pat->image, 0);
	} else if (pat->kind == PAT_OBJECT) {
		write_object_pattern(p, pat);
	} else if (sc_pattern_is_list(pat->kind)) {
		write_list_colours(p, pat);
	} else if (pat->kind == PAT_GRADIENT) {
		line_vec(p, "gradient", pat->gradient);
	} else if (pat->kind == PAT_SPIRAL1 || pat->kind == PAT_SPIRAL2) {
		line(p, "%s %d", pat->kind == PAT_SPIRAL1 ? "spiral1" : "spiral2",
		     pat->arms);
	} else if (pat->kind == PAT_MANDEL || pat->kind == PAT_JULIA ||
		   pat->kind == PAT_MAGNET) {
		write_fractal(p, pat);
	} else if (pat->kind == PAT_SLOPE) {
		indent(p);
		put(p, "slope { ");
		put_vec(p, pat->slope_direction);
		put(p, ", ");
		put_num(p, pat->slope_lo);
		put(p, ", ");
		put_num(p, pat->slope_hi);
		if (v3_length(pat->altitude) > 0) {
			put(p, " altitude ");
			put_vec(p, pat->altitude);
			put(p, ", ");
			put_num(p, pat->altitude_lo);
			put(p, ", ");
			put_num(p, pat->altitude_hi);
		}
		put(p, " }\n");
	} else if (pat->kind == PAT_FUNCTION) {
		char *s = fn_text(pat->fn);
		indent(p);
		put(p, "function { %s }\n", s);
		free(s);
	} else if (pat->kind == PAT_COSINE_WAVES) {
		/* cscene's pigment value 0.5 (1 + h / sum |a|), exactly */
		cs_real total = cosine_total_amplitude(pat);
		line(p, "// cscene's cosine_waves pattern, as a function");
		write_cosine_function(p, pat, 0.5, total > 0 ? 0.5 / total : 0);
	} else {
		line(p, "%s", pattern_word(pat->kind));
		write_pattern_parameters(p, pat);
	}
}

static void write_pigment(struct pov *p, const struct sc_pigment *pig,
			  const struct xform *tex_xf)
{
	const struct sc_pattern *pat = &pig->pattern;
	if (pat->kind == PAT_SOLID) {
		indent(p);
		put(p, "pigment { color ");
		put_rgbft(p, pig->colour);
		put(p, " }\n");
		return;
	}
	open_block(p, "pigment");
	if (pat->uv_mapping)
		line(p, "uv_mapping");
	write_pigment_pattern(p, pat);
	if (!sc_pattern_is_list(pat->kind) && pat->kind != PAT_IMAGE_MAP) {
		write_colour_map(p, pat);
		write_waves(p, pat);
	}
	write_turbulence(p, pat);
	/* a uv_mapping pattern lives in the uv plane: no texture's moves */
	write_relative_xf(p, &pat->xf, pat->uv_mapping ? NULL : tex_xf);
	close_block(p);
}

/* -------------------------------------------------------------- normals */

/* The geometric mean scale of a transform: exact for a similarity. */
static cs_real mean_scale(const struct xform *x)
{
	const cs_real(*m)[4] = x->fwd.m;
	cs_real det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
		      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
		      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
	cs_real s = cbrt(fabs(det));
	return s > 0 ? s : 1;
}

/*
 * POV-Ray has no cosine_waves normal; this writes a function normal of the
 * same height field h.  cscene tilts the unit normal n by G, the world
 * gradient of h (M^-T grad h for pattern transform M): n - bump_size * G,
 * G's tangential part.  POV-Ray moves the pattern-space normal by
 * -(2/15) amount grad f, which is, in world and up to length,
 * n - (2/15) amount |M^T n| M^-T grad f.  With f = 0.5 + h / (4 sum |a|),
 * inside [0.25, 0.75] so that POV-Ray's wave wrap at 1 never cuts it, the
 * two agree for amount = 30 sum |a| bump_size / |M^T n|; s, the pattern's
 * mean scale, stands for |M^T n| (equal when M is a similarity).
 * Approximate in three ways: the difference quotient (accuracy 1/10000 of
 * the shortest wave), s for a transform that is not a similarity, and
 * POV-Ray keeping G's normal part.
 */
static void write_cosine_normal(struct pov *p, const struct sc_normal *n)
{
	const struct sc_pattern *pat = &n->pattern;
	cs_real total = cosine_total_amplitude(pat), shortest = HUGE_VAL;
	for (size_t i = 0; i < pat->nwaves; i++)
		if (pat->waves[i].wavelength != 0)
			shortest = fmin(shortest, fabs(pat->waves[i].wavelength));
	cs_real accuracy = fmin(POV_ACCURACY, shortest / COSINE_SAMPLES_PER_WAVE);
	cs_real gain = total > 0 ? 0.25 / total : 0;
	cs_real amount = gain > 0 ? n->bump_size / (POV_SLOPE_GAIN * gain *
						    mean_scale(&pat->xf)) : 0;
	line(p, "// approximate: POV-Ray has no cosine_waves normal; a function "
	     "normal of");
	line(p, "// the same height field, its slope sampled at the given "
	     "accuracy");
	write_cosine_function(p, pat, 0.5, gain);
	indent(p);
	put_num(p, amount);
	put(p, "\n");
	line_num(p, "accuracy", accuracy);
}

static void write_normal_pattern(struct pov *p, const struct sc_normal *n)
{
	const struct sc_pattern *pat = &n->pattern;
	/* POV-Ray's bump_size replaces the amount; cscene's multiplies it */
	cs_real amount = n->amount * n->bump_size;
	indent(p);
	if (pat->kind == PAT_GRADIENT) {
		put(p, "gradient ");
		put_vec(p, pat->gradient);
		put(p, ", ");
	} else {
		put(p, "%s ", pattern_word(pat->kind));
	}
	put_num(p, amount);
	put(p, "\n");
	write_brick_size(p, pat);
	write_pattern_parameters(p, pat);
	if (!sc_pattern_is_list(pat->kind))
		write_waves(p, pat);
	write_turbulence(p, pat);
	if (n->accuracy > 0)
		line_num(p, "accuracy", n->accuracy);
}

static void write_normal(struct pov *p, const struct sc_normal *n,
			 const struct xform *tex_xf)
{
	open_block(p, "normal");
	if (n->pattern.uv_mapping)
		line(p, "uv_mapping");
	if (n->pattern.kind == PAT_COSINE_WAVES)
		write_cosine_normal(p, n);
	else if (n->pattern.kind == PAT_IMAGE_MAP)
		write_image(p, "bump_map", n->pattern.image,
			    n->amount * n->bump_size);
	else
		write_normal_pattern(p, n);
	write_relative_xf(p, &n->pattern.xf,
			  n->pattern.uv_mapping ? NULL : tex_xf);
	close_block(p);
}

/* ------------------------------------------------ finishes and textures */

static void write_reflection(struct pov *p, const struct sc_finish *f)
{
	if (!colour_positive(f->reflection_min) &&
	    !colour_positive(f->reflection_max))
		return;
	open_block(p, "reflection");
	indent(p);
	put_rgbft(p, f->reflection_min);
	put(p, ", ");
	put_rgbft(p, f->reflection_max);
	put(p, "\n");
	line_num(p, "falloff", f->reflection_falloff);
	if (f->reflection_fresnel)
		line(p, "fresnel on");
	if (f->reflection_metallic)
		line(p, "metallic");
	close_block(p);
}

static void write_finish(struct pov *p, const struct sc_finish *f)
{
	open_block(p, "finish");
	line_colour(p, "ambient", f->ambient);
	line_colour(p, "emission", f->emission);
	if (f->diffuse_back != 0) {	/* POV-Ray's two-value form */
		indent(p);
		put(p, "diffuse ");
		put_num(p, f->diffuse);
		put(p, ", ");
		put_num(p, f->diffuse_back);
		put(p, "\n");
	} else {
		line_num(p, "diffuse", f->diffuse);
	}
	line_num(p, "brilliance", f->brilliance);
	line_num(p, "phong", f->phong);
	line_num(p, "phong_size", f->phong_size);
	line_num(p, "specular", f->specular);
	line_num(p, "roughness", f->roughness);
	if (f->metallic)
		line(p, "metallic");
	write_reflection(p, f);
	if (f->conserve_energy)
		line(p, "conserve_energy");
	close_block(p);
}

/* A texture inside an object: its own transform (texture space -> world)
 * as a matrix relative to the object, its patterns' relative to it.  The
 * layers of a layered texture follow one another from the bottom up, as
 * POV-Ray reads them. */
static void write_texture(struct pov *p, const struct sc_texture *t,
			  const struct xform *obj_xf)
{
	if (t->below)
		write_texture(p, t->below, obj_xf);
	open_block(p, "texture");
	if (t->pigment)
		write_pigment(p, t->pigment, &t->xf);
	if (t->normal && t->normal->pattern.kind != PAT_SOLID)
		write_normal(p, t->normal, &t->xf);
	if (t->finish)
		write_finish(p, t->finish);
	write_relative_xf(p, &t->xf, obj_xf);
	close_block(p);
}

/* Glass is written as POV-Ray's log-linear model through the glass curve:
 * the index at the band's middle and the ratio of its ends. */
static void write_glass_ior(struct pov *p, const struct sc_interior *in)
{
	const struct sc_glass *g = &in->glass;
	if (g->name)
		line(p, "// glass \"%s\"", g->name);
	if (!optics_is_dispersive(in)) {
		line_num(p, "ior", optics_ior_at(in, POV_MIDDLE_NM));
		return;
	}
	line(p, "// approximate: cscene's glass curve as POV-Ray's ior at %g nm "
	     "and dispersion n(%g nm) / n(%g nm)",
	     POV_MIDDLE_NM, POV_VIOLET_NM, POV_RED_NM);
	line_num(p, "ior", optics_ior_at(in, POV_MIDDLE_NM));
	line_num(p, "dispersion", optics_ior_at(in, POV_VIOLET_NM) /
					  optics_ior_at(in, POV_RED_NM));
	line(p, "dispersion_samples %d", in->dispersion_samples);
}

/* A density as POV-Ray reads one: a pigment under another name. */
static void write_density(struct pov *p, const struct sc_pigment *d,
			  const struct xform *enclosing)
{
	const struct sc_pattern *pat = &d->pattern;
	open_block(p, "density");
	if (pat->kind == PAT_SOLID) {
		indent(p);
		put(p, "color ");
		put_rgbft(p, d->colour);
		put(p, "\n");
	} else {
		write_pigment_pattern(p, pat);
		if (!sc_pattern_is_list(pat->kind))
			write_colour_map(p, pat);
		write_turbulence(p, pat);
		write_relative_xf(p, &pat->xf, enclosing);
	}
	close_block(p);
}

/* media { }; its densities relative to the enclosing object's transform
 * (POV-Ray moves them with it). */
static void write_media(struct pov *p, const struct sc_media *m,
			const struct xform *enclosing)
{
	open_block(p, "media");
	line(p, "method %d", m->method);
	line(p, "intervals %d", m->intervals);
	line(p, "samples %d, %d", m->samples_min, m->samples_max);
	line_num(p, "confidence", m->confidence);
	line_num(p, "variance", m->variance);
	line_num(p, "ratio", m->ratio);
	line_num(p, "jitter", m->jitter);
	line(p, "aa_level %d", m->aa_level);
	line_num(p, "aa_threshold", m->aa_threshold);
	line_colour(p, "absorption", m->absorption);
	line_colour(p, "emission", m->emission);
	open_block(p, "scattering");
	indent(p);
	put(p, "%d, color ", (int)m->scattering_kind);
	put_rgbft(p, m->scattering);
	put(p, "\n");
	/* POV-Ray takes eccentricity for Henyey-Greenstein only */
	if (m->scattering_kind == SCATTER_HENYEY_GREENSTEIN)
		line_num(p, "eccentricity", m->eccentricity);
	line_num(p, "extinction", m->extinction);
	close_block(p);
	for (size_t i = 0; i < m->ndensity; i++)
		write_density(p, m->density[i], enclosing);
	if (m->ignore_photons)
		line(p, "ignore_photons");
	close_block(p);
}

static void write_interior(struct pov *p, const struct sc_interior *in,
			   const struct xform *enclosing)
{
	open_block(p, "interior");
	if (in->glass.kind != GLASS_NONE) {
		write_glass_ior(p, in);
	} else {
		line_num(p, "ior", in->ior);
		if (in->dispersion != 1) {
			line_num(p, "dispersion", in->dispersion);
			line(p, "dispersion_samples %d", in->dispersion_samples);
		}
	}
	if (in->fade_distance != 0 || in->fade_power != 0) {
		line_num(p, "fade_distance", in->fade_distance);
		line_num(p, "fade_power", in->fade_power);
		line_colour(p, "fade_color", in->fade_colour);
	}
	/* fake caustics are not written: cscene computes real ones */
	for (size_t i = 0; i < in->nmedia; i++)
		write_media(p, &in->media[i], enclosing);
	close_block(p);
}

/* -------------------------------------------------------------- objects */

static void write_object(struct pov *p, const struct sc_object *o,
			 bool may_target, const struct vec3 *shift);

/* The writer a kind's export hook writes through (scene/kind.h). */
struct pov_writer {
	struct sc_writer w;
	struct pov *p;
	bool at_line_start;
};

static struct pov_writer *pov_writer_of(struct sc_writer *w)
{
	return (struct pov_writer *)w;
}

static struct pov *line_of(struct sc_writer *w)
{
	struct pov_writer *pw = pov_writer_of(w);
	if (pw->at_line_start)
		indent(pw->p);
	pw->at_line_start = false;
	return pw->p;
}

static void pw_text(struct sc_writer *w, const char *s)
{
	fputs(s, line_of(w)->f);
}

static void pw_num(struct sc_writer *w, cs_real x)
{
	put_num(line_of(w), x);
}

static void pw_vec3(struct sc_writer *w, struct vec3 v)
{
	put_vec(line_of(w), v);
}

static void pw_vec2(struct sc_writer *w, struct vec2 v)
{
	put_vec2(line_of(w), v);
}

static void pw_end_line(struct sc_writer *w)
{
	fputc('\n', line_of(w)->f);
	pov_writer_of(w)->at_line_start = true;
}

static void pw_nest(struct sc_writer *w, int change)
{
	pov_writer_of(w)->p->depth += change;
}

static void pw_texture(struct sc_writer *w, const struct sc_texture *t,
		       const struct xform *xf)
{
	write_texture(pov_writer_of(w)->p, t, xf);
}

/* A primitive's keyword and geometry, by its kind. */
static void write_primitive_head(struct pov *p, const struct sc_kind *k,
				 const struct sc_object *o)
{
	struct pov_writer pw = {
		{ pw_text, pw_num, pw_vec3, pw_vec2, pw_end_line, pw_nest,
		  pw_texture },
		p, true,
	};
	k->export_pov(&pw.w, o);
}

static const char *csg_word(enum sc_object_kind k)
{
	switch (k) {
	case OBJ_MERGE:		return "merge";
	case OBJ_INTERSECTION:	return "intersection";
	case OBJ_DIFFERENCE:	return "difference";
	default:		return "union";
	}
}

/* A CSG's children; a difference's subtracted ones hold its interior
 * back. */
static void write_children(struct pov *p, const struct sc_object *o,
			   bool may_target)
{
	const struct sc_interior *outer = p->held;
	for (size_t i = 0; i < o->u.csg.nchildren; i++) {
		if (i == 1 && o->kind == OBJ_DIFFERENCE && o->interior)
			p->held = o->interior;
		write_object(p, o->u.csg.children[i], may_target, NULL);
	}
	p->held = outer;
}

static bool has_difference(const struct sc_object *o)
{
	if (o->kind == OBJ_DIFFERENCE)
		return true;
	for (size_t i = 0; sc_is_csg(o) && i < o->u.csg.nchildren; i++)
		if (has_difference(o->u.csg.children[i]))
			return true;
	return false;
}

static bool writes_interior(const struct pov *p, const struct sc_object *o)
{
	return o->interior && o->interior != p->held &&
	       !(sc_is_csg(o) && has_difference(o));
}

/* The object's keyword and geometry; leaves the block open, one deeper. */
static void write_head(struct pov *p, const struct sc_object *o, bool may_target)
{
	const struct sc_kind *k = sc_kind_of(o->kind);
	if (k) {
		write_primitive_head(p, k, o);
		return;
	}
	open_block(p, csg_word(o->kind));
	write_children(p, o, may_target);
}

static void write_photons(struct pov *p, const struct sc_object *o, bool target)
{
	const struct sc_photons *ph = &o->photons;
	if (!p->photons || (!target && ph->collect && !ph->pass_through))
		return;
	open_block(p, "photons");
	if (target) {
		line_num(p, "target", ph->target ? ph->spacing_mult : 1);
		/* only "on" is written: an "off" here would override the
		 * light's "on" in POV-Ray where cscene's value is a default */
		if (!ph->target || ph->refraction)
			line(p, "refraction on");
		if (!ph->target || ph->reflection)
			line(p, "reflection on");
	}
	if (!ph->collect)
		line(p, "collect off");
	if (ph->pass_through)
		line(p, "pass_through");
	close_block(p);
}

static void write_flags(struct pov *p, const struct sc_object *o)
{
	if (o->inverse)
		line(p, "inverse");
	if (o->no_shadow)
		line(p, "no_shadow");
	if (o->no_image)
		line(p, "no_image");
	if (o->no_reflection)
		line(p, "no_reflection");
	if (o->hollow)
		line(p, "hollow");
	if (o->double_illuminate)
		line(p, "double_illuminate");
}

/* One object and, for CSG, its children.  may_target: no enclosing object
 * is a photon target yet.  shift: a translation added after the object's
 * own transform (a looks_like object, which POV-Ray moves to its light). */
static void write_object(struct pov *p, const struct sc_object *o,
			 bool may_target, const struct vec3 *shift)
{
	bool target = may_target && is_photon_target(p, o);
	write_head(p, o, may_target && !target && o->kind == OBJ_UNION);
	/* a CSG's texture and interior are on its leaves already, where they
	 * win; they are written on the CSG too so the scene reads back whole,
	 * but for interiors about differences (see the head comment) */
	if (o->texture && !p->in_clip)
		write_texture(p, o->texture, &o->xf);
	if (writes_interior(p, o) && !p->in_clip)
		write_interior(p, o->interior, &o->xf);
	if (o->has_xf)
		line_matrix(p, &o->xf);
	/* after the matrix: the clip is in world space already */
	if (o->clip) {
		bool was = p->in_clip;
		open_block(p, "clipped_by");
		p->in_clip = true;
		write_object(p, o->clip, false, NULL);
		p->in_clip = was;
		close_block(p);
	}
	if (shift)
		line_vec(p, "translate", *shift);
	if (!p->in_clip) {
		write_photons(p, o, target);
		write_flags(p, o);
	}
	close_block(p);
}

/* --------------------------------------------------------------- lights */

static void write_area_light(struct pov *p, const struct sc_light *l)
{
	indent(p);
	put(p, "area_light ");
	put_vec(p, l->area_axis1);
	put(p, ", ");
	put_vec(p, l->area_axis2);
	put(p, ", %d, %d\n", l->area_size1, l->area_size2);
	line(p, "adaptive %d", l->adaptive);
	if (l->jitter)
		line(p, "jitter");
	if (l->circular)
		line(p, "circular");
	if (l->orient)
		line(p, "orient");
}

static void write_light_kind(struct pov *p, const struct sc_light *l)
{
	switch (l->kind) {
	case LIGHT_POINT:
		return;
	case LIGHT_SPOT:
		line(p, "spotlight");
		break;
	case LIGHT_CYLINDER:
		line(p, "cylinder");
		break;
	case LIGHT_PARALLEL:
		line(p, "parallel");
		line_vec(p, "point_at", l->point_at);
		return;
	}
	line_vec(p, "point_at", l->point_at);
	line_num(p, "radius", l->radius);
	line_num(p, "falloff", l->falloff);
	line_num(p, "tightness", l->tightness);
}

static void write_light(struct pov *p, const struct sc_light *l)
{
	indent(p);
	put(p, "light_source { ");
	put_vec(p, l->location);
	put(p, "\n");
	p->depth++;
	line_colour(p, "color", l->colour);
	write_light_kind(p, l);
	if (l->area_size1 > 0)
		write_area_light(p, l);
	if (l->fade_distance != 0 || l->fade_power != 0) {
		line_num(p, "fade_distance", l->fade_distance);
		line_num(p, "fade_power", l->fade_power);
	}
	if (l->shadowless)
		line(p, "shadowless");
	if (l->media_attenuation)
		line(p, "media_attenuation on");
	if (!l->media_interaction)
		line(p, "media_interaction off");
	if (p->photons)
		line(p, "photons { refraction %s reflection %s }",
		     l->photons_refraction ? "on" : "off",
		     l->photons_reflection ? "on" : "off");
	if (l->looks_like) {
		/* POV-Ray moves looks_like to the light; cscene's is in world */
		struct vec3 back = v3_neg(l->location);
		open_block(p, "looks_like");
		write_object(p, l->looks_like, false, &back);
		close_block(p);
	}
	if (l->projected_through) {
		open_block(p, "projected_through");
		write_object(p, l->projected_through, false, NULL);
		close_block(p);
	}
	close_block(p);
}

/* ---------------------------------------------------------- entry points */

static void write_sky(struct pov *p, const struct sc_sky *sky)
{
	const struct xform id = xf_identity();
	open_block(p, "sky_sphere");
	for (size_t i = 0; i < sky->npigments; i++)
		write_pigment(p, sky->pigments[i], &id);
	line_colour(p, "emission", sky->emission);
	write_relative_xf(p, &sky->xf, &id);
	close_block(p);
}

static void write_fog(struct pov *p, const struct sc_fog *f)
{
	open_block(p, "fog");
	line(p, "fog_type %d", (int)f->kind);
	line_num(p, "distance", f->distance);
	line_colour(p, "color", f->colour);
	if (f->kind == FOG_GROUND) {
		line_num(p, "fog_offset", f->offset);
		line_num(p, "fog_alt", f->alt);
		line_vec(p, "up", f->up);
	}
	if (v3_max_abs(f->turbulence) > 0) {
		line_vec(p, "turbulence", f->turbulence);
		line_num(p, "turb_depth", f->turb_depth);
		line(p, "octaves %d", f->octaves);
		line_num(p, "omega", f->omega);
		line_num(p, "lambda", f->lambda);
	}
	close_block(p);
}

static void write_rainbow(struct pov *p, const struct sc_rainbow *r)
{
	open_block(p, "rainbow");
	line_num(p, "angle", r->angle);
	line_num(p, "width", r->width);
	line_num(p, "distance", r->distance);
	line_num(p, "jitter", r->jitter);
	line_vec(p, "direction", r->direction);
	line_vec(p, "up", r->up);
	if (r->arc_given) {
		line_num(p, "arc_angle", r->arc_angle);
		line_num(p, "falloff_angle", r->falloff_angle);
	}
	struct sc_pattern map = { .map = r->map, .nmap = r->nmap };
	write_colour_map(p, &map);
	close_block(p);
}

static void write_atmosphere(struct pov *p)
{
	if (p->scene->sky)
		write_sky(p, p->scene->sky);
	for (size_t i = 0; i < p->scene->nfogs; i++)
		write_fog(p, &p->scene->fogs[i]);
	for (size_t i = 0; i < p->scene->nrainbows; i++)
		write_rainbow(p, &p->scene->rainbows[i]);
	const struct xform id = xf_identity();
	for (size_t i = 0; i < p->scene->nmedia; i++)
		write_media(p, &p->scene->media[i], &id);
}

static bool pattern_uses_internal(const struct sc_pattern *pat)
{
	return pat->kind == PAT_FUNCTION && fn_uses_internal(pat->fn);
}

/* Whether a function of o, its textures or its children names an
 * internal function: the export then includes functions.inc. */
static bool uses_internal(const struct sc_object *o)
{
	if (o->kind == OBJ_ISOSURFACE && fn_uses_internal(o->u.iso.fn))
		return true;
	for (const struct sc_texture *t = o->texture; t; t = t->below)
		if (pattern_uses_internal(&t->pigment->pattern) ||
		    (t->normal && pattern_uses_internal(&t->normal->pattern)))
			return true;
	for (size_t i = 0; sc_is_csg(o) && i < o->u.csg.nchildren; i++)
		if (uses_internal(o->u.csg.children[i]))
			return true;
	return false;
}

/* A light's looks_like object, which the scene draws among its objects
 * and the export writes in its light. */
static bool is_looks_like(const struct sc_scene *s, const struct sc_object *o)
{
	for (size_t i = 0; i < s->nlights; i++)
		if (s->lights[i].looks_like == o)
			return true;
	return false;
}

bool export_pov_print(FILE *f, const struct sc_scene *s,
		      const struct render_options *ro)
{
	struct pov p = { .f = f, .scene = s, .width = ro->width,
			 .height = ro->height };
	for (size_t i = 0; i < s->nobjects; i++)
		p.targets_only |= sc_any_photon_target(s->objects[i]);
	p.photons = scene_has_casters(&p);
	put(&p, "// Written by cscene " CSCENE_VERSION " --export-pov: the "
	    "evaluated scene as POV-Ray 3.7 SDL.\n"
	    "// Render it at the size it was exported for: povray +W%d +H%d\n"
	    "#version %s;\n\n", p.width, p.height,
	    /* POV-Ray's gamma mode None needs a version below 3.7, and so
	     * does its 3.6 way of stacking a sky_sphere's layers */
	    s->global.gamma_none || (s->sky && s->version < 3.7) ? "3.6"
								  : "3.7");
	for (size_t i = 0; i < s->nobjects; i++)
		if (uses_internal(s->objects[i])) {
			put(&p, "#include \"functions.inc\"\n\n");
			break;
		}
	write_global(&p);
	write_background(&p);
	write_atmosphere(&p);
	write_camera(&p);
	put(&p, "\n");
	for (size_t i = 0; i < s->nlights; i++)
		write_light(&p, &s->lights[i]);
	put(&p, "\n");
	for (size_t i = 0; i < s->nobjects; i++)
		if (!is_looks_like(s, s->objects[i]))
			write_object(&p, s->objects[i], true, NULL);
	return !ferror(f);
}

/* Writes n bytes through the atomic-file helper; why says what failed. */
static bool write_atomically(const char *path, const char *text, size_t n,
			     char why[AFILE_WHY_MAX])
{
	struct afile af;
	if (!afile_open(&af, path, why))
		return false;
	if (!afile_write_at(&af, text, n, 0)) {
		snprintf(why, AFILE_WHY_MAX, "%s", strerror(errno));
		afile_discard(&af);
		return false;
	}
	return afile_commit(&af, why);
}

bool export_pov_write(const struct sc_scene *s, const char *path,
		      const struct render_options *ro)
{
	char why[AFILE_WHY_MAX] = "out of memory";
	/* open_memstream's buffer comes from the C library: free(), not
	 * cs_free() */
	char *text = NULL;
	size_t n = 0;
	FILE *mem = open_memstream(&text, &n);
	bool ok = mem != NULL;
	if (ok) {
		ok = export_pov_print(mem, s, ro);
		ok = fclose(mem) == 0 && ok;
	}
	if (ok)
		ok = write_atomically(path, text, n, why);
	free(text);
	if (!ok)
		diag_plain(DIAG_ERROR, "cannot write '%s': %s", path, why);
	return ok;
}
