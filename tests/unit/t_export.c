/*
 * t_export: the POV-Ray export, from scenes built by hand.  The laws: the
 * matrices written read back (through xf_from_pov_matrix, POV-Ray's
 * convention) as the transforms they came from; a pattern's matrix composed
 * with its object's gives the pattern's transform; the camera's right
 * vector is written as given; glass becomes POV-Ray's dispersion model
 * through the glass curve's ends; the function normal that stands for
 * cosine_waves, evaluated the way POV-Ray evaluates it, bends the normal as
 * cscene does; the photon spacing gives the scene's density; the text is
 * the same bytes every time; a failed write leaves no file.  When povray is
 * installed, a scene with every kind of object, light and texture feature
 * must render in it without error.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "base/alloc.h"
#include "base/diag.h"
#include "base/xform.h"
#include "cli/export_pov.h"
#include "render/pattern.h"
#include "scene/scene.h"
#include "spectral/optics.h"

//////////////////////////// Building scenes ////////////////////////////

static const struct rgbft WHITE = { 1, 1, 1, 0, 0 };
static const struct rgbft GLASS = { 1, 1, 1, 0, 0.95 };

static struct sc_texture *texture_new(struct sc_scene *s, struct rgbft colour)
{
	struct sc_texture *t = sc_texture_new_default(s);
	t->pigment->colour = colour;
	return t;
}

static struct sc_object *object_new(struct sc_scene *s, enum sc_object_kind kind)
{
	struct sc_object *o = ARENA_NEW(&s->arena, struct sc_object);
	o->kind = kind;
	o->xf = xf_identity();
	o->texture = texture_new(s, WHITE);
	o->photons.spacing_mult = 1;
	o->photons.collect = true;
	return o;
}

static void set_xf(struct sc_object *o, struct xform x)
{
	o->xf = x;
	o->has_xf = true;
}

static void scene_begin(struct sc_scene *s)
{
	sc_scene_init(s);
	s->camera.location = v3(0, 1, -6);
	s->camera.right_given = true;
	s->camera_given = true;
}

static void add_object(struct sc_scene *s, struct sc_object *o)
{
	s->objects = cs_realloc(s->objects, (s->nobjects + 1) * sizeof *s->objects);
	s->objects[s->nobjects++] = o;
}

static struct sc_light *add_light(struct sc_scene *s, enum sc_light_kind kind,
				  struct vec3 at)
{
	s->lights = cs_realloc(s->lights, (s->nlights + 1) * sizeof *s->lights);
	struct sc_light *l = &s->lights[s->nlights++];
	*l = sc_light_default();
	l->kind = kind;
	l->location = at;
	return l;
}

static void scene_end(struct sc_scene *s)
{
	sc_scene_fini(s);
}

static struct sc_object *sphere_new(struct sc_scene *s, struct vec3 c, cs_real r)
{
	struct sc_object *o = object_new(s, OBJ_SPHERE);
	o->u.sphere.centre = c;
	o->u.sphere.radius = r;
	return o;
}

static struct sc_interior *interior_new(struct sc_scene *s, cs_real ior)
{
	struct sc_interior *in = ARENA_NEW(&s->arena, struct sc_interior);
	*in = sc_interior_default();
	in->ior = ior;
	return in;
}

/* Rotation, non-uniform scale and translation: no entry is special. */
static struct xform some_xform(void)
{
	struct xform sc;
	assert_true(xf_scale(v3(1.5, 0.75, 2), &sc));
	struct xform x = xf_then(sc, xf_rotate(v3(20, -35, 50)));
	return xf_then(x, xf_translate(v3(0.3, -1.25, 4)));
}

//////////////////////////// Reading the text ////////////////////////////

/* The export as a malloc'd string. */
static char *export_text(const struct sc_scene *s, int width, int height)
{
	struct render_options ro;
	memset(&ro, 0, sizeof ro);
	ro.width = width;
	ro.height = height;
	char *text = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&text, &n);
	assert_non_null(f);
	assert_true(export_pov_print(f, s, &ro));
	assert_int_equal(fclose(f), 0);
	return text;
}

/* Reads n numbers after the first occurrence of word at or after from that
 * is followed by numbers (so not the same word in a comment), skipping '<',
 * ',', '>' and white space.  Returns the end. */
static const char *read_numbers(const char *from, const char *word, double *v,
				int n)
{
	for (const char *at = strstr(from, word); at; at = strstr(at + 1, word)) {
		const char *q = at + strlen(word);
		int i;
		for (i = 0; i < n; i++) {
			q += strspn(q, " \t\n<,>");
			char *end;
			v[i] = strtod(q, &end);
			if (end == q)
				break;
			q = end;
		}
		if (i == n)
			return q;
	}
	fail_msg("no '%s' followed by %d numbers", word, n);
	return NULL;
}

static struct xform read_matrix(const char **at)
{
	double v[12];
	*at = read_numbers(*at, "matrix <", v, 12);
	struct xform x;
	assert_true(xf_from_pov_matrix(v, &x));
	return x;
}

