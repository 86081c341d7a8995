/*
 * eval.c: the evaluator's entry point.  Sets up the evaluation state,
 * declares the -D definitions, runs the main file, and decides what the top
 * level of a scene does with each evaluated item (objects, camera, lights,
 * settings).  Also the error reporting every evaluator file uses: a located
 * message, one note per macro frame, then a longjmp out.
 */
#include "cscene.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/diag.h"
#include "lang/ev.h"
#include "lang/parse.h"

/* ------------------------------------------------------------------ errors */

_Noreturn void ev_fail(struct ev *E)
{
	longjmp(E->fail, 1);
}

/* Runaway recursion would list hundreds of identical frames. */
#define MAX_FRAME_NOTES 10

static void frame_notes(const struct frame *f)
{
	int n = 0;
	for (; f && n < MAX_FRAME_NOTES; f = f->parent, n++)
		diag_at(DIAG_NOTE, f->call, "in macro '%s' called here", f->macro);
	int rest = 0;
	for (; f; f = f->parent)
		rest++;
	if (rest)
		diag_plain(DIAG_NOTE, "and %d more macro calls", rest);
}

_Noreturn void ev_error(struct ev *E, struct cs_span span,
			const struct frame *frame, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vat(DIAG_ERROR, span, fmt, ap);
	va_end(ap);
	frame_notes(frame);
	ev_fail(E);
}

_Noreturn void ev_error_item(struct ev *E, const struct item *it,
			     const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vat(DIAG_ERROR, it->span, fmt, ap);
	va_end(ap);
	frame_notes(it->frame);
	ev_fail(E);
}

void ev_warning(struct ev *E, struct cs_span span, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vat(DIAG_WARNING, span, fmt, ap);
	va_end(ap);
	frame_notes(E->frame);
}

_Noreturn void ev_unsupported(struct ev *E, struct cs_span span,
			      const struct frame *frame, const char *what)
{
	ev_error(E, span, frame, "%s is not supported by cscene", what);
}

const char *ev_describe(struct ev *E, const struct item *it)
{
	char buf[96];
	switch (it->kind) {
	case IT_KEYWORD:
		snprintf(buf, sizeof buf, "'%s'", kw_name(it->kw));
		break;
	case IT_BLOCK:
		if (it->kw == KW__COUNT)
			snprintf(buf, sizeof buf, "'{ }'");
		else
			snprintf(buf, sizeof buf, "'%s { }'", kw_name(it->kw));
		break;
	case IT_BRACKET:
		snprintf(buf, sizeof buf, "'[ ]'");
		break;
	default:
		snprintf(buf, sizeof buf, "%s", value_type_name(&it->val));
	}
	return arena_strdup(&E->scratch, buf);
}

/* --------------------------------------------------------------- file path */

/* Whether path exists: opening it would wait on a FIFO, and a file that
 * cannot be read (unreadable, a loop of symbolic links) is found, so that
 * reading it says why. */
static bool is_file(const char *path)
{
	return access(path, F_OK) == 0 || errno == ELOOP;
}

char *eval_find_file(const struct eval_options *opt, const char *name)
{
	if (strchr(name, '/') || is_file(name))
		return is_file(name) ? cs_strdup(name) : NULL;
	for (size_t i = 0; i < opt->ninclude_dirs; i++) {
		const char *dir = opt->include_dirs[i];
		size_t n = strlen(dir);
		char *p = cs_malloc(n + strlen(name) + 2);
		memcpy(p, dir, n);
		p[n] = '/';
		strcpy(p + n + 1, name);
		if (is_file(p))
			return p;
		cs_free(p);
	}
	return NULL;
}

/* --------------------------------------------------------- the top level */

void ev_add_object(struct ev *E, struct sc_object *o)
{
	struct sc_scene *s = E->scene;
	size_t n = s->nobjects;
	if (n == 0 || (n >= 8 && (n & (n - 1)) == 0))
		s->objects = cs_realloc(s->objects,
					(n ? 2 * n : 8) * sizeof *s->objects);
	s->objects[s->nobjects++] = o;
}

