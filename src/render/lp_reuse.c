/*
 * lp_reuse.c: a light pass kept for the next frame (lp_reuse.h).  The hash
 * is of one text: the exact dump of what the pass reads (sc_scene_dump_exact:
 * the fogs, the lights and the objects, and the camera when the pass reads
 * it all), then the numbers it reads besides (the globals it consults,
 * the view, the film's size).  Two 64-bit
 * FNV-1a lanes of different primes make an accidental match of two
 * different texts a 2^-128 chance.  A second hash leaves out the camera,
 * the view and the film: equal, the frame's pass splats again the blocks
 * the last one traced (lp_keep.h).
 *
 * Not reused, for now: maps that hold beams (media; bm_beam names its
 * medium by address, which is the previous frame's), scenes with media at
 * all, whose blocks the dump does not write, and mesh cameras' maps (their
 * traced blocks are kept: the second hash has no camera).  Files the
 * scene reads (image maps, height fields, fonts) count by their names: a
 * file rewritten under the same name between two frames is not seen.  Reused maps are carried
 * over to the new frame's scene: their casters are found again in it (the
 * same scene order gives the same ids) and the lights they cover are the
 * new scene's lights of the same numbers; their charts are keyed by the
 * world's primitive numbers, which the same objects give again.
 */
#include "cscene.h"

#include <assert.h>
#include <stdio.h>
#include <stdlib.h>

#include "base/alloc.h"
#include "render/casters.h"
#include "render/caustics_pass.h"
#include "render/lp_keep.h"
#include "render/lp_reuse.h"
#include "scene/dump.h"

struct lp_reuse {
	uint64_t hash[2];
	uint64_t traced[2];	/* the hash without the view, of keep's */
	struct lp_keep *keep;	/* the last pass's traced blocks */
	struct caustic_maps *maps;	/* the last call's (NULL: none) */
	bool reusable;		/* maps, hash and covering are for the next */
	size_t *covering;	/* the maps' covering lights by number */
	struct caustics_stats stats;
};

struct lp_reuse *lp_reuse_new(void)
{
	struct lp_reuse *r = cs_calloc(1, sizeof(struct lp_reuse));
	r->keep = lp_keep_new();
	return r;
}

static void forget(struct lp_reuse *r)
{
	caustics_free(r->maps);
	cs_free(r->covering);
	r->maps = NULL;
	r->covering = NULL;
	r->reusable = false;
}

void lp_reuse_free(struct lp_reuse *r)
{
	if (!r)
		return;
	forget(r);
	lp_keep_free(r->keep);
	cs_free(r);
}

/* ------------------------------------------------------------ the hash */

static bool object_has_media(const struct sc_object *o)
{
	if (!o)
		return false;
	if (o->interior && o->interior->nmedia)
		return true;
	if (o->kind >= OBJ_UNION)
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			if (object_has_media(o->u.csg.children[i]))
				return true;
	return object_has_media(o->clip);
}

static bool scene_has_media(const struct sc_scene *s)
{
	if (s->nmedia)
		return true;
	for (size_t i = 0; i < s->nobjects; i++)
		if (object_has_media(s->objects[i]))
			return true;
	for (size_t i = 0; i < s->nlights; i++)
		if (object_has_media(s->lights[i].looks_like) ||
		    object_has_media(s->lights[i].projected_through))
			return true;
	return false;
}

/* The numbers the pass reads besides the dump's: the globals (#version
 * for the noise of the casters' normals; the other globals, the
 * background and radiosity only the eye pass reads), the lights' media
 * flags, the view and the film. */
static void put_numbers(FILE *f, const struct sc_scene *s, bool view,
			int width, int height)
{
	const struct sc_global *g = &s->global;
	const struct sc_caustics *k = &g->caustics;
	fprintf(f, "version %a spectral %d\n", s->version, g->spectral_samples);
	fprintf(f, "caustics %a %a %ld %d %a %a %d %a %d %d %d\n",
		k->density, k->photon_spacing, k->photon_count, k->max_depth,
		k->max_rays, k->min_power, k->fixed_kernel, k->fixed_radius,
		k->shadow_rays_negative, k->view_density, k->enabled);
	for (size_t i = 0; i < s->nlights; i++)
		fprintf(f, "light %zu media %d %d\n", i,
			s->lights[i].media_attenuation,
			s->lights[i].media_interaction);
	if (!view)
		return;
	struct vg_view v;
	vg_view_init(&v, &s->camera, width, height);
	fprintf(f, "view %d %a %a %a %a %a %a %a film %d %d\n", v.ortho,
		v.location.x, v.location.y, v.location.z, v.axis.x, v.axis.y,
		v.axis.z, v.pixel, width, height);
}

