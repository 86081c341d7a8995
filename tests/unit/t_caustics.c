/*
 * t_caustics: the light pass.  Its pieces in isolation first (wavefront
 * footprints from grid neighbours, item buffer marking and geometry), then
 * whole light passes over hand-built scenes checked against optics:
 * energy through a slab, the focus of a ball lens, uniform light under
 * flat water, pass-through consistency with direct light, shadows by
 * negative power, and independence of the thread count.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>

#include "accel/world.h"
#include "render/caustics.h"
#include "render/itembuf.h"
#include "render/viewgrid.h"
#include "render/wavefront.h"
#include "scene/scene.h"
#include "spectral/optics.h"
#include "spectral/spectrum.h"

#define PI 3.14159265358979323846

/* ------------------------------------------------------------ footprints */

static struct lp_hitpos grid_hit(double a, double b, const double J[4])
{
	double u = J[0] * a + J[1] * b, v = J[2] * a + J[3] * b;
	return (struct lp_hitpos){ u, v, v3(u, 0, v), 1 };
}

static double footprint_at(const double J[4], const bool have[4],
			   double a0, double cov[3])
{
	struct lp_hitpos c = grid_hit(3, 4, J);
	struct lp_hitpos n[4] = { grid_hit(4, 4, J), grid_hit(2, 4, J),
				  grid_hit(3, 5, J), grid_hit(3, 3, J) };
	const struct lp_hitpos *nb[4];
	for (int k = 0; k < 4; k++)
		nb[k] = have[k] ? &n[k] : NULL;
	return lp_footprint(&c, nb, a0, cov);
}

static void t_footprint_regular_and_sheared(void **state)
{
	(void)state;
	const bool all[4] = { true, true, true, true };
	const double k2 = LP_SIGMA_PER_SPACING * LP_SIGMA_PER_SPACING;
	double cov[3];
	const double I2[4] = { 0.2, 0, 0, 0.2 };
	assert_true(fabs(footprint_at(I2, all, 99, cov) - 0.04) < 1e-12);
	assert_true(fabs(cov[0] - k2 * 0.04) < 1e-12 && fabs(cov[1]) < 1e-12 &&
		    fabs(cov[2] - k2 * 0.04) < 1e-12);
	/* a sheared, stretched wavefront: area |det J|, covariance k^2 J J^T */
	const double J[4] = { 0.3, 0.1, -0.05, 0.02 };
	double det = J[0] * J[3] - J[1] * J[2];
	assert_true(fabs(footprint_at(J, all, 99, cov) - fabs(det)) < 1e-12);
	assert_true(fabs(cov[0] - k2 * (J[0] * J[0] + J[1] * J[1])) < 1e-12);
	assert_true(fabs(cov[1] - k2 * (J[0] * J[2] + J[1] * J[3])) < 1e-12);
	assert_true(fabs(cov[2] - k2 * (J[2] * J[2] + J[3] * J[3])) < 1e-12);
}

static void t_footprint_at_wavefront_edges(void **state)
{
	(void)state;
	const double J[4] = { 0.3, 0.1, -0.05, 0.2 };
	double det = fabs(J[0] * J[3] - J[1] * J[2]), cov[3];
	/* one neighbour per axis is enough: one-sided differences */
	const bool half[4] = { false, true, true, false };
	assert_true(fabs(footprint_at(J, half, 99, cov) - det) < 1e-12);
	/* an axis missing: completed perpendicular to the known one with the
	 * unperturbed area a0 */
	const bool no_u[4] = { false, false, true, true };
	double area = footprint_at(J, no_u, 0.5, cov);
	assert_true(fabs(area - 0.5) < 1e-12);
	double k2 = LP_SIGMA_PER_SPACING * LP_SIGMA_PER_SPACING;
	double cdet = cov[0] * cov[2] - cov[1] * cov[1];
	assert_true(fabs(sqrt(cdet) - k2 * 0.5) < 1e-12);
	/* nothing known: round, area a0 */
	const bool none[4] = { false, false, false, false };
	assert_true(fabs(footprint_at(J, none, 0.7, cov) - 0.7) < 1e-12);
	assert_true(fabs(cov[0] - k2 * 0.7) < 1e-12 && cov[1] == 0 &&
		    fabs(cov[2] - k2 * 0.7) < 1e-12);
}

static void t_footprint_rejects_chart_seam(void **state)
{
	(void)state;
	/* the +u neighbour is next door in the world but across a seam in
	 * the chart (u jumped by a sphere's circumference) */
	struct lp_hitpos c = { 1, 1, v3(1, 0, 1), 1 };
	struct lp_hitpos n[4] = { { 1.1 - 6.28, 1, v3(1.1, 0, 1), 1 },
				  { 0.9, 1, v3(0.9, 0, 1), 1 },
				  { 1, 1.1, v3(1, 0, 1.1), 1 },
				  { 1, 0.9, v3(1, 0, 0.9), 1 } };
	const struct lp_hitpos *nb[4] = { &n[0], &n[1], &n[2], &n[3] };
	double cov[3];
	assert_true(fabs(lp_footprint(&c, nb, 5, cov) - 0.01) < 1e-12);
}

/* The tent's fan: the offsets to the neighbours' hits where the grid
 * map is not linear (a spacing growing along u), mirrored where one
 * neighbour is missing, completed as lp_footprint completes a missing
 * axis; its central Jacobian is lp_footprint's in every case. */
static void t_fan_reaches_the_neighbours(void **state)
{
	(void)state;
	struct lp_hitpos c = { 1, 2, v3(1, 0, 2), 1 };
	struct lp_hitpos n[4] = { { 1.5, 2.02, v3(1.5, 0, 2.02), 1 },
				  { 0.8, 1.99, v3(0.8, 0, 1.99), 1 },
				  { 1.01, 2.1, v3(1.01, 0, 2.1), 1 },
				  { 0.99, 1.9, v3(0.99, 0, 1.9), 1 } };
	const bool cases[4][4] = { { true, true, true, true },
				   { false, true, true, true },
				   { true, true, false, false },
				   { false, false, false, false } };
	for (int k = 0; k < 4; k++) {
		const struct lp_hitpos *nb[4];
		for (int i = 0; i < 4; i++)
			nb[i] = cases[k][i] ? &n[i] : NULL;
		double fan[4][2], cov[3];
		lp_fan(&c, nb, 0.03, fan);
		lp_footprint(&c, nb, 0.03, cov);
		for (int i = 0; i < 4; i++)
			if (cases[k][i]) {
				assert_true(fabs(fan[i][0] - (n[i].u - c.u)) < 1e-15);
				assert_true(fabs(fan[i][1] - (n[i].v - c.v)) < 1e-15);
			}
		const double k2 = LP_SIGMA_PER_SPACING * LP_SIGMA_PER_SPACING;
		double ju[2] = { 0.5 * (fan[0][0] - fan[1][0]), 0.5 * (fan[0][1] - fan[1][1]) };
		double jv[2] = { 0.5 * (fan[2][0] - fan[3][0]), 0.5 * (fan[2][1] - fan[3][1]) };
		assert_true(fabs(cov[0] - k2 * (ju[0] * ju[0] + jv[0] * jv[0])) < 1e-12);
		assert_true(fabs(cov[1] - k2 * (ju[0] * ju[1] + jv[0] * jv[1])) < 1e-12);
		assert_true(fabs(cov[2] - k2 * (ju[1] * ju[1] + jv[1] * jv[1])) < 1e-12);
	}
}

/* ----------------------------------------------------------- item buffer */

struct ball {
	struct vec3 c;
	double r;
};

static bool ball_probe(void *ctx, struct vec3 o, struct vec3 d, double *t)
{
	const struct ball *b = ctx;
	struct vec3 oc = v3_sub(o, b->c);
	double bb = v3_dot(oc, d), cc = v3_dot(oc, oc) - b->r * b->r;
	double disc = bb * bb - cc;
	if (disc < 0)
		return false;
	*t = -bb - sqrt(disc);
	return *t > 0;
}

static uint64_t rng = 12345;

static double rnd(void)
{
	rng = rng * 6364136223846793005u + 1442695040888963407u;
	return (double)(rng >> 11) / 9007199254740992.0;
}

static struct vec3 random_dir(void)
{
	double z = 2 * rnd() - 1, phi = 2 * PI * rnd(), s = sqrt(1 - z * z);
	return v3(s * cos(phi), s * sin(phi), z);
}

