/*
 * ev_media.c: media { } and density { } as POV-Ray 3.7's Parse_Media and
 * Parse_Media_Density_Pattern read them, in an interior or at the top
 * level (the atmosphere):
 *     media { [IDENT] method N intervals N samples MIN [, MAX]
 *             confidence C variance V ratio R jitter J aa_level N
 *             aa_threshold T absorption COLOUR emission COLOUR
 *             scattering { TYPE, COLOUR [eccentricity G] [extinction E] }
 *             density { ... }...  ignore_photons  TRANSFORMS }
 *     density { [IDENT] [COLOUR | PATTERN [colour_map | density_map]]
 *               pattern modifiers }
 * A density is a pigment whose colour is the density: a pattern without
 * a map reads through POV-Ray's default density map, black at 0 to white
 * at 1.  An object's transforms move its media (ev_interior_placed).
 * What a medium does to a ray is render/media.c's.
 */
#include "cscene.h"

#include <stddef.h>
#include <string.h>

#include "lang/ev.h"
#include "lang/schema.h"

/* POV-Ray keeps this many density blocks per medium at most; cscene
 * too, so that a medium's densities live in one array */
#define MAX_DENSITIES 16

/* ---------------------------------------------------------------- density */

static const struct sc_map_entry grey_ramp[2] = {
	{ 0, { 0, 0, 0, 0, 0 } }, { 1, { 1, 1, 1, 0, 0 } },
};

/* Whether a density_map's entries name densities ([V Density1]) rather
 * than colours only: then it is a map of densities, as a pigment_map is
 * of pigments. */
static bool has_density_entries(const struct item *blk)
{
	for (size_t i = 0; blk->list && i < blk->list->n; i++) {
		const struct item_list *e = blk->list->v[i].list;
		for (size_t j = 0; e && j < e->n; j++) {
			const struct item *it = &e->v[j];
			if (it->kind == IT_VALUE && it->val.type == VT_DENSITY)
				return true;
		}
	}
	return false;
}

static void density_map(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_pigment *p = obj;
	if (p->pattern.kind == PAT_SOLID)
		ev_error_item(c->E, it, "density: a density_map needs a "
			      "pattern first");
	if (has_density_entries(it)) {
		ev_blend_map(c, it, &p->pattern, EV_BLEND_DENSITY);
		return;
	}
	const struct ev_colour_map *m = ev_colour_map(c->E, it);
	p->pattern.map = m->v;
	p->pattern.nmap = m->n;
}

static const struct sch_param density_rows[] = {
	{ KW_DENSITY_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = density_map,
	  .pov = "Density Maps" },
};
const struct sch_block sch_density = {
	.name = "density", .kw = KW_DENSITY, .parent = KW_MEDIA,
	.pov = "Reference:Density", SCH_ROWS(density_rows),
	.also = &sch_pigment,
};

struct sc_pigment *ev_density(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "density");
	return ev_density_body(&c);
}

struct sc_pigment *ev_density_body(struct cursor *pc)
{
	struct cursor c = *pc;
	struct sc_pigment *p = ARENA_NEW(c.E->perm, struct sc_pigment);
	const struct item *first = cur_peek(&c);
	if (first && first->kind == IT_VALUE && first->val.type == VT_DENSITY) {
		*p = *(const struct sc_pigment *)first->val.u.p;
		c.i++;
	} else {
		p->pattern = sc_pattern_default(PAT_SOLID);
		p->colour = (struct rgbft){ 1, 1, 1, 0, 0 };
	}
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_density, &c, it, p))
			ev_pigment_item(&c, it, p);
	*pc = c;
	if (p->pattern.kind != PAT_SOLID && !p->pattern.map &&
	    !p->pattern.blend) {
		p->pattern.map = (struct sc_map_entry *)grey_ramp;
		p->pattern.nmap = 2;
	}
	return p;
}

/* ------------------------------------------------------------- scattering */

#define MED(field) offsetof(struct sc_media, field)

/* scattering { TYPE, COLOUR [eccentricity G] [extinction E] } */
static const struct sch_param scattering_rows[] = {
	{ KW_ECCENTRICITY, SCH_FLOAT, MED(eccentricity), .dflt = "0",
	  .pov = "Scattering" },
	{ KW_EXTINCTION, SCH_FLOAT, MED(extinction), .dflt = "1",
	  .pov = "Scattering" },
};
const struct sch_block sch_scattering = {
	.name = "scattering", .kw = KW_SCATTERING, .parent = KW_MEDIA,
	.pov = "Reference:Scattering", SCH_ROWS(scattering_rows),
};

