/*
 * ev_global.c: global_settings and background.  POV-Ray's photons block
 * maps onto cscene's light pass (spacing and count); its other photon-map
 * tuning knobs have no counterpart and are reported as ignored.  cscene's
 * own settings:
 *     caustics { [on|off] density D max_depth N max_rays M min_power P
 *                fixed_kernel R negative_shadows BOOL }
 *     spectral_samples N
 */
#include "cscene.h"

#include "lang/ev.h"

/* photons { } words that tune POV-Ray's photon map, meaningless here. */
static bool is_photon_map_knob(const struct item *it)
{
	static const enum kw knobs[] = {
		KW_AUTOSTOP, KW_EXPAND_THRESHOLDS, KW_GATHER, KW_JITTER,
		KW_RADIUS, KW_MAX_TRACE_LEVEL, KW_ADC_BAILOUT,
	};
	if (it->kind != IT_KEYWORD)
		return false;
	for (size_t i = 0; i < sizeof knobs / sizeof knobs[0]; i++)
		if (it->kw == knobs[i])
			return true;
	return false;
}

static void skip_numbers(struct cursor *c)
{
	while (cur_at_number(c))
		c->i++;
}

static void photons_block(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "photons");
	struct sc_caustics *k = &E->scene->global.caustics;
	E->scene->global.photons_given = true;
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind == IT_KEYWORD && it->kw == KW_SPACING) {
			k->photon_spacing = cur_float(&c, "spacing: a float "
						      "expected");
			if (!(k->photon_spacing > 0))
				ev_error_item(E, it, "photons: spacing must be "
					      "positive");
		} else if (it->kind == IT_KEYWORD && it->kw == KW_COUNT) {
			k->photon_count = cur_int(&c, "count: a number expected");
		} else if (is_photon_map_knob(it)) {
			ev_warning(E, it->span, "'%s' tunes POV-Ray's photon map; "
				   "cscene's light pass ignores it",
				   kw_name(it->kw));
			skip_numbers(&c);
		} else {
			cur_unexpected(&c, it);
		}
	}
}

static bool caustics_keyword(struct cursor *c, const struct item *it,
			     struct sc_caustics *k)
{
	switch (it->kw) {
	case KW_DENSITY:
		k->density = cur_float(c, "density: rays per steradian expected");
		break;
	case KW_MAX_DEPTH:
		k->max_depth = cur_int(c, "max_depth: a number expected");
		break;
	case KW_MAX_RAYS:
		k->max_rays = cur_float(c, "max_rays: a number of rays expected");
		break;
	case KW_MIN_POWER:
		k->min_power = cur_float(c, "min_power: a float expected");
		break;
	case KW_FIXED_KERNEL:
		k->fixed_kernel = true;
		k->fixed_radius = cur_float(c, "fixed_kernel: a radius expected");
		break;
	case KW_NEGATIVE_SHADOWS:
		k->shadow_rays_negative = cur_opt_bool(c);
		break;
	default:
		return false;
	}
	return true;
}

static void caustics_block(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "caustics");
	struct sc_caustics *k = &E->scene->global.caustics;
	if (cur_at_float(&c))
		k->enabled = cur_next(&c)->val.u.f != 0;
	for (const struct item *it; (it = cur_next(&c));)
		if (it->kind != IT_KEYWORD || !caustics_keyword(&c, it, k))
			cur_unexpected(&c, it);
	if (k->density < 0 || k->max_depth < 0 || k->min_power < 0 ||
	    (k->fixed_kernel && !(k->fixed_radius > 0)))
		ev_error_item(E, blk, "caustics: density, max_depth and "
			      "min_power must not be negative, and a fixed "
			      "kernel needs a positive radius");
	if (!(k->max_rays >= 1 && k->max_rays <= 1e10))
		ev_error_item(E, blk, "caustics: max_rays must lie between 1 "
			      "and 1e10");
}

static bool global_keyword(struct cursor *c, const struct item *it)
{
	struct sc_global *g = &c->E->scene->global;
	switch (it->kw) {
	case KW_ASSUMED_GAMMA:
		g->assumed_gamma = cur_float(c, "assumed_gamma: a float expected");
		break;
	case KW_MAX_TRACE_LEVEL: {
		int n = cur_int(c, "max_trace_level: a number expected");
		g->max_trace_level = n < 1 ? 1 : n;
		break;
	}
	case KW_ADC_BAILOUT:
		g->adc_bailout = cur_float(c, "adc_bailout: a float expected");
		break;
	case KW_AMBIENT_LIGHT:
		g->ambient_light = cur_colour(c, "ambient_light: colour expected");
		break;
	case KW_SPECTRAL_SAMPLES:
		g->spectral_samples = cur_int(c, "spectral_samples: a number "
					      "expected");
		if (g->spectral_samples < 1)
			ev_error_item(c->E, it, "spectral_samples must be at "
				      "least 1");
		break;
	case KW_MAX_INTERSECTIONS:
		ev_warning(c->E, it->span, "'max_intersections' has no effect "
			   "(as in POV-Ray 3.7)");
		cur_float(c, "max_intersections: a number expected");
		break;
	default:
		return false;
	}
	return true;
}

void ev_global_settings(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "global_settings");
	for (const struct item *it; (it = cur_next(&c));) {
		if (it->kind == IT_BLOCK && it->kw == KW_PHOTONS)
			photons_block(E, it);
		else if (it->kind == IT_BLOCK && it->kw == KW_CAUSTICS)
			caustics_block(E, it);
		else if (it->kind != IT_KEYWORD || !global_keyword(&c, it))
			cur_unexpected(&c, it);
	}
}

/* background { COLOUR } */
void ev_background(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "background");
	E->scene->background = cur_colour(&c, "colour expected");
	if (!cur_done(&c))
		cur_unexpected(&c, cur_peek(&c));
}
