/*
 * ev_radiosity.c: global_settings { radiosity { } } with every parameter
 * of POV-Ray 3.7's Parse_Radiosity, into the scene's sc_radiosity:
 *     radiosity { count N [, MAX] nearest_count N [, MIN] error_bound F
 *                 recursion_limit N low_error_factor F gray_threshold F
 *                 minimum_reuse F maximum_reuse F brightness F
 *                 adc_bailout F always_sample B pretrace_start F
 *                 pretrace_end F max_sample F normal B media B
 *                 subsurface B }
 * Which of them change cscene's estimate is render/radiosity.c's (and
 * cscene.5's) business; the others are checked and kept for the export.
 */
#include "cscene.h"

#include <stddef.h>

#include "lang/ev.h"
#include "lang/schema.h"

#define RAD(field) offsetof(struct sc_radiosity, field)

/* count N [, MAX]: POV-Ray's directions table holds 1600 at most */
static void count(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_radiosity *r = obj;
	r->count = cur_int(c, "count: a number expected");
	if (cur_at_float(c))
		r->count_max = cur_int(c, "count: a number expected");
	if (r->count < 1 || r->count_max < r->count)
		ev_error_item(c->E, it, "radiosity: count must be at least 1 "
			      "and its second number no less than the first");
}

/* nearest_count N [, MIN] */
static void nearest_count(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_radiosity *r = obj;
	r->nearest_count = cur_int(c, "nearest_count: a number expected");
	if (cur_at_float(c))
		r->nearest_min = cur_int(c, "nearest_count: a number expected");
	if (r->nearest_count < 1 || r->nearest_min < 1 ||
	    r->nearest_min > r->nearest_count)
		ev_error_item(c->E, it, "radiosity: nearest_count must be at "
			      "least 1 and its minimum no more than it");
}

static void recursion_limit(struct cursor *c, const struct item *it, void *obj)
{
	int n = ((struct sc_radiosity *)obj)->recursion_limit;
	if (n < 1 || n > 20)
		ev_error_item(c->E, it, "radiosity: recursion_limit must lie "
			      "between 1 and 20, not %d", n);
}

static const struct sch_param radiosity_rows[] = {
	{ KW_COUNT, SCH_CUSTOM, SCH_NO_FIELD, .after = count,
	  .dflt = "35, 1600", .pov = "Radiosity" },
	{ KW_NEAREST_COUNT, SCH_CUSTOM, SCH_NO_FIELD, .after = nearest_count,
	  .dflt = "5, 1", .pov = "Radiosity" },
	{ KW_ERROR_BOUND, SCH_FLOAT, RAD(error_bound), .dflt = "1.8",
	  .pov = "Radiosity" },
	{ KW_RECURSION_LIMIT, SCH_INT, RAD(recursion_limit),
	  .after = recursion_limit, .dflt = "2", .pov = "Radiosity" },
	{ KW_LOW_ERROR_FACTOR, SCH_FLOAT, RAD(low_error_factor), .dflt = "0.5",
	  .pov = "Radiosity" },
	{ KW_GRAY_THRESHOLD, SCH_FLOAT, RAD(gray_threshold), .dflt = "0",
	  .pov = "Radiosity" },
	{ KW_MINIMUM_REUSE, SCH_FLOAT, RAD(minimum_reuse), .dflt = "0.015",
	  .pov = "Radiosity" },
	{ KW_MAXIMUM_REUSE, SCH_FLOAT, RAD(maximum_reuse), .dflt = "0.2",
	  .pov = "Radiosity" },
	{ KW_BRIGHTNESS, SCH_FLOAT, RAD(brightness), .dflt = "1",
	  .pov = "Radiosity" },
	{ KW_ADC_BAILOUT, SCH_FLOAT, RAD(adc_bailout), .dflt = "0.01",
	  .pov = "Radiosity" },
	{ KW_ALWAYS_SAMPLE, SCH_BOOL, RAD(always_sample), .dflt = "off",
	  .pov = "Radiosity" },
	{ KW_PRETRACE_START, SCH_FLOAT, RAD(pretrace_start), .dflt = "0.08",
	  .pov = "Radiosity" },
	{ KW_PRETRACE_END, SCH_FLOAT, RAD(pretrace_end), .dflt = "0.04",
	  .pov = "Radiosity" },
	{ KW_MAX_SAMPLE, SCH_FLOAT, RAD(max_sample), .dflt = "none",
	  .pov = "Radiosity" },
	{ KW_NORMAL, SCH_BOOL, RAD(normal), .dflt = "off", .pov = "Radiosity" },
	{ KW_MEDIA, SCH_BOOL, RAD(media), .dflt = "off", .pov = "Radiosity" },
	{ KW_SUBSURFACE, SCH_BOOL, RAD(subsurface), .dflt = "off",
	  .pov = "Radiosity" },
};
const struct sch_block sch_radiosity = {
	.name = "global_settings.radiosity", .kw = KW_RADIOSITY,
	.parent = KW_GLOBAL_SETTINGS, .pov = "Reference:Radiosity",
	SCH_ROWS(radiosity_rows),
};

static struct sc_radiosity radiosity_default(void)
{
	return (struct sc_radiosity){
		.count = 35, .count_max = 1600, .nearest_count = 5,
		.nearest_min = 1, .error_bound = 1.8, .recursion_limit = 2,
		.low_error_factor = 0.5, .minimum_reuse = 0.015,
		.maximum_reuse = 0.2, .brightness = 1, .adc_bailout = 0.01,
		.pretrace_start = 0.08, .pretrace_end = 0.04, .max_sample = -1,
	};
}

void ev_radiosity_block(struct cursor *gc, const struct item *blk, void *obj)
{
	(void)obj;
	struct ev *E = gc->E;
	struct sc_radiosity *r = &E->scene->global.radiosity;
	struct cursor c;
	cur_init(&c, E, blk, "radiosity");
	if (!r->enabled)
		*r = radiosity_default();
	r->enabled = true;
	for (const struct item *it; (it = cur_next(&c));)
		if (!sch_apply(&sch_radiosity, &c, it, r))
			cur_unexpected(&c, it);
	if (!(r->brightness >= 0) || !(r->error_bound > 0) ||
	    !(r->pretrace_end > 0) || r->pretrace_end > r->pretrace_start)
		ev_error_item(E, blk, "radiosity: brightness must not be "
			      "negative, error_bound must be positive, and "
			      "pretrace_end positive and no more than "
			      "pretrace_start");
}