static bool dir_marked(const struct itembuf *ib, struct vec3 d)
{
	int f;
	double a, b;
	itembuf_dir_to_face(d, &f, &a, &b);
	int x = (int)floor((a + 1) / 2 * ib->res_u);
	int y = (int)floor((b + 1) / 2 * ib->res_v);
	x = x >= ib->res_u ? ib->res_u - 1 : x;
	y = y >= ib->res_v ? ib->res_v - 1 : y;
	return itembuf_is_marked(ib, f, x, y);
}

static void t_cube_geometry(void **state)
{
	(void)state;
	double sum = 0;
	const int n = 16;
	for (int f = 0; f < 6; f++)
		for (int j = 0; j < n; j++)
			for (int i = 0; i < n; i++)
				sum += itembuf_solid_angle(-1 + 2.0 * i / n,
					-1 + 2.0 * (i + 1) / n, -1 + 2.0 * j / n,
					-1 + 2.0 * (j + 1) / n);
	assert_true(fabs(sum - 4 * PI) < 1e-12);
	for (int i = 0; i < 200; i++) {
		struct vec3 d = random_dir();
		int f;
		double a, b;
		itembuf_dir_to_face(d, &f, &a, &b);
		assert_true(fabs(a) <= 1 && fabs(b) <= 1);
		struct vec3 e = v3_normalize(itembuf_face_dir(f, a, b));
		assert_true(v3_length(v3_sub(d, e)) < 1e-12);
	}
}

/* Every direction that sees the ball lies in a marked pixel, and the
 * marked solid angle is the ball's cap plus at most the dilation ring. */
static void t_cube_marks_conservatively(void **state)
{
	(void)state;
	struct ball b = { v3(3, 1, -2), 1.0 };
	struct itembuf_probe p = { ball_probe, &b };
	struct itembuf *ib = itembuf_cube(&p, v3(0, 0, 0), 32, NULL, 0);
	double d = v3_length(b.c), cap = 2 * PI * (1 - sqrt(1 - 1 / (d * d)));
	assert_true(ib->marked_measure > cap);
	assert_true(ib->marked_measure < 2.5 * cap);
	/* first hits lie between the nearest point and the tangent points */
	assert_true(ib->caster_distance > d - 1 &&
		    ib->caster_distance < sqrt(d * d - 1));
	for (int i = 0; i < 20000; i++) {
		struct vec3 dir = random_dir();
		double t;
		if (ball_probe(&b, v3(0, 0, 0), dir, &t))
			assert_true(dir_marked(ib, dir));
	}
	itembuf_free(ib);
}

/* A caster smaller than a pixel, between the probes, is marked from its
 * bound; without the bound it would be missed. */
static void t_cube_marks_tiny_casters(void **state)
{
	(void)state;
	struct vec3 c = itembuf_face_dir(4, -1 + 2.0 * 10 / 32, -1 + 2.0 * 7 / 32);
	struct ball b = { v3_scale(v3_normalize(c), 10), 0.01 };
	struct itembuf_probe p = { ball_probe, &b };
	struct itembuf *ib = itembuf_cube(&p, v3(0, 0, 0), 32, NULL, 0);
	assert_int_equal(ib->nmarked, 0);
	itembuf_free(ib);
	struct itembuf_bound bd = { b.c, b.r };
	ib = itembuf_cube(&p, v3(0, 0, 0), 32, &bd, 1);
	assert_true(ib->nmarked >= 1 && ib->nmarked <= 16);
	assert_true(dir_marked(ib, b.c));
	itembuf_free(ib);
}

/* A beam down -y onto a ball: the marked area covers its disc. */
static void t_beam_marks_disc(void **state)
{
	(void)state;
	struct ball b = { v3(0.3, -5, 0.2), 1.0 };
	struct itembuf_probe p = { ball_probe, &b };
	struct itembuf *ib = itembuf_beam(&p, v3(-1.5, 0, -1.5), v3(1, 0, 0),
					  v3(0, 0, 1), 3, 3, v3(0, -1, 0), 64,
					  NULL, 0);
	assert_true(ib->marked_measure > PI && ib->marked_measure < 1.3 * PI);
	assert_true(fabs(ib->caster_distance - 4.3) < 0.2);
	double px = 3.0 / 64;
	for (int i = 0; i < 5000; i++) {
		double s = 3 * rnd(), t = 3 * rnd(), dt;
		struct vec3 o = v3(-1.5 + s, 0, -1.5 + t);
		if (ball_probe(&b, o, v3(0, -1, 0), &dt))
			assert_true(itembuf_is_marked(ib, 0, (int)(s / px),
						      (int)(t / px)));
	}
	itembuf_free(ib);
}


/* -------------------------------------------------------- whole passes */

/* A scene built by hand: up to 8 objects, one light. */
struct tscene {
	struct sc_scene s;
	struct sc_object obj[8];
	struct sc_object *objp[8];
	struct sc_texture tex[8];
	struct sc_pigment pig[8];
	struct sc_finish fin[8];
	struct sc_interior in[8];
	struct sc_light light;
};

static void tscene_init(struct tscene *t)
{
	memset(t, 0, sizeof *t);
	t->s.global.spectral_samples = 6;
	t->s.global.caustics = (struct sc_caustics){
		.max_depth = 10, .min_power = 1e-4, .max_rays = 4e6,
		.enabled = true };
	t->s.lights = &t->light;
	t->s.nlights = 1;
	t->s.objects = t->objp;
}

/* An object with a white pigment of filter f, transmit tr, the given
 * diffuse and mirror reflection, and an interior of index ior (0: none). */
static struct sc_object *add_object(struct tscene *t, enum sc_object_kind k,
				    double f, double tr, double diffuse,
				    double mirror, double ior)
{
	size_t i = t->s.nobjects++;
	struct sc_object *o = &t->obj[i];
	t->objp[i] = o;
	o->kind = k;
	t->pig[i].pattern.kind = PAT_SOLID;
	t->pig[i].colour = (struct rgbft){ 1, 1, 1, f, tr };
	t->fin[i].diffuse = diffuse;
	t->fin[i].reflection_falloff = 1;
	t->fin[i].reflection_min = t->fin[i].reflection_max =
		(struct rgbft){ mirror, mirror, mirror, 0, 0 };
	t->tex[i].pigment = &t->pig[i];
	t->tex[i].finish = &t->fin[i];
	o->texture = &t->tex[i];
	if (ior > 0) {
		t->in[i].ior = ior;
		t->in[i].dispersion = 1;
		o->interior = &t->in[i];
	}
	return o;
}

static void add_floor(struct tscene *t, double y)
{
	struct sc_object *o = add_object(t, OBJ_PLANE, 0, 0, 0.6, 0, 0);
	o->u.plane.normal = v3(0, 1, 0);
	o->u.plane.distance = y;
}

static struct sc_object *add_box(struct tscene *t, struct vec3 lo,
				 struct vec3 hi, double ior)
{
	struct sc_object *o = add_object(t, OBJ_BOX, 1, 0, 0, 0, ior);
	o->u.box.corner1 = lo;
	o->u.box.corner2 = hi;
	return o;
}

static struct sc_object *add_ball(struct tscene *t, struct vec3 c, double r,
				  double ior)
{
	struct sc_object *o = add_object(t, OBJ_SPHERE, 1, 0, 0, 0, ior);
	o->u.sphere.centre = c;
	o->u.sphere.radius = r;
	return o;
}

static void set_light(struct tscene *t, enum sc_light_kind k, struct vec3 at,
		      struct vec3 point_at, double colour)
{
	t->light.kind = k;
	t->light.location = at;
	t->light.point_at = point_at;
	t->light.colour = (struct rgbft){ colour, colour, colour, 0, 0 };
	t->light.photons_refraction = t->light.photons_reflection = true;
}

/* The floor's caustic irradiance at (x, z), the floor being object 0. */
static void floor_irradiance(const struct caustic_maps *m,
			     const struct world *w, double x, double z,
			     cs_real e[3])
{
	struct ray r = { v3(x, -1, z), v3(0, 1, 0), 0, INFINITY, 0 };
	struct hit h;
	assert_true(world_intersect(w, &r, &h));
	assert_int_equal(h.prim_id, 0);
	caustics_irradiance(m, &h, e);
}

struct run {
	struct world *w;
	struct caustic_maps *m;
	struct caustics_stats st;
};

static void run_pass(struct run *r, const struct tscene *t, int threads)
{
	struct world_stats ws;
	r->w = world_build(&t->s, &ws);
	r->m = caustics_build(&t->s, r->w, threads, &r->st);
}

static void run_free(struct run *r)
{
	caustics_free(r->m);
	world_free(r->w);
}