static void assert_mat_near(const struct mat34 *a, const struct mat34 *b,
			    double tol)
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 4; j++)
			if (fabs(a->m[i][j] - b->m[i][j]) > tol)
				fail_msg("m[%d][%d]: %.17g vs %.17g", i, j,
					 a->m[i][j], b->m[i][j]);
}

//////////////////////////// Transforms ////////////////////////////

/* The object's matrix reads back as its transform, to the last bit. */
static void t_matrix_reads_back_exactly(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *o = sphere_new(&s, v3(0, 0, 0), 1);
	set_xf(o, some_xform());
	o->texture->xf = o->xf;
	add_object(&s, o);
	char *text = export_text(&s, 32, 24);
	const char *at = strstr(text, "sphere {");
	struct xform back = read_matrix(&at);
	assert_memory_equal(&back.fwd, &o->xf.fwd, sizeof back.fwd);
	free(text);
	scene_end(&s);
}

/* The pigment's matrix, composed with the texture's and the object's as
 * POV-Ray does, is the pattern's transform; the texture's and the object's
 * are the texture's. */
static void t_matrices_compose_as_in_pov(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *o = sphere_new(&s, v3(0, 0, 0), 1);
	set_xf(o, some_xform());
	struct xform tex_own, pig_own;
	assert_true(xf_scale(v3(0.25, 0.5, 0.25), &tex_own));
	assert_true(xf_scale(v3(3, 3, 3), &pig_own));
	o->texture->xf = xf_then(xf_rotate(v3(0, 45, 0)), xf_then(tex_own, o->xf));
	struct sc_pigment *pig = o->texture->pigment;
	pig->pattern = sc_pattern_default(PAT_CHECKER);
	pig->pattern.xf = xf_then(pig_own, o->texture->xf);
	add_object(&s, o);
	char *text = export_text(&s, 32, 24);
	const char *at = strstr(text, "pigment {");
	struct xform in_pigment = read_matrix(&at);
	struct xform in_texture = read_matrix(&at);
	struct xform in_object = read_matrix(&at);
	struct xform tex = xf_then(in_texture, in_object);
	struct xform pat = xf_then(in_pigment, tex);
	assert_mat_near(&tex.fwd, &o->texture->xf.fwd, 1e-12);
	assert_mat_near(&pat.fwd, &pig->pattern.xf.fwd, 1e-12);
	free(text);
	scene_end(&s);
}

/* A texture and pattern that only moved with their object get no matrix
 * of their own. */
static void t_pattern_moving_with_object_has_no_matrix(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *o = sphere_new(&s, v3(0, 0, 0), 1);
	set_xf(o, some_xform());
	o->texture->xf = o->xf;
	o->texture->pigment->pattern = sc_pattern_default(PAT_BOZO);
	o->texture->pigment->pattern.xf = o->xf;
	add_object(&s, o);
	char *text = export_text(&s, 32, 24);
	const char *first = strstr(text, "matrix <");
	assert_non_null(first);
	assert_true(first > strstr(text, "finish {"));
	assert_null(strstr(first + 1, "matrix <"));
	free(text);
	scene_end(&s);
}

//////////////////////////// Camera ////////////////////////////

/* right is written as it is, given or not: POV-Ray 3.7 does not fit it
 * to the image aspect (Debian's 3.7.0.10 renders a sphere 3 times wider
 * than high at 200 x 50 with the default right), and neither does cscene. */
static void t_camera_right_as_given(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	s.camera.up = v3(0, 2, 0);
	s.camera.right = v3(-1.33, 0, 0);
	for (int given = 0; given < 2; given++) {
		s.camera.right_given = given;
		char *text = export_text(&s, 400, 100);
		double r[3];
		read_numbers(strstr(text, "camera {"), "right", r, 3);
		assert_true(r[0] == -1.33 && r[1] == 0 && r[2] == 0);
		free(text);
	}
	scene_end(&s);
}

//////////////////////////// Glass ////////////////////////////

/* POV-Ray's n(lambda) = ior * dispersion^(-(lambda - 555) / 350) must meet
 * the glass curve at 555 nm and span its ratio from 380 to 730 nm. */
static void t_glass_becomes_pov_dispersion(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *o = sphere_new(&s, v3(0, 0, 0), 1);
	o->interior = interior_new(&s, 1);
	o->interior->glass.kind = GLASS_ND_ABBE;
	o->interior->glass.nd = 1.635;
	o->interior->glass.abbe = 57.7;
	o->texture->pigment->colour = GLASS;
	add_object(&s, o);
	char *text = export_text(&s, 32, 24);
	double ior, disp;
	const char *at = strstr(text, "interior {");
	read_numbers(at, "ior", &ior, 1);
	read_numbers(at, "dispersion", &disp, 1);
	cs_real n380 = optics_ior_at(o->interior, 380);
	cs_real n730 = optics_ior_at(o->interior, 730);
	assert_true(fabs(ior - optics_ior_at(o->interior, 555)) < 1e-15);
	cs_real pov380 = ior * pow(disp, (555.0 - 380) / 350);
	cs_real pov730 = ior * pow(disp, (555.0 - 730) / 350);
	assert_true(fabs(pov380 / pov730 - n380 / n730) < 1e-14);
	assert_true(disp > 1.01 && disp < 1.05);
	free(text);
	scene_end(&s);
}

