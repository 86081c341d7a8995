/*
 * ev_clip.c: clipped_by { OBJECT... }, POV-Ray's clip: of the object's
 * surface only what lies inside every clipping object stays, and the
 * clipping objects add no surface of their own (unlike an intersection).
 * They move with the transforms written after clipped_by, not with those
 * before it, as in POV-Ray; ev_bake.c places them so.
 */
#include "cscene.h"

#include "lang/ev.h"

void ev_clipped_by(struct ev *E, const struct item *blk, struct ev_object *o)
{
	struct cursor c;
	cur_init(&c, E, blk, "clipped_by");
	const struct ev_object *v[64];
	size_t n = 0;
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind == IT_KEYWORD && it->kw == KW_BOUNDED_BY)
			ev_unsupported(E, it->span, it->frame,
				       "'clipped_by { bounded_by }'");
		const struct ev_object *child = NULL;
		if (it->kind == IT_BLOCK && ev_is_object_keyword(it->kw))
			child = ev_object(E, it);
		else if (it->kind == IT_VALUE && it->val.type == VT_OBJECT)
			child = it->val.u.p;
		else
			cur_unexpected(&c, it);
		if (n == sizeof v / sizeof v[0])
			ev_error_item(E, it, "clipped_by: more than %zu objects",
				      sizeof v / sizeof v[0]);
		v[n++] = child;
	}
	if (n == 0)
		cur_missing(&c, "an object expected");
	struct ev_object *clip = ARENA_NEW(E->perm, struct ev_object);
	clip->o.kind = OBJ_INTERSECTION;
	clip->o.span = blk->span;
	clip->o.xf = xf_identity();
	clip->o.photons.collect = true;
	clip->o.photons.spacing_mult = 1;
	const struct ev_object **children =
		ARENA_ARRAY(E->perm, const struct ev_object *, n);
	for (size_t i = 0; i < n; i++)
		children[i] = v[i];
	clip->children = children;
	clip->nchildren = n;
	/* a second clipped_by clips the clipped object further */
	if (o->clip) {
		const struct ev_object **both =
			ARENA_ARRAY(E->perm, const struct ev_object *, 2);
		both[0] = o->clip;
		both[1] = clip;
		struct ev_object *all = ARENA_NEW(E->perm, struct ev_object);
		*all = *clip;
		all->children = both;
		all->nchildren = 2;
		/* the first one was placed before the transforms since */
		struct ev_object *first = arena_memdup(E->perm, o->clip,
						       sizeof *o->clip);
		first->o.xf = xf_then(first->o.xf,
				      xf_then(*o->clip_undo, o->o.xf));
		first->o.has_xf = true;
		both[0] = first;
		clip = all;
	}
	o->clip = clip;
	struct xform undo = xf_inverse(o->o.xf);
	o->clip_undo = arena_memdup(E->perm, &undo, sizeof undo);
}