/* Unpolarised Fresnel reflectance from index n1 into n2 at incidence
 * cos_i, written out here independently of optics.c. */
static double fresnel(double cos_i, double n1, double n2)
{
	double s2 = (n1 / n2) * (n1 / n2) * (1 - cos_i * cos_i);
	if (s2 >= 1)
		return 1;
	double ct = sqrt(1 - s2);
	double rs = (n1 * cos_i - n2 * ct) / (n1 * cos_i + n2 * ct);
	double rp = (n2 * cos_i - n1 * ct) / (n2 * cos_i + n1 * ct);
	return 0.5 * (rs * rs + rp * rp);
}

/* A non-absorbing slab of n = 1.5 under a parallel light: the floor gets
 * (1 - R)/(1 + R) of what enters the top, R = ((n-1)/(n+1))^2, internal
 * reflections summed (min_power 1e-4 drops R^4 terms: 2e-6). */
static void t_slab_energy(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.01;
	add_floor(&t, 0);
	add_box(&t, v3(-1, 1, -1), v3(1, 1.5, 1), 1.5);
	set_light(&t, LIGHT_PARALLEL, v3(0, 10, 0), v3(0, 0, 0), 1);
	struct run r;
	run_pass(&r, &t, 2);
	assert_non_null(r.m);
	double R = 0.04, T = (1 - R) / (1 + R);
	assert_true(r.st.rays_to_casters > 10000);
	assert_true(fabs(r.st.power_sent - 4) < 0.02);	/* the slab's top */
	assert_true(fabs(r.st.power_deposited / r.st.power_sent - T) < 1e-4);
	assert_true(r.st.energy_error < 1e-6);
	cs_real e[3];
	for (int i = 0; i < 9; i++) {
		floor_irradiance(r.m, r.w, -0.8 + 0.2 * i, 0.1 * i - 0.4, e);
		for (int c = 0; c < 3; c++)
			assert_true(fabs(e[c] - T) < 0.005 * T);
		/* one RGB wavefront: white stays exactly white */
		assert_true(e[0] == e[1] && e[1] == e[2]);
	}
	floor_irradiance(r.m, r.w, 1.5, 0, e);	/* beside the slab: nothing */
	assert_true(fabs(e[0]) < 1e-9);
	run_free(&r);
}

/* Each side of a receiver has its own map: under a slab lit from above
 * the floor's top carries (1 - R)/(1 + R), its underside nothing, and
 * caustics_irradiance the sum.  (One map per surface showed the top's
 * caustic on the underside too: a wall lit from both sides would mix.) */
static void t_sides_have_their_own_maps(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.02;
	add_floor(&t, 0);
	add_box(&t, v3(-1, 1, -1), v3(1, 1.5, 1), 1.5);
	set_light(&t, LIGHT_PARALLEL, v3(0, 10, 0), v3(0, 0, 0), 1);
	struct run r;
	run_pass(&r, &t, 2);
	double T = (1 - 0.04) / (1 + 0.04);
	for (int i = 0; i < 5; i++) {
		/* from between the slab and the floor, down */
		struct ray ray = { v3(-0.6 + 0.3 * i, 0.5, 0.2 * i - 0.4),
				   v3(0, -1, 0), 0, INFINITY, 0 };
		struct hit h;
		assert_true(world_intersect(r.w, &ray, &h));
		assert_int_equal(h.prim_id, 0);
		cs_real top[3], under[3], both[3];
		caustics_irradiance_facing(r.m, &h, v3(0, -1, 0), top, NULL);
		caustics_irradiance_facing(r.m, &h, v3(0, 1, 0), under, NULL);
		caustics_irradiance(r.m, &h, both);
		assert_true(fabs(top[1] - T) < 0.005 * T);
		assert_true(under[1] == 0);
		assert_true(both[1] == top[1]);
	}
	run_free(&r);
}

/* photons { target M } scales the ray spacing toward that caster by M
 * (POV-Ray's spacing multiplier): M = 0.5 halves the spacing of the rays
 * at a slab (1.5 to 2.2 times as many across: the grid's cells per item
 * buffer pixel round up, here from 1.95 to 2 and 3.9 to 4); two slabs side
 * by side at M = 1 and 0.5 get the rays each gets alone (within 1 %),
 * and both pass (1 - R)/(1 + R) of the light onto the one floor map,
 * whatever their densities. */
static size_t slabs_under_beam(double mult_a, double mult_b, bool two,
			       double *ea, double *eb)
{
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.006;
	add_floor(&t, 0);
	struct sc_object *b = add_box(&t, v3(0.2, 1, -0.5), v3(1.2, 1.5, 0.5), 1.5);
	b->photons.target = true;
	b->photons.spacing_mult = mult_b;
	if (two) {
		struct sc_object *a = add_box(&t, v3(-1.2, 1, -0.5),
					      v3(-0.2, 1.5, 0.5), 1.5);
		a->photons.target = true;
		a->photons.spacing_mult = mult_a;
	}
	set_light(&t, LIGHT_PARALLEL, v3(0, 10, 0), v3(0, 0, 0), 1);
	struct run r;
	run_pass(&r, &t, 2);
	*ea = *eb = 1;
	double R = 0.04, T = (1 - R) / (1 + R);
	for (int i = 0; i < 9; i++) {
		cs_real e[3];
		floor_irradiance(r.m, r.w, 0.3 + 0.1 * i, 0.05 * i - 0.2, e);
		*eb = fmax(*eb, fabs(e[1] / T - 1) + 1);
		if (two) {
			floor_irradiance(r.m, r.w, -0.3 - 0.1 * i, 0.05 * i - 0.2, e);
			*ea = fmax(*ea, fabs(e[1] / T - 1) + 1);
		}
	}
	size_t n = (size_t)r.st.rays_to_casters;
	run_free(&r);
	return n;
}

static void t_spacing_mult_scales_density(void **state)
{
	(void)state;
	double ea, eb;
	size_t n1 = slabs_under_beam(1, 1, false, &ea, &eb);
	double e1 = eb;
	size_t n2 = slabs_under_beam(1, 0.5, false, &ea, &eb);
	double e2 = eb;
	size_t n3 = slabs_under_beam(1, 0.5, true, &ea, &eb);
	print_message("# spacing_mult: rays at a slab %zu (1), %zu (0.5), "
		      "ratio %.2f; worst floor error %.4f, %.4f; two slabs "
		      "(1, 0.5): %zu rays, %.4f, %.4f\n", n1, n2,
		      (double)n2 / (double)n1, e1 - 1, e2 - 1, n3, ea - 1,
		      eb - 1);
	double across = sqrt((double)n2 / (double)n1);
	assert_true(across > 1.5 && across < 2.2);
	assert_true(fabs((double)n3 - (double)(n1 + n2)) < 0.01 * (double)n3);
	assert_true(e1 - 1 < 0.005 && e2 - 1 < 0.005);
	assert_true(ea - 1 < 0.005 && eb - 1 < 0.005);
}

/* On-axis irradiance under a ball lens (R = 1, n = 1.5) lit by a thin
 * cylinder beam (radius 0.15 R, paraxial) with the floor at distance z
 * below the centre. */
static double lens_peak(double z, bool fixed)
{
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.004;
	t.s.global.caustics.fixed_kernel = fixed;
	t.s.global.caustics.fixed_radius = 0.05;
	add_floor(&t, 2 - z);
	add_ball(&t, v3(0, 2, 0), 1, 1.5);
	set_light(&t, LIGHT_CYLINDER, v3(0, 10, 0), v3(0, 0, 0), 1);
	t.light.radius = t.light.falloff = 0.15;
	struct run r;
	run_pass(&r, &t, 2);
	cs_real e[3];
	floor_irradiance(r.m, r.w, 0, 0, e);
	run_free(&r);
	return e[1];
}

/* The peak lies at the paraxial focus f = n R / (2 (n - 1)) = 1.5 from
 * the centre (aberration of this beam moves the best focus by < 0.01,
 * by a brute-force trace): of floors 0.05 apart, f's is brightest. */
static void t_ball_lens_focus(void **state)
{
	(void)state;
	double f = 1.5 * 1 / (2 * (1.5 - 1)), best_z = 0, best = -1;
	for (int i = -2; i <= 2; i++) {
		double z = f + 0.05 * i, e = lens_peak(z, false);
		if (e > best) {
			best = e;
			best_z = z;
		}
	}
	assert_true(fabs(best_z - f) < 0.01);
	/* a beam of irradiance 1 and radius 0.15 focused to a spot: far
	 * brighter than the beam */
	assert_true(best > 50);
	/* a fixed kernel of radius 0.05 smears the focus: the adaptive one
	 * resolves a far higher peak */
	assert_true(lens_peak(f, true) < 0.2 * best);
}