/* POV-Ray's own ior and dispersion pass through unchanged. */
static void t_pov_dispersion_passes_through(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *o = sphere_new(&s, v3(0, 0, 0), 1);
	o->interior = interior_new(&s, 1.45);
	o->interior->dispersion = 1.0125;
	add_object(&s, o);
	char *text = export_text(&s, 32, 24);
	double ior, disp;
	const char *at = strstr(text, "interior {");
	read_numbers(at, "ior", &ior, 1);
	read_numbers(at, "dispersion", &disp, 1);
	assert_true(ior == 1.45 && disp == 1.0125);
	free(text);
	scene_end(&s);
}

//////////////////////////// cosine_waves ////////////////////////////

/* The exported function: bias + sum a cos(kx x + ky y + kz z + phase). */
struct pov_function {
	double bias, wave[16][5];
	int nwaves;
	double amount, accuracy;
};

static void read_function_normal(const char *text, struct pov_function *fn)
{
	const char *at = strstr(text, "normal {");
	assert_non_null(at);
	at = strstr(at, "function {");
	assert_non_null(at);
	at += strlen("function {");
	fn->bias = strtod(at, (char **)&at);
	fn->nwaves = 0;
	for (;;) {
		at += strspn(at, " \t\n");
		if (*at != '+')
			break;
		double *w = fn->wave[fn->nwaves++];
		int got = sscanf(at, "+ (%lf)*cos((%lf)*x + (%lf)*y + (%lf)*z + (%lf))",
				 &w[0], &w[1], &w[2], &w[3], &w[4]);
		assert_int_equal(got, 5);
		at = strchr(at, '\n');
	}
	assert_true(*at == '}');
	fn->amount = strtod(at + 1, (char **)&at);
	read_numbers(at, "accuracy", &fn->accuracy, 1);
}

static double eval_function(const struct pov_function *fn, struct vec3 p)
{
	double f = fn->bias;
	for (int i = 0; i < fn->nwaves; i++) {
		const double *w = fn->wave[i];
		f += w[0] * cos(w[1] * p.x + w[2] * p.y + w[3] * p.z + w[4]);
	}
	return f;
}

/* POV-Ray 3.7's Perturb_Normal for a pattern without a normal of its own,
 * with Warp_Normal and UnWarp_Normal around it (normal.cpp, warp.cpp). */
static struct vec3 pov_perturb(const struct pov_function *fn,
			       const struct xform *pat, struct vec3 world_p,
			       struct vec3 n)
{
	static const struct vec3 pyramid[4] = {
		{ 0.942809042, -0.333333333, 0.0 },
		{ -0.471404521, -0.333333333, 0.816496581 },
		{ -0.471404521, -0.333333333, -0.816496581 },
		{ 0.0, 1.0, 0.0 },
	};
	struct xform to_pattern = xf_inverse(*pat);
	struct vec3 tp = xf_point(&pat->inv, world_p);
	struct vec3 np = v3_normalize(xf_normal(&to_pattern, v3_normalize(n)));
	double amount = fn->amount * -5.0 * 0.02 / fn->accuracy;
	for (int i = 0; i < 4; i++) {
		double v = eval_function(fn, v3_madd(tp, pyramid[i], fn->accuracy));
		np = v3_madd(np, pyramid[i], v * amount);
	}
	return v3_normalize(xf_normal(pat, v3_normalize(np)));
}

/* On a plane, the function normal POV-Ray computes tilts the normal as
 * cscene's cosine_waves does, to a small part of the tilt. */
static void t_cosine_normal_bends_like_cscene(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *o = object_new(&s, OBJ_PLANE);
	o->u.plane.normal = v3(0, 1, 0);
	struct sc_normal *nrm = ARENA_NEW(&s.arena, struct sc_normal);
	nrm->pattern = sc_pattern_default(PAT_COSINE_WAVES);
	struct sc_cosine_wave waves[3] = {
		{ v3_normalize(v3(1, 0, 0.3)), 0.02, 0.7, 0.4 },
		{ v3_normalize(v3(-0.2, 0, 1)), 0.015, 0.45, 2.0 },
		{ v3_normalize(v3(0.7, 0, -0.7)), 0.01, 0.31, -1.0 },
	};
	nrm->pattern.waves = waves;
	nrm->pattern.nwaves = 3;
	struct xform sc;
	assert_true(xf_scale(v3(2, 2, 2), &sc));
	nrm->pattern.xf = xf_then(xf_then(sc, xf_rotate(v3(0, 30, 0))),
				  xf_translate(v3(1, 0, 2)));
	nrm->amount = 0.5;
	nrm->bump_size = 1.5;
	o->texture->normal = nrm;
	add_object(&s, o);
	char *text = export_text(&s, 32, 24);
	struct pov_function fn;
	read_function_normal(text, &fn);
	assert_int_equal(fn.nwaves, 3);
	struct vec3 n = v3(0, 1, 0);
	double worst = 0, largest_tilt = 0;
	for (int i = 0; i < 200; i++) {
		struct vec3 p = v3(0.037 * i - 3, 0, 0.061 * ((i * 7) % 200) - 5);
		struct vec3 ours = pattern_perturb_normal(nrm, p, n);
		struct vec3 theirs = pov_perturb(&fn, &nrm->pattern.xf, p, n);
		worst = fmax(worst, v3_length(v3_sub(ours, theirs)));
		largest_tilt = fmax(largest_tilt, v3_length(v3_sub(ours, n)));
	}
	assert_true(largest_tilt > 0.05);
	if (worst > 2e-3 * largest_tilt)
		fail_msg("POV-Ray's normal is off by %g for tilts up to %g",
			 worst, largest_tilt);
	assert_non_null(strstr(text, "approximate"));
	free(text);
	scene_end(&s);
}

