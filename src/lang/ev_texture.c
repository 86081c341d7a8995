/*
 * ev_texture.c: texture, pigment, finish, normal, colour_map and #default
 * with POV-Ray 3.7's rules: a new texture starts as a copy of the default
 * texture, a pigment (finish, normal) block starts from the one it
 * modifies, an identifier may open any of them, a pattern keyword changes
 * only the pattern type, and transforms compose into each pattern's xf
 * (pattern space to world) in the order written.  Shared results are never
 * changed: every modification works on a copy in the scene arena.
 *
 * cosine_waves, cscene's pattern for a pool's water surface:
 *     cosine_waves { wave <DIRECTION>, AMPLITUDE, WAVELENGTH [, PHASE] ... }
 * is the height field sum AMPLITUDE * cos(2 pi DIRECTION.p / WAVELENGTH +
 * PHASE) with DIRECTION normalised and PHASE in degrees.  In a normal the
 * float after the block, or bump_size, scales the heights.
 */
#include "cscene.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "lang/ev.h"
#include "lang/ev_image.h"
#include "lang/schema.h"
#include "scene/fn.h"
#include "scene/tracer.h"

#define MAX_MAP_ENTRIES 256	/* POV-Ray's limit for a colour_map */

/* ------------------------------------------------------------ colour maps */

static void map_entry(struct cursor *mc, const struct item *br,
		      struct sc_map_entry *out, size_t *n)
{
	struct cursor c;
	cur_init(&c, mc->E, br, "colour_map entry");
	double v1 = cur_float(&c, "value expected");
	if (cur_at_float(&c)) {
		/* POV-Ray's old form: [V1 V2 colour C1 colour C2] */
		double v2 = cur_float(&c, "second value expected");
		struct rgbft c1 = cur_colour(&c, "colour expected");
		struct rgbft c2 = cur_colour(&c, "second colour expected");
		out[(*n)++] = (struct sc_map_entry){ v1, c1 };
		out[(*n)++] = (struct sc_map_entry){ v2, c2 };
	} else {
		out[(*n)++] = (struct sc_map_entry){
			v1, cur_colour(&c, "colour expected after the value") };
	}
	if (!cur_done(&c))
		cur_unexpected(&c, cur_peek(&c));
}

static struct rgbft lerp_entry(const struct sc_map_entry *a,
				const struct sc_map_entry *b, double v)
{
	double t = (v - a->value) / (b->value - a->value);
	struct rgbft c;
	c.r = (cs_real)(a->colour.r + t * (b->colour.r - a->colour.r));
	c.g = (cs_real)(a->colour.g + t * (b->colour.g - a->colour.g));
	c.b = (cs_real)(a->colour.b + t * (b->colour.b - a->colour.b));
	c.f = (cs_real)(a->colour.f + t * (b->colour.f - a->colour.f));
	c.t = (cs_real)(a->colour.t + t * (b->colour.t - a->colour.t));
	return c;
}

static void push_entry(struct sc_map_entry *out, size_t *n, double v,
		       struct rgbft c)
{
	if (*n && out[*n - 1].value == v &&
	    memcmp(&out[*n - 1].colour, &c, sizeof c) == 0)
		return;
	out[(*n)++] = (struct sc_map_entry){ v, c };
}

/* A map whose values decrease somewhere (woods.inc has one), rewritten as
 * the sorted map POV-Ray's lookup makes of it: a value at or past the
 * last entry's takes the last colour; below that, the first entry at or
 * above the value and the one before it are blended, so entry k is
 * reached only above the largest value before it. */
static void sort_as_povray(struct ev *E, struct ev_colour_map *m)
{
	const struct sc_map_entry *e = m->v;
	size_t n = m->n, k_out = 0;
	double last = e[n - 1].value, top = e[0].value;
	struct sc_map_entry *out = ARENA_ARRAY(E->perm, struct sc_map_entry,
					       2 * n + 2);
	if (top < last)
		push_entry(out, &k_out, top, e[0].colour);
	for (size_t k = 1; k < n; k++) {
		double hi = e[k].value < last ? e[k].value : last;
		if (hi > top) {
			push_entry(out, &k_out, top, lerp_entry(&e[k - 1], &e[k], top));
			push_entry(out, &k_out, hi, lerp_entry(&e[k - 1], &e[k], hi));
		}
		if (e[k].value > top)
			top = e[k].value;
	}
	push_entry(out, &k_out, last, e[n - 1].colour);
	m->v = out;
	m->n = k_out;
}

/* colour_map { [IDENT] [value colour] ... } */
const struct ev_colour_map *ev_colour_map(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "colour_map");
	struct ev_colour_map *m = ARENA_NEW(E->perm, struct ev_colour_map);
	struct sc_map_entry *v = ARENA_ARRAY(E->perm, struct sc_map_entry,
					     MAX_MAP_ENTRIES + 2);
	const struct item *first = cur_peek(&c);
	if (first && first->kind == IT_VALUE && first->val.type == VT_COLOUR_MAP) {
		const struct ev_colour_map *src = first->val.u.p;
		memcpy(v, src->v, src->n * sizeof *v);
		m->n = src->n;
		c.i++;
	}
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind != IT_BRACKET)
			cur_unexpected(&c, it);
		if (m->n >= MAX_MAP_ENTRIES)
			ev_error_item(E, it, "colour_map: more than %d entries",
				      MAX_MAP_ENTRIES);
		map_entry(&c, it, v, &m->n);
	}
	if (!m->n)
		cur_missing(&c, "entries [value colour] expected");
	m->v = v;
	for (size_t i = 1; i < m->n; i++)
		if (v[i].value < v[i - 1].value) {
			sort_as_povray(E, m);
			break;
		}
	return m;
}

/* ----------------------------------------------------------------- patterns */

/* The pattern keywords of pigments and normals, the K rows of
 * scene/pattern_list.h; a row's value is its kind, which set_pattern
 * applies (the arguments are the kind's). */
static const struct sch_param pattern_kind_rows[] = {
#define ROW_K(id, name, section, flags) { KW_##id, SCH_CUSTOM, SCH_NO_FIELD, \
	.value = PAT_##id, .pov = section },
#define ROW_I(id, name, flags)
	SC_PATTERNS(ROW_K, ROW_I)
#undef ROW_K
#undef ROW_I
};
const struct sch_block sch_patterns = {
	.name = "pattern", .kw = KW__COUNT, .parent = KW__COUNT,
	.pov = "Reference:Pattern", SCH_ROWS(pattern_kind_rows),
	.names_only = true,
};

const struct sch_param *ev_pattern_keyword(const struct item *it)
{
	/* pigment_pattern { PIGMENT }: the one pattern written as a block */
	/* and slope { ... }, its new form, and object { ... } */
	if (it->kind == IT_BLOCK && (it->kw == KW_PIGMENT_PATTERN ||
				     it->kw == KW_SLOPE || it->kw == KW_OBJECT))
		for (size_t i = 0; i < sch_patterns.nparams; i++)
			if (sch_patterns.params[i].kw == it->kw)
				return &sch_patterns.params[i];
	return it->kind == IT_KEYWORD ? sch_find(&sch_patterns, it) : NULL;
}

/* The colours after checker/hexagon/brick; missing ones keep POV-Ray's
 * defaults, which a new pattern keyword restores. */
static void list_colours(struct cursor *c, struct sc_pattern *pat)
{
	struct sc_pattern d = sc_pattern_default(pat->kind);
	memcpy(pat->list, d.list, sizeof pat->list);
	int n = sc_pattern_cells(pat->kind);
	for (int i = 0; i < n; i++) {
		const struct item *it = cur_peek(c);
		if (i == 0 && it && it->kind == IT_BLOCK && it->kw == KW_PIGMENT) {
			ev_blend_list(c, pat, EV_BLEND_PIGMENT);
			return;
		}
		if (!it || it->kind != IT_VALUE || it->val.type != VT_VECTOR ||
		    it->val.n < 3)
			break;
		pat->list[i] = cur_colour(c, "colour expected");
	}
}

