/*
 * ev: the evaluator's private interface, shared by its files (eval.c and
 * ev_*.c).  Evaluation runs in two layers:
 *
 *   1. ev_run walks an AST item list, runs its directives (#declare, #if,
 *      #while, #for, #switch, macro calls, #include, messages) and emits a
 *      flat stream of evaluated items: values, bare keywords, and blocks
 *      whose own items are already evaluated the same way.  A macro called
 *      among items splices its items into the stream.  The items of a
 *      streamed block (the triangles of a long list of faces) are used
 *      up as they come instead (struct ev_stream, ev_mesh.c).
 *   2. Interpreters (ev_object.c, ev_texture.c, ev_camera.c, ...) read an
 *      evaluated block's items with a cursor and build the scene model.
 *
 * Errors are reported at the span of the offending item, with a note for
 * each macro frame the item came from, and then evaluation stops: ev_fail
 * unwinds to eval_scene_file with longjmp.  Everything allocated lives in
 * an arena, so unwinding leaks nothing.
 */
#ifndef CSCENE_EV_H
#define CSCENE_EV_H

#include "cscene.h"

#include <setjmp.h>

#include "lang/ast.h"
#include "lang/builtin.h"
#include "lang/eval.h"
#include "lang/keywords.h"
#include "lang/scope.h"
#include "lang/value.h"
#include "scene/scene.h"

/* A macro call in progress, for the "in macro 'M' called here" notes. */
struct frame {
	const char *macro;
	struct cs_span call;
	const struct frame *parent;
};

enum item_kind { IT_VALUE, IT_KEYWORD, IT_BLOCK, IT_BRACKET };

struct item {
	enum item_kind kind;
	enum kw kw;			/* IT_KEYWORD, IT_BLOCK */
	struct cs_span span;
	const struct frame *frame;	/* the macro that emitted it, or NULL */
	struct value val;		/* IT_VALUE */
	struct item_list *list;		/* IT_BLOCK, IT_BRACKET contents */
};

struct item_list {
	struct item *v;
	size_t n, cap;
	struct ev_stream *stream;	/* NULL: every item is kept */
};

/* A block whose items are consumed as they are produced, so that a long
 * one (10^7 triangles) is never a list of items: take() uses
 * an item up and returns true, or returns false to keep it in the
 * block's list.  Until a kept item may point into scratch (closed), the
 * scratch memory of the items taken is dropped as they go; so the list,
 * the kept items and the frames of macros that emit into the block live
 * in keep, an arena that outlives those drops. */
#define EV_STREAM_FRAMES 8
struct ev;
struct ev_stream {
	bool (*take)(struct ev *E, struct ev_stream *s, const struct item *it);
	bool closed;
	struct arena *keep;
	struct frame *frames[EV_STREAM_FRAMES];	/* recent, for reuse */
	unsigned nframes;
};

/* A scratch arena put aside by a streamed block: alive until scratch is
 * dropped at the top level. */
struct ev_retired {
	struct arena arena;
	struct ev_retired *next;
};

/* A registered catalogue glass (glass { name "X" ... }). */
struct ev_glass {
	const char *name;
	const struct sc_glass *glass;
	struct ev_glass *next;
};

/* A block whose items are being evaluated, and the block it is in: what
 * a misspelt parameter among them is reported against. */
struct ev_open {
	enum kw kw;		/* KW__COUNT: a bracket, not a block */
	const struct ev_open *parent;
};

/* Evaluation recurses on the C stack; the main thread has 8 MiB. */
#define EV_STACK_BUDGET_BYTES (4 << 20)

