/*
 * ev_map.c: POV-Ray's blend maps and lists, which make a pigment, normal or
 * texture out of others chosen by a pattern's value:
 *
 *     pigment { PATTERN pigment_map { [VALUE PIGMENT_BODY] ... } }
 *     normal  { PATTERN normal_map  { [VALUE NORMAL_BODY] ... } }
 *     texture { PATTERN texture_map { [VALUE TEXTURE_BODY] ... } }
 *     pigment { checker pigment { .. } pigment { .. } }      (block lists;
 *     normal  { hexagon normal { .. } normal { .. } normal { .. } }  also
 *     texture { brick texture { .. } texture { .. } }        for textures)
 *     pigment { average pigment_map { [WEIGHT PIGMENT_BODY] ... } }
 *     normal  { PATTERN slope_map { [VALUE <HEIGHT, SLOPE>] ... } }
 *
 * The entries land in the pattern's blend array (scene.h), which the
 * renderer reads (render/pattern_map.c).  A transform of a pigment or
 * texture carries into its entries, as POV-Ray's Transform_Blend_Map
 * does; a normal's entries are evaluated in its pattern space, as
 * POV-Ray's Perturb_Normal does, so they take the normal's transforms
 * made before the map too.  Shared entries are never changed: each
 * transform copies them in the scene arena.
 */
#include "cscene.h"

#include <string.h>

#include "lang/ev.h"
#include "lang/schema.h"

#define MAX_BLEND_ENTRIES 256	/* POV-Ray's limit for a blend map */

static const char *const map_names[] = { "pigment_map", "normal_map",
					 "texture_map", "density_map" };
static const enum kw owner_kw[] = { KW_PIGMENT, KW_NORMAL, KW_TEXTURE,
				    KW_DENSITY };

/* The body after an entry's value, or a block of the owner's kind. */
static void read_body(struct cursor *c, struct sc_blend_entry *e,
		      enum ev_blend_kind owner)
{
	switch (owner) {
	case EV_BLEND_PIGMENT: e->pigment = ev_pigment_body(c, NULL); break;
	case EV_BLEND_NORMAL: e->normal = ev_normal_body(c, NULL); break;
	case EV_BLEND_TEXTURE: e->texture = ev_texture_body(c, NULL); break;
	case EV_BLEND_DENSITY: e->pigment = ev_density_body(c); break;
	}
}

static struct sc_blend_entry transformed_entry(struct ev *E,
					       struct sc_blend_entry e,
					       const struct xform *t)
{
	if (e.pigment && e.pigment->pattern.kind != PAT_SOLID) {
		struct sc_pigment *p = arena_memdup(E->perm, e.pigment,
						    sizeof *p);
		ev_pattern_transform(E, &p->pattern, t);
		e.pigment = p;
	}
	if (e.normal) {
		struct sc_normal *n = arena_memdup(E->perm, e.normal, sizeof *n);
		ev_pattern_transform(E, &n->pattern, t);
		e.normal = n;
	}
	if (e.texture)
		e.texture = ev_texture_transformed(E, e.texture, t);
	return e;
}

void ev_pattern_transform(struct ev *E, struct sc_pattern *pat,
			  const struct xform *t)
{
	if (pat->uv_sealed)
		return;	/* lives in the uv plane */
	pat->xf = xf_then(pat->xf, *t);
	if (!pat->blend)
		return;
	struct sc_blend_entry *v = ARENA_ARRAY(E->perm, struct sc_blend_entry,
					       pat->nblend);
	for (size_t i = 0; i < pat->nblend; i++)
		v[i] = transformed_entry(E, pat->blend[i], t);
	pat->blend = v;
}

const struct sc_pattern *ev_pattern_transformed(struct ev *E,
						const struct sc_pattern *pat,
						const struct xform *t)
{
	struct sc_pattern *p = arena_memdup(E->perm, pat, sizeof *p);
	ev_pattern_transform(E, p, t);
	return p;
}

/* Entries live in their pattern's space: POV-Ray evaluates them at the
 * point the pattern's transforms and warps moved, those written before
 * the map too.  So what moved the pattern so far (the transforms before
 * each warp and after the last) moves them too; later transforms reach
 * both anyway, and render/pattern_map.c hands them the warps' moves.
 * Under uv_mapping only a normal's transforms after it, as before. */