static _Noreturn void top_level_error(struct ev *E, const struct item *it)
{
	ev_error_item(E, it,
		      "unexpected %s at the top level: an object, camera, "
		      "light_source or directive was expected",
		      ev_describe(E, it));
}

static void top_level_block(struct ev *E, const struct item *it)
{
	switch (it->kw) {
	case KW_CAMERA:
		ev_set_camera(E, ev_camera(E, it));
		return;
	case KW_LIGHT_SOURCE:
		ev_add_light(E, ev_light(E, it), NULL);
		return;
	case KW_BACKGROUND:
		ev_background(E, it);
		return;
	case KW_GLOBAL_SETTINGS:
		ev_global_settings(E, it);
		return;
	case KW_SKY_SPHERE:
		ev_sky_sphere(E, it);
		return;
	case KW_FOG:
		ev_fog(E, it);
		return;
	case KW_RAINBOW:
		ev_rainbow(E, it);
		return;
	case KW_MEDIA:
		ev_atmosphere_media(E, it);
		return;
	case KW_GLASS:
		ev_glass_block(E, it);
		return;
	default:
		if (!ev_is_object_keyword(it->kw))
			top_level_error(E, it);
		/* a fresh object: nothing else holds it */
		ev_add_object(E, ev_object_bake_owned(E, (struct ev_object *)
							       ev_object(E, it)));
	}
}

void ev_scene_item(struct ev *E, const struct item *it)
{
	if (it->kind == IT_BLOCK) {
		top_level_block(E, it);
	} else if (it->kind == IT_VALUE && it->val.type == VT_OBJECT) {
		ev_add_object(E, ev_object_bake(E, it->val.u.p));
	} else if (it->kind == IT_VALUE && it->val.type == VT_LIGHT) {
		ev_add_light(E, it->val.u.p, NULL);
	} else {
		top_level_error(E, it);
	}
}

struct value ev_block_value(struct ev *E, const struct item *blk)
{
	if (ev_is_object_keyword(blk->kw))
		return value_ptr(VT_OBJECT, ev_object(E, blk));
	switch (blk->kw) {
	case KW_LIGHT_SOURCE:
		return value_ptr(VT_LIGHT, ev_light(E, blk));
	case KW_TEXTURE:
		return value_ptr(VT_TEXTURE, ev_texture(E, blk, NULL));
	case KW_PIGMENT:
		return value_ptr(VT_PIGMENT, ev_pigment(E, blk, NULL));
	case KW_FINISH:
		return value_ptr(VT_FINISH, ev_finish(E, blk, NULL));
	case KW_NORMAL:
		return value_ptr(VT_NORMAL, ev_normal(E, blk, NULL));
	case KW_INTERIOR:
		return value_ptr(VT_INTERIOR, ev_interior(E, blk, NULL));
	case KW_MATERIAL:
		return value_ptr(VT_MATERIAL, ev_material(E, blk, NULL));
	case KW_CAMERA:
		return value_ptr(VT_CAMERA, ev_camera(E, blk));
	case KW_GLASS:
		return value_ptr(VT_GLASS, ev_glass_block(E, blk));
	case KW_SKY_SPHERE:
		return value_ptr(VT_SKY, ev_sky(E, blk));
	case KW_SPLINE:
		return ev_spline(E, blk);
	case KW_COLOR_MAP:
	case KW_COLOUR_MAP:
		return value_ptr(VT_COLOUR_MAP, ev_colour_map(E, blk));
	case KW_MEDIA:
		return value_ptr(VT_MEDIA, ev_media(E, blk));
	case KW_DENSITY:
		return value_ptr(VT_DENSITY, ev_density(E, blk));
	case KW_TRANSFORM: {
		struct xform *xf = ARENA_NEW(E->perm, struct xform);
		*xf = ev_transform_block(E, blk);
		return value_ptr(VT_TRANSFORM, xf);
	}
	default:
		ev_error_item(E, blk, "%s is not a value", ev_describe(E, blk));
	}
}

/* ------------------------------------------------------------ -D defines */

