/*
 * ev_xform.c: transformations as items: translate V, rotate V, scale V,
 * matrix <12 floats>, transform IDENT and transform { ... [inverse] },
 * read by the rows of sch_transforms, which every block that takes
 * transforms shares.  They compose in the order written (xf_then), as
 * POV-Ray applies them.  Each one, and each composition made here, must
 * stay in range (xf_in_range): a scale of 1e39 would put float infinities
 * in the BVH.
 */
#include "cscene.h"

#include <stddef.h>

#include "lang/ev.h"
#include "lang/schema.h"

/* What a transform row reads into: the vector after the keyword, then
 * the transform its after hook makes of it. */
struct reading {
	struct vec3 v;
	struct xform x;
};

static struct reading *reading_of(void *obj)
{
	return obj;
}

static void translate(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	struct reading *r = reading_of(obj);
	r->x = xf_translate(r->v);
}

static void rotate(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	struct reading *r = reading_of(obj);
	r->x = xf_rotate(r->v);
}

static void scale(struct cursor *c, const struct item *it, void *obj)
{
	struct reading *r = reading_of(obj);
	if (!xf_scale(r->v, &r->x))
		ev_error_item(c->E, it, "%s: scale by zero", c->what);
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

static void matrix(struct cursor *c, const struct item *it, void *obj)
{
	(void)it;
	reading_of(obj)->x = *transform_value(c, "matrix: <12 floats> expected");
}

static void transform_ident(struct cursor *c, const struct item *it, void *obj)
{
	(void)it;
	reading_of(obj)->x = *transform_value(c, "transform: a transform "
					      "identifier or { } expected");
}

static void transform_block(struct cursor *c, const struct item *blk,
			    void *obj)
{
	reading_of(obj)->x = ev_transform_block(c->E, blk);
}

#define VEC offsetof(struct reading, v)

static const struct sch_param transform_rows[] = {
	{ KW_TRANSLATE, SCH_VECTOR, VEC, .after = translate,
	  .pov = "Translate" },
	{ KW_ROTATE, SCH_VECTOR, VEC, .after = rotate, .pov = "Rotate" },
	{ KW_SCALE, SCH_VECTOR, VEC, .after = scale, .pov = "Scale",
	  .expect = "a float or vector expected" },
	{ KW_MATRIX, SCH_CUSTOM, SCH_NO_FIELD, .after = matrix,
	  .pov = "Matrix Keyword" },
	{ KW_TRANSFORM, SCH_CUSTOM, SCH_NO_FIELD, .after = transform_ident,
	  .pov = "Transform" },
	{ KW_TRANSFORM, SCH_BLOCK, SCH_NO_FIELD, .after = transform_block,
	  .pov = "Transform" },
};
const struct sch_block sch_transforms = {
	.name = "transforms", .kw = KW__COUNT, .parent = KW__COUNT,
	.pov = "Reference:Transformations", SCH_ROWS(transform_rows),
};

/* transform { ... }: the transforms, transform identifiers and inverse */
static const struct sch_param transform_block_rows[] = {
	{ KW_INVERSE, SCH_FLAG, 0, .pov = "Transform" },
};
const struct sch_block sch_transform = {
	.name = "transform", .kw = KW_TRANSFORM, .parent = KW__COUNT,
	.pov = "Reference:Transformations", SCH_ROWS(transform_block_rows),
	.transforms = true,
};

void ev_check_xform(struct ev *E, const struct item *at, const char *what,
		    const struct xform *x)
{
	if (!xf_in_range(x))
		ev_error_item(E, at, "%s: the transform is out of range (it "
			      "scales or moves by more than 1e38, or scales by "
			      "less than 1e-38)", what);
}

bool ev_try_transform(struct cursor *c, const struct item *it,
		      struct xform *out)
{
	struct reading r;
	if (!sch_apply(&sch_transforms, c, it, &r))
		return false;
	*out = r.x;
	ev_check_xform(c->E, it, c->what, out);
	return true;
}

/* transform { translate ... rotate ... IDENT ... [inverse] } */
struct xform ev_transform_block(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "transform");
	struct xform xf = xf_identity(), t;
	bool inverse = false;	/* transform_block_rows' field */
	for (const struct item *it; (it = cur_next(&c));) {
		if (ev_try_transform(&c, it, &t))
			xf = xf_then(xf, t);
		else if (it->kind == IT_VALUE && it->val.type == VT_TRANSFORM)
			xf = xf_then(xf, *(const struct xform *)it->val.u.p);
		else if (!sch_apply(&sch_transform, &c, it, &inverse))
			cur_unexpected(&c, it);
		ev_check_xform(E, it, "transform", &xf);
	}
	return inverse ? xf_inverse(xf) : xf;
}
