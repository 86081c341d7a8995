/*
 * query.c: which objects cast caustics, and world-space boxes of objects,
 * from the scene model alone (a primitive's box is its kind's reach,
 * scene/kind.h).  Every leaf's xf maps its own object space
 * to the world; CSG nodes carry none of their own.
 */
#include "cscene.h"

#include <math.h>

#include "base/xform.h"
#include "scene/kind.h"
#include "scene/query.h"

bool sc_is_csg(const struct sc_object *o)
{
	return o->kind == OBJ_UNION || o->kind == OBJ_MERGE ||
	       o->kind == OBJ_INTERSECTION || o->kind == OBJ_DIFFERENCE;
}

bool sc_any_photon_target(const struct sc_object *o)
{
	if (o->photons.target)
		return true;
	if (sc_is_csg(o))
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			if (sc_any_photon_target(o->u.csg.children[i]))
				return true;
	return false;
}

static bool colour_transmits(const struct rgbft *c)
{
	return c->f > 0 || c->t > 0;
}

static bool pigment_may_transmit(const struct sc_pigment *pig)
{
	if (!pig)
		return false;
	const struct sc_pattern *pat = &pig->pattern;
	if (pat->kind == PAT_SOLID)
		return colour_transmits(&pig->colour);
	for (size_t i = 0; i < pat->nmap; i++)
		if (colour_transmits(&pat->map[i].colour))
			return true;
	if (sc_pattern_is_list(pat->kind))
		for (int i = 0; i < 3; i++)
			if (colour_transmits(&pat->list[i]))
				return true;
	return false;
}

static bool rgb_positive(const struct rgbft *c)
{
	return c->r > 0 || c->g > 0 || c->b > 0;
}

bool sc_refracts(const struct sc_object *o)
{
	const struct sc_interior *in = o->interior;
	return in && (in->ior != 1 || in->glass.kind != GLASS_NONE) &&
	       o->texture && pigment_may_transmit(o->texture->pigment);
}

bool sc_is_specular(const struct sc_object *o)
{
	const struct sc_texture *tex = o->texture;
	bool refracts = sc_refracts(o);
	bool reflects = tex && tex->finish &&
			(rgb_positive(&tex->finish->reflection_max) ||
			 rgb_positive(&tex->finish->reflection_min));
	return refracts || reflects;
}

static struct aabb unbounded(void)
{
	return (struct aabb){ v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL),
			      v3(HUGE_VAL, HUGE_VAL, HUGE_VAL) };
}

static struct aabb csg_box(const struct sc_object *o)
{
	struct aabb b = aabb_empty();
	size_t n = o->u.csg.nchildren;
	if (o->kind == OBJ_DIFFERENCE && n)
		return sc_object_bounds(o->u.csg.children[0]);
	if (o->kind == OBJ_INTERSECTION) {
		b = unbounded();
		for (size_t i = 0; i < n; i++) {
			struct aabb c = sc_object_bounds(o->u.csg.children[i]);
			b = (struct aabb){ v3_max(b.lo, c.lo), v3_min(b.hi, c.hi) };
		}
		return b;
	}
	for (size_t i = 0; i < n; i++)
		b = aabb_union(b, sc_object_bounds(o->u.csg.children[i]));
	return b;
}

struct aabb sc_object_bounds(const struct sc_object *o)
{
	if (sc_is_csg(o))
		return o->inverse ? unbounded() : csg_box(o);
	const struct sc_kind *k = sc_kind_of(o->kind);
	struct aabb b;
	if (o->inverse || !k->extent)
		return unbounded();
	if (k->reach)
		b = k->reach(o);
	else if (!k->extent(o, &b))
		return unbounded();
	if (!isfinite(b.lo.x) || !o->has_xf)
		return b;
	return xf_aabb(&o->xf.fwd, b);
}

bool sc_bounds_finite(struct aabb b)
{
	return isfinite(b.lo.x) && isfinite(b.lo.y) && isfinite(b.lo.z) &&
	       isfinite(b.hi.x) && isfinite(b.hi.y) && isfinite(b.hi.z);
}
