/*
 * ev_global.c: global_settings and background.  POV-Ray's photons block
 * maps onto cscene's light pass (spacing and count); its other photon-map
 * tuning knobs have no counterpart and are reported as ignored.  cscene's
 * own settings:
 *     caustics { [on|off] density D max_depth N max_rays M min_power P
 *                fixed_kernel R negative_shadows BOOL view_density BOOL }
 *     spectral_samples N
 */
#include "cscene.h"

#include <stddef.h>

#include "lang/ev.h"
#include "lang/schema.h"

/* ------------------------------------------------------------- photons */

#define CAU(field) offsetof(struct sc_caustics, field)

static void spacing_positive(struct cursor *c, const struct item *it,
			     void *obj)
{
	if (!(((struct sc_caustics *)obj)->photon_spacing > 0))
		ev_error_item(c->E, it, "photons: spacing must be positive");
}

static void photon_count(struct cursor *c, const struct item *it, void *obj)
{
	(void)it;
	((struct sc_caustics *)obj)->photon_count =
		cur_int(c, "count: a number expected");
}

/* A word that tunes POV-Ray's photon map, meaningless here: its numbers
 * are skipped. */
static void photon_map_knob(struct cursor *c, const struct item *it,
			    void *obj)
{
	(void)obj;
	ev_warning(c->E, it->span, "'%s' tunes POV-Ray's photon map; "
		   "cscene's light pass ignores it", kw_name(it->kw));
	while (cur_at_number(c))
		c->i++;
}

#define KNOB(k) { k, SCH_CUSTOM, SCH_NO_FIELD, .after = photon_map_knob, \
		  .dflt = "ignored", .pov = "Photons" }

static const struct sch_param global_photons_rows[] = {
	{ KW_SPACING, SCH_FLOAT, CAU(photon_spacing), .after = spacing_positive,
	  .pov = "Photons" },
	{ KW_COUNT, SCH_CUSTOM, SCH_NO_FIELD, .after = photon_count,
	  .pov = "Photons" },
	KNOB(KW_AUTOSTOP), KNOB(KW_EXPAND_THRESHOLDS), KNOB(KW_GATHER),
	KNOB(KW_JITTER), KNOB(KW_RADIUS), KNOB(KW_MAX_TRACE_LEVEL),
	KNOB(KW_ADC_BAILOUT), KNOB(KW_MEDIA),
};
const struct sch_block sch_global_photons = {
	.name = "global_settings.photons", .kw = KW_PHOTONS,
	.parent = KW_GLOBAL_SETTINGS,
	.pov = "Reference:Global Settings", SCH_ROWS(global_photons_rows),
};

static void photons_block(struct cursor *gc, const struct item *blk,
			  void *obj)
{
	(void)obj;
	struct ev *E = gc->E;
	struct cursor c;
	cur_init(&c, E, blk, "photons");
	E->scene->global.photons_given = true;
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_global_photons, &c, it,
			       &E->scene->global.caustics))
			cur_unexpected(&c, it);
}

/* ------------------------------------------------------------ caustics */

static void fixed_kernel(struct cursor *c, const struct item *it, void *obj)
{
	(void)c, (void)it;
	((struct sc_caustics *)obj)->fixed_kernel = true;
}

static const struct sch_param caustics_rows[] = {
	{ KW_DENSITY, SCH_FLOAT, CAU(density), .dflt = "from the scene",
	  .expect = "rays per steradian expected" },
	{ KW_MAX_RAYS, SCH_FLOAT, CAU(max_rays), .dflt = "4e6",
	  .expect = "a number of rays expected" },
	{ KW_MAX_DEPTH, SCH_INT, CAU(max_depth), .dflt = "10" },
	{ KW_MIN_POWER, SCH_FLOAT, CAU(min_power), .dflt = "1e-4" },
	{ KW_NEGATIVE_SHADOWS, SCH_BOOL, CAU(shadow_rays_negative),
	  .dflt = "on" },
	{ KW_VIEW_DENSITY, SCH_BOOL, CAU(view_density), .dflt = "on" },
	{ KW_FIXED_KERNEL, SCH_FLOAT, CAU(fixed_radius), .before = fixed_kernel,
	  .dflt = "off", .expect = "a radius expected" },
};
const struct sch_block sch_caustics = {
	.name = "global_settings.caustics", .kw = KW_CAUSTICS,
	.parent = KW_GLOBAL_SETTINGS,
	SCH_ROWS(caustics_rows),
};