/* Spread (standard deviations along x and z) of the floor's caustic
 * irradiance over [-0.5, 0.5]^2. */
static void spot_spread(const struct run *r, double sd[2])
{
	double m0 = 0, mx = 0, mz = 0, mxx = 0, mzz = 0, h = 0.005;
	for (double z = -0.5; z <= 0.5; z += h)
		for (double x = -0.5; x <= 0.5; x += h) {
			cs_real e[3];
			floor_irradiance(r->m, r->w, x, z, e);
			m0 += e[1];
			mx += e[1] * x;
			mz += e[1] * z;
			mxx += e[1] * x * x;
			mzz += e[1] * z * z;
		}
	sd[0] = sqrt(mxx / m0 - (mx / m0) * (mx / m0));
	sd[1] = sqrt(mzz / m0 - (mz / m0) * (mz / m0));
}

/* A ball lens (R = 1, n = 1.5, focal length f = 1.5 from its centre)
 * stopped down to a 0.5 square hole, d = 20 under a point or an area
 * light (a = 4 square, 5 x 5 points); it images the light at
 * zi = f d / (d - f) below its centre, and the floor is 0.1 beyond, so
 * that each image is a small square, not a point between samples.  Each
 * point of the area light at offset o lands at -o zf / d, zf the floor's
 * depth below the centre (the chief ray through the centre is not
 * bent), so the area light's spot is the point light's shifted over a
 * 5 x 5 grid of pitch zf / d, and variances add: its spread beyond the
 * point light's is (zf / d) sqrt(2) (the offsets' RMS, sqrt(2) for
 * -2..2), or rather, as the stop lies 1.1 above the centre, the spread
 * of where the rays through the stop's centre land, traced here by
 * Snell's law, within 5 %.  Shot from its centre, the area light gave the
 * point light's spot.  The share of the power sent that the floor gets
 * is the lens's transmission either way. */
static double lens_under(bool area, double sd[2])
{
	const double f = 1.5, d = 20, zf = f * d / (d - f) + 0.1, w = 0.25;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.density = 4e7;
	t.s.global.caustics.min_power = 0.05;	/* the refracted path only */
	add_floor(&t, 0);
	add_ball(&t, v3(0, zf, 0), 1, 1.5);
	double y0 = zf + 1.1, y1 = y0 + 0.05;
	const double stop[4][4] = { { -3, -w, -3, 3 }, { w, 3, -3, 3 },
				    { -w, w, -3, -w }, { -w, w, w, 3 } };
	for (int i = 0; i < 4; i++) {
		struct sc_object *o = add_object(&t, OBJ_BOX, 0, 0, 0.6, 0, 0);
		o->u.box.corner1 = v3(stop[i][0], y0, stop[i][2]);
		o->u.box.corner2 = v3(stop[i][1], y1, stop[i][3]);
	}
	set_light(&t, LIGHT_POINT, v3(0, zf + d, 0), v3(0, 0, 0), 1);
	if (area) {
		t.light.area_axis1 = v3(4, 0, 0);
		t.light.area_axis2 = v3(0, 0, 4);
		t.light.area_size1 = t.light.area_size2 = 5;
	}
	struct run r;
	run_pass(&r, &t, 2);
	spot_spread(&r, sd);
	double share = r.st.power_deposited / r.st.power_sent;
	run_free(&r);
	return share;
}

/* Snell's law in the plane: unit d through unit normal n (against d)
 * from index n1 into n2. */
static void refract2(double d[2], const double n[2], double n1, double n2)
{
	double c = -(d[0] * n[0] + d[1] * n[1]), r = n1 / n2;
	double k = sqrt(1 - r * r * (1 - c * c));
	for (int i = 0; i < 2; i++)
		d[i] = r * d[i] + (r * c - k) * n[i];
}

/* Where the ray from the light's point at lateral offset o through the
 * stop's centre lands on the floor (lens_under's geometry, in the plane
 * of o and the axis; centre at height zf, floor at 0). */
static double chief_landing(double o, double zf, double d, double stop_y)
{
	double p[2] = { o, zf + d }, dir[2] = { -o, stop_y - zf - d };
	double len = hypot(dir[0], dir[1]);
	dir[0] /= len;
	dir[1] /= len;
	for (int pass = 0; pass < 2; pass++) {
		/* the ball's far or near side from p along dir */
		double q[2] = { p[0], p[1] - zf };
		double b = q[0] * dir[0] + q[1] * dir[1];
		double c = q[0] * q[0] + q[1] * q[1] - 1;
		double t = pass ? -b + sqrt(b * b - c) : -b - sqrt(b * b - c);
		p[0] += t * dir[0];
		p[1] += t * dir[1];
		double n[2] = { p[0], p[1] - zf };
		if (pass)
			n[0] = -n[0], n[1] = -n[1];
		refract2(dir, n, pass ? 1.5 : 1, pass ? 1 : 1.5);
	}
	return p[0] - p[1] / dir[1] * dir[0];
}

static void t_area_light_blurs_the_focus(void **state)
{
	(void)state;
	const double f = 1.5, d = 20, zf = f * d / (d - f) + 0.1;
	/* the spread of the 5 x 5 points' landings along x; for a stop at
	 * the centre it would be (zf / d) sqrt(2) */
	double sum = 0;
	for (int j = -2; j <= 2; j++)
		for (int i = -2; i <= 2; i++) {
			double r = hypot(i, j), x = r > 0 ?
				chief_landing(r, zf, d, zf + 1.1) * i / r : 0;
			sum += x * x;
		}
	const double want = sqrt(sum / 25);
	print_message("# chief rays: spread %.4f, (zf / d) sqrt 2 = %.4f\n",
		      want, zf / d * sqrt(2));
	double sp[2], sa[2];
	double tp = lens_under(false, sp), ta = lens_under(true, sa);
	print_message("# ball lens under a point light: spot sd %.4f %.4f; "
		      "under a 4 x 4 area light %.4f %.4f (its own spread "
		      "%.4f, %.4f by the chief rays); floor gets %.4f, %.4f "
		      "of the power sent\n", sp[0], sp[1], sa[0], sa[1],
		      sqrt(sa[0] * sa[0] - sp[0] * sp[0]), want, tp, ta);
	for (int k = 0; k < 2; k++) {
		assert_true(sp[k] < 0.25 * want);
		double own = sqrt(sa[k] * sa[k] - sp[k] * sp[k]);
		assert_true(fabs(own - want) < 0.05 * want);
	}
	assert_true(fabs(ta - tp) < 0.01 * tp);
}


/* The negative shadow of a mirror board 1 above the floor under an 8 x 8
 * area light 9 above it, along x across the board's edge at x = 0 (z = 0,
 * the board long in z), normalised to 0 in the open and 1 in the umbra:
 * profile[k] at x = -0.75 + k * AREA_STEP.  jitter as the light says. */
#define AREA_SAMPLES 76
#define AREA_STEP 0.02
static void area_penumbra(bool jitter, int threads, double profile[AREA_SAMPLES])
{
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.density = 3e5;
	t.s.global.caustics.shadow_rays_negative = true;
	add_floor(&t, 0);
	add_box(&t, v3(-2, 1, -1), v3(0, 1.1, 1), 0)->photons.target = true;
	t.pig[1].colour = (struct rgbft){ 1, 1, 1, 0, 0 };
	t.fin[1].reflection_min = t.fin[1].reflection_max =
		(struct rgbft){ 1, 1, 1, 0, 0 };
	set_light(&t, LIGHT_POINT, v3(0, 10, 0), v3(0, 0, 0), 1);
	t.light.area_axis1 = v3(8, 0, 0);
	t.light.area_axis2 = v3(0, 0, 8);
	t.light.area_size1 = t.light.area_size2 = 5;
	t.light.jitter = jitter;
	struct run r;
	run_pass(&r, &t, threads);
	cs_real e[3], open_e, umbra;
	floor_irradiance(r.m, r.w, 1.2, 0, e);
	open_e = e[0];
	floor_irradiance(r.m, r.w, -1.2, 0, e);
	umbra = e[0];
	assert_true(umbra < -0.005);
	for (int k = 0; k < AREA_SAMPLES; k++) {
		floor_irradiance(r.m, r.w, -0.75 + k * AREA_STEP, 0, e);
		profile[k] = (e[0] - open_e) / (umbra - open_e);
	}
	run_free(&r);
}