/* V [, LO, HI] of slope's direction or altitude; LO, HI default 0, 1 */
static struct vec3 slope_vector(struct cursor *c, cs_real *lo, cs_real *hi,
				const char *what)
{
	struct vec3 v = cur_vector(c, what);
	*lo = 0, *hi = 1;
	if (cur_at_float(c)) {
		*lo = cur_float(c, "the low value expected");
		*hi = cur_float(c, "the high value expected");
	}
	return v;
}

/* slope <D> (the old form) or slope { <D> [, LO, HI] [altitude <A>
 * [, LO, HI]] } */
static void slope_arguments(struct cursor *pc, struct sc_pattern *pat)
{
	const struct item *it = &pc->l->v[pc->i - 1];
	pat->altitude = v3(0, 0, 0);
	pat->altitude_lo = 0, pat->altitude_hi = 1;
	if (it->kind != IT_BLOCK) {
		pat->slope_direction = cur_vector(pc, "slope: a direction "
						  "expected");
		pat->slope_lo = 0, pat->slope_hi = 1;
		return;
	}
	struct cursor c;
	cur_init(&c, pc->E, it, "slope");
	pat->slope_direction = slope_vector(&c, &pat->slope_lo,
					    &pat->slope_hi,
					    "slope: a direction expected");
	const struct item *a = cur_peek(&c);
	if (a && a->kind == IT_KEYWORD && a->kw == KW_ALTITUDE) {
		c.i++;
		pat->altitude = slope_vector(&c, &pat->altitude_lo,
					     &pat->altitude_hi, "altitude: a "
					     "direction expected");
	}
	if (!cur_done(&c))
		cur_unexpected(&c, cur_peek(&c));
}

/* object { OBJECT LIST_A, LIST_B }: POV-Ray's object pattern, 1 inside
 * the object (which stays in pattern space) and 0 outside, its two
 * colours, pigments, normals or textures inside the block (outside
 * first).  The inside test is built once, and the scene frees it. */
static void read_object_pattern(struct cursor *pc, struct sc_pattern *pat,
			   enum ev_blend_kind owner)
{
	struct ev *E = pc->E;
	struct cursor c;
	cur_init(&c, E, &pc->l->v[pc->i - 1], "object");
	const struct item *it = cur_next(&c);
	const struct ev_object *o = NULL;
	if (it && it->kind == IT_BLOCK && ev_is_object_keyword(it->kw))
		o = ev_object(E, it);
	else if (it && it->kind == IT_VALUE && it->val.type == VT_OBJECT)
		o = it->val.u.p;
	else if (it)
		ev_error_item(E, it, "object: the pattern's object expected "
			      "first");
	else
		cur_missing(&c, "an object expected");
	pat->object = ev_object_bake(E, o);
	struct sc_scene *s = E->scene;
	CS_GROW(s->insides, s->cap_insides, s->ninsides + 1);
	pat->inside = s->insides[s->ninsides++] = sc_inside_new(pat->object);
	if (owner == EV_BLEND_PIGMENT)
		list_colours(&c, pat);
	else
		ev_blend_list(&c, pat, owner);
	if (!cur_done(&c))
		cur_unexpected(&c, cur_peek(&c));
}

void ev_set_pattern(struct cursor *c, struct sc_pattern *pat,
		    enum sc_pattern_kind k, enum ev_blend_kind owner)
{
	enum sc_pattern_kind old = pat->kind;
	struct sc_pattern d = sc_pattern_default(k);
	pat->kind = k;
	/* a new pattern drops the maps of the old one, as POV-Ray does */
	pat->blend = NULL;
	pat->nblend = 0;
	pat->blend_list = false;
	if (sc_pattern_info(k)->flags & SC_PATF_TRIANGLE_WAVE)
		pat->wave_type = WAVE_TRIANGLE;
	if (sc_pattern_is_list(k))
		pat->frequency = 0;
	if (k == PAT_BRICK && old != PAT_BRICK) {
		pat->brick_size = d.brick_size;
		pat->mortar = d.mortar;
	}
	if (k == PAT_GRADIENT) {
		struct vec3 g = cur_vector(c, "gradient: direction expected");
		pat->gradient = v3_normalize(g);
	}
	if (c->E->noise_generator)
		pat->noise_generator = c->E->noise_generator;
	if (k == PAT_WAVES || k == PAT_RIPPLES)
		pat->number_of_waves = c->E->number_of_waves ?
				       c->E->number_of_waves : 10;
	if (k == PAT_MANDEL || k == PAT_JULIA || k == PAT_MAGNET)
		ev_fractal_arguments(c, pat);
	if (k == PAT_DENSITY_FILE)
		pat->df3 = ev_density_file(c);
	if (k == PAT_PIGMENT_PATTERN)
		pat->pigment_pattern = ev_pigment(c->E, &c->l->v[c->i - 1],
						  NULL);
	if (k == PAT_SLOPE)
		slope_arguments(c, pat);
	if (k == PAT_SPIRAL1 || k == PAT_SPIRAL2) {
		/* POV-Ray's default wave for the spirals */
		pat->wave_type = WAVE_TRIANGLE;
		pat->arms = (int)cur_float(c, "the number of arms expected");
	}
	if (k == PAT_OBJECT)
		read_object_pattern(c, pat, owner);
	else if (sc_pattern_is_list(k) && owner == EV_BLEND_PIGMENT)
		list_colours(c, pat);
	else if (sc_pattern_is_list(k))
		ev_blend_list(c, pat, owner);
}

/* function { ... } among a pigment's or a normal's items: the function
 * pattern, POV-Ray's value of the function at the pattern-space point. */
static bool function_pattern(struct cursor *c, const struct item *it,
			     struct sc_pattern *pat)
{
	if (it->kind != IT_VALUE || it->val.type != VT_FUNCTION)
		return false;
	ev_set_pattern(c, pat, PAT_FUNCTION, EV_BLEND_NORMAL);	/* no list */
	pat->fn = it->val.u.p;
	return true;
}

/* The waves of a cosine_waves { } block, in perm. */
struct wave_list {
	struct sc_cosine_wave *v;
	size_t n, cap;
};

/* wave <DIRECTION>, AMPLITUDE, WAVELENGTH [, PHASE] */
static void wave(struct cursor *c, const struct item *it, void *obj)
{
	struct ev *E = c->E;
	struct wave_list *w = obj;
	struct vec3 d = cur_vector(c, "wave: direction expected");
	if (!(v3_length(d) > 0))
		ev_error_item(E, it, "cosine_waves: a wave's direction is zero");
	if (w->n == w->cap) {
		w->cap = w->cap ? w->cap * 2 : 8;
		struct sc_cosine_wave *nw = ARENA_ARRAY(
			E->perm, struct sc_cosine_wave, w->cap);
		if (w->n)
			memcpy(nw, w->v, w->n * sizeof *w->v);
		w->v = nw;
	}
	struct sc_cosine_wave *cw = &w->v[w->n++];
	cw->direction = v3_normalize(d);
	cw->amplitude = cur_float(c, "wave: amplitude expected after the "
				  "direction");
	cw->wavelength = cur_float(c, "wave: wavelength expected after the "
				   "amplitude");
	if (!(cw->wavelength > 0))
		ev_error_item(E, it, "cosine_waves: a wavelength must be "
			      "positive");
	cw->phase_radians = cur_opt_float(c, 0) * (CS_PI / 180);
}

static const struct sch_param cosine_waves_rows[] = {
	{ KW_WAVE, SCH_CUSTOM, SCH_NO_FIELD, .after = wave },
};
const struct sch_block sch_cosine_waves = {
	.name = "cosine_waves", .kw = KW_COSINE_WAVES, .parent = KW__COUNT,
	SCH_ROWS(cosine_waves_rows),
};