/* caustics { [on|off] ITEMS } */
static void caustics_block(struct cursor *gc, const struct item *blk,
			   void *obj)
{
	(void)obj;
	struct ev *E = gc->E;
	struct cursor c;
	cur_init(&c, E, blk, "caustics");
	struct sc_caustics *k = &E->scene->global.caustics;
	if (cur_at_float(&c))
		k->enabled = cur_next(&c)->val.u.f != 0;
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_caustics, &c, it, k))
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

/* ----------------------------------------------------- global_settings */

#define GLO(field) offsetof(struct sc_global, field)

static void at_least_one_level(struct cursor *c, const struct item *it,
			       void *obj)
{
	(void)c, (void)it;
	struct sc_global *g = obj;
	if (g->max_trace_level < 1)
		g->max_trace_level = 1;
}

static void spectral_samples(struct cursor *c, const struct item *it,
			     void *obj)
{
	if (((struct sc_global *)obj)->spectral_samples < 1)
		ev_error_item(c->E, it, "spectral_samples must be at least 1");
}

static void max_intersections(struct cursor *c, const struct item *it,
			      void *obj)
{
	(void)obj;
	ev_warning(c->E, it->span, "'max_intersections' has no effect "
		   "(as in POV-Ray 3.7)");
	cur_float(c, "max_intersections: a number expected");
}

static void assumed_gamma_given(struct cursor *c, const struct item *it,
				void *obj)
{
	(void)c, (void)it;
	((struct sc_global *)obj)->assumed_gamma_given = true;
}

/* POV-Ray's switch to writing height fields as 16-bit gray images */
static void hf_gray_16(struct cursor *c, const struct item *it, void *obj)
{
	(void)obj;
	cur_opt_bool(c);
	ev_warning(c->E, it->span, "'hf_gray_16' has no effect: cscene writes "
		   "colour images");
}

static const struct sch_param global_rows[] = {
	{ KW_ASSUMED_GAMMA, SCH_FLOAT, GLO(assumed_gamma),
	  .after = assumed_gamma_given, .dflt = "1", .pov = "Assumed_Gamma" },
	{ KW_MAX_TRACE_LEVEL, SCH_INT, GLO(max_trace_level),
	  .after = at_least_one_level, .dflt = "5", .pov = "Max_Trace_Level" },
	{ KW_ADC_BAILOUT, SCH_FLOAT, GLO(adc_bailout), .dflt = "1/255",
	  .pov = "Adc_Bailout" },
	{ KW_AMBIENT_LIGHT, SCH_COLOUR, GLO(ambient_light), .dflt = "1",
	  .pov = "Ambient_Light" },
	{ KW_IRID_WAVELENGTH, SCH_COLOUR, GLO(irid_wavelength),
	  .dflt = "<0.25, 0.18, 0.14>", .pov = "Irid_Wavelength" },
	{ KW_SPECTRAL_SAMPLES, SCH_INT, GLO(spectral_samples),
	  .after = spectral_samples, .dflt = "6" },
	{ KW_MAX_INTERSECTIONS, SCH_CUSTOM, SCH_NO_FIELD,
	  .after = max_intersections, .dflt = "ignored",
	  .pov = "Max_Intersections" },
	{ KW_NUMBER_OF_WAVES, SCH_CUSTOM, SCH_NO_FIELD,
	  .after = ev_number_of_waves, .dflt = "10", .pov = "Number_Of_Waves" },
	{ KW_NOISE_GENERATOR, SCH_CUSTOM, SCH_NO_FIELD,
	  .after = ev_noise_generator, .dflt = "2", .pov = "Noise_generator" },
	{ KW_HF_GRAY_16, SCH_CUSTOM, SCH_NO_FIELD, .after = hf_gray_16,
	  .dflt = "ignored", .pov = "HF_Gray_16" },
	{ KW_CAUSTICS, SCH_BLOCK, SCH_NO_FIELD, .after = caustics_block },
	{ KW_PHOTONS, SCH_BLOCK, SCH_NO_FIELD, .after = photons_block,
	  .pov = "Photons" },
	{ KW_RADIOSITY, SCH_BLOCK, SCH_NO_FIELD, .after = ev_radiosity_block,
	  .pov = "Radiosity" },
};
const struct sch_block sch_global = {
	.name = "global_settings", .kw = KW_GLOBAL_SETTINGS,
	.parent = KW__COUNT, .pov = "Reference:Global Settings",
	SCH_ROWS(global_rows),
};

void ev_global_settings(struct ev *E, const struct item *blk)
{
	struct cursor c;
	cur_init(&c, E, blk, "global_settings");
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_global, &c, it, &E->scene->global))
			cur_unexpected(&c, it);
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