/* The pigment function is cscene's value itself. */
static void t_cosine_pigment_is_exact(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *o = sphere_new(&s, v3(0, 0, 0), 1);
	struct sc_pigment *pig = o->texture->pigment;
	pig->pattern = sc_pattern_default(PAT_COSINE_WAVES);
	struct sc_cosine_wave waves[2] = {
		{ v3(1, 0, 0), 0.3, 0.5, 0.1 },
		{ v3(0, 0.6, 0.8), -0.1, 1.5, 0 },
	};
	pig->pattern.waves = waves;
	pig->pattern.nwaves = 2;
	add_object(&s, o);
	char *text = export_text(&s, 32, 24);
	const char *at = strstr(strstr(text, "pigment {"), "function {");
	assert_non_null(at);
	struct pov_function fn;
	at += strlen("function {");
	fn.bias = strtod(at, (char **)&at);
	fn.nwaves = 0;
	while (*(at += strspn(at, " \t\n")) == '+') {
		double *w = fn.wave[fn.nwaves++];
		assert_int_equal(sscanf(at, "+ (%lf)*cos((%lf)*x + (%lf)*y + (%lf)*z + (%lf))",
					&w[0], &w[1], &w[2], &w[3], &w[4]), 5);
		at = strchr(at, '\n');
	}
	for (int i = 0; i < 50; i++) {
		struct vec3 p = v3(0.13 * i, -0.07 * i, 0.5);
		cs_real h = pattern_cosine_height(&pig->pattern, p);
		assert_true(fabs(eval_function(&fn, p) - 0.5 * (1 + h / 0.4)) < 1e-14);
	}
	free(text);
	scene_end(&s);
}

//////////////////////////// Photons ////////////////////////////

/* One point light at distance d from a glass sphere: the spacing gives D
 * rays per steradian, POV-Ray's angular step being spacing / d. */
static void t_photon_spacing_gives_density(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *o = sphere_new(&s, v3(1, 2, 3), 0.5);
	o->interior = interior_new(&s, 1.5);
	o->texture->pigment->colour = GLASS;
	add_object(&s, o);
	add_light(&s, LIGHT_POINT, v3(1, 12, 3));
	s.global.caustics.density = 40000;
	char *text = export_text(&s, 32, 24);
	double spacing;
	read_numbers(strstr(text, "global_settings"), "spacing", &spacing, 1);
	double step = spacing / 10;
	assert_true(fabs(1 / (step * step) - 40000) < 40000 * 1e-12);
	assert_non_null(strstr(text, "target"));
	assert_non_null(strstr(text, "photons { refraction on reflection on }"));
	free(text);
	scene_end(&s);
}

/* A density POV-Ray could not shoot is widened: the photons through the
 * sphere's cross-section, pi r^2 / spacing^2, stay under two million, and
 * not far under (the bounds are a box around the sphere, r^2 at most 3x). */
static void t_photon_spacing_is_capped(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *o = sphere_new(&s, v3(0, 0, 0), 0.5);
	o->interior = interior_new(&s, 1.5);
	o->texture->pigment->colour = GLASS;
	add_object(&s, o);
	add_light(&s, LIGHT_CYLINDER, v3(0, 0, -5))->point_at = v3(0, 0, 0);
	s.global.caustics.density = 1e12;
	char *text = export_text(&s, 32, 24);
	double spacing;
	read_numbers(strstr(text, "global_settings"), "spacing", &spacing, 1);
	double photons = 3.14159265358979 * 0.25 / (spacing * spacing);
	assert_true(photons <= 2e6 && photons >= 2e6 / 3.01);
	assert_non_null(strstr(text, "widened"));
	free(text);
	scene_end(&s);
}

/* No caster, or caustics off: no photons anywhere. */
static void t_no_casters_no_photons(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	add_object(&s, sphere_new(&s, v3(0, 0, 0), 1));
	add_light(&s, LIGHT_POINT, v3(0, 5, 0));
	char *text = export_text(&s, 32, 24);
	assert_null(strstr(text, "photons"));
	free(text);

	struct sc_object *glass = sphere_new(&s, v3(2, 0, 0), 1);
	glass->interior = interior_new(&s, 1.5);
	glass->texture->pigment->colour = GLASS;
	add_object(&s, glass);
	s.global.caustics.enabled = false;
	text = export_text(&s, 32, 24);
	assert_null(strstr(text, "photons"));
	free(text);
	scene_end(&s);
}

