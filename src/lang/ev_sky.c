/*
 * ev_sky.c: the atmosphere's scene items, sky_sphere { } and fog { }, read
 * as POV-Ray 3.7's Parse_Skysphere and Parse_Fog read them.  A later
 * sky_sphere replaces an earlier one; every fog applies.  What they do to
 * a ray is render/sky.c's and render/fog.c's.
 */
#include "cscene.h"

#include <math.h>
#include <stddef.h>

#include "lang/ev.h"
#include "lang/schema.h"

/* ------------------------------------------------------------ sky_sphere */

/* The sky being read: its pigments grow in the scratch arena first. */
struct sky_read {
	struct sc_sky sky;
	const struct sc_pigment *pig[64];
};

#define SKY(field) offsetof(struct sky_read, sky.field)

static void sky_pigment(struct cursor *c, const struct item *it, void *obj)
{
	struct sky_read *r = obj;
	if (r->sky.npigments == sizeof r->pig / sizeof r->pig[0])
		ev_error_item(c->E, it, "sky_sphere: more than %zu pigments",
			      sizeof r->pig / sizeof r->pig[0]);
	r->pig[r->sky.npigments++] = ev_pigment(c->E, it, NULL);
}

static const struct sch_param sky_rows[] = {
	{ KW_PIGMENT, SCH_BLOCK, SCH_NO_FIELD, .after = sky_pigment,
	  .pov = "Sky Sphere" },
	{ KW_EMISSION, SCH_COLOUR, SKY(emission), .dflt = "1",
	  .pov = "Sky Sphere" },
};
const struct sch_block sch_sky_sphere = {
	.name = "sky_sphere", .kw = KW_SKY_SPHERE, .parent = KW__COUNT,
	.pov = "Reference:Sky Sphere", SCH_ROWS(sky_rows), .transforms = true,
};

/* sky_sphere { SKY_IDENTIFIER ... }: a copy of the declared sky, to
 * which the items after it add pigments and transforms (Parse_Skysphere). */
static void sky_base(struct cursor *c, struct sky_read *r)
{
	const struct item *it = cur_peek(c);
	if (!it || it->kind != IT_VALUE || it->val.type != VT_SKY)
		return;
	c->i++;
	const struct sc_sky *base = it->val.u.p;
	r->sky = *base;
	for (size_t i = 0; i < base->npigments; i++)
		r->pig[i] = base->pigments[i];
}

/* sky_sphere { [SKY_IDENTIFIER] PIGMENT... [emission COLOUR] TRANSFORMS } */
const struct sc_sky *ev_sky(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "sky_sphere");
	struct sky_read r = { .sky = { .emission = { 1, 1, 1, 0, 0 },
				       .xf = xf_identity() } };
	sky_base(&c, &r);
	struct xform t;
	for (const struct item *it; (it = cur_next(&c));) {
		if (ev_try_transform(&c, it, &t))
			r.sky.xf = xf_then(r.sky.xf, t);
		else if (!sch_apply(&sch_sky_sphere, &c, it, &r))
			cur_unexpected(&c, it);
	}
	struct sc_sky *sky = ARENA_NEW(E->perm, struct sc_sky);
	*sky = r.sky;
	sky->pigments = ARENA_ARRAY(E->perm, const struct sc_pigment *,
				    r.sky.npigments + 1);
	for (size_t i = 0; i < r.sky.npigments; i++)
		sky->pigments[i] = r.pig[i];
	return sky;
}

void ev_sky_sphere(struct ev *E, const struct item *blk)
{
	E->scene->sky = ev_sky(E, blk);
}

/* ------------------------------------------------------------------- fog */

#define FOG(field) offsetof(struct sc_fog, field)

static void fog_type(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_fog *f = obj;
	if (f->kind != FOG_CONSTANT && f->kind != FOG_GROUND)
		ev_error_item(c->E, it, "fog: fog_type must be 1 (constant) or "
			      "2 (ground fog), found %d", (int)f->kind);
}

static void fog_octaves(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	struct sc_fog *f = obj;
	f->octaves = f->octaves < 1 ? 1 : f->octaves > 10 ? 10 : f->octaves;
}

static const struct sch_param fog_rows[] = {
	{ KW_FOG_TYPE, SCH_INT, FOG(kind), .after = fog_type, .dflt = "1",
	  .pov = "Fog" },
	{ KW_DISTANCE, SCH_FLOAT, FOG(distance), .dflt = "0", .pov = "Fog" },
	{ KW_TURBULENCE, SCH_VECTOR, FOG(turbulence), .dflt = "0",
	  .pov = "Fog" },
	{ KW_TURB_DEPTH, SCH_FLOAT, FOG(turb_depth), .dflt = "0.5",
	  .pov = "Fog" },
	{ KW_OCTAVES, SCH_INT, FOG(octaves), .after = fog_octaves,
	  .dflt = "6", .pov = "Fog" },
	{ KW_OMEGA, SCH_FLOAT, FOG(omega), .dflt = "0.5", .pov = "Fog" },
	{ KW_LAMBDA, SCH_FLOAT, FOG(lambda), .dflt = "2", .pov = "Fog" },
	{ KW_FOG_OFFSET, SCH_FLOAT, FOG(offset), .dflt = "0", .pov = "Fog" },
	{ KW_FOG_ALT, SCH_FLOAT, FOG(alt), .dflt = "1", .pov = "Fog" },
	{ KW_UP, SCH_VECTOR, FOG(up), .dflt = "<0, 1, 0>", .pov = "Fog" },
};
const struct sch_block sch_fog = {
	.name = "fog", .kw = KW_FOG, .parent = KW__COUNT,
	.pov = "Reference:Fog", SCH_ROWS(fog_rows), .transforms = true,
};

static struct sc_fog fog_default(void)
{
	return (struct sc_fog){ .kind = FOG_CONSTANT, .turb_depth = 0.5,
				.octaves = 6, .omega = 0.5, .lambda = 2,
				.alt = 1, .up = v3(0, 1, 0) };
}

static bool is_colour_value(const struct item *it)
{
	return it->kind == IT_VALUE &&
	       (it->val.type == VT_FLOAT ||
		(it->val.type == VT_VECTOR && it->val.n >= 3));
}

/* fog { [fog_type N] distance D COLOUR ... TRANSFORMS }: the transforms
 * turn the ground fog's up, as POV-Ray's do. */
void ev_fog(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "fog");
	struct sc_fog f = fog_default();
	struct xform t;
	for (const struct item *it; (it = cur_peek(&c));) {
		if (is_colour_value(it)) {
			f.colour = cur_colour(&c, "colour expected");
			continue;
		}
		c.i++;
		if (ev_try_transform(&c, it, &t))
			f.up = xf_dir(&t.fwd, f.up);
		else if (!sch_apply(&sch_fog, &c, it, &f))
			cur_unexpected(&c, it);
	}
	if (!(v3_length(f.up) > 0))
		ev_error_item(E, blk, "fog: the up vector is zero");
	f.up = v3_normalize(f.up);
	if (f.kind == FOG_GROUND && f.alt == 0)
		ev_error_item(E, blk, "fog: fog_alt of a ground fog must not "
			      "be 0");
	struct sc_scene *s = E->scene;
	s->fogs = arena_append(E->perm, s->fogs, s->nfogs++, &f, sizeof f);
}