static void cosine_waves(struct ev *E, const struct item *blk,
			 struct sc_pattern *pat)
{
	struct cursor c;
	cur_init(&c, E, blk, "cosine_waves");
	struct wave_list w = { NULL, 0, 0 };
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_cosine_waves, &c, it, &w))
			cur_unexpected(&c, it);
	if (!w.n)
		cur_missing(&c, "at least one 'wave <direction>, amplitude, "
			    "wavelength' expected");
	pat->kind = PAT_COSINE_WAVES;
	pat->waves = w.v;
	pat->nwaves = w.n;
}

static void set_colour_map(struct cursor *c, const struct item *it,
			   struct sc_pattern *pat)
{
	if (pat->kind == PAT_SOLID || sc_pattern_is_list(pat->kind))
		ev_error_item(c->E, it, "%s: a colour_map needs a pattern that "
			      "is not a solid colour, checker, hexagon or brick",
			      c->what);
	const struct ev_colour_map *m = ev_colour_map(c->E, it);
	pat->map = m->v;
	pat->nmap = m->n;
}

static void poly_exponent(struct cursor *c, const struct item *it, void *obj)
{
	(void)it;
	struct sc_pattern *pat = obj;
	pat->wave_exponent = cur_opt_float(c, pat->wave_exponent);
}

static void octaves_1_to_10(struct cursor *c, const struct item *it,
			    void *obj)
{
	(void)c, (void)it;
	struct sc_pattern *pat = obj;
	pat->octaves = pat->octaves < 1 ? 1 : pat->octaves > 10 ? 10
								 : pat->octaves;
}

static void need_brick(struct cursor *c, const struct item *it, void *obj)
{
	if (((struct sc_pattern *)obj)->kind != PAT_BRICK)
		ev_error_item(c->E, it, "%s: '%s' needs the brick pattern",
			      c->what, kw_name(it->kw));
}

static void need_agate(struct cursor *c, const struct item *it, void *obj)
{
	if (((struct sc_pattern *)obj)->kind != PAT_AGATE)
		ev_error_item(c->E, it, "%s: '%s' needs the agate pattern",
			      c->what, kw_name(it->kw));
}

static void need_quilted(struct cursor *c, const struct item *it, void *obj)
{
	if (((struct sc_pattern *)obj)->kind != PAT_QUILTED)
		ev_error_item(c->E, it, "%s: '%s' needs the quilted pattern",
			      c->what, kw_name(it->kw));
}

static void need_crackle(struct cursor *c, const struct item *it, void *obj)
{
	if (((struct sc_pattern *)obj)->kind != PAT_CRACKLE)
		ev_error_item(c->E, it, "%s: '%s' needs the crackle pattern",
			      c->what, kw_name(it->kw));
}

static void check_noise_generator(struct cursor *c, const struct item *it,
				  int n)
{
	if (n < 1 || n > 3)
		ev_error_item(c->E, it, "noise_generator: 1, 2 or 3 expected, "
			      "not %d", n);
}

/* Patterns made after this take it as their default (POV-Ray reads the
 * scene's at render time: the same for a global_settings that comes
 * first, as it does in POV-Ray's examples), and so does f_noise3d. */
void ev_noise_generator(struct cursor *c, const struct item *it, void *obj)
{
	(void)obj;
	int n = (int)cur_float(c, "noise_generator: 1, 2 or 3 expected");
	check_noise_generator(c, it, n);
	c->E->noise_generator = n;
	fn_set_noise_generator(n);
}

void ev_number_of_waves(struct cursor *c, const struct item *it, void *obj)
{
	(void)obj;
	double n = cur_float(c, "number_of_waves: a number expected");
	if (!(n >= 1 && n <= 1e6))
		ev_error_item(c->E, it, "number_of_waves: 1 or more expected");
	if (n > 10)
		ev_warning(c->E, it->span, "number_of_waves: cscene has POV-Ray's "
			   "first 10 wave sources and uses those");
	c->E->number_of_waves = n > 10 ? 10 : (int)n;
}

static void noise_generator(struct cursor *c, const struct item *it,
			    void *obj)
{
	check_noise_generator(c, it,
			      ((struct sc_pattern *)obj)->noise_generator);
}

/* The leading warp { turbulence ... } POV-Ray keeps as the pattern's
 * first warp: the pattern's own turbulence, when nothing has moved the
 * pattern yet and it has no turbulence and no formula of its own that
 * reads turbulence (marble, wood, agate). */
static bool is_own_turbulence(const struct sc_pattern *pat,
			      const struct item *first)
{
	return first->kw == KW_TURBULENCE && !pat->nwarps &&
	       xf_is_identity(&pat->xf) &&
	       !(sc_pattern_info(pat->kind)->flags & SC_PATF_OWN_TURBULENCE) &&
	       pat->turbulence.x == 0 && pat->turbulence.y == 0 &&
	       pat->turbulence.z == 0;
}

/* warp { turbulence V [octaves N] [omega F] [lambda F] } as the pattern's
 * own turbulence */
static void own_turbulence(struct cursor *c, struct sc_pattern *pat)
{
	for (const struct item *it; (it = cur_next(c));) {
		bool ok = it->kind == IT_KEYWORD &&
			  (it->kw == KW_TURBULENCE || it->kw == KW_OCTAVES ||
			   it->kw == KW_OMEGA || it->kw == KW_LAMBDA);
		if (!ok || !sch_apply(&sch_pattern, c, it, pat))
			cur_unexpected(c, it);
	}
}

static bool next_is(struct cursor *c, enum kw k)
{
	const struct item *it = cur_peek(c);
	if (!it || it->kind != IT_KEYWORD || it->kw != k)
		return false;
	c->i++;
	return true;
}

/* turbulence V [octaves N] [omega F] [lambda F] */
static void turbulence_warp(struct cursor *c, struct sc_warp *w)
{
	w->turbulence = cur_vector(c, "turbulence: amount expected");
	w->octaves = 6, w->omega = 0.5, w->lambda = 2;
	for (;;)
		if (next_is(c, KW_OCTAVES)) {
			double n = cur_float(c, "octaves: a number expected");
			w->octaves = n < 1 ? 1 : n > 10 ? 10 : (int)n;
		} else if (next_is(c, KW_OMEGA)) {
			w->omega = cur_float(c, "omega: a float expected");
		} else if (next_is(c, KW_LAMBDA)) {
			w->lambda = cur_float(c, "lambda: a float expected");
		} else {
			return;
		}
}

/* repeat V [offset V] [flip V]: V along one axis */
static void repeat_warp(struct cursor *c, const struct item *at,
			struct sc_warp *w)
{
	struct vec3 r = cur_vector(c, "repeat: a vector along an axis "
				   "expected");
	int n = (r.x != 0) + (r.y != 0) + (r.z != 0);
	if (n != 1)
		ev_error_item(c->E, at, "repeat: the vector must lie along x, "
			      "y or z");
	w->axis = r.x != 0 ? 0 : r.y != 0 ? 1 : 2;
	w->width = fabs(v3_get(r, w->axis));
	w->flip = v3(1, 1, 1);
	for (;;)
		if (next_is(c, KW_OFFSET)) {
			w->offset = cur_vector(c, "offset: a vector expected");
		} else if (next_is(c, KW_FLIP)) {
			struct vec3 f = cur_vector(c, "flip: a vector expected");
			w->flip = v3(f.x != 0 ? -1 : 1, f.y != 0 ? -1 : 1,
				     f.z != 0 ? -1 : 1);
		} else {
			return;
		}
}

/* cylindrical, spherical, toroidal: [orientation V] [dist_exp F]
 * [major_radius F]; planar: [V [, F]] */