static void fnv1a(const char *text, size_t n, uint64_t hash[2])
{
	uint64_t a = 0xcbf29ce484222325ULL, b = 0x84222325cbf29ce4ULL;
	for (size_t i = 0; i < n; i++) {
		unsigned char c = (unsigned char)text[i];
		a = (a ^ c) * 0x100000001b3ULL;
		b = (b ^ c) * 0x100000000000067ULL;
	}
	hash[0] = a;
	hash[1] = b;
}

/* The hash of what the light pass of s reads, or (view false) of what it
 * reads but the view; false when it cannot tell (media; with the view, a
 * mesh camera, whose meshes the dump counts but does not write; no
 * memory for the text). */
static bool pass_hash(const struct sc_scene *s, bool view, int width,
		      int height, uint64_t hash[2])
{
	if (scene_has_media(s) || (view && s->camera.kind == CAM_MESH))
		return false;
	char *text = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&text, &n);
	if (!f)
		return false;
	sc_scene_dump_exact(f, s, view && s->global.caustics.view_density);
	put_numbers(f, s, view, width, height);
	bool ok = fclose(f) == 0;
	if (ok)
		fnv1a(text, n, hash);
	free(text);	/* open_memstream's, from malloc */
	return ok;
}

/* ------------------------------------------------------------ the cache */

/* Carries r's maps over to scene, the one whose pass they equal. */
static void adopt(struct lp_reuse *r, const struct sc_scene *scene)
{
	struct caustic_maps *m = r->maps;
	casters_fini(&m->casters);
	casters_find(scene, &m->casters);
	for (size_t i = 0; i < m->ncovering; i++) {
		assert(r->covering[i] < scene->nlights);
		m->covering[i] = &scene->lights[r->covering[i]];
	}
}

/* Keeps r's maps, scene's fresh ones, for the next frame. */
static void keep(struct lp_reuse *r, const struct sc_scene *scene,
		 const struct caustics_stats *st)
{
	struct caustic_maps *m = r->maps;
	r->reusable = true;
	r->stats = *st;
	r->covering = cs_malloc((m->ncovering ? m->ncovering : 1) *
				sizeof *r->covering);
	for (size_t i = 0; i < m->ncovering; i++)
		r->covering[i] = (size_t)(m->covering[i] - scene->lights);
}

struct caustic_maps *lp_reuse_build(struct lp_reuse *r,
				    const struct sc_scene *scene,
				    const struct world *w, int width,
				    int height, int threads, FILE *progress_out,
				    struct caustics_stats *st, bool *reused)
{
	uint64_t hash[2] = { 0, 0 };
	bool known = pass_hash(scene, true, width, height, hash);
	*reused = known && r->reusable && hash[0] == r->hash[0] &&
		  hash[1] == r->hash[1];
	if (*reused) {
		adopt(r, scene);
		*st = r->stats;
		return r->maps;
	}
	forget(r);
	/* the view changed, or something else: the blocks traced under the
	 * last view are kept where the rest is the same */
	uint64_t traced[2] = { 0, 0 };
	bool keeps = pass_hash(scene, false, width, height, traced);
	if (!keeps || traced[0] != r->traced[0] || traced[1] != r->traced[1])
		lp_keep_clear(r->keep);
	r->traced[0] = traced[0];
	r->traced[1] = traced[1];
	struct vg_view view;
	vg_view_init(&view, &scene->camera, width, height);
	r->maps = caustics_build_kept(scene, w, &view, threads, progress_out,
				      keeps ? r->keep : NULL, st);
	if (r->maps && known && !r->maps->beams) {
		keep(r, scene, st);
		r->hash[0] = hash[0];
		r->hash[1] = hash[1];
	}
	return r->maps;
}
