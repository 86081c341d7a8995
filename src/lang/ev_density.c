/*
 * ev_density.c: density { } as a value, for "#declare D = density { ... }"
 * (media4.pov).  A density is a pigment in POV-Ray (Parse_Media reads it
 * with Parse_Pigment, starting from solid white), so it is kept as one,
 * under a type of its own: a density is no pigment to the script.  What a
 * medium does with it is media's business, not this file's.
 */
#include "cscene.h"

#include "lang/ev.h"

const struct sc_pigment *ev_density(struct ev *E, const struct item *blk)
{
	struct sc_pigment white = *E->default_texture->pigment;
	white.pattern.kind = PAT_SOLID;
	white.colour = (struct rgbft){ 1, 1, 1, 0, 0 };
	const struct sc_pigment *base = &white;
	struct item body = *blk;
	struct item_list rest;
	const struct item *first = blk->list->n ? &blk->list->v[0] : NULL;
	if (first && first->kind == IT_VALUE && first->val.type == VT_DENSITY) {
		/* density { D ... }: a copy of D, changed by what follows */
		base = first->val.u.p;
		rest = *blk->list;
		rest.v++;
		rest.n--;
		body.list = &rest;
	}
	return ev_pigment(E, &body, base);
}
