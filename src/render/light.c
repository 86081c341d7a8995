/*
 * light: light directions, attenuation and area-light sample positions with
 * POV-Ray 3.7's formulas (lighting/point.cpp Attenuate_Light, render/trace.cpp
 * ComputeOneWhiteLightRay and the area-light grid of
 * TraceAreaLightSubsetShadowRay), and the light pass's jittered points
 * (Kensler's correlated multi-jittered sampling).  Spotlight radius and falloff are angles in
 * degrees in the scene; cylinder radius and falloff are distances.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <stdint.h>

#include "render/light.h"

#define DEG_TO_RAD (CS_PI / 180.0)

/* POV-Ray's EPSILON for "no fade distance" */
#define FADE_DISTANCE_EPSILON 1e-10

/* A fade with fade_distance 0 is pow(d, -fade_power), unbounded at d = 0. */
#define MAX_ATTENUATION 1e30

void light_prepare(struct light *l, const struct sc_light *sc)
{
	l->sc = sc;
	struct vec3 axis = v3_sub(sc->point_at, sc->location);
	/* point_at on the light itself: POV-Ray leaves the direction zero,
	 * which darkens spotlights entirely; pointing down keeps them sane */
	l->axis = v3_dot(axis, axis) > 0 ? v3_normalize(axis) : v3(0, -1, 0);
	l->cos_radius = cos(sc->radius * DEG_TO_RAD);
	l->cos_falloff = cos(sc->falloff * DEG_TO_RAD);
	l->is_area = sc->area_size1 > 0 && sc->area_size2 > 0;
}

static bool is_beam(const struct light *l)
{
	return l->sc->kind == LIGHT_PARALLEL || l->sc->kind == LIGHT_CYLINDER;
}

void light_toward(const struct light *l, struct vec3 offset, struct vec3 p,
		  struct vec3 *dir, cs_real *distance)
{
	struct vec3 centre = v3_add(l->sc->location, offset);
	if (is_beam(l)) {
		/* an area beam aims from each of its points at point_at */
		struct vec3 back = v3_sub(centre, l->sc->point_at);
		*dir = v3_dot(back, back) > 0 ? v3_normalize(back) : v3_neg(l->axis);
		*distance = v3_dot(v3_sub(centre, p), *dir);
		return;
	}
	struct vec3 to = v3_sub(centre, p);
	*distance = v3_length(to);
	*dir = *distance > 0 ? v3_scale(to, 1 / *distance) : v3(0, 1, 0);
}

cs_real light_cubic_spline(cs_real low, cs_real high, cs_real pos)
{
	if (pos < low)
		return 0;
	if (pos >= high)
		return 1;
	/* low < pos < high here, so high - low > 0 */
	cs_real x = (pos - low) / (high - low);
	return (3 - 2 * x) * x * x;
}

static cs_real spot_factor(const struct light *l, struct vec3 dir)
{
	cs_real cos_theta = -v3_dot(dir, l->axis);
	if (cos_theta <= 0)
		return 0;
	cs_real a = pow(cos_theta, l->sc->tightness);
	if (l->cos_radius > 0 && cos_theta < l->cos_radius)
		a *= light_cubic_spline(l->cos_falloff, l->cos_radius, cos_theta);
	return a;
}

/* POV-Ray's beam: full inside radius, a cubic down to zero at falloff,
 * nothing outside falloff or behind the light. */
static cs_real cylinder_factor(const struct light *l, struct vec3 p)
{
	struct vec3 v = v3_sub(p, l->sc->location);
	cs_real along = v3_dot(v, l->axis);
	cs_real falloff = l->sc->falloff, radius = l->sc->radius;
	if (along <= 0 || falloff <= 0)
		return 0;
	cs_real off_axis = v3_length(v3_madd(v, l->axis, -along));
	if (off_axis >= falloff)
		return 0;
	cs_real rest = 1 - off_axis / falloff;
	cs_real a = pow(rest, l->sc->tightness);
	if (radius > 0 && off_axis > radius)
		a *= light_cubic_spline(0, 1 - radius / falloff, rest);
	return a;
}

static cs_real fade_factor(const struct sc_light *sc, cs_real distance)
{
	if (sc->fade_power <= 0)
		return 1;
	cs_real d = fabs(distance);
	cs_real a;
	if (fabs(sc->fade_distance) >= FADE_DISTANCE_EPSILON)
		a = 2 / (1 + pow(d / sc->fade_distance, sc->fade_power));
	else
		a = pow(d, -sc->fade_power);
	return isfinite(a) ? fmin(a, MAX_ATTENUATION) : MAX_ATTENUATION;
}