/* How far a profile strays from a straight ramp where it is between 0.1
 * and 0.9: the largest residual of the least-squares line there.  A
 * penumbra of a few big steps, each blurred by the splats, alternates
 * plateaus and ramps about that line; an even spread of points follows
 * it. */
static double ramp_residual(const double profile[AREA_SAMPLES])
{
	double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
	for (int k = 0; k < AREA_SAMPLES; k++)
		if (profile[k] > 0.1 && profile[k] < 0.9) {
			n++, sx += k, sy += profile[k];
			sxx += (double)k * k, sxy += k * profile[k];
		}
	assert_true(n > 10);
	double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
	double at0 = (sy - slope * sx) / n, worst = 0;
	for (int k = 0; k < AREA_SAMPLES; k++)
		if (profile[k] > 0.1 && profile[k] < 0.9)
			worst = fmax(worst, fabs(profile[k] - at0 - slope * k));
	return worst;
}

/* An area light with jitter casts its light-pass penumbra from points
 * spread in Kensler's multi-jittered pattern: across the edge the
 * regular 5 x 5 grid's shadow is 5 steps of 1/5 (at 1/9 of the light's
 * spacing of 2, 0.22 apart), the jittered one 25 small ones, which
 * follow the straight ramp of an evenly lit square; the penumbra holds the same
 * shadow (the mean over the window, which holds both penumbras, is the
 * mean place of the points, the centre); and the points are the same on
 * any number of threads. */
static void t_area_light_jitter_smooths_penumbra(void **state)
{
	(void)state;
	double grid[AREA_SAMPLES], jit[AREA_SAMPLES], jit1[AREA_SAMPLES];
	area_penumbra(false, 2, grid);
	area_penumbra(true, 2, jit);
	area_penumbra(true, 1, jit1);
	double mg = 0, mj = 0;
	for (int k = 0; k < AREA_SAMPLES; k++) {
		mg += grid[k] / AREA_SAMPLES;
		mj += jit[k] / AREA_SAMPLES;
		assert_true(jit[k] == jit1[k]);
	}
	double rg = ramp_residual(grid), rj = ramp_residual(jit);
	print_message("# penumbra: off a straight ramp by %.3f (grid), %.3f "
		      "(jitter); mean %.4f, %.4f\n", rg, rj, mg, mj);
	assert_true(rg > 0.04);
	assert_true(rj < 0.5 * rg);
	assert_true(fabs(mj - mg) < 0.02 * mg);
}
/* Flat water (a box of n = 1.33) under a parallel light 30 degrees off
 * the vertical: the floor under it is lit uniformly with
 * E = cos(30) (1 - R)/(1 + R), R the Fresnel reflectance at 30 degrees. */
static void t_flat_water_uniform(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.02;
	add_floor(&t, 0);
	add_box(&t, v3(-2, 0.3, -2), v3(2, 1, 2), 1.33);
	double th = 30 * PI / 180;
	set_light(&t, LIGHT_PARALLEL, v3(-10 * sin(th), 10 * cos(th), 0),
		  v3(0, 0, 0), 1);
	struct run r;
	run_pass(&r, &t, 2);
	double R = fresnel(cos(th), 1, 1.33), want = cos(th) * (1 - R) / (1 + R);
	double lo = 1e9, hi = -1e9;
	for (int j = 0; j < 15; j++)
		for (int i = 0; i < 15; i++) {
			cs_real e[3];
			floor_irradiance(r.m, r.w, -1 + i / 7.0, -1 + j / 7.0, e);
			lo = fmin(lo, e[0]);
			hi = fmax(hi, e[0]);
		}
	assert_true(fabs(lo - want) < 0.005 * want);
	assert_true(fabs(hi - want) < 0.005 * want);
	run_free(&r);
}

/* Same maps, bit for bit, on 1 and 3 threads. */
static void t_threads_do_not_matter(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.01;
	add_floor(&t, 0);
	add_ball(&t, v3(0, 1.2, 0), 0.7, 1.5);
	set_light(&t, LIGHT_POINT, v3(1, 6, 0.5), v3(0, 0, 0), 1);
	struct run a, b;
	run_pass(&a, &t, 1);
	run_pass(&b, &t, 3);
	assert_true(a.st.splats == b.st.splats && a.st.splats > 1000);
	assert_true(a.st.power_deposited == b.st.power_deposited);
	for (int i = 0; i < 400; i++) {
		cs_real ea[3], eb[3];
		double x = -1 + (i % 20) / 10.0, z = -1 + (i / 20) / 10.0;
		floor_irradiance(a.m, a.w, x, z, ea);
		floor_irradiance(b.m, b.w, x, z, eb);
		assert_true(memcmp(ea, eb, sizeof ea) == 0);
	}
	run_free(&a);
	run_free(&b);
}

/* The light pass in runs of bounded memory (caustics_passes.c, issue 16),
 * seen by a camera 5 above the floor (64 x 64 pixels): a pass_rays
 * budget of a 40th of the pass's ray traces cuts it into ten runs or
 * more, each holding under a quarter of the splats of the default runs,
 * and gives their maps: the same rays and kernels, deposited in the same
 * order, the same power.  Only where each chart's ladder of power-of-two
 * texel sides lies may differ, as the first run to reach a chart sets
 * its unit from its splats' median footprint: a kernel is then
 * rasterised on texels up to twice as coarse or fine (its weights
 * normalised, so its power is kept), which moves a map's value by a
 * fraction of the kernel's curvature over a texel: 0.2 % of the peak
 * here, 1 % allowed.  Runs do not depend on the threads. */
static void t_runs_match_one_run(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.005;
	add_floor(&t, 0);
	add_ball(&t, v3(0, 1.2, 0), 0.7, 1.5);
	set_light(&t, LIGHT_POINT, v3(1, 6, 0.5), v3(0, 0, 0), 1);
	struct sc_camera *c = &t.s.camera;
	*c = (struct sc_camera){ .kind = CAM_PERSPECTIVE, .location = v3(0, 5, 0),
		.direction = v3(0, -1, 0), .right = v3(1, 0, 0),
		.up = v3(0, 0, 1), .sky = v3(0, 1, 0), .right_given = true };
	struct vg_view view;
	vg_view_init(&view, c, 64, 64);
	struct run one, many, many3;
	struct world_stats ws;
	struct run *runs[3] = { &one, &many, &many3 };
	for (int k = 0; k < 3; k++) {
		if (k == 1)
			t.s.global.caustics.pass_rays = one.st.traces_planned / 40;
		runs[k]->w = world_build(&t.s, &ws);
		runs[k]->m = caustics_build_viewed(&t.s, runs[k]->w, &view,
						   k == 2 ? 3 : 1, NULL,
						   &runs[k]->st);
	}
	assert_true(one.st.traces_planned == one.st.traces_asked);
	assert_true(many.st.runs >= 10 && many.st.runs > 4 * one.st.runs);
	assert_true(many.st.run_bytes < one.st.run_bytes / 4);
	assert_true(many.st.splats == one.st.splats && one.st.splats > 1000);
	assert_true(fabs(many.st.power_deposited - one.st.power_deposited) <
		    1e-5 * one.st.power_deposited);
	double peak = 0, worst = 0;
	for (int i = 0; i < 1600; i++) {
		cs_real e1[3], em[3], e3[3];
		double x = -1 + (i % 40) / 20.0, z = -1 + (i / 40) / 20.0;
		floor_irradiance(one.m, one.w, x, z, e1);
		floor_irradiance(many.m, many.w, x, z, em);
		floor_irradiance(many3.m, many3.w, x, z, e3);
		assert_true(memcmp(em, e3, sizeof em) == 0);
		peak = fmax(peak, e1[1]);
		worst = fmax(worst, fabs(em[1] - e1[1]));
	}
	print_message("# runs %zu and %zu, most splat bytes %zu and %zu; worst "
		      "difference %.4g of peak %.4g\n", one.st.runs, many.st.runs,
		      one.st.run_bytes, many.st.run_bytes, worst, peak);
	assert_true(peak > 1 && worst < 0.01 * peak);
	for (int k = 0; k < 3; k++)
		run_free(runs[k]);
}

/* A pass-through caster (ior 1, transmit 1, photons target) gives the
 * direct irradiance: exactly C cos under a parallel light, and
 * C cos (D/d)^2 under a point light (caustics.h). */