static void scattering(struct cursor *mc, const struct item *blk, void *obj)
{
	struct sc_media *m = obj;
	struct cursor c;
	cur_init(&c, mc->E, blk, "scattering");
	int type = cur_int(&c, "a scattering type 1..5 expected");
	if (type < SCATTER_ISOTROPIC || type > SCATTER_HENYEY_GREENSTEIN)
		ev_error_item(c.E, blk, "scattering: the type must be 1 "
			      "(isotropic), 2 (Mie hazy), 3 (Mie murky), 4 "
			      "(Rayleigh) or 5 (Henyey-Greenstein), not %d", type);
	m->scattering_kind = (enum sc_scattering_kind)type;
	m->scattering = cur_colour(&c, "colour expected after the type");
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_scattering, &c, it, m))
			cur_unexpected(&c, it);
}

/* ------------------------------------------------------------------ media */

/* The density blocks grow here while the medium is read. */
struct media_read {
	struct sc_media m;
	const struct sc_pigment *density[MAX_DENSITIES];
	size_t ndensity;
};

static void density_block(struct cursor *c, const struct item *it, void *obj)
{
	struct media_read *r = obj;
	if (r->ndensity == MAX_DENSITIES)
		ev_error_item(c->E, it, "media: more than %d density blocks",
			      MAX_DENSITIES);
	r->density[r->ndensity++] = ev_density(c->E, it);
}

static void method_1_to_3(struct cursor *c, const struct item *it, void *obj)
{
	int m = ((struct sc_media *)obj)->method;
	if (m < 1 || m > 3)
		ev_error_item(c->E, it, "media: method must be 1, 2 or 3, not %d",
			      m);
}

static void at_least_one(struct cursor *c, const struct item *it, void *obj)
{
	const struct sc_media *m = obj;
	if (m->intervals < 1 || m->aa_level < 1)
		ev_error_item(c->E, it, "media: '%s' must be at least 1",
			      kw_name(it->kw));
}

/* samples MIN [, MAX] */
static void samples(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_media *m = obj;
	m->samples_min = cur_int(c, "samples: a number expected");
	m->samples_max = cur_at_float(c) ? cur_int(c, "a number expected")
					 : m->samples_min;
	if (m->samples_min < 1 || m->samples_max < m->samples_min)
		ev_error_item(c->E, it, "media: samples must be at least 1, and "
			      "the maximum no less than the minimum");
}

static void scattering_to_media(struct cursor *c, const struct item *it,
				void *obj)
{
	scattering(c, it, &((struct media_read *)obj)->m);
}

#define MR(field) offsetof(struct media_read, m.field)

static const struct sch_param media_rows[] = {
	{ KW_METHOD, SCH_INT, MR(method), .after = method_1_to_3, .dflt = "3",
	  .pov = "Media" },
	{ KW_INTERVALS, SCH_INT, MR(intervals), .after = at_least_one,
	  .dflt = "1", .pov = "Media" },
	{ KW_SAMPLES, SCH_CUSTOM, SCH_NO_FIELD, .after = samples,
	  .dflt = "10", .pov = "Media" },
	{ KW_CONFIDENCE, SCH_FLOAT, MR(confidence), .dflt = "0.9",
	  .pov = "Media" },
	{ KW_VARIANCE, SCH_FLOAT, MR(variance), .dflt = "1/128",
	  .pov = "Media" },
	{ KW_RATIO, SCH_FLOAT, MR(ratio), .dflt = "0.9", .pov = "Media" },
	{ KW_JITTER, SCH_FLOAT, MR(jitter), .dflt = "0", .pov = "Media" },
	{ KW_AA_LEVEL, SCH_INT, MR(aa_level), .after = at_least_one,
	  .dflt = "3", .pov = "Media" },
	{ KW_AA_THRESHOLD, SCH_FLOAT, MR(aa_threshold), .dflt = "0.1",
	  .pov = "Media" },
	{ KW_ABSORPTION, SCH_COLOUR, MR(absorption), .dflt = "0",
	  .pov = "Absorption" },
	{ KW_EMISSION, SCH_COLOUR, MR(emission), .dflt = "0",
	  .pov = "Emission" },
	{ KW_SCATTERING, SCH_BLOCK, SCH_NO_FIELD, .after = scattering_to_media,
	  .pov = "Scattering" },
	{ KW_DENSITY, SCH_BLOCK, SCH_NO_FIELD, .after = density_block,
	  .pov = "Density" },
	{ KW_IGNORE_PHOTONS, SCH_FLAG, MR(ignore_photons), .pov = "Media" },
};
const struct sch_block sch_media = {
	.name = "media", .kw = KW_MEDIA, .parent = KW__COUNT,
	.pov = "Reference:Media", SCH_ROWS(media_rows), .transforms = true,
};

