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
#include <string.h>

#include "lang/ev.h"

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

static bool is_list_pattern(enum sc_pattern_kind k)
{
	return k == PAT_CHECKER || k == PAT_HEXAGON || k == PAT_BRICK;
}

/* A keyword naming a pattern, and its kind. */
static bool pattern_keyword(enum kw k, enum sc_pattern_kind *out)
{
	static const struct { enum kw kw; enum sc_pattern_kind kind; } map[] = {
		{ KW_CHECKER, PAT_CHECKER }, { KW_HEXAGON, PAT_HEXAGON },
		{ KW_BRICK, PAT_BRICK }, { KW_GRADIENT, PAT_GRADIENT },
		{ KW_RADIAL, PAT_RADIAL }, { KW_ONION, PAT_ONION },
		{ KW_LEOPARD, PAT_LEOPARD }, { KW_MARBLE, PAT_MARBLE },
		{ KW_WOOD, PAT_WOOD }, { KW_AGATE, PAT_AGATE },
		{ KW_BOZO, PAT_BOZO }, { KW_GRANITE, PAT_GRANITE },
		{ KW_SPOTTED, PAT_SPOTTED }, { KW_WAVES, PAT_WAVES },
		{ KW_RIPPLES, PAT_RIPPLES }, { KW_BUMPS, PAT_BUMPS },
		{ KW_DENTS, PAT_DENTS }, { KW_WRINKLES, PAT_WRINKLES },
	};
	for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
		if (map[i].kw == k)
			return *out = map[i].kind, true;
	return false;
}

/* The colours after checker/hexagon/brick; missing ones keep POV-Ray's
 * defaults, which a new pattern keyword restores. */
static void list_colours(struct cursor *c, struct sc_pattern *pat)
{
	struct sc_pattern d = sc_pattern_default(pat->kind);
	memcpy(pat->list, d.list, sizeof pat->list);
	int n = pat->kind == PAT_HEXAGON ? 3 : 2;
	for (int i = 0; i < n; i++) {
		const struct item *it = cur_peek(c);
		if (it && it->kind == IT_BLOCK && it->kw == KW_PIGMENT)
			ev_unsupported(c->E, it->span, it->frame,
				       "a pigment list in a pattern");
		if (!it || it->kind != IT_VALUE || it->val.type != VT_VECTOR ||
		    it->val.n < 3)
			break;
		pat->list[i] = cur_colour(c, "colour expected");
	}
}

/* A pattern keyword changes the type and what POV-Ray resets with it. */
static void set_pattern(struct cursor *c, struct sc_pattern *pat,
			enum sc_pattern_kind k, bool pigment)
{
	enum sc_pattern_kind old = pat->kind;
	struct sc_pattern d = sc_pattern_default(k);
	pat->kind = k;
	if (k == PAT_MARBLE || k == PAT_WOOD)
		pat->wave_type = WAVE_TRIANGLE;
	if (is_list_pattern(k))
		pat->frequency = 0;
	if (k == PAT_BRICK && old != PAT_BRICK) {
		pat->brick_size = d.brick_size;
		pat->mortar = d.mortar;
	}
	if (k == PAT_GRADIENT) {
		struct vec3 g = cur_vector(c, "gradient: direction expected");
		pat->gradient = v3_normalize(g);
	}
	if (is_list_pattern(k) && pigment)
		list_colours(c, pat);
}

static void cosine_waves(struct ev *E, const struct item *blk,
			 struct sc_pattern *pat)
{
	struct cursor c;
	cur_init(&c, E, blk, "cosine_waves");
	struct sc_cosine_wave *w = NULL;
	size_t n = 0, cap = 0;
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind != IT_KEYWORD || it->kw != KW_WAVE)
			cur_unexpected(&c, it);
		struct vec3 d = cur_vector(&c, "wave: direction expected");
		if (!(v3_length(d) > 0))
			ev_error_item(E, it, "cosine_waves: a wave's direction "
				      "is zero");
		if (n == cap) {
			cap = cap ? cap * 2 : 8;
			struct sc_cosine_wave *nw = ARENA_ARRAY(
				E->perm, struct sc_cosine_wave, cap);
			if (n)
				memcpy(nw, w, n * sizeof *w);
			w = nw;
		}
		struct sc_cosine_wave *cw = &w[n++];
		cw->direction = v3_normalize(d);
		cw->amplitude = cur_float(&c, "wave: amplitude expected after "
					  "the direction");
		cw->wavelength = cur_float(&c, "wave: wavelength expected after "
					   "the amplitude");
		if (!(cw->wavelength > 0))
			ev_error_item(E, it, "cosine_waves: a wavelength must be "
				      "positive");
		cw->phase_radians = cur_opt_float(&c, 0) * (CS_PI / 180);
	}
	if (!n)
		cur_missing(&c, "at least one 'wave <direction>, amplitude, "
			    "wavelength' expected");
	pat->kind = PAT_COSINE_WAVES;
	pat->waves = w;
	pat->nwaves = n;
}

