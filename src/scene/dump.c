/*
 * dump.c: sc_scene_dump, the scene as text for tests and for reading what
 * the evaluator made.  One thing per line, nested things indented by two
 * spaces, transforms as the three rows of the object-to-world matrix.
 */
#include "cscene.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "base/strbuf.h"
#include "scene/dump.h"
#include "scene/kind.h"

struct out {
	FILE *f;
	int indent;
};

/* ---------------------------------------------------------------- numbers */

/* sc_scene_dump_exact's: every number as C99 hex floats, bit for bit */
static bool exact;

/* Residues of rounding (cos 90 degrees = 6e-17) print as 0, and so does
 * -0, so that dumps read the same on every libm. */
static const char *num(char buf[32], double x)
{
	if (exact) {
		snprintf(buf, 32, "%a", x);
		return buf;
	}
	if (fabs(x) < 1e-12)
		x = 0;
	snprintf(buf, 32, "%.6g", x);
	return buf;
}

static void line(struct out *o, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static void line(struct out *o, const char *fmt, ...)
{
	fprintf(o->f, "%*s", 2 * o->indent, "");
	va_list ap;
	va_start(ap, fmt);
	vfprintf(o->f, fmt, ap);
	va_end(ap);
	fputc('\n', o->f);
}

/* Formatters return text in a rotating set of buffers, so that a line may
 * hold several of them. */
static char *slot(void)
{
	static char bufs[16][256];
	static int next;
	next = (next + 1) % 16;
	return bufs[next];
}

static const char *f1(double x)
{
	char *s = slot();
	num(s, x);
	return s;
}

static const char *v3s(struct vec3 v)
{
	char a[32], b[32], c[32];
	char *s = slot();
	snprintf(s, 256, "<%s, %s, %s>", num(a, v.x), num(b, v.y), num(c, v.z));
	return s;
}

static const char *v2s(struct vec2 v)
{
	char a[32], b[32];
	char *s = slot();
	snprintf(s, 256, "<%s, %s>", num(a, v.x), num(b, v.y));
	return s;
}

static const char *cs(struct rgbft c)
{
	char a[32], b[32], d[32], e[32], g[32];
	char *s = slot();
	snprintf(s, 256, "<%s, %s, %s, %s, %s>", num(a, c.r), num(b, c.g),
		 num(d, c.b), num(e, c.f), num(g, c.t));
	return s;
}

static bool same_colour(struct rgbft a, struct rgbft b)
{
	return a.r == b.r && a.g == b.g && a.b == b.b && a.f == b.f && a.t == b.t;
}

static bool same_vec(struct vec3 a, struct vec3 b)
{
	return a.x == b.x && a.y == b.y && a.z == b.z;
}

static void xform_line(struct out *o, const char *label, const struct xform *x)
{
	const cs_real(*m)[4] = x->fwd.m;
	char r[3][160];
	for (int i = 0; i < 3; i++) {
		char a[32], b[32], c[32], d[32];
		snprintf(r[i], sizeof r[i], "<%s, %s, %s, %s>", num(a, m[i][0]),
			 num(b, m[i][1]), num(c, m[i][2]), num(d, m[i][3]));
	}
	line(o, "%s %s %s %s", label, r[0], r[1], r[2]);
}

static const char *on_off(bool b)
{
	return b ? "on" : "off";
}

/* --------------------------------------------------------------- patterns */

static const char *pattern_name(enum sc_pattern_kind k)
{
	return sc_pattern_info(k)->name;
}

static const char *wave_name(int w)
{
	static const char *const names[] = { "ramp_wave", "sine_wave",
		"triangle_wave", "scallop_wave", "cubic_wave", "poly_wave" };
	return w >= 0 && w < 6 ? names[w] : "?";
}

static void dump_warp(struct out *o, const struct sc_warp *w)
{
	static const char *const names[] = { "turbulence", "repeat",
		"cylindrical", "spherical", "toroidal", "planar" };
	if (!xf_is_identity(&w->inner))
		xform_line(o, "warp_inner", &w->inner);
	if (w->kind == WARP_TURBULENCE)
		line(o, "warp turbulence %s octaves %d omega %s lambda %s",
		     v3s(w->turbulence), w->octaves, f1(w->omega),
		     f1(w->lambda));
	else if (w->kind == WARP_REPEAT)
		line(o, "warp repeat axis %d width %s offset %s flip %s",
		     w->axis, f1(w->width), v3s(w->offset), v3s(w->flip));
	else
		line(o, "warp %s orientation %s dist_exp %s major_radius %s",
		     names[w->kind], v3s(w->orientation), f1(w->dist_exp),
		     f1(w->major_radius));
}

static void pattern_modifiers(struct out *o, const struct sc_pattern *p)
{
	struct sc_pattern d = sc_pattern_default(p->kind);
	struct strbuf buf;
	strbuf_init(&buf);
#define ADD(...) strbuf_printf(&buf, __VA_ARGS__)
	if (p->kind == PAT_GRADIENT)
		ADD(" direction %s", v3s(p->gradient));
	if (p->kind == PAT_BRICK)
		ADD(" brick_size %s mortar %s", v3s(p->brick_size), f1(p->mortar));
	if (p->kind == PAT_AGATE && p->agate_turb != d.agate_turb)
		ADD(" agate_turb %s", f1(p->agate_turb));
	if (p->noise_generator != d.noise_generator)
		ADD(" noise_generator %d", p->noise_generator);
	if (p->kind == PAT_QUILTED)
		ADD(" control0 %s control1 %s", f1(p->control0), f1(p->control1));
	if (p->number_of_waves != d.number_of_waves)
		ADD(" number_of_waves %d", p->number_of_waves);
	if (p->kind == PAT_MANDEL || p->kind == PAT_JULIA ||
	    p->kind == PAT_MAGNET)
		ADD(" max_iterations %d", p->max_iterations);
	if (p->fractal_exponent != d.fractal_exponent)
		ADD(" exponent %d", p->fractal_exponent);
	if (p->interior_type != d.interior_type ||
	    p->interior_factor != d.interior_factor)
		ADD(" interior %d, %s", p->interior_type, f1(p->interior_factor));
	if (p->exterior_type != d.exterior_type ||
	    p->exterior_factor != d.exterior_factor)
		ADD(" exterior %d, %s", p->exterior_type, f1(p->exterior_factor));
	if (p->kind == PAT_JULIA || (p->kind == PAT_MAGNET && p->magnet_julia))
		ADD(" c <%s, %s>", f1(p->julia_c.x), f1(p->julia_c.y));
	if (p->kind == PAT_MAGNET)
		ADD(" magnet %d %s", p->magnet_type,
		    p->magnet_julia ? "julia" : "mandel");
	if (p->kind == PAT_SPIRAL1 || p->kind == PAT_SPIRAL2)
		ADD(" arms %d", p->arms);
	if (p->image)
		ADD(" file \"%s\" %dx%d map_type %d interpolate %d%s",
		    p->image->name, p->image->width, p->image->height,
		    p->image->map_type, p->image->interpolate,
		    p->image->once ? " once" : "");
	if (p->kind == PAT_CRACKLE)
		ADD(" form %s metric %s offset %s%s", v3s(p->crackle_form),
		    f1(p->crackle_metric), f1(p->crackle_offset),
		    p->crackle_solid ? " solid" : "");
	if (p->frequency != d.frequency)
		ADD(" frequency %s", f1(p->frequency));
	if (p->phase != d.phase)
		ADD(" phase %s", f1(p->phase));
	if (p->wave_type != d.wave_type || p->wave_type == WAVE_POLY)
		ADD(" %s", wave_name((int)p->wave_type));
	if (p->wave_type == WAVE_POLY)
		ADD(" %s", f1(p->wave_exponent));
	if (!same_vec(p->turbulence, v3(0, 0, 0)))
		ADD(" turbulence %s", v3s(p->turbulence));
	if (p->octaves != d.octaves)
		ADD(" octaves %d", p->octaves);
	if (p->omega != d.omega)
		ADD(" omega %s", f1(p->omega));
	if (p->lambda != d.lambda)
		ADD(" lambda %s", f1(p->lambda));
#undef ADD
	if (buf.len)
		line(o, "modifiers%s", strbuf_str(&buf));
	strbuf_fini(&buf);
	for (size_t i = 0; i < p->nwarps; i++)
		dump_warp(o, &p->warps[i]);
	if (p->uv_mapping)
		line(o, "uv_mapping");
	if (!xf_is_identity(&p->xf))
		xform_line(o, "xf", &p->xf);
	for (size_t i = 0; i < p->nmap; i++)
		line(o, "map %s %s", f1(p->map[i].value), cs(p->map[i].colour));
	for (size_t i = 0; i < p->nwaves; i++) {
		const struct sc_cosine_wave *w = &p->waves[i];
		line(o, "wave %s amplitude %s wavelength %s phase %s",
		     v3s(w->direction), f1(w->amplitude), f1(w->wavelength),
		     f1(w->phase_radians * 180 / CS_PI));
	}
}

static void dump_pigment(struct out *o, const struct sc_pigment *p)
{
	const struct sc_pattern *pat = &p->pattern;
	int cells = sc_pattern_cells(pat->kind);
	if (pat->kind == PAT_SOLID) {
		line(o, "pigment solid %s", cs(p->colour));
		return;
	}
	if (cells == 3)
		line(o, "pigment %s %s %s %s", pattern_name(pat->kind),
		     cs(pat->list[0]), cs(pat->list[1]), cs(pat->list[2]));
	else if (cells == 2)
		line(o, "pigment %s %s %s", pattern_name(pat->kind),
		     cs(pat->list[0]), cs(pat->list[1]));
	else
		line(o, "pigment %s", pattern_name(pat->kind));
	o->indent++;
	pattern_modifiers(o, pat);
	o->indent--;
}

static void dump_normal(struct out *o, const struct sc_normal *n)
{
	line(o, "normal %s amount %s bump_size %s%s%s",
	     pattern_name(n->pattern.kind), f1(n->amount), f1(n->bump_size),
	     n->accuracy > 0 ? " accuracy " : "",
	     n->accuracy > 0 ? f1(n->accuracy) : "");
	o->indent++;
	pattern_modifiers(o, &n->pattern);
	o->indent--;
}

static void dump_finish(struct out *o, const struct sc_finish *f)
{
	struct sc_finish d = sc_finish_default();
	struct strbuf buf;
	strbuf_init(&buf);
#define ADD(...) strbuf_printf(&buf, __VA_ARGS__)
	if (!same_colour(f->ambient, d.ambient))
		ADD(" ambient %s", cs(f->ambient));
	if (!same_colour(f->emission, d.emission))
		ADD(" emission %s", cs(f->emission));
	if (f->diffuse != d.diffuse)
		ADD(" diffuse %s", f1(f->diffuse));
	if (f->diffuse_back != d.diffuse_back)
		ADD(" diffuse_back %s", f1(f->diffuse_back));
	if (f->brilliance != d.brilliance)
		ADD(" brilliance %s", f1(f->brilliance));
	if (f->phong != d.phong || f->phong_size != d.phong_size)
		ADD(" phong %s phong_size %s", f1(f->phong), f1(f->phong_size));
	if (f->specular != d.specular || f->roughness != d.roughness)
		ADD(" specular %s roughness %s", f1(f->specular), f1(f->roughness));
	if (f->metallic)
		ADD(" metallic");
	if (!same_colour(f->reflection_min, d.reflection_min) ||
	    !same_colour(f->reflection_max, d.reflection_max))
		ADD(" reflection %s %s falloff %s", cs(f->reflection_min),
		    cs(f->reflection_max), f1(f->reflection_falloff));
	if (f->reflection_fresnel)
		ADD(" fresnel");
	if (f->reflection_metallic)
		ADD(" reflection_metallic");
	if (f->conserve_energy)
		ADD(" conserve_energy");
#undef ADD
	line(o, "finish%s", buf.len ? strbuf_str(&buf) : " default");
	strbuf_fini(&buf);
}

static void dump_texture(struct out *o, const struct sc_texture *t)
{
	line(o, "texture");
	o->indent++;
	if (!xf_is_identity(&t->xf))
		xform_line(o, "xf", &t->xf);
	dump_pigment(o, t->pigment);
	dump_finish(o, t->finish);
	if (t->normal)
		dump_normal(o, t->normal);
	if (t->below) {
		line(o, "below");
		o->indent++;
		dump_texture(o, t->below);
		o->indent--;
	}
	o->indent--;
}

/* --------------------------------------------------------------- interior */

static void dump_glass(struct out *o, const struct sc_glass *g)
{
	const char *name = g->name ? g->name : "";
	if (g->kind == GLASS_ND_ABBE)
		line(o, "glass nd %s abbe %s%s%s%s", f1(g->nd), f1(g->abbe),
		     *name ? " name \"" : "", name, *name ? "\"" : "");
	else if (g->kind == GLASS_SELLMEIER)
		line(o, "glass sellmeier <%s, %s, %s> <%s, %s, %s> nd %s abbe %s%s%s%s",
		     f1(g->sellmeier_b[0]), f1(g->sellmeier_b[1]),
		     f1(g->sellmeier_b[2]), f1(g->sellmeier_c[0]),
		     f1(g->sellmeier_c[1]), f1(g->sellmeier_c[2]), f1(g->nd),
		     f1(g->abbe), *name ? " name \"" : "", name, *name ? "\"" : "");
}

static void dump_interior(struct out *o, const struct sc_interior *in)
{
	struct sc_interior d = sc_interior_default();
	struct strbuf buf;
	strbuf_init(&buf);
#define ADD(...) strbuf_printf(&buf, __VA_ARGS__)
	if (in->ior != d.ior)
		ADD(" ior %s", f1(in->ior));
	if (in->dispersion != d.dispersion)
		ADD(" dispersion %s", f1(in->dispersion));
	if (in->dispersion_samples != d.dispersion_samples)
		ADD(" dispersion_samples %d", in->dispersion_samples);
	if (in->fade_distance != 0 || in->fade_power != 0)
		ADD(" fade_distance %s fade_power %s", f1(in->fade_distance),
		    f1(in->fade_power));
	if (!same_colour(in->fade_colour, d.fade_colour))
		ADD(" fade_colour %s", cs(in->fade_colour));
	if (in->caustics != 0)
		ADD(" caustics %s", f1(in->caustics));
#undef ADD
	line(o, "interior%s", buf.len ? strbuf_str(&buf) : " default");
	strbuf_fini(&buf);
	o->indent++;
	dump_glass(o, &in->glass);
	o->indent--;
}

/* ---------------------------------------------------------------- objects */

static const char *csg_name(enum sc_object_kind k)
{
	switch (k) {
	case OBJ_MERGE: return "merge";
	case OBJ_INTERSECTION: return "intersection";
	case OBJ_DIFFERENCE: return "difference";
	default: return "union";
	}
}

/* The writer a kind's dump hook writes through (scene/kind.h). */
struct dump_writer {
	struct sc_writer w;
	struct out *o;
	bool at_line_start;
};

static struct dump_writer *dump_writer_of(struct sc_writer *w)
{
	return (struct dump_writer *)w;
}

static void dw_text(struct sc_writer *w, const char *s)
{
	struct dump_writer *d = dump_writer_of(w);
	if (d->at_line_start)
		fprintf(d->o->f, "%*s", 2 * d->o->indent, "");
	d->at_line_start = false;
	fputs(s, d->o->f);
}

static void dw_num(struct sc_writer *w, cs_real x)
{
	dw_text(w, f1(x));
}

static void dw_vec3(struct sc_writer *w, struct vec3 v)
{
	dw_text(w, v3s(v));
}

static void dw_vec2(struct sc_writer *w, struct vec2 v)
{
	dw_text(w, v2s(v));
}

static void dw_end_line(struct sc_writer *w)
{
	struct dump_writer *d = dump_writer_of(w);
	if (d->at_line_start)
		dw_text(w, "");
	fputc('\n', d->o->f);
	d->at_line_start = true;
}

static void dw_nest(struct sc_writer *w, int change)
{
	dump_writer_of(w)->o->indent += change;
}

static void dw_texture(struct sc_writer *w, const struct sc_texture *t,
		       const struct xform *xf)
{
	(void)xf;
	dump_texture(dump_writer_of(w)->o, t);
}

static void dump_shape(struct out *o, const struct sc_object *s)
{
	struct dump_writer d = {
		{ dw_text, dw_num, dw_vec3, dw_vec2, dw_end_line, dw_nest,
		  dw_texture },
		o, true,
	};
	sc_kind_of(s->kind)->dump(&d.w, s);
}

static void dump_flags(struct out *o, const struct sc_object *s)
{
	char buf[128] = "";
	if (s->inverse) strcat(buf, " inverse");
	if (s->no_shadow) strcat(buf, " no_shadow");
	if (s->no_image) strcat(buf, " no_image");
	if (s->no_reflection) strcat(buf, " no_reflection");
	if (s->hollow) strcat(buf, " hollow");
	if (s->double_illuminate) strcat(buf, " double_illuminate");
	if (*buf)
		line(o, "flags%s", buf);
	const struct sc_photons *p = &s->photons;
	if (p->target || p->refraction || p->reflection || !p->collect ||
	    p->pass_through)
		line(o, "photons target %s spacing_mult %s refraction %s "
		     "reflection %s collect %s pass_through %s", on_off(p->target),
		     f1(p->spacing_mult), on_off(p->refraction),
		     on_off(p->reflection), on_off(p->collect),
		     on_off(p->pass_through));
}

static void dump_object(struct out *o, const struct sc_object *s)
{
	const struct sc_kind *k = sc_kind_of(s->kind);
	line(o, "object %s", k ? k->name : csg_name(s->kind));
	o->indent++;
	if (k)
		dump_shape(o, s);
	if (s->has_xf)
		xform_line(o, "xf", &s->xf);
	dump_flags(o, s);
	dump_texture(o, s->texture);
	if (s->interior)
		dump_interior(o, s->interior);
	if (s->kind >= OBJ_UNION) {
		line(o, "children %zu", s->u.csg.nchildren);
		for (size_t i = 0; i < s->u.csg.nchildren; i++)
			dump_object(o, s->u.csg.children[i]);
	}
	if (s->clip) {
		line(o, "clipped_by");
		o->indent++;
		dump_object(o, s->clip);
		o->indent--;
	}
	o->indent--;
}

/* ---------------------------------------------------------- camera, lights */

static void dump_camera(struct out *o, const struct sc_scene *s)
{
	const struct sc_camera *c = &s->camera;
	line(o, "camera %s%s", sc_camera_keyword(c->kind),
	     s->camera_given ? "" : " (default)");
	o->indent++;
	line(o, "location %s", v3s(c->location));
	line(o, "direction %s", v3s(c->direction));
	line(o, "right %s%s", v3s(c->right), c->right_given ? " (given)" : "");
	line(o, "up %s", v3s(c->up));
	line(o, "sky %s", v3s(c->sky));
	if (c->kind == CAM_SPHERICAL)
		line(o, "angle %s, %s", f1(c->h_angle), f1(c->v_angle));
	else if (c->kind == CAM_MESH)
		line(o, "rays %d distribution %d meshes %zu%s",
		     c->mesh->rays_per_pixel, c->mesh->distribution,
		     c->mesh->nmeshes, c->mesh->smooth ? " smooth" : "");
	else if (c->kind != CAM_PERSPECTIVE && c->kind != CAM_ORTHOGRAPHIC)
		line(o, "angle %s", f1(c->angle));
	if (c->normal)
		dump_normal(o, c->normal);
	if (c->aperture > 0)
		line(o, "aperture %s focal_point %s blur_samples %d, %d",
		     f1(c->aperture), v3s(c->focal_point),
		     c->blur_samples_min, c->blur_samples);
	o->indent--;
}

static const char *light_name(enum sc_light_kind k)
{
	static const char *const names[] = { "point", "spotlight", "cylinder",
					     "parallel" };
	return names[k];
}

static void dump_light(struct out *o, const struct sc_light *l)
{
	line(o, "light %s", light_name(l->kind));
	o->indent++;
	line(o, "location %s colour %s", v3s(l->location), cs(l->colour));
	if (l->kind != LIGHT_POINT)
		line(o, "point_at %s", v3s(l->point_at));
	if (l->kind == LIGHT_SPOT || l->kind == LIGHT_CYLINDER)
		line(o, "radius %s falloff %s tightness %s", f1(l->radius),
		     f1(l->falloff), f1(l->tightness));
	if (l->area_size1)
		line(o, "area_light %s %s %d %d adaptive %d%s%s%s",
		     v3s(l->area_axis1), v3s(l->area_axis2), l->area_size1,
		     l->area_size2, l->adaptive, l->jitter ? " jitter" : "",
		     l->circular ? " circular" : "", l->orient ? " orient" : "");
	if (l->fade_distance != 0 || l->fade_power != 0)
		line(o, "fade_distance %s fade_power %s", f1(l->fade_distance),
		     f1(l->fade_power));
	if (l->shadowless)
		line(o, "shadowless");
	if (!l->photons_refraction || !l->photons_reflection)
		line(o, "photons refraction %s reflection %s",
		     on_off(l->photons_refraction), on_off(l->photons_reflection));
	if (l->looks_like) {
		line(o, "looks_like");
		o->indent++;
		dump_object(o, l->looks_like);
		o->indent--;
	}
	if (l->projected_through) {
		line(o, "projected_through");
		o->indent++;
		dump_object(o, l->projected_through);
		o->indent--;
	}
	o->indent--;
}

/* ---------------------------------------------------------------- globals */

static void dump_global(struct out *o, const struct sc_scene *s)
{
	const struct sc_global *g = &s->global;
	line(o, "version %s clock %s", f1(s->version), f1(s->clock));
	line(o, "background %s", cs(s->background));
	line(o, "global assumed_gamma %s max_trace_level %d adc_bailout %s "
	     "ambient_light %s spectral_samples %d", f1(g->assumed_gamma),
	     g->max_trace_level, f1(g->adc_bailout), cs(g->ambient_light),
	     g->spectral_samples);
	if (g->gamma_none)
		line(o, "gamma none (#version %s without assumed_gamma)",
		     f1(s->version));
	const struct sc_caustics *k = &g->caustics;
	char kernel[48] = "";
	if (k->fixed_kernel)
		snprintf(kernel, sizeof kernel, " fixed_kernel %s",
			 f1(k->fixed_radius));
	line(o, "caustics %s density %s max_depth %d max_rays %s min_power "
	     "%s%s negative_shadows %s", on_off(k->enabled), f1(k->density),
	     k->max_depth, f1(k->max_rays), f1(k->min_power), kernel,
	     on_off(k->shadow_rays_negative));
	if (g->photons_given)
		line(o, "photons spacing %s count %ld", f1(k->photon_spacing),
		     k->photon_count);
}

static void dump_fog(struct out *o, const struct sc_fog *f)
{
	line(o, "fog %s distance %s colour %s",
	     f->kind == FOG_GROUND ? "ground" : "constant",
	     f1(f->distance), cs(f->colour));
	o->indent++;
	if (f->kind == FOG_GROUND)
		line(o, "offset %s alt %s up %s", f1(f->offset),
		     f1(f->alt), v3s(f->up));
	if (v3_max_abs(f->turbulence) > 0)
		line(o, "turbulence %s depth %s octaves %d omega %s "
		     "lambda %s", v3s(f->turbulence),
		     f1(f->turb_depth), f->octaves, f1(f->omega),
		     f1(f->lambda));
	o->indent--;
}

/* The sky, the fogs and the rainbows, only when the scene has them (dumps
 * of scenes without stay as they were). */
static void dump_atmosphere(struct out *o, const struct sc_scene *s)
{
	if (s->sky) {
		line(o, "sky_sphere pigments %zu emission %s",
		     s->sky->npigments, cs(s->sky->emission));
		o->indent++;
		xform_line(o, "transform", &s->sky->xf);
		for (size_t i = 0; i < s->sky->npigments; i++)
			dump_pigment(o, s->sky->pigments[i]);
		o->indent--;
	}
	for (size_t i = 0; i < s->nfogs; i++)
		dump_fog(o, &s->fogs[i]);
	for (size_t i = 0; i < s->nrainbows; i++) {
		const struct sc_rainbow *r = &s->rainbows[i];
		line(o, "rainbow angle %s width %s distance %s jitter %s",
		     f1(r->angle), f1(r->width), f1(r->distance), f1(r->jitter));
		o->indent++;
		line(o, "direction %s up %s right %s", v3s(r->direction),
		     v3s(r->up), v3s(r->right));
		line(o, "arc_angle %s%s falloff_angle %s", f1(r->arc_angle),
		     r->arc_given ? "" : " (default)", f1(r->falloff_angle));
		for (size_t k = 0; k < r->nmap; k++)
			line(o, "map %s %s", f1(r->map[k].value),
			     cs(r->map[k].colour));
		o->indent--;
	}
}

void sc_scene_dump(FILE *f, const struct sc_scene *s)
{
	struct out o = { f, 0 };
	dump_global(&o, s);
	dump_atmosphere(&o, s);
	dump_camera(&o, s);
	line(&o, "lights %zu", s->nlights);
	for (size_t i = 0; i < s->nlights; i++)
		dump_light(&o, &s->lights[i]);
	line(&o, "objects %zu", s->nobjects);
	for (size_t i = 0; i < s->nobjects; i++)
		dump_object(&o, s->objects[i]);
}

void sc_scene_dump_exact(FILE *f, const struct sc_scene *s, bool camera)
{
	struct out o = { f, 0 };
	exact = true;
	for (size_t i = 0; i < s->nfogs; i++)
		dump_fog(&o, &s->fogs[i]);
	if (camera)
		dump_camera(&o, s);
	for (size_t i = 0; i < s->nlights; i++)
		dump_light(&o, &s->lights[i]);
	for (size_t i = 0; i < s->nobjects; i++)
		dump_object(&o, s->objects[i]);
	exact = false;
}