static void mapping_warp(struct cursor *c, enum kw k, struct sc_warp *w)
{
	w->orientation = v3(0, 0, 1);
	w->major_radius = 1;
	if (k == KW_PLANAR) {
		const struct item *it = cur_peek(c);
		if (it && it->kind == IT_VALUE && it->val.type == VT_VECTOR) {
			w->orientation = v3_normalize(cur_vector(c, "planar: "
						      "orientation expected"));
			w->dist_exp = cur_opt_float(c, 0);
		}
		return;
	}
	for (;;)
		if (next_is(c, KW_ORIENTATION))
			w->orientation = v3_normalize(cur_vector(c,
					"orientation: a vector expected"));
		else if (next_is(c, KW_DIST_EXP))
			w->dist_exp = cur_float(c, "dist_exp: a float expected");
		else if (k == KW_TOROIDAL && next_is(c, KW_MAJOR_RADIUS))
			w->major_radius = cur_float(c, "major_radius: a float "
						    "expected");
		else
			return;
}

/* POV-Ray's Check_BH_Parameters, after each repeat and turbulence of a
 * repeated black hole: on each repeated axis the centre is at least the
 * radius, and the spacing holds centre, radius and turbulence (widened,
 * with a warning, if not). */
static void black_hole_fit(struct cursor *c, const struct item *at,
			   struct sc_warp *w)
{
	if (!w->repeated)
		return;
	cs_real *centre = &w->centre.x, *spacing = &w->spacing.x;
	const cs_real *moved = &w->turbulence.x;
	for (int a = 0; a < 3; a++) {
		if (spacing[a] <= 0)
			continue;
		if (centre[a] < w->radius)
			centre[a] = w->radius;
		cs_real need = centre[a] + w->radius + moved[a];
		if (spacing[a] < need) {
			spacing[a] = need;
			ev_warning(c->E, at->span, "black_hole: repeat's %c too "
				   "small; increased to %g", "xyz"[a], need);
		}
	}
}

/* black_hole CENTRE, RADIUS [strength F] [falloff F] [inverse] [type N]
 * [repeat V] [turbulence V], with POV-Ray's defaults (strength 1,
 * falloff 2); turbulence moves the copies of a repeated one only. */
static void black_hole_warp(struct cursor *c, struct sc_warp *w)
{
	w->centre = cur_vector(c, "black_hole: the centre expected");
	w->radius = cur_float(c, "black_hole: the radius expected");
	w->strength = 1, w->falloff = 2;
	for (const struct item *at = cur_peek(c);; at = cur_peek(c))
		if (next_is(c, KW_STRENGTH)) {
			w->strength = cur_float(c, "strength: a float expected");
		} else if (next_is(c, KW_FALLOFF)) {
			w->falloff = cur_float(c, "falloff: a float expected");
		} else if (next_is(c, KW_INVERSE)) {
			w->inverse = true;
		} else if (next_is(c, KW_TYPE)) {
			w->type = (int)cur_float(c, "type: a number expected");
		} else if (next_is(c, KW_REPEAT)) {
			w->spacing = cur_vector(c, "repeat: a vector expected");
			w->repeated = true;
			black_hole_fit(c, at, w);
		} else if (next_is(c, KW_TURBULENCE)) {
			w->turbulence = cur_vector(c, "turbulence: a vector "
						   "expected");
			black_hole_fit(c, at, w);
		} else {
			return;
		}
}

/* warp { KIND ... }: POV-Ray's warps, kept in the order written with the
 * transforms written before each (sc_warp.inner); the pattern's xf then
 * holds only those after the last (render/pattern_warp.c). */
static void warp_block(struct cursor *pc, const struct item *blk, void *obj)
{
	struct sc_pattern *pat = obj;
	struct ev *E = pc->E;
	struct cursor c;
	cur_init(&c, E, blk, "warp");
	const struct item *first = cur_next(&c);
	if (!first || first->kind != IT_KEYWORD)
		ev_unsupported(E, blk->span, blk->frame, "a warp without a "
			       "kind");
	if (is_own_turbulence(pat, first)) {
		c.i--;
		own_turbulence(&c, pat);
		return;
	}
	struct sc_warp w;
	memset(&w, 0, sizeof w);
	w.inner = pat->xf;
	switch (first->kw) {
	case KW_TURBULENCE:	w.kind = WARP_TURBULENCE; break;
	case KW_REPEAT:		w.kind = WARP_REPEAT; break;
	case KW_CYLINDRICAL:	w.kind = WARP_CYLINDRICAL; break;
	case KW_SPHERICAL:	w.kind = WARP_SPHERICAL; break;
	case KW_TOROIDAL:	w.kind = WARP_TOROIDAL; break;
	case KW_PLANAR:		w.kind = WARP_PLANAR; break;
	case KW_BLACK_HOLE:	w.kind = WARP_BLACK_HOLE; break;
	default:
		ev_unsupported(E, first->span, first->frame, "this kind of "
			       "warp");
	}
	if (w.kind == WARP_TURBULENCE)
		turbulence_warp(&c, &w);
	else if (w.kind == WARP_REPEAT)
		repeat_warp(&c, first, &w);
	else if (w.kind == WARP_BLACK_HOLE)
		black_hole_warp(&c, &w);
	else
		mapping_warp(&c, first->kw, &w);
	if (!cur_done(&c))
		cur_unexpected(&c, cur_peek(&c));
	struct sc_warp *v = ARENA_ARRAY(E->perm, struct sc_warp,
					pat->nwarps + 1);
	if (pat->nwarps)
		memcpy(v, pat->warps, pat->nwarps * sizeof *v);
	v[pat->nwarps] = w;
	pat->warps = v;
	pat->nwarps++;
	pat->xf = xf_identity();
}

/* uv_mapping: the rest of the block is evaluated at the surface's uv
 * coordinates <u, v, 0>, as POV-Ray's UV_MAP_PATTERN evaluates the
 * pigment that follows it; transforms before it are dropped, as they
 * belong to the outer pattern POV-Ray makes. */
static void uv_mapping(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	struct sc_pattern *pat = obj;
	pat->uv_mapping = true;
	pat->xf = xf_identity();
}

void ev_seal_uv(struct sc_pattern *pat)
{
	if (pat->uv_mapping)
		pat->uv_sealed = true;
}

#define PAT(field) offsetof(struct sc_pattern, field)
#define WAVE(k, type) { k, SCH_CHOICE, PAT(wave_type), .value = type, \
	.pov = "Wave Types" }

