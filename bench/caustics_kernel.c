/*
 * caustics_kernel: the light pass's adaptive kernel against fixed-radius
 * kernels (photon mapping's), on a ball lens (R = 1, n = 1.5) under a
 * parallel beam of radius 0.95 and irradiance 1 (a cylinder light, down
 * the y axis), the floor at the paraxial focus (1.5 R below the ball's
 * centre: a sharp spike in the spherical aberration's halo) and past it
 * (2 R: a bright ring, the fold caustic, around a dimmer disc).  The
 * light shoots refraction only, so every ray crosses the ball once.
 *
 * The reference is independent of the light pass: a 1D radial trace of
 * REF_RAYS rays by Snell and Fresnel, each carrying its annulus of the
 * beam, binned by landing radius into NBINS annuli.  A map's error is the
 * relative RMS over the floor, sqrt(sum A (E - E_ref)^2 / sum A E_ref^2),
 * with E the map's irradiance averaged over each annulus (SAMPLES points).
 * For each ray count it prints the light pass's time and the error of the
 * adaptive kernel and of fixed kernels of several radii.
 *
 *   caustics_kernel
 */
#include "cscene.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "accel/world.h"
#include "render/caustics.h"
#include "scene/scene.h"

#define PI 3.14159265358979323846
#define BALL_N 1.5
#define BEAM_RADIUS 0.95
#define REF_RAYS 4000000
#define NBINS 300
#define SAMPLES 96		/* map points per annulus */

/* ------------------------------------------------------- the reference */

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

/*
 * The ray entering at height h (distance from the axis) in the meridian
 * plane: (x, y) with the ball's centre at the origin and the beam along
 * -y.  Returns its landing radius on the floor y = -depth and sets
 * *t to its Fresnel transmission in and out.  Refraction by the vector
 * form of Snell's law, written out here.
 */
static double land(double h, double depth, double *t)
{
	double x = h, y = sqrt(1 - h * h);	/* entry point = its normal */
	double dx = 0, dy = -1;
	double cos1 = y, eta = 1 / BALL_N;
	double k = 1 - eta * eta * (1 - cos1 * cos1);
	double c = eta * cos1 - sqrt(k);
	double ex = eta * dx + c * x, ey = eta * dy + c * y;	/* inside */
	/* the chord: the second root of |p + s e| = 1 */
	double s = -2 * (x * ex + y * ey);
	double px = x + s * ex, py = y + s * ey;
	double cos2 = px * ex + py * ey;	/* against the inward normal -p */
	*t = (1 - fresnel(cos1, 1, BALL_N)) * (1 - fresnel(cos2, BALL_N, 1));
	double k2 = 1 - BALL_N * BALL_N * (1 - cos2 * cos2);
	double c2 = BALL_N * cos2 - sqrt(k2);
	double ox = BALL_N * ex + c2 * -px, oy = BALL_N * ey + c2 * -py;
	double u = (-depth - py) / oy;
	return fabs(px + u * ox);
}

struct ref {
	double depth, r_max, bin;
	double e[NBINS];	/* irradiance per annulus */
};

static void reference(struct ref *R, double depth)
{
	double dh = BEAM_RADIUS / REF_RAYS, t;
	R->depth = depth;
	R->r_max = 0;
	for (int i = 0; i < REF_RAYS; i++)
		R->r_max = fmax(R->r_max, land((i + 0.5) * dh, depth, &t));
	R->bin = 1.02 * R->r_max / NBINS;
	double power[NBINS] = { 0 };
	for (int i = 0; i < REF_RAYS; i++) {
		double h = (i + 0.5) * dh, r = land(h, depth, &t);
		int b = (int)(r / R->bin);
		power[b < NBINS ? b : NBINS - 1] += 2 * PI * h * dh * t;
	}
	for (int b = 0; b < NBINS; b++) {
		double a = PI * R->bin * R->bin * (2.0 * b + 1);
		R->e[b] = power[b] / a;
	}
}

/* ----------------------------------------------------------- the scene */

struct bscene {
	struct sc_scene s;
	struct sc_object obj[2];
	struct sc_object *objp[2];
	struct sc_texture tex[2];
	struct sc_pigment pig[2];
	struct sc_finish fin[2];
	struct sc_interior in;
	struct sc_light light;
};