static struct sc_media media_default(void)
{
	struct sc_media m;
	memset(&m, 0, sizeof m);
	m.scattering_kind = SCATTER_ISOTROPIC;
	m.extinction = 1;
	m.method = 3;
	m.intervals = 1;
	m.samples_min = m.samples_max = 10;
	m.confidence = 0.9;
	m.variance = 1.0 / 128;
	m.ratio = 0.9;
	m.aa_level = 3;
	m.aa_threshold = 0.1;
	m.xf = xf_identity();
	return m;
}

/* The densities moved by xf, in the scene arena. */
static const struct sc_pigment **moved_densities(struct ev *E,
						 const struct sc_pigment *const *d,
						 size_t n, const struct xform *xf)
{
	const struct sc_pigment **v = ARENA_ARRAY(E->perm,
						  const struct sc_pigment *,
						  n ? n : 1);
	for (size_t i = 0; i < n; i++) {
		struct sc_pigment *p = arena_memdup(E->perm, d[i], sizeof *p);
		/* a density_map's densities move with it */
		ev_pattern_transform(E, &p->pattern, xf);
		v[i] = p;
	}
	return v;
}

struct sc_media *ev_media(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "media");
	struct media_read r = { .m = media_default() };
	const struct item *first = cur_peek(&c);
	if (first && first->kind == IT_VALUE && first->val.type == VT_MEDIA) {
		const struct sc_media *src = first->val.u.p;
		r.m = *src;
		memcpy(r.density, src->density, src->ndensity * sizeof *r.density);
		r.ndensity = src->ndensity;
		c.i++;
	}
	/* transforms move the densities read so far, as POV-Ray's
	 * Transform_Density does */
	struct xform t;
	for (const struct item *it; (it = cur_next(&c));) {
		if (ev_try_transform(&c, it, &t)) {
			const struct sc_pigment **v = moved_densities(
				E, r.density, r.ndensity, &t);
			memcpy(r.density, v, r.ndensity * sizeof *v);
			r.m.xf = xf_then(r.m.xf, t);
		} else if (!sch_apply(&sch_media, &c, it, &r)) {
			cur_unexpected(&c, it);
		}
	}
	struct sc_media *m = ARENA_NEW(E->perm, struct sc_media);
	*m = r.m;
	m->density = ARENA_ARRAY(E->perm, const struct sc_pigment *,
				 r.ndensity ? r.ndensity : 1);
	memcpy(m->density, r.density, r.ndensity * sizeof *r.density);
	m->ndensity = r.ndensity;
	return m;
}

/* A growing list of media in the scene arena (POV-Ray keeps them in the
 * order written). */
static void append(struct ev *E, const struct sc_media **v, size_t *n,
		   const struct sc_media *m)
{
	*v = arena_append(E->perm, *v, (*n)++, m, sizeof *m);
}

void ev_interior_media(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_interior *in = obj;
	append(c->E, &in->media, &in->nmedia, ev_media(c->E, it));
}

void ev_atmosphere_media(struct ev *E, const struct item *blk)
{
	struct sc_scene *s = E->scene;
	const struct sc_media *v = s->media;
	append(E, &v, &s->nmedia, ev_media(E, blk));
	s->media = (struct sc_media *)v;
}

struct sc_interior *ev_interior_placed(struct ev *E,
				       struct sc_interior *in,
				       const struct xform *world, bool hollow)
{
	if (!in || ((!in->nmedia || xf_is_identity(world)) &&
		    in->hollow == hollow))
		return in;
	struct sc_interior *c = arena_memdup(E->perm, in, sizeof *c);
	c->hollow = hollow;
	if (!in->nmedia || xf_is_identity(world))
		return c;
	struct sc_media *m = ARENA_ARRAY(E->perm, struct sc_media, in->nmedia);
	for (size_t i = 0; i < in->nmedia; i++) {
		m[i] = in->media[i];
		m[i].density = moved_densities(E, in->media[i].density,
					       in->media[i].ndensity, world);
		m[i].xf = xf_then(m[i].xf, *world);
	}
	c->media = m;
	return c;
}
