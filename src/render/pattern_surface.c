/*
 * pattern_surface: POV-Ray 3.7's patterns of the surface rather than of
 * the point.  slope is the angle of the surface normal n to the plane
 * normal to its direction D, 0.5 + asin(n.D) / pi for a unit D (as
 * POV-Ray's renders show), mapped from [lo, hi] to [0, 1] and blended, by
 * the two vectors' lengths, with altitude: the pattern-space point's height
 * along A mapped the same way; each is held in [0, 1].  aoi is the angle
 * of incidence, acos(n.d) / pi with n facing the ray d (1 head on, 0.5
 * grazing).  n is the surface's normal in the world (a rotated slope
 * pattern does not turn, as in POV-Ray), turned to face the ray as
 * POV-Ray turns it, before any normal perturbation.  Off a surface (media,
 * the sky) both are 0.
 */
#include "cscene.h"

#include <math.h>

#include "render/pattern.h"
#include "render/pattern_kinds.h"

static struct vec3 facing_normal(const struct pattern_surface *s)
{
	struct vec3 n = s->hit->ns;
	return v3_dot(n, s->dir) > 0 ? v3_neg(n) : n;
}

static cs_real off_surface(const struct sc_pattern *pat, struct vec3 p)
{
	(void)pat, (void)p;
	return 0;
}

/* v from [lo, hi] to [0, 1], held there (the wave modifiers would wrap
 * it otherwise) */
static cs_real mapped(cs_real v, cs_real lo, cs_real hi)
{
	if (hi != lo)
		v = (v - lo) / (hi - lo);
	return fmin(1.0, fmax(0.0, v));
}

static cs_real slope(const struct sc_pattern *pat, struct vec3 p,
		     const struct pattern_surface *s)
{
	cs_real ls = v3_length(pat->slope_direction);
	cs_real la = v3_length(pat->altitude);
	struct vec3 n = facing_normal(s);
	cs_real c = ls > 0 ? v3_dot(n, pat->slope_direction) / ls : 0;
	cs_real v = 0.5 + asin(fmax(-1.0, fmin(1.0, c))) / CS_PI;
	v = mapped(v, pat->slope_lo, pat->slope_hi);
	if (!(la > 0))
		return v;
	cs_real h = mapped(v3_dot(p, pat->altitude) / la, pat->altitude_lo,
			   pat->altitude_hi);
	return (ls * v + la * h) / (ls + la);
}

static cs_real aoi(const struct sc_pattern *pat, struct vec3 p,
		   const struct pattern_surface *s)
{
	(void)pat, (void)p;
	cs_real c = v3_dot(facing_normal(s), v3_normalize(s->dir));
	return acos(fmax(-1.0, fmin(1.0, c))) / CS_PI;
}

const struct pattern_kind slope_pattern = { .value = off_surface,
					    .on_surface = slope };
const struct pattern_kind aoi_pattern = { .value = off_surface,
					  .on_surface = aoi };