/* Modifiers every pattern takes (Parse_Pattern's pattern_modifier). */
static const struct sch_param pattern_rows[] = {
	WAVE(KW_RAMP_WAVE, WAVE_RAMP), WAVE(KW_TRIANGLE_WAVE, WAVE_TRIANGLE),
	WAVE(KW_SINE_WAVE, WAVE_SINE), WAVE(KW_SCALLOP_WAVE, WAVE_SCALLOP),
	WAVE(KW_CUBIC_WAVE, WAVE_CUBIC),
	{ KW_POLY_WAVE, SCH_CHOICE, PAT(wave_type), .value = WAVE_POLY,
	  .after = poly_exponent, .pov = "Wave Types" },
	{ KW_FREQUENCY, SCH_FLOAT, PAT(frequency), .dflt = "1",
	  .pov = "Frequency" },
	{ KW_PHASE, SCH_FLOAT, PAT(phase), .dflt = "0", .pov = "Phase" },
	{ KW_TURBULENCE, SCH_VECTOR, PAT(turbulence), .dflt = "0",
	  .pov = "Turbulence", .expect = "amount expected" },
	{ KW_OCTAVES, SCH_INT, PAT(octaves), .after = octaves_1_to_10,
	  .dflt = "6", .pov = "Octaves" },
	{ KW_OMEGA, SCH_FLOAT, PAT(omega), .dflt = "0.5", .pov = "Omega" },
	{ KW_LAMBDA, SCH_FLOAT, PAT(lambda), .dflt = "2", .pov = "Lambda" },
	{ KW_BRICK_SIZE, SCH_VECTOR, PAT(brick_size), .before = need_brick,
	  .dflt = "<8, 3, 4.5>", .pov = "Brick", .expect = "a vector expected" },
	{ KW_MORTAR, SCH_FLOAT, PAT(mortar), .before = need_brick,
	  .dflt = "0.5", .pov = "Brick" },
	{ KW_AGATE_TURB, SCH_FLOAT, PAT(agate_turb), .before = need_agate,
	  .dflt = "1", .pov = "Agate" },
	{ KW_WARP, SCH_BLOCK, SCH_NO_FIELD, .after = warp_block,
	  .pov = "Warps" },
	{ KW_UV_MAPPING, SCH_CUSTOM, SCH_NO_FIELD, .after = uv_mapping,
	  .pov = "UV Mapping" },
	{ KW_NOISE_GENERATOR, SCH_INT, PAT(noise_generator),
	  .after = noise_generator, .dflt = "2", .pov = "Noise Generators" },
	{ KW_CONTROL0, SCH_FLOAT, PAT(control0), .before = need_quilted,
	  .dflt = "1", .pov = "Quilted" },
	{ KW_CONTROL1, SCH_FLOAT, PAT(control1), .before = need_quilted,
	  .dflt = "1", .pov = "Quilted" },
	{ KW_FORM, SCH_VECTOR, PAT(crackle_form), .before = need_crackle,
	  .dflt = "<-1, 1, 0>", .pov = "Crackle Patterns",
	  .expect = "a vector expected" },
	{ KW_METRIC, SCH_FLOAT, PAT(crackle_metric), .before = need_crackle,
	  .dflt = "2", .pov = "Crackle Patterns" },
	{ KW_OFFSET, SCH_FLOAT, PAT(crackle_offset), .before = need_crackle,
	  .dflt = "0", .pov = "Crackle Patterns" },
	{ KW_SOLID, SCH_FLAG, PAT(crackle_solid), .before = need_crackle,
	  .dflt = "off", .pov = "Crackle Patterns" },
	{ KW_INTERPOLATE, SCH_INT, PAT(df3_interpolate),
	  .before = ev_need_density_file, .dflt = "0", .pov = "Density_File" },
	{ KW_EXPONENT, SCH_CUSTOM, SCH_NO_FIELD, .after = ev_fractal_exponent,
	  .dflt = "2", .pov = "Mandel" },
	{ KW_INTERIOR, SCH_CUSTOM, SCH_NO_FIELD, .after = ev_fractal_colouring,
	  .dflt = "0, 1", .pov = "Mandel" },
	{ KW_EXTERIOR, SCH_CUSTOM, SCH_NO_FIELD, .after = ev_fractal_colouring,
	  .dflt = "1, 1", .pov = "Mandel" },
};
const struct sch_block sch_pattern = {
	.name = "pattern_modifier", .kw = KW__COUNT, .parent = KW__COUNT,
	.pov = "Reference:Pattern Modifiers", SCH_ROWS(pattern_rows),
	.also = &sch_patterns, .transforms = true,
};

bool ev_pattern_modifier(struct cursor *c, const struct item *it,
			 struct sc_pattern *pat)
{
	struct xform t;
	if (ev_try_transform(c, it, &t)) {
		ev_pattern_transform(c->E, pat, &t);
		return true;
	}
	return sch_apply(&sch_pattern, c, it, pat);
}

/* ----------------------------------------------------------------- pigment */

static bool is_colour_item(const struct item *it)
{
	return it->kind == IT_VALUE && it->val.type == VT_VECTOR && it->val.n >= 3;
}

static void pigment_cosine_waves(struct cursor *c, const struct item *it,
				 void *obj)
{
	cosine_waves(c->E, it, &((struct sc_pigment *)obj)->pattern);
}

static void pigment_colour_map(struct cursor *c, const struct item *it,
			       void *obj)
{
	set_colour_map(c, it, &((struct sc_pigment *)obj)->pattern);
}

static void pigment_map(struct cursor *c, const struct item *it, void *obj)
{
	ev_blend_map(c, it, &((struct sc_pigment *)obj)->pattern,
		     EV_BLEND_PIGMENT);
}

/* image_map { ... } and image_pattern { ... } (ev_image.c) */
static void pigment_image(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_pattern *pat = &((struct sc_pigment *)obj)->pattern;
	bool map = it->kw == KW_IMAGE_MAP;
	pat->image = ev_image(c->E, it, kw_name(it->kw), NULL);
	pat->kind = map ? PAT_IMAGE_MAP : PAT_IMAGE_PATTERN;
}

/* read for POV-Ray's preview renders, which cscene has none of */
static void quick_colour(struct cursor *c, const struct item *it, void *obj)
{
	(void)it, (void)obj;
	cur_colour(c, "quick_color: colour expected");
}

/* pigment { White filter 0.9 }: a component after the colour changes it,
 * as POV-Ray's colour expression reads one after an identifier. */
static void colour_component(struct cursor *c, const struct item *it,
			     void *obj)
{
	struct sc_pigment *p = obj;
	if (p->pattern.kind != PAT_SOLID)
		ev_error_item(c->E, it, "pigment: '%s' changes a colour, and "
			      "this pigment has a pattern", kw_name(it->kw));
	double f = cur_float(c, "a float expected");
	switch (it->kw) {
	case KW_RED: p->colour.r = (cs_real)f; break;
	case KW_GREEN: p->colour.g = (cs_real)f; break;
	case KW_BLUE: p->colour.b = (cs_real)f; break;
	case KW_FILTER: p->colour.f = (cs_real)f; break;
	default: p->colour.t = (cs_real)f; break;
	}
}

#define COMPONENT(k) { k, SCH_CUSTOM, SCH_NO_FIELD, \
	.after = colour_component, .pov = "Color Expressions" }

static const struct sch_param pigment_rows[] = {
	COMPONENT(KW_RED), COMPONENT(KW_GREEN), COMPONENT(KW_BLUE),
	COMPONENT(KW_FILTER), COMPONENT(KW_TRANSMIT),
	{ KW_COLOR_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = pigment_colour_map,
	  .pov = "Color Maps" },
	{ KW_COLOUR_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = pigment_colour_map,
	  .pov = "Color Maps" },
	{ KW_COSINE_WAVES, SCH_BLOCK, SCH_NO_FIELD,
	  .after = pigment_cosine_waves },
	{ KW_PIGMENT_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = pigment_map,
	  .pov = "Pigment Maps and Pigment Lists" },
	{ KW_IMAGE_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = pigment_image,
	  .pov = "Image Maps" },
	{ KW_IMAGE_PATTERN, SCH_BLOCK, SCH_NO_FIELD, .after = pigment_image,
	  .pov = "Image Pattern" },
	{ KW_QUICK_COLOR, SCH_CUSTOM, SCH_NO_FIELD, .after = quick_colour,
	  .dflt = "ignored", .pov = "Quick Color" },
	{ KW_QUICK_COLOUR, SCH_CUSTOM, SCH_NO_FIELD, .after = quick_colour,
	  .dflt = "ignored", .pov = "Quick Color" },
};
const struct sch_block sch_pigment = {
	.name = "pigment", .kw = KW_PIGMENT, .parent = KW__COUNT,
	.pov = "Reference:Pigment", SCH_ROWS(pigment_rows),
	.also = &sch_pattern,
};

static void pigment_item(struct cursor *c, const struct item *it,
			 struct sc_pigment *p)
{
	const struct sch_param *pattern = ev_pattern_keyword(it);
	if (is_colour_item(it)) {
		p->pattern.kind = PAT_SOLID;
		p->colour = ev_value_colour(&it->val);
	} else if (pattern) {
		ev_set_pattern(c, &p->pattern, pattern->value, EV_BLEND_PIGMENT);
	} else if (function_pattern(c, it, &p->pattern)) {
		return;
	} else if (!sch_apply(&sch_pigment, c, it, p) &&
		   !ev_pattern_modifier(c, it, &p->pattern)) {
		cur_unexpected(c, it);
	}
}

void ev_pigment_item(struct cursor *c, const struct item *it,
		     struct sc_pigment *p)
{
	pigment_item(c, it, p);
}