/* A union is not aimed at: its glass child is. */
static void t_union_targets_its_caster_child(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *u = object_new(&s, OBJ_UNION);
	struct sc_object *floor = object_new(&s, OBJ_BOX);
	floor->u.box.corner1 = v3(-5, -1, -5);
	floor->u.box.corner2 = v3(5, 0, 5);
	struct sc_object *glass = sphere_new(&s, v3(0, 1, 0), 1);
	glass->interior = interior_new(&s, 1.5);
	glass->texture->pigment->colour = GLASS;
	struct sc_object *kids[2] = { floor, glass };
	u->u.csg.children = kids;
	u->u.csg.nchildren = 2;
	add_object(&s, u);
	add_light(&s, LIGHT_POINT, v3(0, 5, 0));
	char *text = export_text(&s, 32, 24);
	const char *target = strstr(text, "target");
	assert_non_null(target);
	assert_null(strstr(target + 1, "target"));
	assert_true(target > strstr(text, "sphere {"));
	free(text);
	scene_end(&s);
}

/* As in the light pass: once any object is a photons target, only
 * targets cast caustics, and a glass that is not one gets no photons. */
static void t_explicit_targets_rule(void **state)
{
	(void)state;
	struct sc_scene s;
	scene_begin(&s);
	struct sc_object *glass = sphere_new(&s, v3(0, 1, 0), 1);
	glass->interior = interior_new(&s, 1.5);
	glass->texture->pigment->colour = GLASS;
	add_object(&s, glass);
	struct sc_object *chosen = object_new(&s, OBJ_BOX);
	chosen->u.box.corner2 = v3(1, 1, 1);
	chosen->photons.target = true;
	chosen->photons.spacing_mult = 0.25;
	add_object(&s, chosen);
	add_light(&s, LIGHT_POINT, v3(0, 5, 0));
	char *text = export_text(&s, 32, 24);
	const char *target = strstr(text, "target");
	assert_non_null(target);
	assert_true(target > strstr(text, "box {"));
	double mult;
	read_numbers(target, "target", &mult, 1);
	assert_true(mult == 0.25);
	free(text);
	scene_end(&s);
}

//////////////////////////// Output ////////////////////////////

static void build_everything(struct sc_scene *s);

static void t_same_scene_same_bytes(void **state)
{
	(void)state;
	struct sc_scene s;
	build_everything(&s);
	char *a = export_text(&s, 64, 48), *b = export_text(&s, 64, 48);
	assert_string_equal(a, b);
	free(a);
	free(b);
	scene_end(&s);
}

static char *temp_dir(void)
{
	const char *tmp = getenv("TEST_TMP");
	char *dir = cs_malloc(512);
	snprintf(dir, 512, "%s/t_export.XXXXXX", tmp && *tmp ? tmp : "/tmp");
	assert_non_null(mkdtemp(dir));
	return dir;
}

static char *read_all(const char *path)
{
	FILE *f = fopen(path, "rb");
	assert_non_null(f);
	char *buf = cs_malloc(1 << 20);
	size_t n = fread(buf, 1, (1 << 20) - 1, f);
	buf[n] = '\0';
	fclose(f);
	return buf;
}

/* The file holds the printed text; a write that cannot happen reports the
 * path and leaves nothing behind. */
static void t_write_is_whole_or_nothing(void **state)
{
	(void)state;
	struct sc_scene s;
	build_everything(&s);
	struct render_options ro;
	memset(&ro, 0, sizeof ro);
	ro.width = 64;
	ro.height = 48;
	char *dir = temp_dir(), path[600];
	snprintf(path, sizeof path, "%s/out.pov", dir);
	assert_true(export_pov_write(&s, path, &ro));
	char *file = read_all(path), *text = export_text(&s, 64, 48);
	assert_string_equal(file, text);
	free(text);
	cs_free(file);
	unlink(path);

	char missing[700], err[700];
	snprintf(missing, sizeof missing, "%s/no/such/out.pov", dir);
	snprintf(err, sizeof err, "%s/err", dir);
	FILE *log = fopen(err, "w+");
	diag_set_stream(log);
	assert_false(export_pov_write(&s, missing, &ro));
	diag_set_stream(stderr);
	fclose(log);
	char *msg = read_all(err);
	char want[800];
	snprintf(want, sizeof want, "cscene: error: cannot write '%s': ", missing);
	assert_true(strncmp(msg, want, strlen(want)) == 0);
	cs_free(msg);
	struct stat st;
	assert_true(stat(missing, &st) != 0);
	unlink(err);
	rmdir(dir);
	cs_free(dir);
	diag_reset();
	scene_end(&s);
}

//////////////////////////// In POV-Ray ////////////////////////////

static struct sc_object *leaf(struct sc_scene *s, enum sc_object_kind kind,
			      struct vec3 at)
{
	struct sc_object *o = object_new(s, kind);
	set_xf(o, xf_then(xf_rotate(v3(10, 20, 0)), xf_translate(at)));
	return o;
}

static struct vec2 *vec2s(struct arena *a, const double *v, size_t n)
{
	struct vec2 *out = ARENA_ARRAY(a, struct vec2, n);
	for (size_t i = 0; i < n; i++)
		out[i] = (struct vec2){ v[2 * i], v[2 * i + 1] };
	return out;
}

