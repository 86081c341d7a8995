/*
 * csg.c: union, merge, intersection and difference, as POV-Ray classifies
 * them: a hit on one child's surface belongs to the compound's surface
 * when the point is (union) anywhere, (merge) inside no other child,
 * (intersection) inside every other child, (difference) outside every
 * subtracted child when it is on the first child, or inside the first and
 * outside the other subtracted ones when it is on a subtracted child.  The
 * hits of each child are walked in order by asking again from the last t
 * (primitives return roots strictly beyond tmin, computed the same way
 * every time, so the walk neither repeats nor skips), and each child's
 * first kept hit competes for the closest.
 *
 * Normals point out of the resulting solid: a subtracted child's normal is
 * flipped (its outside is the compound's inside), and so is everything for
 * an inverse compound.  An inverse union is POV-Ray's intersection of
 * inverted children, which has no internal surfaces: it is classified as a
 * merge.  A clip (clipped_by) keeps the hits on its first child that are
 * inside its second, and is inside where both are.
 */
#include "cscene.h"

#include <math.h>

#include "geom/geom.h"

static enum csg_op effective_op(const struct shape *s)
{
	if (s->inverse && s->u.csg.op == CSG_UNION)
		return CSG_MERGE;
	return s->u.csg.op;
}

static bool inside_any_but(const struct shape *s, size_t from, size_t skip,
			   struct vec3 p)
{
	for (size_t j = from; j < s->u.csg.nchildren; j++)
		if (j != skip && shape_inside(s->u.csg.children[j], p))
			return true;
	return false;
}

static bool inside_all_but(const struct shape *s, size_t skip, struct vec3 p)
{
	for (size_t j = 0; j < s->u.csg.nchildren; j++)
		if (j != skip && !shape_inside(s->u.csg.children[j], p))
			return false;
	return true;
}

/* Whether a hit at p on child i is on the compound's surface. */
static bool keeps(const struct shape *s, enum csg_op op, size_t i,
		  struct vec3 p)
{
	switch (op) {
	case CSG_UNION:
		return true;
	case CSG_MERGE:
		return !inside_any_but(s, 0, i, p);
	case CSG_INTERSECTION:
		return inside_all_but(s, i, p);
	case CSG_DIFFERENCE:
		if (i == 0)
			return !inside_any_but(s, 1, i, p);
		return shape_inside(s->u.csg.children[0], p) &&
		       !inside_any_but(s, 1, i, p);
	case CSG_CLIP:
		return i == 0 && shape_inside(s->u.csg.children[1], p);
	}
	return false;
}

bool csg_intersect(const struct shape *s, const struct geom_ray *r,
		   struct geom_hit *h)
{
	enum csg_op op = effective_op(s);
	struct geom_ray cr = *r;
	bool found = false;
	/* a clip's own surface is never kept: only the object is walked */
	size_t walked = op == CSG_CLIP ? 1 : s->u.csg.nchildren;
	for (size_t i = 0; i < walked; i++) {
		const struct shape *c = s->u.csg.children[i];
		struct geom_hit ch;
		cr.tmin = r->tmin;
		while (shape_intersect_local(c, &cr, &ch)) {
			shape_hit_finish(c, &ch);
			if (keeps(s, op, i, ch.p)) {
				if (op == CSG_DIFFERENCE && i > 0) {
					ch.n = v3_neg(ch.n);
					ch.ns = v3_neg(ch.ns);
				}
				*h = ch;
				found = true;
				cr.tmax = ch.t;
				break;
			}
			cr.tmin = ch.t;
		}
	}
	if (found && s->inverse) {
		h->n = v3_neg(h->n);
		h->ns = v3_neg(h->ns);
	}
	return found;
}

bool csg_inside(const struct shape *s, struct vec3 p)
{
	size_t n = s->u.csg.nchildren;
	bool in = false;
	switch (s->u.csg.op) {
	case CSG_UNION:
	case CSG_MERGE:
		in = inside_any_but(s, 0, n, p);
		break;
	case CSG_INTERSECTION:
	case CSG_CLIP:
		in = inside_all_but(s, n, p);
		break;
	case CSG_DIFFERENCE:
		in = shape_inside(s->u.csg.children[0], p) &&
		     !inside_any_but(s, 1, n, p);
		break;
	}
	return in != s->inverse;
}

bool csg_bounds(const struct shape *s, struct aabb *out)
{
	if (s->inverse)
		return false;
	struct aabb b, all = aabb_empty();
	bool any = false;
	switch (s->u.csg.op) {
	case CSG_UNION:
	case CSG_MERGE:
		for (size_t i = 0; i < s->u.csg.nchildren; i++) {
			if (!shape_bounds(s->u.csg.children[i], &b))
				return false;
			all = aabb_union(all, b);
		}
		*out = all;
		return true;
	case CSG_INTERSECTION:
	case CSG_CLIP:
		/* the overlap of the bounded children holds it */
		all = (struct aabb){ v3(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL),
				     v3(HUGE_VAL, HUGE_VAL, HUGE_VAL) };
		for (size_t i = 0; i < s->u.csg.nchildren; i++) {
			if (!shape_bounds(s->u.csg.children[i], &b))
				continue;
			all.lo = v3_max(all.lo, b.lo);
			all.hi = v3_min(all.hi, b.hi);
			any = true;
		}
		*out = all;
		return any;
	case CSG_DIFFERENCE:
		return shape_bounds(s->u.csg.children[0], out);
	}
	return false;
}
