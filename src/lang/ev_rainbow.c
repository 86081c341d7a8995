/*
 * ev_rainbow.c: rainbow { }, read as POV-Ray 3.7's Parse_Rainbow reads it
 * (its checks and messages), into the scene's list of rainbows; every one
 * applies.  What it does to a ray is render/rainbow.c's.
 */
#include "cscene.h"

#include <math.h>
#include <stddef.h>

#include "lang/ev.h"
#include "lang/schema.h"

#define RB(field) offsetof(struct sc_rainbow, field)

/* POV-Ray's EPSILON, for its zero and co-linear tests */
#define RB_EPSILON 1e-10

static void rainbow_colour_map(struct cursor *c, const struct item *it,
			       void *obj)
{
	struct sc_rainbow *r = obj;
	const struct ev_colour_map *m = ev_colour_map(c->E, it);
	r->map = m->v;
	r->nmap = m->n;
}

static void angle_0_to_360(struct cursor *c, const struct item *it,
			   cs_real a, const char *name)
{
	if (a < 0 || a > 360)
		ev_error_item(c->E, it, "rainbow: illegal %s %g (use a value "
			      "from 0 to 360 degrees)", name, a);
}

static void arc_angle(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_rainbow *r = obj;
	angle_0_to_360(c, it, r->arc_angle, "arc_angle");
	r->arc_given = true;
}

static void falloff_angle(struct cursor *c, const struct item *it, void *obj)
{
	angle_0_to_360(c, it, ((struct sc_rainbow *)obj)->falloff_angle,
		       "falloff_angle");
}

static const struct sch_param rainbow_rows[] = {
	{ KW_ANGLE, SCH_FLOAT, RB(angle), .dflt = "0", .pov = "Rainbow" },
	{ KW_WIDTH, SCH_FLOAT, RB(width), .dflt = "0", .pov = "Rainbow" },
	{ KW_DISTANCE, SCH_FLOAT, RB(distance), .dflt = "1e7",
	  .pov = "Rainbow" },
	{ KW_JITTER, SCH_FLOAT, RB(jitter), .dflt = "0", .pov = "Rainbow" },
	{ KW_DIRECTION, SCH_VECTOR, RB(direction), .dflt = "<0, 0, 0>",
	  .pov = "Rainbow" },
	{ KW_UP, SCH_VECTOR, RB(up), .dflt = "<0, 1, 0>", .pov = "Rainbow" },
	{ KW_ARC_ANGLE, SCH_FLOAT, RB(arc_angle), .after = arc_angle,
	  .dflt = "360", .pov = "Rainbow" },
	{ KW_FALLOFF_ANGLE, SCH_FLOAT, RB(falloff_angle),
	  .after = falloff_angle, .dflt = "arc_angle", .pov = "Rainbow" },
	{ KW_COLOR_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = rainbow_colour_map,
	  .pov = "Rainbow" },
	{ KW_COLOUR_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = rainbow_colour_map,
	  .pov = "Rainbow" },
};
const struct sch_block sch_rainbow = {
	.name = "rainbow", .kw = KW_RAINBOW, .parent = KW__COUNT,
	.pov = "Reference:Rainbow", SCH_ROWS(rainbow_rows),
};

/* Parse_Rainbow's checks, and its frame: up made perpendicular to the
 * direction, right = up x direction. */
static void rainbow_frame(struct ev *E, const struct item *blk,
			  struct sc_rainbow *r, bool falloff_given)
{
	if (!falloff_given)
		r->falloff_angle = r->arc_angle;
	if (r->arc_angle < r->falloff_angle)
		ev_error_item(E, blk, "rainbow: the arc_angle %g is smaller "
			      "than the falloff_angle %g", r->arc_angle,
			      r->falloff_angle);
	if (fabs(v3_dot(r->direction, r->direction)) < RB_EPSILON)
		ev_error_item(E, blk, "rainbow: the direction vector is zero");
	if (fabs(v3_dot(r->up, r->up)) < RB_EPSILON)
		ev_error_item(E, blk, "rainbow: the up vector is zero");
	r->direction = v3_normalize(r->direction);
	r->up = v3_normalize(r->up);
	if (fabs(1 - fabs(v3_dot(r->up, r->direction))) < RB_EPSILON)
		ev_error_item(E, blk, "rainbow: the up and direction vectors "
			      "are co-linear");
	r->right = v3_normalize(v3_cross(r->up, r->direction));
	r->up = v3_normalize(v3_cross(r->direction, r->right));
}

/* rainbow { angle A width W distance D direction V [up V] [jitter J]
 * [arc_angle A] [falloff_angle A] colour_map { ... } } */
void ev_rainbow(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "rainbow");
	struct sc_rainbow r = { .distance = 1e7, .up = v3(0, 1, 0),
				.arc_angle = 360 };
	bool falloff_given = false;
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind == IT_KEYWORD && it->kw == KW_FALLOFF_ANGLE)
			falloff_given = true;
		if (!sch_apply(&sch_rainbow, &c, it, &r))
			cur_unexpected(&c, it);
	}
	rainbow_frame(E, blk, &r, falloff_given);
	struct sc_scene *s = E->scene;
	s->rainbows = arena_append(E->perm, s->rainbows, s->nrainbows++, &r,
				   sizeof r);
}