/* The first item may name a value of the block's own type to start from. */
static const void *leading_value(struct cursor *c, enum value_type t)
{
	const struct item *it = cur_peek(c);
	if (it && it->kind == IT_VALUE && it->val.type == t) {
		c->i++;
		return it->val.u.p;
	}
	return NULL;
}

struct sc_pigment *ev_pigment_body(struct cursor *c,
				   const struct sc_pigment *base)
{
	struct ev *E = c->E;
	const struct sc_pigment *src = leading_value(c, VT_PIGMENT);
	if (!src)
		src = base ? base : E->default_texture->pigment;
	struct sc_pigment *p = arena_memdup(E->perm, src, sizeof *p);
	for (const struct item *it; (it = cur_next(c));)
		pigment_item(c, it, p);
	ev_seal_uv(&p->pattern);
	return p;
}

struct sc_pigment *ev_pigment(struct ev *E, const struct item *blk,
			      const struct sc_pigment *base)
{
	struct cursor c;
	cur_init(&c, E, blk, "pigment");
	return ev_pigment_body(&c, base);
}

/* ------------------------------------------------------------------ normal */

/* bump_size and the float after a pattern scale the bumps; cosine_waves
 * keeps the scale in bump_size (its heights are its own). */
static void set_bump_amount(struct sc_normal *n, double a)
{
	if (n->pattern.kind == PAT_COSINE_WAVES)
		n->bump_size = a;
	else
		n->amount = a;
}

/* The normal a normal { } block changes, and whether it has a pattern. */
struct normal_read {
	struct sc_normal *n;
	bool has_pattern;
};

/* A pattern, and the amount that may follow it. */
static void normal_pattern_amount(struct cursor *c, struct normal_read *r)
{
	r->has_pattern = true;
	if (cur_at_float(c))
		set_bump_amount(r->n, cur_float(c, "amount"));
}

static void normal_cosine_waves(struct cursor *c, const struct item *it,
				void *obj)
{
	struct normal_read *r = obj;
	cosine_waves(c->E, it, &r->n->pattern);
	normal_pattern_amount(c, r);
}

static void bump_size(struct cursor *c, const struct item *it, void *obj)
{
	(void)it;
	struct normal_read *r = obj;
	set_bump_amount(r->n, cur_float(c, "bump_size: a float expected"));
}

static void accuracy(struct cursor *c, const struct item *it, void *obj)
{
	struct normal_read *r = obj;
	r->n->accuracy = cur_float(c, "accuracy: a float expected");
	if (!(r->n->accuracy > 0))
		ev_error_item(c->E, it, "normal: the accuracy must be more than 0");
}

static void normal_map(struct cursor *c, const struct item *it, void *obj)
{
	struct normal_read *r = obj;
	ev_blend_map(c, it, &r->n->pattern, EV_BLEND_NORMAL);
}

static void slope_map(struct cursor *c, const struct item *it, void *obj)
{
	ev_slope_map(c, it, &((struct normal_read *)obj)->n->pattern);
}

/* bump_map { ... } (its bump_size is the amount) and image_pattern */
static void normal_image(struct cursor *c, const struct item *it, void *obj)
{
	struct normal_read *r = obj;
	bool map = it->kw == KW_BUMP_MAP;
	cs_real amount = r->n->amount;
	r->n->pattern.image = ev_image(c->E, it, kw_name(it->kw),
				       map ? &amount : NULL);
	r->n->pattern.kind = map ? PAT_IMAGE_MAP : PAT_IMAGE_PATTERN;
	r->n->amount = amount;
	normal_pattern_amount(c, r);
}

static const struct sch_param normal_rows[] = {
	{ KW_NORMAL_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = normal_map,
	  .pov = "Normal Maps and Normal Lists" },
	{ KW_SLOPE_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = slope_map,
	  .pov = "Slope Maps" },
	{ KW_BUMP_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = normal_image,
	  .pov = "Bump Maps" },
	{ KW_IMAGE_PATTERN, SCH_BLOCK, SCH_NO_FIELD, .after = normal_image,
	  .pov = "Image Pattern" },
	{ KW_COSINE_WAVES, SCH_BLOCK, SCH_NO_FIELD,
	  .after = normal_cosine_waves },
	{ KW_BUMP_SIZE, SCH_CUSTOM, SCH_NO_FIELD, .after = bump_size,
	  .dflt = "0.5 (cosine_waves 1)", .pov = "Bump_Size" },
	{ KW_ACCURACY, SCH_CUSTOM, SCH_NO_FIELD, .after = accuracy,
	  .dflt = "0.02", .pov = "Normal" },
};
const struct sch_block sch_normal = {
	.name = "normal", .kw = KW_NORMAL, .parent = KW__COUNT,
	.pov = "Reference:Normal", SCH_ROWS(normal_rows),
	.also = &sch_pattern,
};

static void normal_item(struct cursor *c, const struct item *it,
			struct normal_read *r)
{
	const struct sch_param *pattern = ev_pattern_keyword(it);
	if (pattern) {
		ev_set_pattern(c, &r->n->pattern, pattern->value,
			       EV_BLEND_NORMAL);
		normal_pattern_amount(c, r);
	} else if (function_pattern(c, it, &r->n->pattern)) {
		normal_pattern_amount(c, r);
	} else if (!sch_apply(&sch_normal, c, it, r) &&
		   !ev_pattern_modifier(c, it, &r->n->pattern)) {
		cur_unexpected(c, it);
	}
}

static struct sc_normal *fresh_normal(struct ev *E)
{
	struct sc_normal *n = ARENA_NEW(E->perm, struct sc_normal);
	n->pattern = sc_pattern_default(PAT_BUMPS);
	n->amount = 0.5;
	n->bump_size = 1;
	return n;
}

/* A normal without a pattern is an error but in #default, where POV-Ray
 * keeps its amount for the normals made later and perturbs nothing. */
static struct sc_normal *normal_body(struct cursor *c,
				     const struct sc_normal *base,
				     bool need_pattern)
{
	struct ev *E = c->E;
	const struct sc_normal *src = leading_value(c, VT_NORMAL);
	bool has_pattern = src || base || E->default_texture->normal;
	if (!src)
		src = base ? base : E->default_texture->normal;
	struct sc_normal *n = src ? arena_memdup(E->perm, src, sizeof *n)
				  : fresh_normal(E);
	struct normal_read r = { n, has_pattern };
	for (const struct item *it; (it = cur_next(c));)
		normal_item(c, it, &r);
	ev_seal_uv(&n->pattern);
	if (!r.has_pattern && !need_pattern)
		n->pattern.kind = PAT_SOLID;
	else if (!r.has_pattern)
		cur_missing(c, "a pattern (bumps, dents, ripples, waves, "
			    "wrinkles, ...) expected");
	return n;
}

struct sc_normal *ev_normal_body(struct cursor *c,
				 const struct sc_normal *base)
{
	return normal_body(c, base, true);
}

struct sc_normal *ev_normal(struct ev *E, const struct item *blk,
			    const struct sc_normal *base)
{
	struct cursor c;
	cur_init(&c, E, blk, "normal");
	return normal_body(&c, base, true);
}

/* ------------------------------------------------------------------ finish */

#define FIN(field) offsetof(struct sc_finish, field)

/* reflection COLOUR: the same colour head-on and grazing, no fresnel. */
static void reflection_colour(struct cursor *c, const struct item *it,
			      void *obj)
{
	(void)it;
	struct sc_finish *f = obj;
	struct rgbft r = cur_colour(c, "reflection: a value or { } expected");
	f->reflection_min = f->reflection_max = r;
	f->reflection_falloff = 1;
	f->reflection_fresnel = false;
}

/* The finish a reflection { } block changes, and whether it gave a
 * second (grazing) colour. */
struct reflection_read {
	struct sc_finish f;
	bool second;
};
#define REFL(field) offsetof(struct reflection_read, f.field)