static void set_colour_map(struct cursor *c, const struct item *it,
			   struct sc_pattern *pat)
{
	if (pat->kind == PAT_SOLID || is_list_pattern(pat->kind))
		ev_error_item(c->E, it, "%s: a colour_map needs a pattern that "
			      "is not a solid colour, checker, hexagon or brick",
			      c->what);
	const struct ev_colour_map *m = ev_colour_map(c->E, it);
	pat->map = m->v;
	pat->nmap = m->n;
}

static bool wave_keyword(struct cursor *c, enum kw k, struct sc_pattern *pat)
{
	switch (k) {
	case KW_RAMP_WAVE: pat->wave_type = WAVE_RAMP; return true;
	case KW_TRIANGLE_WAVE: pat->wave_type = WAVE_TRIANGLE; return true;
	case KW_SINE_WAVE: pat->wave_type = WAVE_SINE; return true;
	case KW_SCALLOP_WAVE: pat->wave_type = WAVE_SCALLOP; return true;
	case KW_CUBIC_WAVE: pat->wave_type = WAVE_CUBIC; return true;
	case KW_POLY_WAVE:
		pat->wave_type = WAVE_POLY;
		pat->wave_exponent = cur_opt_float(c, pat->wave_exponent);
		return true;
	default: return false;
	}
}

static void need_brick(struct cursor *c, const struct item *it,
		       const struct sc_pattern *pat)
{
	if (pat->kind != PAT_BRICK)
		ev_error_item(c->E, it, "%s: '%s' needs the brick pattern",
			      c->what, kw_name(it->kw));
}

/* Modifiers every pattern takes (Parse_Pattern's pattern_modifier). */
static bool pattern_modifier(struct cursor *c, const struct item *it,
			     struct sc_pattern *pat)
{
	struct xform t;
	if (ev_try_transform(c, it, &t)) {
		pat->xf = xf_then(pat->xf, t);
		return true;
	}
	if (it->kind != IT_KEYWORD)
		return false;
	if (wave_keyword(c, it->kw, pat))
		return true;
	switch (it->kw) {
	case KW_TURBULENCE:
		pat->turbulence = cur_vector(c, "turbulence: amount expected");
		return true;
	case KW_OCTAVES: {
		int n = cur_int(c, "octaves: a number expected");
		pat->octaves = n < 1 ? 1 : n > 10 ? 10 : n;
		return true;
	}
	case KW_OMEGA: pat->omega = cur_float(c, "omega: a float expected"); return true;
	case KW_LAMBDA: pat->lambda = cur_float(c, "lambda: a float expected"); return true;
	case KW_FREQUENCY:
		pat->frequency = cur_float(c, "frequency: a float expected");
		return true;
	case KW_PHASE: pat->phase = cur_float(c, "phase: a float expected"); return true;
	case KW_BRICK_SIZE:
		need_brick(c, it, pat);
		pat->brick_size = cur_vector(c, "brick_size: a vector expected");
		return true;
	case KW_MORTAR:
		need_brick(c, it, pat);
		pat->mortar = cur_float(c, "mortar: a float expected");
		return true;
	default:
		return false;
	}
}

/* ----------------------------------------------------------------- pigment */

static bool is_colour_item(const struct item *it)
{
	return it->kind == IT_VALUE && it->val.type == VT_VECTOR && it->val.n >= 3;
}