cs_real light_attenuation(const struct light *l, struct vec3 p, struct vec3 dir,
			  cs_real distance)
{
	cs_real a = 1;
	if (l->sc->kind == LIGHT_SPOT)
		a = spot_factor(l, dir);
	else if (l->sc->kind == LIGHT_CYLINDER)
		a = cylinder_factor(l, p);
	if (a > 0)
		a *= fade_factor(l->sc, distance);
	return a;
}

void light_area_axes(const struct light *l, struct vec3 dir, struct vec3 *axis1,
		     struct vec3 *axis2)
{
	*axis1 = l->sc->area_axis1;
	*axis2 = l->sc->area_axis2;
	if (!l->sc->orient)
		return;
	/* too close to z for a cross product with it: use y */
	struct vec3 helper = fabs(fabs(dir.z) - 1) < 0.01 ? v3(0, 1, 0) : v3(0, 0, 1);
	cs_real len = v3_length(l->sc->area_axis1);
	struct vec3 a1 = v3_normalize(v3_cross(dir, helper));
	struct vec3 a2 = v3_normalize(v3_cross(dir, a1));
	*axis1 = v3_scale(a1, len);
	*axis2 = v3_scale(a2, len);
}

/* Position in [-1/2, 1/2] of grid coordinate u along an axis of n points. */
static cs_real grid_position(cs_real u, int n)
{
	return n > 1 ? u / (n - 1) - 0.5 : 0;
}

struct vec3 light_area_offset(const struct light *l, struct vec3 axis1,
			      struct vec3 axis2, cs_real u, cs_real v)
{
	int n1 = l->sc->area_size1, n2 = l->sc->area_size2;
	cs_real ju = grid_position(u, n1), jv = grid_position(v, n2);
	if (l->sc->circular && n1 > 1 && n2 > 1) {
		/* POV-Ray squeezes each square shell onto a circle; the 0.001
		 * keeps the centre off the origin (no 0/0) */
		ju += 0.001;
		jv += 0.001;
		cs_real scale = fmax(fabs(ju), fabs(jv)) / sqrt(ju * ju + jv * jv);
		ju *= scale;
		jv *= scale;
	}
	return v3_add(v3_scale(axis1, ju), v3_scale(axis2, jv));
}

/* Kensler, "Correlated Multi-Jittered Sampling", Pixar Technical Memo
 * 13-01 (2013), listing 3: element i of a pseudo-random permutation of
 * 0 .. l - 1 chosen by p (a hash walked in cycles below l). */
static uint32_t cmj_permute(uint32_t i, uint32_t l, uint32_t p)
{
	uint32_t w = l - 1;
	w |= w >> 1;
	w |= w >> 2;
	w |= w >> 4;
	w |= w >> 8;
	w |= w >> 16;
	do {
		i ^= p;
		i *= 0xe170893d;
		i ^= p >> 16;
		i ^= (i & w) >> 4;
		i ^= p >> 8;
		i *= 0x0929eb3f;
		i ^= p >> 23;
		i ^= (i & w) >> 1;
		i *= 1 | p >> 27;
		i *= 0x6935fa69;
		i ^= (i & w) >> 11;
		i *= 0x74dcb303;
		i ^= (i & w) >> 2;
		i *= 0x9e501cc3;
		i ^= (i & w) >> 2;
		i *= 0xc860a3df;
		i &= w;
		i ^= i >> 5;
	} while (i >= l);
	return (i + p) % l;
}

/* The memo's listing 4: a hash of i and p in [0, 1). */
static double cmj_random(uint32_t i, uint32_t p)
{
	i ^= p;
	i ^= i >> 17;
	i ^= i >> 10;
	i *= 0xb36534e5;
	i ^= i >> 12;
	i ^= i >> 21;
	i *= 0x93fc4795;
	i ^= 0xdf6e307f;
	i ^= i >> 17;
	i *= 1 | p >> 18;
	return i * (1.0 / 4294967296.0);
}

void light_area_jittered(const struct sc_light *l, int i, int j, int m1,
			 int m2, unsigned seed, cs_real *u, cs_real *v)
{
	assert(i >= 0 && i < m1 && j >= 0 && j < m2);
	uint32_t s = (uint32_t)(j * m1 + i), p = seed;
	uint32_t sx = cmj_permute((uint32_t)i, (uint32_t)m1, p * 0xa511e9b3);
	uint32_t sy = cmj_permute((uint32_t)j, (uint32_t)m2, p * 0x63d83595);
	double x = (i + (sy + cmj_random(s, p * 0xa399d265)) / m2) / m1;
	double y = (j + (sx + cmj_random(s, p * 0x711ad6a5)) / m1) / m2;
	*u = x * l->area_size1 - 0.5;
	*v = y * l->area_size2 - 0.5;
}