struct ev {
	struct sc_scene *scene;
	const struct eval_options *opt;
	char **read_roots;	/* realpaths a scene may read under (ev_access.c) */
	size_t nread_roots, read_roots_cap;
	size_t nwrite_roots;	/* the first of them, where it may write */
	struct ev_file *files;	/* open #fopen files (ev_file.c) */
	size_t nfiles, files_cap;
	size_t nown_roots;	/* the first: not from --allow-read */
	struct arena *perm;	/* the scene arena: values that outlive items */
	struct arena parse;	/* ASTs of every file read, kept for macros */
	struct arena scratch;	/* evaluated items and temporaries */
	struct value_strings strings;	/* the strings symbols hold */
	struct ev_retired *retired;	/* more scratch, dropped with it */
	struct ev_streamed *streamed;	/* streamed blocks open (ev_mesh.c) */
	size_t stream_heap;	/* bytes of their arrays on the heap */
	int collecting;		/* > 0: items go to a list, not to the scene */
	struct scope scope;
	const struct frame *frame;	/* innermost macro call */
	const struct ev_open *open;	/* innermost block being evaluated */
	int depth;		/* macro calls and includes in progress */
	uintptr_t stack_base;	/* frame address where evaluation began */
	long work;		/* loop iterations, macro calls, includes */
	long work_limit;
	size_t memory_limit;	/* bytes of perm, parse and scratch */
	size_t reserved;	/* bytes of arrays not yet allocated */
	int recursion_limit;
	size_t max_array;
	struct sc_texture *default_texture;	/* #default; shared, never changed */
	struct ev_interned *interned;	/* records shared by content (ev_intern.c) */
	struct ev_glass *glasses;
	bool glass_inc_tried;
	bool crand_warned;	/* crand is ignored; said once */
	bool layers_warned;	/* layers shaded with the top's finish; once */
	int noise_generator;	/* global_settings'; 0: POV-Ray's 2 */
	/* trace(): the last object traced and its tracer (ev_trace.c) */
	const struct ev_object *trace_obj;
	struct sc_tracer *tracer;
	int number_of_waves;	/* global_settings'; 0: POV-Ray's 10 */
	struct cs_span break_span;	/* the last #break run */
	unsigned *rand_streams;
	size_t nstreams, streams_cap;
	/* the arguments of the macro calls in progress, innermost last, that
	 * go back to their identifiers (ev_call_macro) */
	struct ev_passed {
		const struct ast *ident;	/* NULL: not an identifier */
		struct value val;		/* as passed in */
	} *passed;
	size_t npassed, passed_cap;
	struct ev_split *splits;	/* macros that work on tokens (ev_split.c) */
	int light_groups;	/* light_group blocks read: the last one's id */
	jmp_buf fail;
};

/* --------------------------------------------------------- errors (eval.c) */
_Noreturn void ev_fail(struct ev *E);
/* An error at span, with notes for frame and its callers; then stops. */
_Noreturn void ev_error(struct ev *E, struct cs_span span,
			const struct frame *frame, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));