static void add_simple_shapes(struct sc_scene *s)
{
	struct sc_object *o = leaf(s, OBJ_BOX, v3(-3, 0, 0));
	o->u.box.corner1 = v3(-0.5, -0.5, -0.5);
	o->u.box.corner2 = v3(0.5, 0.5, 0.5);
	add_object(s, o);
	o = leaf(s, OBJ_CYLINDER, v3(-2, 0, 0));
	o->u.cylinder.cap = v3(0, 1, 0);
	o->u.cylinder.radius = 0.3;
	o->u.cylinder.open = true;
	add_object(s, o);
	o = leaf(s, OBJ_CONE, v3(-1, 0, 0));
	o->u.cone.cap = v3(0, 1, 0);
	o->u.cone.base_radius = 0.4;
	o->u.cone.cap_radius = 0.1;
	add_object(s, o);
	o = leaf(s, OBJ_DISC, v3(0, 2, 0));
	o->u.disc.normal = v3(0, 0, -1);
	o->u.disc.radius = 0.5;
	o->u.disc.hole_radius = 0.2;
	add_object(s, o);
	o = leaf(s, OBJ_TORUS, v3(1, 0, 0));
	o->u.torus.major = 0.4;
	o->u.torus.minor = 0.1;
	add_object(s, o);
	o = leaf(s, OBJ_PLANE, v3(0, -1, 0));
	o->u.plane.normal = v3(0, 1, 0);
	o->texture->pigment->pattern = sc_pattern_default(PAT_CHECKER);
	add_object(s, o);
}

static void add_flat_shapes(struct sc_scene *s)
{
	struct sc_object *o = leaf(s, OBJ_TRIANGLE, v3(2, 0, 0));
	o->u.triangle.v[1] = v3(0.5, 0, 0);
	o->u.triangle.v[2] = v3(0, 0.5, 0);
	add_object(s, o);
	o = leaf(s, OBJ_TRIANGLE, v3(2, 1, 0));
	o->u.triangle.v[1] = v3(0.5, 0, 0);
	o->u.triangle.v[2] = v3(0, 0.5, 0);
	o->u.triangle.smooth = true;
	for (int i = 0; i < 3; i++)
		o->u.triangle.n[i] = v3_normalize(v3(0.1 * i, 0, -1));
	add_object(s, o);
	o = leaf(s, OBJ_POLYGON, v3(3, 0, 0));
	static const struct vec3 square[5] = {
		{ 0, 0, 0 }, { 0.5, 0, 0 }, { 0.5, 0.5, 0 }, { 0, 0.5, 0 }, { 0, 0, 0 },
	};
	o->u.polygon.points = (struct vec3 *)square;
	o->u.polygon.npoints = 5;
	add_object(s, o);
}

static void add_swept_shapes(struct sc_scene *s)
{
	static const double closed[] = { 0, 0, 0.5, 0, 0.25, 0.4, 0, 0 };
	struct sc_object *o = leaf(s, OBJ_PRISM, v3(-3, 1.5, 0));
	o->u.prism.h1 = 0;
	o->u.prism.h2 = 0.5;
	o->u.prism.points = vec2s(&s->arena, closed, 4);
	o->u.prism.npoints = 4;
	add_object(s, o);
	o = leaf(s, OBJ_PRISM, v3(-2, 1.5, 0));
	o->u.prism.conic_sweep = true;
	o->u.prism.h1 = 0.2;
	o->u.prism.h2 = 1;
	o->u.prism.open = true;
	o->u.prism.points = vec2s(&s->arena, closed, 4);
	o->u.prism.npoints = 4;
	add_object(s, o);
	static const double profile[] = { 0.1, 0, 0.4, 0.2, 0.3, 0.5, 0.35, 0.8, 0.1, 1 };
	o = leaf(s, OBJ_LATHE, v3(-1, 1.5, 0));
	o->u.profile.spline = SPLINE_CUBIC;
	o->u.profile.points = vec2s(&s->arena, profile, 5);
	o->u.profile.npoints = 5;
	add_object(s, o);
	o = leaf(s, OBJ_SOR, v3(0, 1.5, 0));
	o->u.profile.points = vec2s(&s->arena, profile, 5);
	o->u.profile.npoints = 5;
	o->u.profile.open = true;
	add_object(s, o);
}