static void settle_entries(struct ev *E, struct sc_pattern *pat,
			   struct sc_blend_entry *v, size_t n,
			   enum ev_blend_kind owner)
{
	struct xform sofar = xf_identity();
	if (pat->uv_mapping && owner != EV_BLEND_NORMAL)
		return;
	for (size_t i = 0; !pat->uv_mapping && i < pat->nwarps; i++)
		sofar = xf_then(sofar, pat->warps[i].inner);
	sofar = xf_then(sofar, pat->xf);
	if (xf_is_identity(&sofar))
		return;
	for (size_t i = 0; i < n; i++)
		v[i] = transformed_entry(E, v[i], &sofar);
}

/* The next [ ... ] entry of a map c holding n entries so far, as a cursor
 * ec over its items; false at the map's end. */
static bool next_entry(struct cursor *c, size_t n, const char *name,
		       struct cursor *ec)
{
	const struct item *it = cur_next(c);
	if (!it)
		return false;
	if (it->kind != IT_BRACKET)
		cur_unexpected(c, it);
	if (n == MAX_BLEND_ENTRIES)
		ev_error_item(c->E, it, "%s: more than %d entries", name,
			      MAX_BLEND_ENTRIES);
	cur_init(ec, c->E, it, name);
	return true;
}

/* PIGMENT_MAP { [VALUE BODY] ... } (or normal_map, texture_map) */
void ev_blend_map(struct cursor *pc, const struct item *blk,
		  struct sc_pattern *pat, enum ev_blend_kind owner)
{
	struct ev *E = pc->E;
	const char *name = map_names[owner];
	if (pat->kind == PAT_SOLID || sc_pattern_is_list(pat->kind))
		ev_error_item(E, blk, "%s: a %s needs a pattern that is not "
			      "a solid colour, checker, hexagon or brick",
			      pc->what, name);
	struct cursor c;
	cur_init(&c, E, blk, name);
	struct sc_blend_entry *v = ARENA_ARRAY(E->perm, struct sc_blend_entry,
					       MAX_BLEND_ENTRIES);
	size_t n = 0;
	for (struct cursor ec; next_entry(&c, n, name, &ec);) {
		memset(&v[n], 0, sizeof v[n]);
		/* average's weights may be left out: 1 (POV-Ray) */
		v[n].value = pat->kind == PAT_AVERAGE && !cur_at_float(&ec)
			? 1 : cur_float(&ec, "value expected");
		read_body(&ec, &v[n], owner);
		n++;
	}
	if (!n)
		cur_missing(&c, "entries [value ...] expected");
	settle_entries(E, pat, v, n, owner);
	pat->blend = v;
	pat->nblend = n;
	pat->blend_list = false;
}

/* checker/hexagon/brick BLOCK BLOCK [BLOCK]: as many of the owner's blocks
 * as the pattern has cells; missing ones are POV-Ray's defaults (the
 * list's colour, no bumps, the default texture). */
void ev_blend_list(struct cursor *c, struct sc_pattern *pat,
		   enum ev_blend_kind owner)
{
	struct ev *E = c->E;
	size_t cells = (size_t)sc_pattern_cells(pat->kind), n = 0;
	struct sc_blend_entry *v = ARENA_ARRAY(E->perm, struct sc_blend_entry,
					       cells);
	memset(v, 0, cells * sizeof *v);
	for (const struct item *it; n < cells && (it = cur_peek(c)) &&
	     it->kind == IT_BLOCK && it->kw == owner_kw[owner]; n++) {
		c->i++;
		struct cursor bc;
		cur_init(&bc, E, it, kw_name(it->kw));
		read_body(&bc, &v[n], owner);
	}
	if (!n)
		return;
	for (size_t i = 0; i < cells; i++) {
		v[i].value = (cs_real)i;
		if (i >= n && owner == EV_BLEND_PIGMENT) {
			struct sc_pigment *p = ARENA_NEW(E->perm,
							 struct sc_pigment);
			p->pattern = sc_pattern_default(PAT_SOLID);
			p->colour = pat->list[i];
			v[i].pigment = p;
		} else if (i >= n && owner == EV_BLEND_TEXTURE) {
			v[i].texture = E->default_texture;
		}
	}
	settle_entries(E, pat, v, cells, owner);
	pat->blend = v;
	pat->nblend = cells;
	pat->blend_list = true;
}