_Noreturn void ev_error_item(struct ev *E, const struct item *it,
			     const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
void ev_warning(struct ev *E, struct cs_span span, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
/* "'media' is not supported by cscene" */
_Noreturn void ev_unsupported(struct ev *E, struct cs_span span,
			      const struct frame *frame, const char *what);
/* Returns a scratch string describing it for messages: "'hollow'",
 * "float 2.5", "string \"abc\"", "a texture block"... */
const char *ev_describe(struct ev *E, const struct item *it);

/* ------------------------------------- shared records (ev_intern.c) */
/* The scene arena's copy of the size bytes at rec: the one made by an
 * earlier call with the same bytes, else a new one.  Only for records
 * that are never changed once made. */
const void *ev_intern(struct ev *E, const void *rec, size_t size);
void ev_intern_fini(struct ev *E);

/* ---------------------------------------------- items (ev_run.c) */
struct item_list *ev_list_new(struct ev *E);
struct item *ev_list_push(struct ev *E, struct item_list *l);
/* Runs the AST items of list in the current scope; evaluated items are
 * appended to out, or handed to the scene when out is NULL (top level).
 * Returns true when a #break stopped it. */
bool ev_run(struct ev *E, const struct ast_list *list, struct item_list *out);
/* Evaluates a block node's items into a new list (scratch); a streamed
 * block's through its stream (ev_stream_new). */
struct item *ev_block_item(struct ev *E, const struct ast *blk);
/* The frame of a macro call emitting into out: in scratch, or in the
 * stream's keep arena (reusing an equal one), or at local when out is
 * NULL (the scene uses items up before the call returns). */
struct frame *ev_frame(struct ev *E, struct item_list *out,
		       struct frame *local, struct frame f);
/* Drops scratch and the retired arenas (ev_fini, safe points). */
void ev_drop_scratch(struct ev *E);
/* Runs the items of a parsed file in a new local table (an #include). */
void ev_run_file(struct ev *E, const char *name, struct cs_span at,
		 struct item_list *out);
/* One unit of the evaluation's work budget (a loop iteration, a macro call,
 * an include) spent at span; also checks the memory budget.  Errors out
 * when either runs out. */
void ev_tick(struct ev *E, struct cs_span span);
/* Errors out at span when more bytes would pass the memory budget. */
void ev_check_memory(struct ev *E, struct cs_span span, size_t more);
/* value_persist into perm, within the memory budget. */
struct value ev_persist(struct ev *E, struct cs_span span, struct value v);
/* The same for a value a symbol is to hold: a string becomes one of
 * E->strings, given back when the symbol no longer holds it. */
struct value ev_persist_held(struct ev *E, struct cs_span span,
			     struct value v);
/* Pops the top table of the scope, giving back its symbols' strings. */
void ev_scope_pop(struct ev *E);
/* Called where scratch may be reset and strings given back freed: at the
 * top level, between items and statements. */
void ev_safe_point(struct ev *E);
/* #ifdef and defined(): an identifier, or an assigned array element. */
bool ev_is_defined(struct ev *E, const struct ast *n);
/* The use of name, which holds a VT_UNSUPPORTED value: an error. */
_Noreturn void ev_use_unsupported(struct ev *E, struct cs_span span,
				  const char *name, const struct value *v);
/* What the top level does with an item (eval.c). */
void ev_scene_item(struct ev *E, const struct item *it);

/* ----------------------------------------------- expressions (ev_expr.c) */
struct value ev_expr(struct ev *E, const struct ast *n);
double ev_float(struct ev *E, const struct ast *n, const char *what);
bool ev_truth(struct ev *E, const struct ast *n);
/* Calls macro m with args, emitting its items to out (NULL: scene). */
/* The body to run for a call of m, a macro that works on tokens (op 1),
 * once the #if directives that split a bracket are decided; in the
 * parse arena.  Called in the macro's scope. */
const struct ast_list *ev_split_body(struct ev *E, const struct ast *call,
				     const struct ast *m);
void ev_call_macro(struct ev *E, const struct ast *call, const struct ast *m,
		   struct item_list *out);
/* Type error at n: "WHAT: float expected, found string". */
_Noreturn void ev_type_error(struct ev *E, const struct ast *n,
			     const char *what, const char *expected,
			     const struct value *found);
/* "'Foo': unknown identifier" */
_Noreturn void ev_unknown(struct ev *E, struct cs_span span, const char *name);
/* The value a block item stands for: an object, a texture, a colour map
 * (eval.c). */
struct value ev_block_value(struct ev *E, const struct item *blk);

/* ------------------------------------------------ functions (ev_fn.c) */
struct fn_program;
/* function [(params)] { body }, compiled: a VT_FUNCTION value. */
struct value ev_function(struct ev *E, const struct ast *blk);
/* F(args) in an expression: a float, or a colour for a pigment's. */
struct value ev_call_function(struct ev *E, const struct ast *call,
			      const struct fn_program *f);

/* ------------------------------------------------ trace() (ev_trace.c) */
struct value ev_trace(struct ev *E, const struct ast *call);
void ev_trace_fini(struct ev *E);

/* ------------------------------------------------ splines (ev_spline.c) */
struct fn_spline;
/* spline { ... }: a VT_SPLINE value (a struct fn_spline, scene/fn.h). */
struct value ev_spline(struct ev *E, const struct item *blk);
/* S(t): the spline's vector at t. */
struct value ev_call_spline(struct ev *E, const struct ast *call,
			    const struct fn_spline *s);

/* A colour_map's entries, sorted by value (VT_COLOUR_MAP). */
struct ev_colour_map {
	struct sc_map_entry *v;
	size_t n;
};
const struct ev_colour_map *ev_colour_map(struct ev *E, const struct item *blk);

/* --------------------------------------------- builtins (builtin.c) */
/* Constants (x, pi, true, clock...): true and *out when name is one. */
bool builtin_constant(struct ev *E, const char *name, struct value *out);
struct value builtin_call(struct ev *E, const struct ast *call);
bool builtin_is_reserved(const char *name);

/* --------------------------------------------------- cursor (ev_cursor.c) */
/* Reads a block's items in order.  what names the block in messages. */
struct cursor {
	struct ev *E;
	const struct item *blk;		/* the block, for "missing" messages */
	const struct item_list *l;
	size_t i;
	const char *what;		/* "sphere", "finish", ... */
};

void cur_init(struct cursor *c, struct ev *E, const struct item *blk,
	      const char *what);
bool cur_done(const struct cursor *c);
const struct item *cur_peek(const struct cursor *c);
const struct item *cur_next(struct cursor *c);
/* The next item is a value of a numeric type (float or vector). */
bool cur_at_number(const struct cursor *c);
bool cur_at_float(const struct cursor *c);
/* Reads a parameter; msg says what was expected, e.g. "radius expected
 * after the centre" (prefixed with "sphere: "). */
double cur_float(struct cursor *c, const char *msg);
struct vec3 cur_vector(struct cursor *c, const char *msg);
struct vec2 cur_uv(struct cursor *c, const char *msg);
struct rgbft cur_colour(struct cursor *c, const char *msg);
const char *cur_string(struct cursor *c, const char *msg);
int cur_int(struct cursor *c, const char *msg);
/* A float if one follows, else dflt (POV-Ray's Allow_Float). */
double cur_opt_float(struct cursor *c, double dflt);
/* An optional boolean after a flag keyword: 'hollow', 'hollow off'. */
bool cur_opt_bool(struct cursor *c);
/* A block item of keyword k must follow. */
const struct item *cur_block(struct cursor *c, enum kw k, const char *msg);
_Noreturn void cur_missing(struct cursor *c, const char *msg);
/* "unexpected 'hollow' in finish (a parameter of an object)": the hint
 * when another block of the schema takes it. */
_Noreturn void cur_unexpected(struct cursor *c, const struct item *it);
struct rgbft ev_value_colour(const struct value *v);

/* ---------------------------------------------- reading (ev_access.c) */
/* The directories a scene may read under, from the scene's path and opt. */
void ev_access_init(struct ev *E, const char *scene);
void ev_access_fini(struct ev *E);
/* Whether path (resolved with realpath) lies under one of them. */
bool ev_may_read(const struct ev *E, const char *path);
/* Whether the scene may write path: under its own directory or the
 * current one (the file need not exist; its directory must). */
bool ev_may_write(const struct ev *E, const char *path);

/* ev_file.c: #fopen, #read, #write, #fclose. */
struct ev_file {
	char *handle;		/* the identifier that names it */
	FILE *fp;
	bool writing;
};
bool ev_is_file_directive(enum kw k);
void ev_file_directive(struct ev *E, const struct ast *n);
/* Closes the files a scene left open. */
void ev_files_close(struct ev *E);
/* Whether path is under the scene's directory, the current one or the
 * include path: not only a file --allow-read lets the scene read. */
bool ev_is_own_file(const struct ev *E, const char *path);

/* ----------------------------------------- transforms (ev_xform.c) */
/* When the item at c is a transform (translate rotate scale matrix
 * transform), reads it into *out and returns true. */
bool ev_try_transform(struct cursor *c, const struct item *it,
		      struct xform *out);
struct xform ev_transform_block(struct ev *E, const struct item *blk);
/* An error at `at` when x is out of range (xf_in_range). */
void ev_check_xform(struct ev *E, const struct item *at, const char *what,
		    const struct xform *x);

/* -------------------------------------------- textures (ev_texture.c) */
struct sc_texture *ev_texture(struct ev *E, const struct item *blk,
			      const struct sc_texture *base);
struct sc_pigment *ev_pigment(struct ev *E, const struct item *blk,
			      const struct sc_pigment *base);
/* Returns a finish in the scene arena, shared with every other finish of
 * the same bytes (ev_intern): never change it. */
struct sc_finish *ev_finish(struct ev *E, const struct item *blk,
			    const struct sc_finish *base);
struct sc_normal *ev_normal(struct ev *E, const struct item *blk,
			    const struct sc_normal *base);
/* A pigment, normal or texture block read from c's next item on (a map
 * entry's body after its value); in perm. */
struct sc_pigment *ev_pigment_body(struct cursor *c,
				   const struct sc_pigment *base);
struct sc_normal *ev_normal_body(struct cursor *c,
				 const struct sc_normal *base);
struct sc_texture *ev_texture_body(struct cursor *c,
				   const struct sc_texture *base);
struct sch_param;
/* What a pattern's blend entries are: what owns the pattern (a
 * density_map's entries are densities, pigments by another name). */
enum ev_blend_kind { EV_BLEND_PIGMENT, EV_BLEND_NORMAL, EV_BLEND_TEXTURE,
		     EV_BLEND_DENSITY };
/* The pattern keyword it names (its row's value is the kind), or NULL. */
const struct sch_param *ev_pattern_keyword(const struct item *it);
/* A pattern keyword changes the type and what POV-Ray resets with it, and
 * reads the kind's arguments (a block pattern's colours or owner's
 * blocks). */
void ev_set_pattern(struct cursor *c, struct sc_pattern *pat,
		    enum sc_pattern_kind k, enum ev_blend_kind owner);
/* A pattern modifier or transform of pat: read, and true; else false. */
bool ev_pattern_modifier(struct cursor *c, const struct item *it,
			 struct sc_pattern *pat);
/* ev_map.c: pigment_map, normal_map, texture_map { [VALUE BODY] ... }
 * into pat's blend; a block pattern's pigment { } ... list; slope_map;
 * transforms that carry into the entries; texture-level patterns. */
void ev_blend_map(struct cursor *c, const struct item *blk,
		  struct sc_pattern *pat, enum ev_blend_kind owner);
void ev_blend_list(struct cursor *c, struct sc_pattern *pat,
		   enum ev_blend_kind owner);
void ev_slope_map(struct cursor *c, const struct item *blk,
		  struct sc_pattern *pat);
/* pat->xf composed with t, its blend entries transformed the same
 * (copies in perm, as POV-Ray's Transform_Blend_Map). */
/* uv_mapping's block has ended: later transforms leave pat alone. */
void ev_seal_uv(struct sc_pattern *pat);
/* t with its pigment and normal at the uv coordinates (in perm). */
struct sc_texture *ev_texture_uv(struct ev *E, const struct sc_texture *t);
void ev_pattern_transform(struct ev *E, struct sc_pattern *pat,
			  const struct xform *t);
const struct sc_pattern *ev_pattern_transformed(struct ev *E,
						const struct sc_pattern *pat,
						const struct xform *t);
/* A pattern keyword, texture_map or pattern modifier in a texture: the
 * texture becomes a blend of textures; true when it was one. */
bool ev_texture_pattern_item(struct cursor *c, const struct item *it,
			     struct sc_texture *t);
/* A copy of t with xf applied after its own transforms (in perm). */
struct sc_texture *ev_texture_transformed(struct ev *E,
					  const struct sc_texture *t,
					  const struct xform *xf);
/* top laid over bottom (POV-Ray's texture { } texture { }, bottom the one
 * written first): a copy of top's layers with bottom under the last, unless
 * a layer of top is opaque everywhere. */
struct sc_texture *ev_texture_layered(struct ev *E,
				      const struct sc_texture *top,
				      struct sc_texture *bottom);
/* Warns (once, at) when a lower layer of t is lit differently from the top
 * (its own finish or normal), which the renderer does not do; called for
 * the textures objects of the scene wear. */
/* global_settings' noise_generator N, for f_noise3d and the patterns
 * made after it (obj unused). */
void ev_noise_generator(struct cursor *c, const struct item *it, void *obj);
/* global_settings' number_of_waves N, for the waves and ripples patterns
 * made after it (obj unused). */
void ev_number_of_waves(struct cursor *c, const struct item *it, void *obj);
void ev_texture_check_layers(struct ev *E, struct cs_span at,
			     const struct sc_texture *t);
bool ev_texture_is_opaque(const struct sc_texture *t);
void ev_default(struct ev *E, const struct item *blk);

/* ---------------------------------------- radiosity (ev_radiosity.c) */
/* global_settings { radiosity { } }: a row's hook */
void ev_radiosity_block(struct cursor *gc, const struct item *blk, void *obj);

/* ----------------------------------------------- media (ev_media.c) */
struct sc_media *ev_media(struct ev *E, const struct item *blk);
struct sc_pigment *ev_density(struct ev *E, const struct item *blk);
/* The same from the items at c: a density_map entry's body. */
struct sc_pigment *ev_density_body(struct cursor *c);
/* interior { media { } }: a row's hook, obj the sc_interior */
void ev_interior_media(struct cursor *c, const struct item *it, void *obj);
/* media { } at the top level: the atmosphere's */
void ev_atmosphere_media(struct ev *E, const struct item *blk);
/* in, or a copy whose media are moved by world (an object's transform)
 * and that holds the object's hollow */
struct sc_interior *ev_interior_placed(struct ev *E, struct sc_interior *in,
				       const struct xform *world, bool hollow);
/* One item of a pigment block (ev_texture.c), for density { } */
void ev_pigment_item(struct cursor *c, const struct item *it,
		     struct sc_pigment *p);

/* ------------------------------------ interiors, glass (ev_interior.c) */
struct sc_interior *ev_interior(struct ev *E, const struct item *blk,
				const struct sc_interior *base);
const struct sc_glass *ev_glass_block(struct ev *E, const struct item *blk);

struct ev_material {
	struct sc_texture *texture;	/* NULL: none given */
	struct sc_interior *interior;
};
struct ev_material *ev_material(struct ev *E, const struct item *blk,
				const struct ev_material *base);

/* ---------------------------------------------- objects (ev_object.c) */
/* An object as the script builds it.  Transforms are kept relative to the
 * parent and textures unbaked, so that object { Ident ... } copies only
 * this node; ev_object_bake composes everything into the scene model. */
struct ev_object {
	struct sc_object o;	/* kind, parameters, flags; o.xf: local */
	const struct sc_texture *texture;	/* NULL: inherited or default */
	/* this node, when texture is its private copy, which a pigment,
	 * finish or normal may change in place (own_texture); a copy of the
	 * node (object { O }) still names O here, so it copies first */
	const struct ev_object *texture_owner;
	/* applied to the object after its texture, NULL for none (each
	 * xform pointer here is in the scene arena, shared by copies of
	 * the node and never changed: an object is mostly these) */
	const struct xform *tex_after;
	/* interior_texture, and the object's transforms after it; NULL */
	const struct sc_texture *interior_texture;
	const struct xform *itex_after;
	struct sc_interior *interior;
	const struct ev_object **children;	/* CSG */
	size_t nchildren;
	/* the CSG node whose block wrote this one, which alone holds it;
	 * NULL when it was written anywhere else */
	const struct ev_object *made_in;
	const struct ev_light **lights;		/* light_source in a CSG */
	size_t nlights;
	bool hollow_set, refl_set, refr_set;
	bool uv_mapping;	/* its textures at the uv coordinates */
	/* clipped_by's objects (an intersection), or NULL; clip_undo takes
	 * back the transforms the object had when it was clipped, which do
	 * not move the clip (ev_clip.c) */
	const struct ev_object *clip;
	const struct xform *clip_undo;
};
/* *xf, or the identity for NULL (ev_object's transforms) */
static inline struct xform ev_xf_or_identity(const struct xform *xf)
{
	return xf ? *xf : xf_identity();
}

/* clipped_by { ... } on o (ev_clip.c) */
void ev_clipped_by(struct ev *E, const struct item *blk, struct ev_object *o);

bool ev_is_object_keyword(enum kw k);
/* Object modifiers; false when it is not one. */
bool ev_object_modifier(struct cursor *c, const struct item *it,
			struct ev_object *o);
/* A box holding o (ev_bounds.c); false (and +-1e10) when unbounded. */
bool ev_object_bounds(const struct ev_object *o, struct aabb *out);
/* The parameters of the kinds whose blocks stream their entries, which
 * the evaluator reads itself (sc_kind.read NULL: ev_mesh.c), spelt k. */
void ev_stream_kind_params(struct cursor *c, struct ev_object *o, enum kw k);
/* blob's components and threshold (ev_blob.c), for ev_stream_kind_params. */
void ev_blob_params(struct cursor *c, struct ev_object *o);
/* Streamed blocks (ev_mesh.c): whether a block of keyword k opened here
 * streams its items; then ev_stream_new makes its stream (in keep) for
 * the block's item blk.  Every other block's body runs between
 * ev_stream_enter and ev_stream_leave (a body whose sections stream),
 * and every block made is shown to ev_stream_block_done (a count that
 * later sections' checks need). */
bool ev_streams(const struct ev *E, enum kw k);
/* The same for the CSG blocks, whose children stream (ev_object.c). */
bool ev_csg_streams(const struct ev *E, enum kw k);
struct ev_stream *ev_csg_stream_new(struct ev *E, const struct item *blk,
				    struct arena *keep);
struct ev_stream *ev_stream_new(struct ev *E, const struct item *blk,
				struct arena *keep);
void ev_stream_enter(struct ev *E, enum kw k);
void ev_stream_leave(struct ev *E, enum kw k);
void ev_stream_block_done(struct ev *E, const struct item *blk);
/* Frees the arrays of the streamed blocks not done (with scratch, which
 * holds their streams). */
void ev_stream_drop_open(struct ev *E);
const struct ev_object *ev_object(struct ev *E, const struct item *blk);
/* The finished scene object (world transforms, textures pushed down). */
struct sc_object *ev_object_bake(struct ev *E, const struct ev_object *o);
/* The same, built in o's own storage: for an object nothing else holds
 * (a top-level block), which is used up by this. */
struct sc_object *ev_object_bake_owned(struct ev *E, struct ev_object *o);

/* -------------------------------------------------- camera, lights, global */
const void *ev_camera(struct ev *E, const struct item *blk);
/* The fractal patterns' arguments after their keyword, and their
 * exponent, interior and exterior modifiers (ev_fractal.c). */
void ev_fractal_arguments(struct cursor *c, struct sc_pattern *pat);
void ev_fractal_exponent(struct cursor *c, const struct item *it, void *obj);
void ev_fractal_colouring(struct cursor *c, const struct item *it, void *obj);
/* density_file df3 "FILE" after its keyword, and the check of its
 * interpolate (ev_density_file.c). */
const struct sc_df3 *ev_density_file(struct cursor *c);
void ev_need_density_file(struct cursor *c, const struct item *it, void *obj);
/* mesh_camera { } (ev_mesh_camera.c); in the scene arena */
const struct sc_mesh_camera *ev_mesh_camera(struct ev *E,
					    const struct item *blk);
void ev_set_camera(struct ev *E, const void *cam);
/* A light as the script holds it: its looks_like object stays unbaked
 * until the light joins the scene. */
struct ev_light {
	struct sc_light l;
	const struct ev_object *looks_like;	/* NULL: none */
	struct xform looks_like_xf;	/* applied to it since attached */
	const struct ev_object *projected;	/* projected_through; NULL */
	struct xform projected_xf;	/* applied to it since attached */
};
const struct ev_light *ev_light(struct ev *E, const struct item *blk);
/* Adds a baked object to the scene's objects (eval.c). */
void ev_add_object(struct ev *E, struct sc_object *o);
/* Adds l, moved by world (NULL: as it is), to the scene, and its
 * looks_like object to the objects (ev_light.c). */
void ev_add_light(struct ev *E, const struct ev_light *l,
		  const struct xform *world);
void ev_global_settings(struct ev *E, const struct item *blk);
void ev_background(struct ev *E, const struct item *blk);
/* sky_sphere { } and fog { } (ev_sky.c) */
void ev_sky_sphere(struct ev *E, const struct item *blk);
/* The sky a sky_sphere block describes, in perm (#declare S = sky_sphere). */
const struct sc_sky *ev_sky(struct ev *E, const struct item *blk);
void ev_fog(struct ev *E, const struct item *blk);
/* rainbow { } (ev_rainbow.c) */
void ev_rainbow(struct ev *E, const struct item *blk);

#endif
