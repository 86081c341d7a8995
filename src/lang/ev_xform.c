/*
 * ev_xform.c: transformations as items: translate V, rotate V, scale V,
 * matrix <12 floats>, transform IDENT and transform { ... [inverse] }.
 * They compose in the order written (xf_then), as POV-Ray applies them.
 * Each one, and each composition made here, must stay in range
 * (xf_in_range): a scale of 1e39 would put float infinities in the BVH.
 */
#include "cscene.h"

#include "lang/ev.h"

static struct xform scale_of(struct cursor *c, const struct item *at)
{
	struct vec3 s = cur_vector(c, "scale: a float or vector expected");
	struct xform x;
	if (!xf_scale(s, &x))
		ev_error_item(c->E, at, "%s: scale by zero", c->what);
	return x;
}

static const struct xform *transform_value(struct cursor *c, const char *msg)
{
	const struct item *it = cur_next(c);
	if (!it)
		cur_missing(c, msg);
	if (it->kind != IT_VALUE || it->val.type != VT_TRANSFORM)
		ev_error_item(c->E, it, "%s: %s, found %s", c->what, msg,
			      ev_describe(c->E, it));
	return it->val.u.p;
}

void ev_check_xform(struct ev *E, const struct item *at, const char *what,
		    const struct xform *x)
{
	if (!xf_in_range(x))
		ev_error_item(E, at, "%s: the transform is out of range (it "
			      "scales or moves by more than 1e38, or scales by "
			      "less than 1e-38)", what);
}

static bool try_transform(struct cursor *c, const struct item *it,
			  struct xform *out)
{
	if (it->kind == IT_BLOCK && it->kw == KW_TRANSFORM) {
		*out = ev_transform_block(c->E, it);
		return true;
	}
	if (it->kind != IT_KEYWORD)
		return false;
	switch (it->kw) {
	case KW_TRANSLATE:
		*out = xf_translate(cur_vector(c, "translate: vector expected"));
		return true;
	case KW_ROTATE:
		*out = xf_rotate(cur_vector(c, "rotate: vector expected"));
		return true;
	case KW_SCALE:
		*out = scale_of(c, it);
		return true;
	case KW_MATRIX:
		*out = *transform_value(c, "matrix: <12 floats> expected");
		return true;
	case KW_TRANSFORM:
		*out = *transform_value(c, "transform: a transform identifier "
					   "or { } expected");
		return true;
	default:
		return false;
	}
}

bool ev_try_transform(struct cursor *c, const struct item *it,
		      struct xform *out)
{
	if (!try_transform(c, it, out))
		return false;
	ev_check_xform(c->E, it, c->what, out);
	return true;
}

/* transform { translate ... rotate ... IDENT ... [inverse] } */
struct xform ev_transform_block(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "transform");
	struct xform xf = xf_identity(), t;
	bool inverse = false;
	for (const struct item *it; (it = cur_next(&c));) {
		if (ev_try_transform(&c, it, &t))
			xf = xf_then(xf, t);
		else if (it->kind == IT_VALUE && it->val.type == VT_TRANSFORM)
			xf = xf_then(xf, *(const struct xform *)it->val.u.p);
		else if (it->kind == IT_KEYWORD && it->kw == KW_INVERSE)
			inverse = true;
		else
			cur_unexpected(&c, it);
		ev_check_xform(E, it, "transform", &xf);
	}
	return inverse ? xf_inverse(xf) : xf;
}