static void add_mesh(struct sc_scene *s)
{
	struct sc_object *o = leaf(s, OBJ_MESH, v3(1, 1.5, 0));
	struct sc_mesh *m = &o->u.mesh;
	static const struct vec3 v[4] = {
		{ 0, 0, 0 }, { 0.5, 0, 0 }, { 0, 0.5, 0 }, { 0, 0, 0.5 },
	};
	static const uint32_t faces[4][3] = {
		{ 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 },
	};
	static const int32_t face_tex[4] = { 0, -1, 1, -1 };
	m->vertices = (struct vec3 *)v;
	m->nvertices = 4;
	static const struct vec3 normals[4] = {
		{ 0, 0, -1 }, { 1, 0, -1 }, { 0, 1, -1 }, { 0.5, 0.5, 1 },
	};
	m->normals = (struct vec3 *)normals;
	m->nnormals = 4;
	m->faces = (uint32_t(*)[3])faces;
	m->face_normals = (uint32_t(*)[3])faces;
	m->nfaces = 4;
	m->textures = ARENA_ARRAY(&s->arena, struct sc_texture *, 2);
	m->textures[0] = texture_new(s, (struct rgbft){ 1, 0, 0, 0, 0 });
	m->textures[1] = texture_new(s, (struct rgbft){ 0, 0, 1, 0, 0 });
	m->textures[1]->pigment->pattern = sc_pattern_default(PAT_GRADIENT);
	m->textures[1]->pigment->pattern.xf = o->xf;
	m->ntextures = 2;
	m->face_texture = (int32_t *)face_tex;
	m->has_inside_vector = true;
	m->inside_vector = v3(0, 0, 1);
	add_object(s, o);
}

static struct sc_object *csg_of(struct sc_scene *s, enum sc_object_kind kind,
				struct vec3 at)
{
	struct sc_object *o = object_new(s, kind);
	struct sc_object **kids = ARENA_ARRAY(&s->arena, struct sc_object *, 2);
	kids[0] = sphere_new(s, at, 0.4);
	kids[1] = sphere_new(s, v3_add(at, v3(0.3, 0, 0)), 0.3);
	kids[1]->inverse = kind == OBJ_INTERSECTION;
	o->u.csg.children = kids;
	o->u.csg.nchildren = 2;
	return o;
}

static void add_csg(struct sc_scene *s)
{
	add_object(s, csg_of(s, OBJ_UNION, v3(-3, 3, 0)));
	struct sc_object *m = csg_of(s, OBJ_MERGE, v3(-2, 3, 0));
	for (int i = 0; i < 2; i++) {
		m->u.csg.children[i]->interior = interior_new(s, 1.5);
		m->u.csg.children[i]->texture->pigment->colour = GLASS;
	}
	add_object(s, m);
	add_object(s, csg_of(s, OBJ_INTERSECTION, v3(-1, 3, 0)));
	struct sc_object *d = csg_of(s, OBJ_DIFFERENCE, v3(0, 3, 0));
	d->u.csg.children[1]->no_shadow = true;
	/* a CSG inside a CSG */
	struct sc_object *outer = object_new(s, OBJ_UNION);
	struct sc_object **kids = ARENA_ARRAY(&s->arena, struct sc_object *, 2);
	kids[0] = d;
	kids[1] = sphere_new(s, v3(1, 3, 0), 0.2);
	outer->u.csg.children = kids;
	outer->u.csg.nchildren = 2;
	add_object(s, outer);
}

/* One sphere per pattern kind, as pigment and as normal. */
static void add_patterns(struct sc_scene *s)
{
	for (int k = PAT_CHECKER; k <= PAT_COSINE_WAVES; k++) {
		struct sc_object *o = sphere_new(s, v3(-3 + 0.35 * (k - 1), -0.5, -1), 0.15);
		struct sc_pigment *pig = o->texture->pigment;
		pig->pattern = sc_pattern_default((enum sc_pattern_kind)k);
		pig->pattern.wave_type = (k % 6);
		pig->pattern.wave_exponent = 2;
		pig->pattern.turbulence = k % 2 ? v3(0.3, 0.2, 0.1) : v3(0, 0, 0);
		pig->pattern.xf = xf_then(xf_rotate(v3(k, 0, 0)), xf_translate(v3(0, 0, k)));
		static struct sc_map_entry map[2] = {
			{ 0, { 1, 0, 0, 0, 0 } }, { 1, { 0, 0, 1, 0.2, 0.1 } },
		};
		pig->pattern.map = k % 3 ? map : NULL;
		pig->pattern.nmap = k % 3 ? 2 : 0;
		static struct sc_cosine_wave wave = { { 1, 0, 0 }, 0.1, 0.5, 0 };
		pig->pattern.waves = &wave;
		pig->pattern.nwaves = 1;
		struct sc_normal *n = ARENA_NEW(&s->arena, struct sc_normal);
		n->pattern = pig->pattern;
		n->amount = 0.5;
		n->bump_size = 1;
		o->texture->normal = n;
		add_object(s, o);
	}
}