/* fresnel without a grazing colour: from nothing head-on to the colour */
static void fresnel_from_zero(struct cursor *c, const struct item *it,
			      void *obj)
{
	(void)c, (void)it;
	struct reflection_read *r = obj;
	if (r->f.reflection_fresnel && !r->second)
		r->f.reflection_min = (struct rgbft){ 0, 0, 0, 0, 0 };
}

static const struct sch_param reflection_rows[] = {
	{ KW_FRESNEL, SCH_BOOL, REFL(reflection_fresnel),
	  .after = fresnel_from_zero, .dflt = "off", .pov = "Fresnel Reflection" },
	{ KW_FALLOFF, SCH_FLOAT, REFL(reflection_falloff), .dflt = "1",
	  .pov = "Falloff" },
	{ KW_METALLIC, SCH_BOOL, REFL(reflection_metallic), .dflt = "off",
	  .pov = "Metallic Reflection" },
};
const struct sch_block sch_reflection = {
	.name = "finish.reflection", .kw = KW_REFLECTION, .parent = KW_FINISH,
	.pov = "Reference:Finish",
	SCH_ROWS(reflection_rows),
};

/* reflection { MIN [, MAX] ITEMS } */
static void reflection_block(struct cursor *fc, const struct item *blk,
			     void *obj)
{
	struct sc_finish *f = obj;
	struct cursor c;
	cur_init(&c, fc->E, blk, "reflection");
	struct reflection_read r = { *f, false };
	r.f.reflection_min = cur_colour(&c, "colour expected");
	r.second = cur_at_number(&c);
	r.f.reflection_max = r.second ? cur_colour(&c, "colour expected")
				      : r.f.reflection_min;
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_reflection, &c, it, &r))
			cur_unexpected(&c, it);
	*f = r.f;
}

static const struct sch_param irid_rows[] = {
	{ KW_THICKNESS, SCH_FLOAT, FIN(irid_thickness), .dflt = "0",
	  .pov = "Iridescence" },
	{ KW_TURBULENCE, SCH_FLOAT, FIN(irid_turbulence), .dflt = "0",
	  .pov = "Iridescence" },
};
const struct sch_block sch_irid = {
	.name = "finish.irid", .kw = KW_IRID, .parent = KW_FINISH,
	.pov = "Reference:Finish", SCH_ROWS(irid_rows),
};

/* irid { AMOUNT [thickness T] [turbulence U] } */
static void irid_block(struct cursor *fc, const struct item *blk, void *obj)
{
	struct sc_finish *f = obj;
	struct cursor c;
	cur_init(&c, fc->E, blk, "irid");
	f->irid = cur_float(&c, "the amount expected");
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_irid, &c, it, f))
			cur_unexpected(&c, it);
}

static void crand(struct cursor *c, const struct item *it, void *obj)
{
	(void)obj;
	cur_float(c, "crand: a float expected");
	if (!c->E->crand_warned)
		ev_warning(c->E, it->span, "crand has no effect in cscene "
			   "(said once)");
	c->E->crand_warned = true;
}

/* diffuse A [, B]: B, POV-Ray 3.7's backside illumination, when a float
 * follows (commas are no items). */
static void diffuse_back(struct cursor *c, const struct item *it, void *obj)
{
	(void)it;
	struct sc_finish *f = obj;
	const struct item *next = cur_peek(c);
	if (next && next->kind == IT_VALUE && next->val.type == VT_FLOAT)
		f->diffuse_back = cur_float(c, "a float expected");
}

static const struct sch_param finish_rows[] = {
	{ KW_AMBIENT, SCH_COLOUR, FIN(ambient), .dflt = "0.1", .pov = "Ambient" },
	{ KW_EMISSION, SCH_COLOUR, FIN(emission), .dflt = "0",
	  .pov = "Emission" },
	{ KW_DIFFUSE, SCH_FLOAT, FIN(diffuse), .after = diffuse_back,
	  .dflt = "0.6", .pov = "Diffuse" },
	{ KW_BRILLIANCE, SCH_FLOAT, FIN(brilliance), .dflt = "1",
	  .pov = "Brilliance" },
	{ KW_PHONG, SCH_FLOAT, FIN(phong), .dflt = "0",
	  .pov = "Phong Highlights" },
	{ KW_PHONG_SIZE, SCH_FLOAT, FIN(phong_size), .dflt = "40",
	  .pov = "Phong Highlights" },
	{ KW_SPECULAR, SCH_FLOAT, FIN(specular), .dflt = "0",
	  .pov = "Specular Highlight" },
	{ KW_ROUGHNESS, SCH_FLOAT, FIN(roughness), .dflt = "0.05",
	  .pov = "Specular Highlight" },
	{ KW_METALLIC, SCH_BOOL, FIN(metallic), .dflt = "off",
	  .pov = "Metallic Highlight Modifier" },
	{ KW_CONSERVE_ENERGY, SCH_BOOL, FIN(conserve_energy), .dflt = "off",
	  .pov = "Conserve Energy for Reflection" },
	{ KW_CRAND, SCH_CUSTOM, SCH_NO_FIELD, .after = crand, .dflt = "0",
	  .pov = "Crand Graininess" },
	{ KW_REFLECTION, SCH_CUSTOM, SCH_NO_FIELD, .after = reflection_colour,
	  .dflt = "0", .pov = "Specular Reflection" },
	{ KW_REFLECTION, SCH_BLOCK, SCH_NO_FIELD, .after = reflection_block,
	  .pov = "Specular Reflection" },
	{ KW_IRID, SCH_BLOCK, SCH_NO_FIELD, .after = irid_block,
	  .pov = "Iridescence" },
};
const struct sch_block sch_finish = {
	.name = "finish", .kw = KW_FINISH, .parent = KW__COUNT,
	.pov = "Reference:Finish",
	SCH_ROWS(finish_rows),
};

struct sc_finish *ev_finish(struct ev *E, const struct item *blk,
			    const struct sc_finish *base)
{
	struct cursor c;
	cur_init(&c, E, blk, "finish");
	const struct sc_finish *src = leading_value(&c, VT_FINISH);
	if (!src)
		src = base ? base : E->default_texture->finish;
	struct sc_finish f;
	memcpy(&f, src, sizeof f);	/* padding too, for ev_intern */
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_finish, &c, it, &f))
			cur_unexpected(&c, it);
	return (struct sc_finish *)ev_intern(E, &f, sizeof f);
}

/* ----------------------------------------------------------------- texture */

struct sc_texture *ev_texture_transformed(struct ev *E,
					  const struct sc_texture *t,
					  const struct xform *xf)
{
	struct sc_texture *c = arena_memdup(E->perm, t, sizeof *c);
	c->xf = xf_then(t->xf, *xf);
	/* a solid colour has no pattern space worth carrying */
	if (t->pigment->pattern.kind != PAT_SOLID) {
		struct sc_pigment *p = arena_memdup(E->perm, t->pigment,
						    sizeof *p);
		ev_pattern_transform(E, &p->pattern, xf);
		c->pigment = p;
	}
	if (t->normal) {
		struct sc_normal *n = arena_memdup(E->perm, t->normal, sizeof *n);
		ev_pattern_transform(E, &n->pattern, xf);
		c->normal = n;
	}
	if (t->pattern)
		c->pattern = ev_pattern_transformed(E, t->pattern, xf);
	/* POV-Ray transforms every layer of a layered texture */
	if (t->below)
		c->below = ev_texture_transformed(E, t->below, xf);
	return c;
}

/* Whether a lower layer is shaded differently from the top one, which
 * the renderer's compositing (shade_layers) does not do. */
static bool layer_differs(const struct sc_texture *top,
			  const struct sc_texture *l)
{
	if (l->finish != top->finish &&
	    memcmp(l->finish, top->finish, sizeof *l->finish) != 0)
		return true;
	if (!l->normal != !top->normal)
		return true;
	return l->normal && l->normal != top->normal &&
	       memcmp(l->normal, top->normal, sizeof *l->normal) != 0;
}