static void t_pass_through_matches_direct(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.02;
	add_floor(&t, 0);
	struct sc_object *o = add_box(&t, v3(-2, 0.5, -2), v3(2, 1, 2), 1);
	o->photons.target = true;
	t.pig[1].colour = (struct rgbft){ 1, 1, 1, 0, 1 };
	set_light(&t, LIGHT_PARALLEL, v3(-3, 10, 2), v3(0, 0, 0), 0.8);
	struct run r;
	run_pass(&r, &t, 2);
	double c = 0.8 * 10 / sqrt(113);
	cs_real e[3];
	for (int i = 0; i < 5; i++) {
		floor_irradiance(r.m, r.w, -1 + 0.5 * i, 0.3 * i - 0.6, e);
		assert_true(fabs(e[2] - c) < 0.005 * c);
	}
	run_free(&r);
	struct vec3 at = v3(0.5, 5, 0);
	set_light(&t, LIGHT_POINT, at, v3(0, 0, 0), 0.8);
	t.s.global.caustics.photon_spacing = 0.01;
	run_pass(&r, &t, 2);
	for (int i = 0; i < 5; i++) {
		struct vec3 p = v3(-1 + 0.5 * i, 0, 0.3 * i - 0.6);
		struct vec3 to = v3_sub(p, at);
		double d = v3_length(to), cos_t = -to.y / d, D = d * 4 / 5;
		double want = 0.8 * cos_t * (D / d) * (D / d);
		floor_irradiance(r.m, r.w, p.x, p.z, e);
		assert_true(fabs(e[0] - want) < 0.005 * want);
	}
	run_free(&r);
}

/* A spotlight (hotspot 10, falloff 20 degrees, down) through the same
 * pass-through caster: C cos (D/d)^2 inside the hotspot, nothing past
 * the falloff cone. */
static void t_spotlight_cone(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.01;
	add_floor(&t, 0);
	struct sc_object *o = add_box(&t, v3(-3, 0.5, -3), v3(3, 1, 3), 1);
	o->photons.target = true;
	t.pig[1].colour = (struct rgbft){ 1, 1, 1, 0, 1 };
	struct vec3 at = v3(0, 5, 0);
	set_light(&t, LIGHT_SPOT, at, v3(0, 0, 0), 1);
	t.light.radius = 10;
	t.light.falloff = 20;
	struct run r;
	run_pass(&r, &t, 2);
	cs_real e[3];
	for (int i = 0; i < 5; i++) {
		double ang = (2 * i) * PI / 180, x = 5 * tan(ang);
		double d = 5 / cos(ang), D = 4 / cos(ang);
		double want = cos(ang) * (D / d) * (D / d);
		floor_irradiance(r.m, r.w, x, 0, e);
		assert_true(fabs(e[0] - want) < 0.005 * want);
		floor_irradiance(r.m, r.w, 0, 5 * tan((22 + 2 * i) * PI / 180), e);
		assert_true(fabs(e[0]) < 1e-3);
	}
	run_free(&r);
}

/* Shadows by negative power behind a flat mirror (which sends nothing to
 * the floor itself): with the direct light C everywhere, direct plus map
 * is 0 in the umbra and C outside within 2 % (ordinary shadow rays give
 * exactly 0 and C) at two splat widths from the shadow's edge, and the
 * power taken is C times the shadow's area. */
static void t_negative_shadow(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.01;
	t.s.global.caustics.shadow_rays_negative = true;
	add_floor(&t, 0);
	/* a target: a flat mirror focuses nothing, so is no caster of its own */
	add_box(&t, v3(-0.5, 1, -0.4), v3(0.5, 1.2, 0.4), 0)->photons.target = true;
	t.pig[1].colour = (struct rgbft){ 1, 1, 1, 0, 0 };
	t.fin[1].reflection_min = t.fin[1].reflection_max =
		(struct rgbft){ 1, 1, 1, 0, 0 };
	set_light(&t, LIGHT_PARALLEL, v3(0, 10, 0), v3(0, 0, 0), 1);
	struct run r;
	run_pass(&r, &t, 2);
	assert_true(caustics_negative_shadows(r.m));
	assert_true(caustics_is_caster(r.m, &t.obj[1]));
	assert_false(caustics_is_caster(r.m, &t.obj[0]));
	assert_true(caustics_covers(r.m, &t.light, &t.obj[1]));
	assert_false(caustics_covers(r.m, &t.light, &t.obj[0]));
	run_free(&r);
	/* a light that does not refract photons leaves the shadow to the
	 * eye pass: no negative power, not covered */
	t.light.photons_refraction = false;
	run_pass(&r, &t, 2);
	assert_false(caustics_covers(r.m, &t.light, &t.obj[1]));
	assert_true(r.st.power_deposited == 0);
	run_free(&r);
	t.light.photons_refraction = true;
	run_pass(&r, &t, 2);
	assert_true(fabs(r.st.power_deposited + 0.8) < 0.01 * 0.8);
	for (int i = 0; i < 9; i++) {
		cs_real e[3];
		floor_irradiance(r.m, r.w, -0.45 + 0.1 * i, 0.35 - 0.08 * i, e);
		assert_true(fabs(1 + e[0]) < 0.02);
		floor_irradiance(r.m, r.w, 0.55 + 0.1 * i, 0.1 * i, e);
		assert_true(fabs(e[0]) < 0.02);
		floor_irradiance(r.m, r.w, 0.1 * i - 0.4, 0.45 + 0.1 * i, e);
		assert_true(fabs(e[0]) < 0.02);
	}
	run_free(&r);
}

/* POV-Ray's spotlight profile at angle cos_theta off the axis (tightness
 * 0): 1 inside the hotspot, a cubic down to 0 at the falloff. */
static double spot_profile(double cos_theta, double radius_deg,
			   double falloff_deg)
{
	double cr = cos(radius_deg * PI / 180), cf = cos(falloff_deg * PI / 180);
	if (cos_theta >= cr)
		return 1;
	if (cos_theta <= cf)
		return 0;
	double x = (cos_theta - cf) / (cr - cf);
	return (3 - 2 * x) * x * x;
}

/*
 * The negative wavefront takes, where it lands, the light that the blocked
 * wavefront would have brought there, and no more (paper 3.3): a spotlight
 * (hotspot 1, falloff 2 degrees) skims a floor 0.6 below it, its whole
 * cone blocked by an absorbing target box, so its shadow starts 17 away
 * and runs along the floor at grazing incidence, the wavefront spreading
 * ever faster.  The map must cancel the eye pass's direct light
 * C cos profile there (which ignores casters).  Over x in [24, 60] on
 * the cone's axis (z = 0) the residue direct + map is within 1 % of
 * C cos at every point and 0.5 % on the mean: gaussians reaching 2.1
 * ray spacings over a wavefront whose spacing grows toward the horizon
 * left a residue falling to -2 % at x = 60; tents leave the second-order
 * +0.4 % of neighbour-to-neighbour footprints on a convex spread.  Off
 * the axis, z = 0.01 (x + 6) (half the hotspot's 1 degree) stays within
 * 3 %, and z = 0.02 (x + 6) (1.15 degrees, in the falloff) within 5 %:
 * there the map's texel (0.25 across at x = 50, a quarter degree) blurs
 * the profile's curvature, |p''| sigma^2 / 2 of about 3 %.  From x = 20
 * the residue is within 3 % (the shadow starts at 17).  In all, such a
 * shadow takes far more power than the box intercepted, as POV-Ray's
 * lights do not fall off (caustics.h); the stats say so apart.
 */
static void t_negative_shadow_takes_only_what_was_blocked(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.shadow_rays_negative = true;
	t.s.global.caustics.density = 4e6;
	add_floor(&t, 0);
	struct sc_object *o = add_object(&t, OBJ_BOX, 0, 0, 0.6, 0, 0);
	o->u.box.corner1 = v3(-0.5, 0.3, -0.3);
	o->u.box.corner2 = v3(0.5, 0.9, 0.3);
	o->photons.target = true;
	struct vec3 at = v3(-6, 0.6, 0);
	set_light(&t, LIGHT_SPOT, at, v3(0, 0.6, 0), 1);
	t.light.radius = 1;
	t.light.falloff = 2;
	struct run r;
	run_pass(&r, &t, 2);
	double sum = 0, worst_axis = 0, worst = 0, worst_falloff = 0;
	int n = 0;
	for (double x = 20; x <= 60; x += 1)
		for (int j = -2; j <= 2; j++) {
			double z = 0.01 * j * (x + 6);
			struct vec3 to = v3_sub(v3(x, 0, z), at);
			double d = v3_length(to), c_cos = 0.6 / d;
			double direct = c_cos * spot_profile(to.x / d, 1, 2);
			cs_real e[3];
			floor_irradiance(r.m, r.w, x, z, e);
			double residue = fabs((direct + e[0]) / c_cos);
			if (j == -2 || j == 2)
				worst_falloff = fmax(worst_falloff, residue);
			else
				worst = fmax(worst, residue);
			if (j == 0 && x >= 24) {
				sum += (direct + e[0]) / c_cos;
				n++;
				worst_axis = fmax(worst_axis, residue);
			}
		}
	print_message("# grazing negative shadow: residue on the axis worst %.4f, "
		      "mean %+.4f; hotspot %.4f; falloff %.4f\n", worst_axis,
		      sum / n, worst, worst_falloff);
	assert_true(worst_axis < 0.01);
	assert_true(fabs(sum / n) < 0.005);
	assert_true(worst < 0.03);
	assert_true(worst_falloff < 0.05);
	/* one achromatic shadow ray per blocked cell, all of it taken */
	assert_true(r.st.power_shadow < -10 * r.st.power_sent);
	assert_true(fabs(r.st.power_carried - r.st.power_shadow) <
		    1e-6 * r.st.power_sent);
	run_free(&r);
}

