/*
 * ev_bounds.c: bounding boxes of the script's objects, for POV-Ray's
 * min_extent() and max_extent().  A primitive's box is its kind's extent
 * (scene/kind.h), which holds the object and is often tighter than
 * POV-Ray's own.  Unbounded kinds, inverted objects and what contains
 * them are unbounded, which POV-Ray reports as +-1e10.
 */
#include "cscene.h"

#include <math.h>

#include "lang/ev.h"
#include "scene/kind.h"

#define UNBOUNDED 1e10	/* POV-Ray's BOUND_HUGE / 2 */

static struct aabb unbounded(void)
{
	return (struct aabb){ v3(-UNBOUNDED, -UNBOUNDED, -UNBOUNDED),
			      v3(UNBOUNDED, UNBOUNDED, UNBOUNDED) };
}

static bool is_unbounded(const struct aabb *b)
{
	return b->lo.x <= -UNBOUNDED || b->hi.x >= UNBOUNDED;
}

/* union and merge: every child; intersection and difference: inside every
 * child that is not inverted (difference inverts all but its first). */
static struct aabb csg_box(const struct ev_object *o)
{
	bool all = o->o.kind == OBJ_UNION || o->o.kind == OBJ_MERGE;
	struct aabb b = all ? aabb_empty() : unbounded(), cb;
	for (size_t i = 0; i < o->nchildren; i++) {
		const struct ev_object *c = o->children[i];
		if (!all && (c->o.inverse || (o->o.kind == OBJ_DIFFERENCE && i)))
			continue;
		ev_object_bounds(c, &cb);
		b = all ? aabb_union(b, cb)
			: (struct aabb){ v3_max(b.lo, cb.lo), v3_min(b.hi, cb.hi) };
	}
	return b;
}

/* A primitive's box is its kind's extent (geom/); CSG's is made here from
 * its children as the script holds them. */
static struct aabb local_box(const struct ev_object *o)
{
	const struct sc_kind *k = sc_kind_of(o->o.kind);
	struct aabb b;
	if (!k)
		return csg_box(o);
	if (!k->extent || !k->extent(&o->o, &b))
		return unbounded();
	return b;
}

bool ev_object_bounds(const struct ev_object *o, struct aabb *out)
{
	struct aabb b = local_box(o);
	if (o->o.inverse || is_unbounded(&b) || b.lo.x > b.hi.x) {
		*out = unbounded();
		return false;
	}
	*out = o->o.has_xf ? xf_aabb(&o->o.xf.fwd, b) : b;
	return true;
}
