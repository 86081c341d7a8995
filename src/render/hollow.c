/*
 * hollow: the plain solids (objects without interior, not hollow) a ray
 * is in.  POV-Ray tells them as its ray interior list tells any interior
 * (trace.cpp ComputeRefraction): passing a surface whose interior is in
 * the list removes it, else adds it, whatever the normal says; so a
 * transparent polygon or disc also shuts media off behind it, as POV-Ray
 * renders it.  The key here is the leaf object hit; a CSG's leaves share
 * one interior in POV-Ray, so a ray leaving a closed leaf (by its normal)
 * whose key is not listed leaves the innermost solid instead (entered
 * through another leaf of the same CSG: cscene keeps no parent).
 */
#include "cscene.h"

#include <string.h>

#include "geom/geom.h"
#include "render/hollow.h"

void hollow_start(const struct world *w, struct vec3 p, struct trace_media *m)
{
	size_t n = world_plain_solids_containing(w, p, m->plain, TRACE_MAX_PLAIN);
	m->nplain = (int)(n < TRACE_MAX_PLAIN ? n : TRACE_MAX_PLAIN);
}

static void drop(struct trace_media *m, int k)
{
	memmove(m->plain + k, m->plain + k + 1,
		(size_t)(m->nplain - k - 1) * sizeof *m->plain);
	m->nplain--;
}

void hollow_cross(const struct trace_media *m, const struct hit *h,
		  bool entering, struct trace_media *after)
{
	*after = *m;
	for (int k = after->nplain - 1; k >= 0; k--)
		if (after->plain[k] == h->obj) {
			drop(after, k);
			return;
		}
	bool closed = h->leaf && !h->leaf->csg && h->leaf->ops->inside;
	if (!entering && closed && after->nplain > 0)
		drop(after, after->nplain - 1);
	else if (after->nplain < TRACE_MAX_PLAIN)
		after->plain[after->nplain++] = h->obj;
}