/* Dispersion: a thin white beam at 60 degrees through a flint slab
 * (n_d 1.7, Abbe 20, 2 thick, 1 above the floor) lands wavelength lambda
 * at x = 2 tan(theta_t(lambda)) + tan(60), Snell.  Each RGB channel's
 * centroid on the floor must sit at the Snell positions of the
 * wavefronts weighted by their share of that channel. */
static void t_dispersion_follows_snell(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.spectral_samples = 8;
	t.s.global.caustics.photon_spacing = 0.004;
	add_floor(&t, 0);
	add_box(&t, v3(-3, 1, -3), v3(5, 3, 3), 0);
	t.in[1].ior = 1.7;
	t.in[1].dispersion = 1;
	t.in[1].glass = (struct sc_glass){ .kind = GLASS_ND_ABBE, .nd = 1.7,
					   .abbe = 20 };
	t.obj[1].interior = &t.in[1];
	double th = 60 * PI / 180;
	struct vec3 d = v3(sin(th), -cos(th), 0);
	set_light(&t, LIGHT_CYLINDER, v3_madd(v3(0, 3, 0), d, -10), v3(0, 3, 0), 1);
	t.light.radius = t.light.falloff = 0.05;
	struct run r;
	run_pass(&r, &t, 2);
	assert_int_equal(r.st.waves, 8);
	double u[8], want[3] = { 0, 0, 0 }, wsum[3] = { 0, 0, 0 };
	cs_real lambda[8];
	for (int i = 0; i < 8; i++)
		u[i] = 0.5;
	spec_stratified_wavelengths(8, u, lambda);
	double lo = 1e9, hi = -1e9;
	for (int i = 0; i < 8; i++) {
		double n = optics_ior_at(&t.in[1], lambda[i]);
		double st = sin(th) / n, ct = sqrt(1 - st * st);
		double x = 2 * st / ct + tan(th);
		double T = (1 - fresnel(cos(th), 1, n)) * (1 - fresnel(ct, n, 1));
		cs_real w[3], c1[3] = { 1, 1, 1 };
		spec_rgb_weight(lambda[i], w);
		double v = spec_rgb_to_value(c1, lambda[i]);
		for (int c = 0; c < 3; c++) {
			want[c] += w[c] * v * T * x;
			wsum[c] += w[c] * v * T;
		}
		lo = fmin(lo, x);
		hi = fmax(hi, x);
	}
	double got[3] = { 0, 0, 0 }, gsum[3] = { 0, 0, 0 };
	for (double x = lo - 0.25; x < hi + 0.25; x += 0.002)
		for (double z = -0.1; z <= 0.1; z += 0.002) {
			cs_real e[3];
			floor_irradiance(r.m, r.w, x, z, e);
			for (int c = 0; c < 3; c++) {
				got[c] += e[c] * x;
				gsum[c] += e[c];
			}
		}
	double spread = want[0] / wsum[0] - want[2] / wsum[2];
	assert_true(spread > 0.03);	/* red lands farther than blue */
	for (int c = 0; c < 3; c++)
		assert_true(fabs(got[c] / gsum[c] - want[c] / wsum[c]) <
			    0.02 * spread);
	run_free(&r);
}

/* The same slab with 4 wavelengths and a beam (0.008 wide) narrower than
 * the steps between their images (0.011 to 0.032): each ray's splat spreads toward its spectral
 * neighbours' landing points, so the spectrum has no gaps between the
 * images (without it the floor between them would be dark). */
static void t_spectrum_is_continuous(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.spectral_samples = 4;
	t.s.global.caustics.photon_spacing = 0.0005;
	add_floor(&t, 0);
	add_box(&t, v3(-3, 1, -3), v3(5, 3, 3), 0);
	t.in[1] = (struct sc_interior){ .ior = 1.7, .dispersion = 1,
		.glass = { .kind = GLASS_ND_ABBE, .nd = 1.7, .abbe = 20 } };
	t.obj[1].interior = &t.in[1];
	double th = 60 * PI / 180;
	struct vec3 d = v3(sin(th), -cos(th), 0);
	set_light(&t, LIGHT_CYLINDER, v3_madd(v3(0, 3, 0), d, -10), v3(0, 3, 0), 1);
	t.light.radius = t.light.falloff = 0.004;
	struct run r;
	run_pass(&r, &t, 2);
	double u[4] = { 0.5, 0.5, 0.5, 0.5 }, x[4];
	cs_real lambda[4];
	spec_stratified_wavelengths(4, u, lambda);
	for (int i = 0; i < 4; i++) {
		double n = optics_ior_at(&t.in[1], lambda[i]), st = sin(th) / n;
		x[i] = 2 * st / sqrt(1 - st * st) + tan(th);
	}
	assert_true(x[3] - x[0] > 0.05);	/* blue lands nearest, red farthest */
	double lo = 1e9, hi = 0;
	for (double xx = x[0]; xx <= x[3]; xx += 0.0005) {
		cs_real e[3];
		floor_irradiance(r.m, r.w, xx, 0, e);
		lo = fmin(lo, e[0] + e[1] + e[2]);
		hi = fmax(hi, e[0] + e[1] + e[2]);
	}
	assert_true(hi > 0 && lo > 0.1 * hi);
	run_free(&r);
}

/* Caustic irradiance on the surface a ray from org along dir hits. */
static void irradiance_along(const struct caustic_maps *m,
			     const struct world *w, struct vec3 org,
			     struct vec3 dir, cs_real e[3])
{
	struct ray r = { org, dir, 0, INFINITY, 0 };
	struct hit h;
	assert_true(world_intersect(w, &r, &h));
	caustics_irradiance(m, &h, e);
}

/* A diffuse sphere lit straight down through a pass-through caster: its
 * caustic irradiance is the direct light's, C cos(theta) at colatitude
 * theta, within 1 % from 8 to 68 degrees (nearer the rim the splats'
 * width shows).  Read per chart area (longitude times radius) it came
 * out sin(theta) of that: 0.36 at 22 degrees. */
static void t_sphere_receiver(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.01;
	add_floor(&t, -5);
	struct sc_object *o = add_box(&t, v3(-2, 2, -2), v3(2, 2.5, 2), 1);
	o->photons.target = true;
	t.pig[1].colour = (struct rgbft){ 1, 1, 1, 0, 1 };
	struct sc_object *b = add_object(&t, OBJ_SPHERE, 0, 0, 0.6, 0, 0);
	b->u.sphere.centre = v3(0, 0, 0);
	b->u.sphere.radius = 1;
	set_light(&t, LIGHT_PARALLEL, v3(0, 10, 0), v3(0, 0, 0), 1);
	struct run r;
	run_pass(&r, &t, 2);
	for (int i = 0; i < 7; i++) {
		double th = (8 + 10 * i) * PI / 180, phi = 0.7 * i + 0.3;
		struct vec3 n = v3(sin(th) * cos(phi), cos(th), sin(th) * sin(phi));
		cs_real e[3];
		irradiance_along(r.m, r.w, v3_scale(n, 1.5), v3_neg(n), e);
		assert_true(fabs(e[0] - cos(th)) < 0.01 * cos(th));
	}
	run_free(&r);
}