struct sc_texture *ev_texture_layered(struct ev *E,
				      const struct sc_texture *top,
				      struct sc_texture *bottom)
{
	struct sc_texture *head = arena_memdup(E->perm, top, sizeof *head);
	struct sc_texture *l = head;
	while (l->below) {
		l->below = arena_memdup(E->perm, l->below, sizeof *l);
		l = l->below;
	}
	/* nothing shows through an opaque layer: POV-Ray stops there too */
	if (ev_texture_is_opaque(l))
		return head;
	l->below = bottom;
	return head;
}

void ev_texture_check_layers(struct ev *E, struct cs_span at,
			     const struct sc_texture *t)
{
	for (const struct sc_texture *b = t->below; b && !E->layers_warned;
	     b = b->below)
		if (layer_differs(t, b)) {
			ev_warning(E, at, "layered texture: cscene shades every "
				   "layer with the top layer's finish and "
				   "normal (said once)");
			E->layers_warned = true;
		}
}

static bool opaque(struct rgbft c)
{
	return c.f == 0 && c.t == 0;
}

bool ev_texture_is_opaque(const struct sc_texture *t)
{
	if (t->pattern)
		return false;
	const struct sc_pigment *p = t->pigment;
	const struct sc_pattern *pat = &p->pattern;
	if (pat->kind == PAT_SOLID)
		return opaque(p->colour);
	if (pat->blend)
		return false;
	if (pat->kind == PAT_IMAGE_MAP)
		return false;	/* alpha, filter, transmit or once */
	if (sc_pattern_is_list(pat->kind)) {
		for (int i = 0; i < 3; i++)
			if (!opaque(pat->list[i]))
				return false;
		return true;
	}
	for (size_t i = 0; i < pat->nmap; i++)
		if (!opaque(pat->map[i].colour))
			return false;
	return true;
}

static void texture_pigment(struct cursor *c, const struct item *it,
			    void *obj)
{
	struct sc_texture *t = obj;
	t->pigment = ev_pigment(c->E, it, t->pigment);
}

static void texture_finish(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_texture *t = obj;
	t->finish = ev_finish(c->E, it, t->finish);
}

static void texture_normal(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_texture *t = obj;
	struct cursor nc;
	cur_init(&nc, c->E, it, "normal");
	/* c reads #default's items when the normal is #default's */
	t->normal = normal_body(&nc, t->normal, strcmp(c->what, "#default"));
}

static void texture_map(struct cursor *c, const struct item *it, void *obj)
{
	ev_texture_pattern_item(c, it, obj);
}

static const struct sch_param texture_rows[] = {
	{ KW_TEXTURE_MAP, SCH_BLOCK, SCH_NO_FIELD, .after = texture_map,
	  .pov = "Texture Maps" },
	{ KW_PIGMENT, SCH_BLOCK, SCH_NO_FIELD, .after = texture_pigment,
	  .pov = "Pigment" },
	{ KW_FINISH, SCH_BLOCK, SCH_NO_FIELD, .after = texture_finish,
	  .pov = "Finish" },
	{ KW_NORMAL, SCH_BLOCK, SCH_NO_FIELD, .after = texture_normal,
	  .pov = "Normal" },
};
const struct sch_block sch_texture = {
	.name = "texture", .kw = KW_TEXTURE, .parent = KW__COUNT,
	.pov = "Reference:Texture", SCH_ROWS(texture_rows), .transforms = true,
};

/* A transform, an identifier of a part, or a part's block. */
static void texture_item(struct cursor *c, const struct item *it,
			 struct sc_texture **tp)
{
	struct sc_texture *t = *tp;
	struct xform xf;
	if (ev_try_transform(c, it, &xf)) {
		*tp = ev_texture_transformed(c->E, t, &xf);
	} else if (it->kind == IT_VALUE && it->val.type == VT_PIGMENT) {
		t->pigment = (struct sc_pigment *)it->val.u.p;
	} else if (it->kind == IT_VALUE && it->val.type == VT_FINISH) {
		t->finish = (struct sc_finish *)it->val.u.p;
	} else if (it->kind == IT_VALUE && it->val.type == VT_NORMAL) {
		t->normal = (struct sc_normal *)it->val.u.p;
	} else if (!sch_apply(&sch_texture, c, it, t) &&
		   !ev_texture_pattern_item(c, it, t)) {
		cur_unexpected(c, it);
	}
}

struct sc_texture *ev_texture_body(struct cursor *c,
				   const struct sc_texture *base)
{
	struct ev *E = c->E;
	const struct sc_texture *src = leading_value(c, VT_TEXTURE);
	if (!src)
		src = base ? base : E->default_texture;
	struct sc_texture *t = arena_memdup(E->perm, src, sizeof *t);
	bool uv = false;
	for (const struct item *it; (it = cur_next(c));)
		if (it->kind == IT_KEYWORD && it->kw == KW_UV_MAPPING)
			uv = true;
		else
			texture_item(c, it, &t);
	return uv ? ev_texture_uv(E, t) : t;
}

/* t with its pigment and normal evaluated at the uv coordinates, as
 * texture { uv_mapping ... } and an object's uv_mapping make it; in
 * perm, t's parts unchanged. */
struct sc_texture *ev_texture_uv(struct ev *E, const struct sc_texture *t)
{
	struct sc_texture *out = arena_memdup(E->perm, t, sizeof *out);
	if (t->pigment && t->pigment->pattern.kind != PAT_SOLID) {
		struct sc_pigment *p = arena_memdup(E->perm, t->pigment,
						    sizeof *p);
		p->pattern.uv_mapping = p->pattern.uv_sealed = true;
		out->pigment = p;
	}
	if (t->normal && t->normal->pattern.kind != PAT_SOLID) {
		struct sc_normal *n = arena_memdup(E->perm, t->normal,
						   sizeof *n);
		n->pattern.uv_mapping = n->pattern.uv_sealed = true;
		out->normal = n;
	}
	return out;
}

struct sc_texture *ev_texture(struct ev *E, const struct item *blk,
			      const struct sc_texture *base)
{
	struct cursor c;
	cur_init(&c, E, blk, "texture");
	return ev_texture_body(&c, base);
}

/* ----------------------------------------------------------------- default */

/* A #default item changes a copy of the default texture, which replaces
 * it: textures made so far keep the old one. */
static void default_texture(struct cursor *c, const struct item *it,
			    void *obj)
{
	(void)obj;
	c->E->default_texture = ev_texture(c->E, it, NULL);
}

static void default_part(struct cursor *c, const struct item *it, void *obj)
{
	(void)obj;
	struct ev *E = c->E;
	struct sc_texture *t = arena_memdup(E->perm, E->default_texture,
					    sizeof *t);
	sch_apply(&sch_texture, c, it, t);
	E->default_texture = t;
}

static const struct sch_param default_rows[] = {
	{ KW_TEXTURE, SCH_BLOCK, SCH_NO_FIELD, .after = default_texture,
	  .pov = "The #default Directive" },
	{ KW_PIGMENT, SCH_BLOCK, SCH_NO_FIELD, .after = default_part,
	  .pov = "The #default Directive" },
	{ KW_FINISH, SCH_BLOCK, SCH_NO_FIELD, .after = default_part,
	  .pov = "The #default Directive" },
	{ KW_NORMAL, SCH_BLOCK, SCH_NO_FIELD, .after = default_part,
	  .pov = "The #default Directive" },
};
const struct sch_block sch_default = {
	.name = "#default", .kw = KW__COUNT, .parent = KW__COUNT,
	.pov = "Reference:Language Directives", SCH_ROWS(default_rows),
};

/* #default { texture {...} pigment {...} finish {...} normal {...} } */
void ev_default(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "#default");
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind == IT_BLOCK && it->kw == KW_CAMERA)
			ev_unsupported(E, it->span, it->frame,
				       "a camera in #default");
		else if (!sch_apply(&sch_default, &c, it, NULL))
			cur_unexpected(&c, it);
	}
}