/* slope_map { [VALUE <HEIGHT, SLOPE>] ... } */
void ev_slope_map(struct cursor *pc, const struct item *blk,
		  struct sc_pattern *pat)
{
	struct ev *E = pc->E;
	struct cursor c;
	cur_init(&c, E, blk, "slope_map");
	struct sc_slope_entry *v = ARENA_ARRAY(E->perm, struct sc_slope_entry,
					       MAX_BLEND_ENTRIES);
	size_t n = 0;
	for (struct cursor ec; next_entry(&c, n, "slope_map", &ec);) {
		v[n].value = cur_float(&ec, "value expected");
		struct vec2 hs = cur_uv(&ec, "<height, slope> expected after "
					"the value");
		v[n].height = hs.x;
		v[n].slope = hs.y;
		if (!cur_done(&ec))
			cur_unexpected(&ec, cur_peek(&ec));
		n++;
	}
	if (!n)
		cur_missing(&c, "entries [value <height, slope>] expected");
	pat->slope = v;
	pat->nslope = n;
}

/* ------------------------------------------------------- texture patterns */

/* A private copy of t's pattern to change. */
static struct sc_pattern *own_pattern(struct ev *E, struct sc_texture *t)
{
	struct sc_pattern *p = arena_memdup(E->perm, t->pattern, sizeof *p);
	t->pattern = p;
	return p;
}

/* tiles { TEXTURE... tile2 TEXTURE... }: POV-Ray's old checker of two
 * (layered) textures. */
static const struct sc_pattern *tiles(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "tiles");
	struct sc_pattern *p = ARENA_NEW(E->perm, struct sc_pattern);
	*p = sc_pattern_default(PAT_CHECKER);
	struct sc_blend_entry *v = ARENA_ARRAY(E->perm, struct sc_blend_entry,
					       2);
	memset(v, 0, 2 * sizeof *v);
	int tile = 0;
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind == IT_KEYWORD && it->kw == KW_TILE2 && tile == 0) {
			tile = 1;
			continue;
		}
		if (it->kind != IT_BLOCK || it->kw != KW_TEXTURE)
			cur_unexpected(&c, it);
		struct sc_texture *layer = ev_texture(E, it, NULL);
		v[tile].texture = v[tile].texture
			? ev_texture_layered(E, layer,
					     (struct sc_texture *)v[tile].texture)
			: layer;
	}
	for (int i = 0; i < 2; i++) {
		v[i].value = i;
		if (!v[i].texture)
			cur_missing(&c, i ? "tile2 and a texture expected"
				    : "a texture expected");
	}
	p->blend = v;
	p->nblend = 2;
	p->blend_list = true;
	return p;
}

bool ev_texture_pattern_item(struct cursor *c, const struct item *it,
			     struct sc_texture *t)
{
	struct ev *E = c->E;
	if (it->kind == IT_BLOCK && it->kw == KW_TILES) {
		t->pattern = tiles(E, it);
		return true;
	}
	const struct sch_param *kind = ev_pattern_keyword(it);
	if (kind) {
		struct sc_pattern *p = ARENA_NEW(E->perm, struct sc_pattern);
		*p = sc_pattern_default(PAT_SOLID);
		ev_set_pattern(c, p, kind->value, EV_BLEND_TEXTURE);
		t->pattern = p;
		return true;
	}
	if (it->kind == IT_BLOCK && it->kw == KW_TEXTURE_MAP) {
		if (!t->pattern)
			ev_error_item(E, it, "texture: a texture_map needs a "
				      "pattern before it");
		ev_blend_map(c, it, own_pattern(E, t), EV_BLEND_TEXTURE);
		return true;
	}
	if (!t->pattern)
		return false;
	struct sc_pattern saved = *t->pattern;
	struct sc_pattern *p = own_pattern(E, t);
	if (ev_pattern_modifier(c, it, p))
		return true;
	*p = saved;
	return false;
}