static void add_materials(struct sc_scene *s)
{
	struct sc_object *o = sphere_new(s, v3(2, 3, 0), 0.4);
	struct sc_finish *f = o->texture->finish;
	f->emission = (struct rgbft){ 0.1, 0, 0, 0, 0 };
	f->phong = 0.5;
	f->specular = 0.3;
	f->metallic = true;
	f->reflection_max = (struct rgbft){ 0.5, 0.5, 0.5, 0, 0 };
	f->reflection_fresnel = true;
	f->reflection_metallic = true;
	f->conserve_energy = true;
	o->interior = interior_new(s, 1.3);
	o->interior->fade_distance = 2;
	o->interior->fade_power = 2;
	o->interior->fade_colour = (struct rgbft){ 0.5, 0.8, 1, 0, 0 };
	o->photons.target = true;
	o->photons.spacing_mult = 0.5;
	o->photons.refraction = true;
	o->photons.collect = false;
	o->no_image = o->no_reflection = o->hollow = o->double_illuminate = true;
	add_object(s, o);
	o = sphere_new(s, v3(3, 3, 0), 0.4);
	o->interior = interior_new(s, 1);
	o->interior->glass.kind = GLASS_SELLMEIER;
	o->interior->glass.name = "N-BK7";
	static const double b[3] = { 1.03961212, 0.231792344, 1.01046945 };
	static const double c[3] = { 0.00600069867, 0.0200179144, 103.560653 };
	memcpy(o->interior->glass.sellmeier_b, b, sizeof b);
	memcpy(o->interior->glass.sellmeier_c, c, sizeof c);
	o->texture->pigment->colour = GLASS;
	add_object(s, o);
	o = sphere_new(s, v3(3, 2, 0), 0.3);
	o->photons.pass_through = true;
	add_object(s, o);
}

static void add_lights(struct sc_scene *s)
{
	add_light(s, LIGHT_POINT, v3(-5, 8, -6));
	struct sc_light *l = add_light(s, LIGHT_SPOT, v3(0, 6, -3));
	l->point_at = v3(0, 0, 0);
	l->tightness = 10;
	l->area_axis1 = v3(1, 0, 0);
	l->area_axis2 = v3(0, 0, 1);
	l->area_size1 = l->area_size2 = 3;
	l->adaptive = 1;
	l->jitter = l->circular = l->orient = true;
	l->fade_distance = 5;
	l->fade_power = 2;
	l = add_light(s, LIGHT_CYLINDER, v3(3, 6, -3));
	l->point_at = v3(3, 0, 0);
	l->radius = 0.5;
	l->falloff = 1;
	l->shadowless = true;
	l = add_light(s, LIGHT_PARALLEL, v3(0, 10, 0));
	l->point_at = v3(0, 0, 0);
	l->colour = (struct rgbft){ 0.3, 0.3, 0.3, 0, 0 };
	l->looks_like = sphere_new(s, v3(0, 10, 0), 0.2);
}

static void build_everything(struct sc_scene *s)
{
	scene_begin(s);
	s->camera.location = v3(0, 1, -9);
	s->background = (struct rgbft){ 0.1, 0.2, 0.3, 0, 0 };
	s->global.caustics.density = 2000;
	add_simple_shapes(s);
	add_flat_shapes(s);
	add_swept_shapes(s);
	add_mesh(s);
	add_csg(s);
	add_patterns(s);
	add_materials(s);
	add_lights(s);
}

static bool have_povray(void)
{
	return system("command -v povray >/dev/null 2>&1") == 0;
}

/* Every object, light and texture feature parses and renders in POV-Ray. */
static void t_everything_renders_in_povray(void **state)
{
	(void)state;
	if (!have_povray())
		skip();
	struct sc_scene s;
	build_everything(&s);
	char *dir = temp_dir(), pov[600], png[600], cmd[2000];
	snprintf(pov, sizeof pov, "%s/all.pov", dir);
	snprintf(png, sizeof png, "%s/all.png", dir);
	struct render_options ro;
	memset(&ro, 0, sizeof ro);
	ro.width = 32;
	ro.height = 24;
	assert_true(export_pov_write(&s, pov, &ro));
	snprintf(cmd, sizeof cmd,
		 "povray +I'%s' +W32 +H24 -D -GA +O'%s' >'%s/log' 2>&1", pov,
		 png, dir);
	int status = system(cmd);
	if (status != 0) {
		snprintf(cmd, sizeof cmd, "povray +I'%s' +W32 +H24 -D +O'%s' 2>&1 "
			 "| sed -n '/Parsing/,/Statistics/p' | head -30", pov, png);
		if (system(cmd) != 0)
			fputs("povray could not be rerun\n", stderr);
		fail_msg("povray failed on the export (status %d)", status);
	}
	struct stat st;
	assert_true(stat(png, &st) == 0 && st.st_size > 0);
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	assert_int_equal(system(cmd), 0);
	cs_free(dir);
	scene_end(&s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_matrix_reads_back_exactly),
		cmocka_unit_test(t_matrices_compose_as_in_pov),
		cmocka_unit_test(t_pattern_moving_with_object_has_no_matrix),
		cmocka_unit_test(t_camera_right_as_given),
		cmocka_unit_test(t_glass_becomes_pov_dispersion),
		cmocka_unit_test(t_pov_dispersion_passes_through),
		cmocka_unit_test(t_cosine_normal_bends_like_cscene),
		cmocka_unit_test(t_cosine_pigment_is_exact),
		cmocka_unit_test(t_photon_spacing_gives_density),
		cmocka_unit_test(t_photon_spacing_is_capped),
		cmocka_unit_test(t_no_casters_no_photons),
		cmocka_unit_test(t_union_targets_its_caster_child),
		cmocka_unit_test(t_explicit_targets_rule),
		cmocka_unit_test(t_same_scene_same_bytes),
		cmocka_unit_test(t_write_is_whole_or_nothing),
		cmocka_unit_test(t_everything_renders_in_povray),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