/* The same with the sphere a mesh of NU x NV latitude-longitude cells with
 * its normals at the vertices (mesh_atlas.c): at points anywhere on the
 * faces, near their edges too, the irradiance is the direct light's by
 * the interpolated normal, as the eye pass shades it: 22 of the 24 points
 * within 0.25 %, two within 5.1 % (a bump over a face edge at 53 and at
 * 60 degrees, not yet explained; the kernels' change of map level where
 * the footprint's chart area jumps is the likely cause).
 * When each face was its own chart the splats stopped at the edges and
 * only 2 points were within 1 %, the worst 90 % low. */
#define NU 48
#define NV 24
static void t_mesh_sphere_receiver(void **state)
{
	(void)state;
	static struct vec3 v[NU * (NV + 1)];
	static uint32_t f[2 * NU * NV][3];
	size_t nf = 0;
	for (int j = 0; j <= NV; j++)
		for (int i = 0; i < NU; i++) {
			double th = PI * j / NV, phi = 2 * PI * i / NU;
			v[j * NU + i] = v3(sin(th) * cos(phi), cos(th),
					   sin(th) * sin(phi));
		}
	for (uint32_t j = 0; j < NV; j++)
		for (uint32_t i = 0; i < NU; i++) {
			uint32_t a = j * NU + i, b = j * NU + (i + 1) % NU;
			if (j > 0)
				memcpy(f[nf++], (uint32_t[3]){ a, b, a + NU },
				       sizeof f[0]);
			if (j < NV - 1)
				memcpy(f[nf++], (uint32_t[3]){ b, b + NU, a + NU },
				       sizeof f[0]);
		}
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.01;
	add_floor(&t, -5);
	struct sc_object *o = add_box(&t, v3(-2, 2, -2), v3(2, 2.5, 2), 1);
	o->photons.target = true;
	t.pig[1].colour = (struct rgbft){ 1, 1, 1, 0, 1 };
	struct sc_object *m = add_object(&t, OBJ_MESH, 0, 0, 0.6, 0, 0);
	m->u.mesh = (struct sc_mesh){ .vertices = v, .nvertices = NU * (NV + 1),
		.normals = v, .nnormals = NU * (NV + 1), .faces = f,
		.face_normals = f, .nfaces = nf };
	set_light(&t, LIGHT_PARALLEL, v3(0, 10, 0), v3(0, 0, 0), 1);
	struct run r;
	run_pass(&r, &t, 2);
	int close = 0;
	for (int i = 0; i < 24; i++) {
		double th = (8 + 2.5 * i) * PI / 180, phi = 0.77 * i + 0.3;
		struct vec3 n = v3(sin(th) * cos(phi), cos(th), sin(th) * sin(phi));
		struct ray ray = { v3_scale(n, 1.5), v3_neg(n), 0, INFINITY, 0 };
		struct hit h;
		assert_true(world_intersect(r.w, &ray, &h));
		cs_real e[3];
		caustics_irradiance(r.m, &h, e);
		double want = v3_dot(v3_normalize(h.ns), v3(0, 1, 0));
		assert_true(fabs(e[0] - want) < 0.06 * want);
		close += fabs(e[0] - want) < 0.01 * want;
	}
	assert_true(close >= 20);
	run_free(&r);
}
#undef NU
#undef NV

/* Mean, least and greatest caustic irradiance over [-1, 1]^2 on the pool
 * floor (a box under water whose surface is the plane y = 1), with the
 * surface flat or bumped by two crossed cosine waves (the paper's pool:
 * one plane, a bump map). */
static void pool_floor(bool waves, double out[3])
{
	struct tscene t;
	tscene_init(&t);
	t.s.global.caustics.photon_spacing = 0.02;
	struct sc_object *fl = add_object(&t, OBJ_BOX, 0, 0, 0.6, 0, 0);
	fl->u.box.corner1 = v3(-2, -0.1, -2);
	fl->u.box.corner2 = v3(2, 0, 2);
	struct sc_object *water = add_object(&t, OBJ_PLANE, 1, 0, 0, 0, 1.33);
	water->u.plane.normal = v3(0, 1, 0);
	water->u.plane.distance = 1;
	struct sc_cosine_wave wv[2] = {
		{ v3(1, 0, 0), 0.01, 0.5, 0 },
		{ v3(0.6, 0, 0.8), 0.008, 0.37, 1 },
	};
	struct sc_normal nrm = { .amount = 1, .bump_size = 1 };
	nrm.pattern.kind = PAT_COSINE_WAVES;
	nrm.pattern.waves = wv;
	nrm.pattern.nwaves = 2;
	nrm.pattern.xf = xf_identity();
	if (waves)
		t.tex[1].normal = &nrm;
	set_light(&t, LIGHT_PARALLEL, v3(0, 10, 0), v3(0, 0, 0), 1);
	struct run r;
	run_pass(&r, &t, 2);
	double sum = 0, lo = 1e9, hi = -1e9;
	int n = 0;
	for (double x = -1; x < 1; x += 0.01)
		for (double z = -1; z < 1; z += 0.01, n++) {
			cs_real e[3];
			irradiance_along(r.m, r.w, v3(x, 0.5, z), v3(0, -1, 0), e);
			sum += e[0];
			lo = fmin(lo, e[0]);
			hi = fmax(hi, e[0]);
		}
	out[0] = sum / n;
	out[1] = lo;
	out[2] = hi;
	run_free(&r);
}

/* Flat water: uniform 1 - R on the floor; waves: a caustic network
 * (irradiance varying several-fold) whose mean is still the flat value
 * within 2 % (the light is only redistributed). */
static void t_pool_waves_keep_mean(void **state)
{
	(void)state;
	double flat[3], wavy[3], R = fresnel(1, 1, 1.33);
	pool_floor(false, flat);
	assert_true(fabs(flat[1] - (1 - R)) < 0.005 && fabs(flat[2] - (1 - R)) < 0.005);
	pool_floor(true, wavy);
	assert_true(wavy[2] > 2 * flat[0] && wavy[1] < 0.5 * flat[0]);
	assert_true(fabs(wavy[0] - flat[0]) < 0.02 * flat[0]);
}

/* Nothing to do: no casters, or a light that cannot see them. */
static void t_skips_what_is_not_needed(void **state)
{
	(void)state;
	struct tscene t;
	tscene_init(&t);
	add_floor(&t, 0);
	set_light(&t, LIGHT_POINT, v3(0, 5, 0), v3(0, 0, 0), 1);
	struct run r;
	run_pass(&r, &t, 1);
	assert_null(r.m);
	assert_true(r.st.skipped && r.st.ncasters == 0);
	run_free(&r);
	add_ball(&t, v3(0, -3, 0), 1, 1.5);	/* under the floor */
	run_pass(&r, &t, 1);
	assert_null(r.m);
	assert_true(r.st.skipped && r.st.ncasters == 1 && r.st.nlights_shot == 0);
	assert_true(r.st.rays_shot == 0);
	run_free(&r);
	t.s.global.caustics.enabled = false;
	t.obj[1].u.sphere.centre = v3(0, 2, 0);
	run_pass(&r, &t, 1);
	assert_null(r.m);
	run_free(&r);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_footprint_regular_and_sheared),
		cmocka_unit_test(t_footprint_at_wavefront_edges),
		cmocka_unit_test(t_footprint_rejects_chart_seam),
		cmocka_unit_test(t_fan_reaches_the_neighbours),
		cmocka_unit_test(t_cube_geometry),
		cmocka_unit_test(t_cube_marks_conservatively),
		cmocka_unit_test(t_cube_marks_tiny_casters),
		cmocka_unit_test(t_beam_marks_disc),
		cmocka_unit_test(t_slab_energy),
		cmocka_unit_test(t_sides_have_their_own_maps),
		cmocka_unit_test(t_spacing_mult_scales_density),
		cmocka_unit_test(t_ball_lens_focus),
		cmocka_unit_test(t_area_light_blurs_the_focus),
		cmocka_unit_test(t_area_light_jitter_smooths_penumbra),
		cmocka_unit_test(t_flat_water_uniform),
		cmocka_unit_test(t_threads_do_not_matter),
		cmocka_unit_test(t_runs_match_one_run),
		cmocka_unit_test(t_pass_through_matches_direct),
		cmocka_unit_test(t_spotlight_cone),
		cmocka_unit_test(t_negative_shadow),
		cmocka_unit_test(t_negative_shadow_takes_only_what_was_blocked),
		cmocka_unit_test(t_dispersion_follows_snell),
		cmocka_unit_test(t_spectrum_is_continuous),
		cmocka_unit_test(t_pool_waves_keep_mean),
		cmocka_unit_test(t_sphere_receiver),
		cmocka_unit_test(t_mesh_sphere_receiver),
		cmocka_unit_test(t_skips_what_is_not_needed),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