static void make_scene(struct bscene *b, double depth, double spacing,
		       double fixed_radius)
{
	memset(b, 0, sizeof *b);
	b->s.global.spectral_samples = 1;
	b->s.global.caustics = (struct sc_caustics){
		.max_depth = 10, .min_power = 1e-4, .max_rays = 4e6,
		.enabled = true, .photon_spacing = spacing, .fixed_kernel = fixed_radius > 0,
		.fixed_radius = fixed_radius };
	b->s.lights = &b->light;
	b->s.nlights = 1;
	b->s.objects = b->objp;
	b->s.nobjects = 2;
	for (int i = 0; i < 2; i++) {
		b->objp[i] = &b->obj[i];
		b->pig[i].pattern.kind = PAT_SOLID;
		b->tex[i].pigment = &b->pig[i];
		b->tex[i].finish = &b->fin[i];
		b->obj[i].texture = &b->tex[i];
	}
	/* the floor, object 0, at y = 0; the ball's centre at y = depth */
	b->obj[0].kind = OBJ_PLANE;
	b->obj[0].u.plane.normal = v3(0, 1, 0);
	b->obj[0].u.plane.distance = 0;
	b->pig[0].colour = (struct rgbft){ 1, 1, 1, 0, 0 };
	b->fin[0].diffuse = 0.6;
	b->obj[1].kind = OBJ_SPHERE;
	b->obj[1].u.sphere.centre = v3(0, depth, 0);
	b->obj[1].u.sphere.radius = 1;
	b->pig[1].colour = (struct rgbft){ 1, 1, 1, 1, 0 };
	b->in.ior = BALL_N;
	b->in.dispersion = 1;
	b->obj[1].interior = &b->in;
	b->light.kind = LIGHT_CYLINDER;
	b->light.location = v3(0, 10, 0);
	b->light.point_at = v3(0, 0, 0);
	b->light.colour = (struct rgbft){ 1, 1, 1, 0, 0 };
	b->light.radius = b->light.falloff = BEAM_RADIUS;
	b->light.photons_refraction = true;
	b->light.photons_reflection = false;
}

static double now_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The floor's caustic irradiance at (x, z), green channel. */
static double floor_e(const struct caustic_maps *m, const struct world *w,
		      double x, double z)
{
	struct ray r = { v3(x, -1, z), v3(0, 1, 0), 0, INFINITY, 0 };
	struct hit h;
	cs_real e[3] = { 0, 0, 0 };
	if (world_intersect(w, &r, &h) && h.prim_id == 0)
		caustics_irradiance(m, &h, e);
	return e[1];
}

struct result {
	double seconds, error;
	uint64_t rays;
};

/* One light pass at ray spacing `spacing` (fixed_radius 0: adaptive),
 * and its error against R. */
static struct result run(const struct ref *R, double spacing,
			 double fixed_radius)
{
	struct bscene b;
	make_scene(&b, R->depth, spacing, fixed_radius);
	struct world_stats ws;
	struct world *w = world_build(&b.s, &ws);
	struct caustics_stats st;
	double t0 = now_seconds();
	struct caustic_maps *m = caustics_build(&b.s, w, 2, &st);
	struct result res = { now_seconds() - t0, 0, st.rays_to_casters };
	double num = 0, den = 0;
	for (int i = 0; i < NBINS; i++) {
		double sum = 0;
		for (int k = 0; k < SAMPLES; k++) {
			/* uniform in the annulus's area, angles golden-spaced */
			double f = (k + 0.5) / SAMPLES;
			double r = R->bin * sqrt(i * i + f * (2.0 * i + 1));
			double phi = 2.399963229728653 * k;
			sum += floor_e(m, w, r * cos(phi), r * sin(phi));
		}
		double a = 2.0 * i + 1, d = sum / SAMPLES - R->e[i];
		num += a * d * d;
		den += a * R->e[i] * R->e[i];
	}
	res.error = sqrt(num / den);
	caustics_free(m);
	world_free(w);
	return res;
}

/* The table for the floor `depth` below the ball's centre. */
static void table(double depth)
{
	static const double rays[] = { 1e4, 3e4, 1e5, 2e5, 1e6 };
	static const double radii[] = { 0.0025, 0.005, 0.01, 0.02, 0.04, 0.08 };
	const int nradii = (int)(sizeof radii / sizeof radii[0]);
	struct ref R;
	reference(&R, depth);
	printf("ball lens R 1, n %.2f, beam radius %.2f, floor %.1f R below "
	       "the centre;\nreference: %d rays in 1D, %d annuli to r = %.3f; "
	       "error: relative RMS over the floor\n\n", BALL_N, BEAM_RADIUS,
	       depth, REF_RAYS, NBINS, NBINS * R.bin);
	printf("%9s %-10s %8s %9s %9s\n", "rays", "kernel", "radius",
	       "time_s", "rel_rms");
	for (size_t i = 0; i < sizeof rays / sizeof rays[0]; i++) {
		double spacing = sqrt(PI * BEAM_RADIUS * BEAM_RADIUS / rays[i]);
		struct result a = run(&R, spacing, 0);
		printf("%9llu %-10s %8s %9.3f %9.4f\n",
		       (unsigned long long)a.rays, "adaptive", "-", a.seconds,
		       a.error);
		struct result best = { 0, INFINITY, 0 };
		double best_radius = 0;
		for (int j = 0; j < nradii; j++) {
			struct result f = run(&R, spacing, radii[j]);
			printf("%9llu %-10s %8.4f %9.3f %9.4f\n",
			       (unsigned long long)f.rays, "fixed", radii[j],
			       f.seconds, f.error);
			if (f.error < best.error) {
				best = f;
				best_radius = radii[j];
			}
		}
		printf("%9s best fixed (radius %.4f) / adaptive error: %.2f\n\n",
		       "", best_radius, best.error / a.error);
		fflush(stdout);
	}
}

int main(void)
{
	table(1.5);
	table(2.0);
	return 0;
}