static void pigment_item(struct cursor *c, const struct item *it,
			 struct sc_pigment *p)
{
	enum sc_pattern_kind k;
	if (is_colour_item(it)) {
		p->pattern.kind = PAT_SOLID;
		p->colour = ev_value_colour(&it->val);
	} else if (it->kind == IT_KEYWORD && pattern_keyword(it->kw, &k)) {
		set_pattern(c, &p->pattern, k, true);
	} else if (it->kind == IT_BLOCK && it->kw == KW_COSINE_WAVES) {
		cosine_waves(c->E, it, &p->pattern);
	} else if (it->kind == IT_BLOCK && (it->kw == KW_COLOR_MAP ||
					    it->kw == KW_COLOUR_MAP)) {
		set_colour_map(c, it, &p->pattern);
	} else if (it->kind == IT_KEYWORD && (it->kw == KW_QUICK_COLOR ||
					      it->kw == KW_QUICK_COLOUR)) {
		cur_colour(c, "quick_color: colour expected");
	} else if (!pattern_modifier(c, it, &p->pattern)) {
		cur_unexpected(c, it);
	}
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

struct sc_pigment *ev_pigment(struct ev *E, const struct item *blk,
			      const struct sc_pigment *base)
{
	struct cursor c;
	cur_init(&c, E, blk, "pigment");
	const struct sc_pigment *src = leading_value(&c, VT_PIGMENT);
	if (!src)
		src = base ? base : E->default_texture->pigment;
	struct sc_pigment *p = arena_memdup(E->perm, src, sizeof *p);
	for (const struct item *it; (it = cur_next(&c));)
		pigment_item(&c, it, p);
	return p;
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

static void normal_item(struct cursor *c, const struct item *it,
			struct sc_normal *n, bool *has_pattern)
{
	enum sc_pattern_kind k;
	if (it->kind == IT_KEYWORD && pattern_keyword(it->kw, &k)) {
		set_pattern(c, &n->pattern, k, false);
		*has_pattern = true;
		if (cur_at_float(c))
			set_bump_amount(n, cur_float(c, "amount"));
	} else if (it->kind == IT_BLOCK && it->kw == KW_COSINE_WAVES) {
		cosine_waves(c->E, it, &n->pattern);
		*has_pattern = true;
		if (cur_at_float(c))
			set_bump_amount(n, cur_float(c, "amount"));
	} else if (it->kind == IT_KEYWORD && it->kw == KW_BUMP_SIZE) {
		set_bump_amount(n, cur_float(c, "bump_size: a float expected"));
	} else if (!pattern_modifier(c, it, &n->pattern)) {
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

struct sc_normal *ev_normal(struct ev *E, const struct item *blk,
			    const struct sc_normal *base)
{
	struct cursor c;
	cur_init(&c, E, blk, "normal");
	const struct sc_normal *src = leading_value(&c, VT_NORMAL);
	bool has_pattern = src || base || E->default_texture->normal;
	if (!src)
		src = base ? base : E->default_texture->normal;
	struct sc_normal *n = src ? arena_memdup(E->perm, src, sizeof *n)
				  : fresh_normal(E);
	for (const struct item *it; (it = cur_next(&c));)
		normal_item(&c, it, n, &has_pattern);
	if (!has_pattern)
		cur_missing(&c, "a pattern (bumps, dents, ripples, waves, "
			    "wrinkles, ...) expected");
	return n;
}

/* ------------------------------------------------------------------ finish */

static void reflection_block(struct cursor *fc, const struct item *blk,
			     struct sc_finish *f)
{
	struct cursor c;
	cur_init(&c, fc->E, blk, "reflection");
	f->reflection_min = cur_colour(&c, "colour expected");
	bool second = cur_at_number(&c);
	f->reflection_max = second ? cur_colour(&c, "colour expected")
				   : f->reflection_min;
	for (const struct item *it; (it = cur_next(&c));) {
		switch (it->kind == IT_KEYWORD ? it->kw : KW__COUNT) {
		case KW_FRESNEL:
			f->reflection_fresnel = cur_opt_bool(&c);
			if (f->reflection_fresnel && !second)
				f->reflection_min = (struct rgbft){ 0, 0, 0, 0, 0 };
			break;
		case KW_FALLOFF:
			f->reflection_falloff = cur_float(&c, "falloff: a float "
							  "expected");
			break;
		case KW_METALLIC:
			f->reflection_metallic = cur_opt_float(&c, 1) > 0;
			break;
		default:
			cur_unexpected(&c, it);
		}
	}
}

static bool finish_keyword(struct cursor *c, enum kw k, struct sc_finish *f)
{
	switch (k) {
	case KW_AMBIENT: f->ambient = cur_colour(c, "ambient: colour expected"); break;
	case KW_EMISSION: f->emission = cur_colour(c, "emission: colour expected"); break;
	case KW_DIFFUSE: f->diffuse = cur_float(c, "diffuse: a float expected"); break;
	case KW_BRILLIANCE: f->brilliance = cur_float(c, "brilliance: a float expected"); break;
	case KW_PHONG: f->phong = cur_float(c, "phong: a float expected"); break;
	case KW_PHONG_SIZE: f->phong_size = cur_float(c, "phong_size: a float expected"); break;
	case KW_SPECULAR: f->specular = cur_float(c, "specular: a float expected"); break;
	case KW_ROUGHNESS: f->roughness = cur_float(c, "roughness: a float expected"); break;
	case KW_METALLIC: f->metallic = cur_opt_float(c, 1) > 0; break;
	case KW_CONSERVE_ENERGY: f->conserve_energy = cur_opt_bool(c); break;
	case KW_CRAND: {
		struct cs_span at = c->l->v[c->i - 1].span;
		cur_float(c, "crand: a float expected");
		if (!c->E->crand_warned)
			ev_warning(c->E, at, "crand has no effect in cscene "
				   "(said once)");
		c->E->crand_warned = true;
		break;
	}
	case KW_REFLECTION: {
		struct rgbft r = cur_colour(c, "reflection: a value or { } expected");
		f->reflection_min = f->reflection_max = r;
		f->reflection_falloff = 1;
		f->reflection_fresnel = false;
		break;
	}
	default: return false;
	}
	return true;
}

struct sc_finish *ev_finish(struct ev *E, const struct item *blk,
			    const struct sc_finish *base)
{
	struct cursor c;
	cur_init(&c, E, blk, "finish");
	const struct sc_finish *src = leading_value(&c, VT_FINISH);
	if (!src)
		src = base ? base : E->default_texture->finish;
	struct sc_finish *f = arena_memdup(E->perm, src, sizeof *f);
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind == IT_BLOCK && it->kw == KW_REFLECTION)
			reflection_block(&c, it, f);
		else if (it->kind != IT_KEYWORD || !finish_keyword(&c, it->kw, f))
			cur_unexpected(&c, it);
	}
	return f;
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
		p->pattern.xf = xf_then(p->pattern.xf, *xf);
		c->pigment = p;
	}
	if (t->normal) {
		struct sc_normal *n = arena_memdup(E->perm, t->normal, sizeof *n);
		n->pattern.xf = xf_then(n->pattern.xf, *xf);
		c->normal = n;
	}
	return c;
}

static bool opaque(struct rgbft c)
{
	return c.f == 0 && c.t == 0;
}

bool ev_texture_is_opaque(const struct sc_texture *t)
{
	const struct sc_pigment *p = t->pigment;
	const struct sc_pattern *pat = &p->pattern;
	if (pat->kind == PAT_SOLID)
		return opaque(p->colour);
	if (is_list_pattern(pat->kind)) {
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

static void texture_item(struct cursor *c, const struct item *it,
			 struct sc_texture **tp)
{
	struct ev *E = c->E;
	struct sc_texture *t = *tp;
	struct xform xf;
	if (ev_try_transform(c, it, &xf)) {
		*tp = ev_texture_transformed(E, t, &xf);
	} else if (it->kind == IT_VALUE && it->val.type == VT_PIGMENT) {
		t->pigment = (struct sc_pigment *)it->val.u.p;
	} else if (it->kind == IT_VALUE && it->val.type == VT_FINISH) {
		t->finish = (struct sc_finish *)it->val.u.p;
	} else if (it->kind == IT_VALUE && it->val.type == VT_NORMAL) {
		t->normal = (struct sc_normal *)it->val.u.p;
	} else if (it->kind == IT_BLOCK && it->kw == KW_PIGMENT) {
		t->pigment = ev_pigment(E, it, t->pigment);
	} else if (it->kind == IT_BLOCK && it->kw == KW_FINISH) {
		t->finish = ev_finish(E, it, t->finish);
	} else if (it->kind == IT_BLOCK && it->kw == KW_NORMAL) {
		t->normal = ev_normal(E, it, t->normal);
	} else {
		cur_unexpected(c, it);
	}
}

struct sc_texture *ev_texture(struct ev *E, const struct item *blk,
			      const struct sc_texture *base)
{
	struct cursor c;
	cur_init(&c, E, blk, "texture");
	const struct sc_texture *src = leading_value(&c, VT_TEXTURE);
	if (!src)
		src = base ? base : E->default_texture;
	struct sc_texture *t = arena_memdup(E->perm, src, sizeof *t);
	for (const struct item *it; (it = cur_next(&c));)
		texture_item(&c, it, &t);
	return t;
}

/* ----------------------------------------------------------------- default */

/* #default { texture {...} pigment {...} finish {...} normal {...} } */
void ev_default(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "#default");
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind == IT_BLOCK && it->kw == KW_TEXTURE) {
			E->default_texture = ev_texture(E, it, NULL);
			continue;
		}
		struct sc_texture *t = arena_memdup(E->perm, E->default_texture,
						    sizeof *t);
		if (it->kind == IT_BLOCK && it->kw == KW_PIGMENT)
			t->pigment = ev_pigment(E, it, t->pigment);
		else if (it->kind == IT_BLOCK && it->kw == KW_FINISH)
			t->finish = ev_finish(E, it, t->finish);
		else if (it->kind == IT_BLOCK && it->kw == KW_NORMAL)
			t->normal = ev_normal(E, it, t->normal);
		else if (it->kind == IT_BLOCK && it->kw == KW_CAMERA)
			ev_unsupported(E, it->span, it->frame,
				       "a camera in #default");
		else
			cur_unexpected(&c, it);
		E->default_texture = t;
	}
}
