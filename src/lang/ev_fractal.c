/*
 * ev_fractal.c: the fractal patterns' words (POV-Ray's Parse_Pattern):
 * mandel N, julia <c>, N, magnet 1|2 mandel N and magnet 1|2 julia <c>, N
 * after the pattern's keyword, and the modifiers exponent N (mandel and
 * julia, 2 to 33), interior TYPE, FACTOR and exterior TYPE, FACTOR (types
 * 0 to 6) that the pattern rows of ev_texture.c call.
 */
#include "cscene.h"

#include "lang/ev.h"

#define FRACTAL_MAX_EXPONENT 33	/* POV-Ray's */

static int iterations(struct cursor *c, const char *what)
{
	const struct item *at = cur_peek(c);
	double n = cur_float(c, "the number of iterations expected");
	if (!(n >= 1 && n <= 1e7))
		ev_error_item(c->E, at ? at : c->blk, "%s: 1 to 1e7 iterations "
			      "expected", what);
	return (int)n;
}

/* magnet 1|2 mandel N, magnet 1|2 julia <c>, N */
static void magnet_arguments(struct cursor *c, struct sc_pattern *pat)
{
	const struct item *at = cur_peek(c);
	int type = cur_int(c, "magnet: the formula (1 or 2) expected");
	if (type != 1 && type != 2)
		ev_error_item(c->E, at, "magnet: the formula must be 1 or 2, "
			      "found %d", type);
	pat->magnet_type = type;
	const struct item *form = cur_next(c);
	if (!form)
		cur_missing(c, "magnet: mandel or julia expected");
	if (form->kind != IT_KEYWORD ||
	    (form->kw != KW_MANDEL && form->kw != KW_JULIA))
		ev_error_item(c->E, form, "magnet: mandel or julia expected, "
			      "found %s", ev_describe(c->E, form));
	pat->magnet_julia = form->kw == KW_JULIA;
	if (pat->magnet_julia)
		pat->julia_c = cur_uv(c, "magnet julia: the <c> expected");
	pat->max_iterations = iterations(c, "magnet");
}

void ev_fractal_arguments(struct cursor *c, struct sc_pattern *pat)
{
	switch (pat->kind) {
	case PAT_MANDEL:
		pat->max_iterations = iterations(c, "mandel");
		break;
	case PAT_JULIA:
		pat->julia_c = cur_uv(c, "julia: the <c> expected");
		pat->max_iterations = iterations(c, "julia");
		break;
	case PAT_MAGNET:
		magnet_arguments(c, pat);
		break;
	default:
		break;
	}
}

void ev_fractal_exponent(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_pattern *pat = obj;
	if (pat->kind != PAT_MANDEL && pat->kind != PAT_JULIA)
		ev_error_item(c->E, it, "%s: 'exponent' needs the mandel or "
			      "julia pattern", c->what);
	int n = cur_int(c, "exponent: a number expected");
	if (n < 2 || n > FRACTAL_MAX_EXPONENT)
		ev_error_item(c->E, it, "%s: the exponent must be 2 to %d, "
			      "found %d", c->what, FRACTAL_MAX_EXPONENT, n);
	pat->fractal_exponent = n;
}

/* interior TYPE, FACTOR and exterior TYPE, FACTOR */
void ev_fractal_colouring(struct cursor *c, const struct item *it, void *obj)
{
	struct sc_pattern *pat = obj;
	if (pat->kind != PAT_MANDEL && pat->kind != PAT_JULIA &&
	    pat->kind != PAT_MAGNET)
		ev_error_item(c->E, it, "%s: '%s' needs a fractal pattern "
			      "(mandel, julia or magnet)", c->what,
			      kw_name(it->kw));
	int type = cur_int(c, "the colouring's type (0 to 6) expected");
	if (type < 0 || type > 6)
		ev_error_item(c->E, it, "%s: the %s type must be 0 to 6, found "
			      "%d", c->what, kw_name(it->kw), type);
	double f = cur_float(c, "the colouring's factor expected");
	if (it->kw == KW_INTERIOR) {
		pat->interior_type = type;
		pat->interior_factor = f;
	} else {
		pat->exterior_type = type;
		pat->exterior_factor = f;
	}
}
