/*
 * ev_cursor.c: reading the evaluated items of a block in order, the way
 * POV-Ray's parser reads tokens: parameters by type (Parse_Float,
 * Parse_Vector, Parse_Colour with their promotions), optional floats
 * (Allow_Float), and messages that name the block and what was expected.
 */
#include "cscene.h"

#include <string.h>

#include "lang/ev.h"
#include "lang/schema.h"

void cur_init(struct cursor *c, struct ev *E, const struct item *blk,
	      const char *what)
{
	c->E = E;
	c->blk = blk;
	c->l = blk->list;
	c->i = 0;
	c->what = what;
}

bool cur_done(const struct cursor *c)
{
	return c->i >= c->l->n;
}

const struct item *cur_peek(const struct cursor *c)
{
	return cur_done(c) ? NULL : &c->l->v[c->i];
}

const struct item *cur_next(struct cursor *c)
{
	return cur_done(c) ? NULL : &c->l->v[c->i++];
}

static bool is_value(const struct item *it, enum value_type t)
{
	return it && it->kind == IT_VALUE && it->val.type == t;
}

bool cur_at_float(const struct cursor *c)
{
	return is_value(cur_peek(c), VT_FLOAT);
}

bool cur_at_number(const struct cursor *c)
{
	const struct item *it = cur_peek(c);
	return is_value(it, VT_FLOAT) || is_value(it, VT_VECTOR);
}

/* The closing brace of the block: where a missing item is reported. */
static struct cs_span block_end(const struct item *blk)
{
	struct cs_span s = blk->span;
	if (s.end > s.start)
		s.start = s.end - 1;
	return s;
}

_Noreturn void cur_missing(struct cursor *c, const char *msg)
{
	ev_error(c->E, block_end(c->blk), c->blk->frame, "%s: %s", c->what, msg);
}

/* A parameter of another block says which. */
_Noreturn void cur_unexpected(struct cursor *c, const struct item *it)
{
	const char *owner = sch_owner(it, c->blk->kw);
	if (owner)
		ev_error_item(c->E, it, "unexpected %s in %s (a parameter of %s)",
			      ev_describe(c->E, it), c->what, owner);
	ev_error_item(c->E, it, "unexpected %s in %s", ev_describe(c->E, it),
		      c->what);
}

/* The next item, which must be a value; NULL never returns. */
static const struct item *next_value(struct cursor *c, const char *msg)
{
	const struct item *it = cur_peek(c);
	if (!it)
		cur_missing(c, msg);
	if (it->kind != IT_VALUE)
		ev_error_item(c->E, it, "%s: %s, found %s", c->what, msg,
			      ev_describe(c->E, it));
	c->i++;
	return it;
}

static _Noreturn void wrong_type(struct cursor *c, const struct item *it,
				 const char *msg, const char *expected)
{
	ev_error_item(c->E, it, "%s: %s, found %s instead of %s", c->what,
		      msg, ev_describe(c->E, it), expected);
}

double cur_float(struct cursor *c, const char *msg)
{
	const struct item *it = next_value(c, msg);
	if (it->val.type != VT_FLOAT)
		wrong_type(c, it, msg, "a float");
	return it->val.u.f;
}

int cur_int(struct cursor *c, const char *msg)
{
	const struct item *it = cur_peek(c);
	double f = cur_float(c, msg);
	if (!(f > -2147483648.0 && f < 2147483648.0))
		ev_error_item(c->E, it, "%s: %g is out of range", c->what, f);
	return (int)f;
}

/* Parse_Vector: a float fills all three components, a 2-D vector gets
 * z = 0. */
struct vec3 cur_vector(struct cursor *c, const char *msg)
{
	const struct item *it = next_value(c, msg);
	const struct value *v = &it->val;
	if (v->type == VT_FLOAT)
		return v3(v->u.f, v->u.f, v->u.f);
	if (v->type != VT_VECTOR || v->n > 3)
		wrong_type(c, it, msg, "a vector");
	return v3(v->u.v[0], v->u.v[1], v->u.v[2]);
}

struct vec2 cur_uv(struct cursor *c, const char *msg)
{
	const struct item *it = next_value(c, msg);
	const struct value *v = &it->val;
	if (v->type == VT_FLOAT)
		return (struct vec2){ v->u.f, v->u.f };
	if (v->type != VT_VECTOR || v->n != 2)
		wrong_type(c, it, msg, "a 2-D vector");
	return (struct vec2){ v->u.v[0], v->u.v[1] };
}

struct rgbft ev_value_colour(const struct value *v)
{
	double c[5];
	value_promote(v, 5, c);
	return (struct rgbft){ c[0], c[1], c[2], c[3], c[4] };
}

/* Parse_Colour: a float sets all five components (POV-Ray's rule for a
 * bare float), a vector of 3 to 5 components is padded with zeros. */
static bool at_component(const struct cursor *c)
{
	const struct item *it = cur_peek(c);
	return it && it->kind == IT_KEYWORD && kw_class_of(it->kw) == KWC_COMPONENT;
}

/* Parse_Colour without a base: "blue 0.4 filter 0.2" sets components of
 * black (whiltile.pov's colour_map entries). */
static struct rgbft components(struct cursor *c)
{
	struct rgbft rgb = { 0, 0, 0, 0, 0 };
	while (at_component(c)) {
		enum kw k = cur_next(c)->kw;
		cs_real f = (cs_real)cur_float(c, "a float expected after the "
					       "colour component");
		switch (k) {
		case KW_RED: rgb.r = f; break;
		case KW_GREEN: rgb.g = f; break;
		case KW_BLUE: rgb.b = f; break;
		case KW_FILTER: rgb.f = f; break;
		case KW_TRANSMIT: rgb.t = f; break;
		default: rgb.r = rgb.g = rgb.b = f; break;
		}
	}
	return rgb;
}

struct rgbft cur_colour(struct cursor *c, const char *msg)
{
	if (at_component(c))
		return components(c);
	const struct item *it = next_value(c, msg);
	const struct value *v = &it->val;
	if (v->type != VT_FLOAT && (v->type != VT_VECTOR || v->n < 3))
		wrong_type(c, it, msg, "a colour");
	return ev_value_colour(v);
}

const char *cur_string(struct cursor *c, const char *msg)
{
	const struct item *it = next_value(c, msg);
	if (it->val.type != VT_STRING)
		wrong_type(c, it, msg, "a string");
	return it->val.u.s;
}

double cur_opt_float(struct cursor *c, double dflt)
{
	return cur_at_float(c) ? cur_next(c)->val.u.f : dflt;
}

bool cur_opt_bool(struct cursor *c)
{
	return cur_opt_float(c, 1) > 0;
}

const struct item *cur_block(struct cursor *c, enum kw k, const char *msg)
{
	const struct item *it = cur_peek(c);
	if (!it)
		cur_missing(c, msg);
	if (it->kind != IT_BLOCK || it->kw != k)
		ev_error_item(c->E, it, "%s: %s, found %s", c->what, msg,
			      ev_describe(c->E, it));
	c->i++;
	return it;
}