static bool is_identifier(const char *s)
{
	if (!(*s == '_' || (*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z')))
		return false;
	for (; *s; s++)
		if (!(*s == '_' || (*s >= 'a' && *s <= 'z') ||
		      (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9')))
			return false;
	return true;
}

bool eval_is_declarable(const char *name)
{
	return is_identifier(name) && kw_lookup(name, strlen(name), NULL) < 0 &&
	       !builtin_is_reserved(name);
}

/* -D NAME=VALUE: a number when all of VALUE reads as one, else a string. */
static void declare_define(struct ev *E, const struct eval_define *d)
{
	if (!eval_is_declarable(d->name)) {
		diag_plain(DIAG_ERROR, "-D %s: not a name a scene can declare",
			   d->name);
		ev_fail(E);
	}
	char *end;
	double f = strtod(d->value, &end);
	struct value v = *d->value && !*end ? value_float(f)
					    : value_string(d->value);
	const char *name = arena_strdup(E->perm, d->name);
	struct sym *s = scope_slot(&E->scope, 0, name);
	s->kind = SYM_VALUE;
	s->val = value_persist(E->perm, v);
}

/* ------------------------------------------------------------- the entry */

static void ev_init(struct ev *E, const struct eval_options *opt,
		    struct sc_scene *scene)
{
	memset(E, 0, sizeof *E);
	E->stack_base = (uintptr_t)__builtin_frame_address(0);
	E->scene = scene;
	E->opt = opt;
	E->perm = &scene->arena;
	arena_init(&E->parse);
	arena_init(&E->scratch);
	value_strings_init(&E->strings);
	scope_init(&E->scope);
	E->work_limit = opt->loop_limit > 0 ? opt->loop_limit
					     : EVAL_DEFAULT_LOOP_LIMIT;
	E->memory_limit = opt->memory_limit > 0 ? opt->memory_limit
						 : EVAL_DEFAULT_MEMORY_LIMIT;
	E->recursion_limit = opt->recursion_limit > 0
				     ? opt->recursion_limit
				     : EVAL_DEFAULT_RECURSION_LIMIT;
	E->max_array = opt->max_array_elements > 0 ? opt->max_array_elements
						   : EVAL_DEFAULT_MAX_ARRAY;
	E->default_texture = sc_texture_new_default(scene);
	scene->clock = opt->clock;
}

static void ev_fini(struct ev *E)
{
	ev_files_close(E);
	ev_trace_fini(E);
	ev_access_fini(E);
	ev_intern_fini(E);
	scope_fini(&E->scope);
	value_strings_fini(&E->strings);
	arena_fini(&E->parse);
	ev_drop_scratch(E);
	arena_fini(&E->scratch);	/* and the blocks reset kept */
	cs_free(E->rand_streams);
	cs_free(E->passed);
}

static void run_main(struct ev *E, const char *path)
{
	ev_access_init(E, path);
	for (size_t i = 0; i < E->opt->ndefines; i++)
		declare_define(E, &E->opt->defines[i]);
	const struct cs_source *src = source_from_file(E->perm, path, NULL, 0);
	if (!src) {
		diag_plain(DIAG_ERROR, "cannot read '%s': %s", path,
			   strerror(errno));
		ev_fail(E);
	}
	int nerr = 0;
	struct ast_list *items = parse_source(&E->parse, src, &nerr);
	if (nerr)
		ev_fail(E);
	if (ev_run(E, items, NULL))
		ev_error(E, E->break_span, NULL,
			 "#break outside #switch, #while or #for");
	/* POV-Ray 3.7 decides once the scene is read, by its last #version
	 * (here, as in cscene's own scenes, 3.7 when there is none) */
	struct sc_global *g = &E->scene->global;
	g->gamma_none = !g->assumed_gamma_given && E->scene->version < 3.7;
}

bool eval_scene_file(const char *path, const struct eval_options *opt,
		     struct sc_scene *scene)
{
	struct ev *E = cs_malloc(sizeof *E);
	ev_init(E, opt, scene);
	volatile bool ok = false;
	if (setjmp(E->fail) == 0) {
		run_main(E, path);
		ok = true;
	}
	ev_fini(E);
	cs_free(E);
	return ok;
}
