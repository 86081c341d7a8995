/*
 * aov.c: the table of layers, their names on the command line, and the data
 * layers' one ray a pixel.  The light layers are rendered by render.c,
 * which owns the samples they must share with the beauty.
 */
#include "cscene.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "render/aov.h"
#include "render/pattern.h"

const struct aov_row aov_table[AOV_COUNT] = {
	[AOV_DIRECT] = { "direct", FILM_COLOUR, false, TRACE_TERM_DIRECT },
	[AOV_CAUSTICS] = { "caustics", FILM_COLOUR, false, TRACE_TERM_CAUSTICS },
	[AOV_EMISSION] = { "emission", FILM_COLOUR, false, TRACE_TERM_EMISSION },
	[AOV_BACKGROUND] = { "background", FILM_COLOUR, false,
			     TRACE_TERM_BACKGROUND },
	/* distances and ids are exact in float, not in half */
	[AOV_Z] = { "Z", FILM_SCALAR, true, 0 },
	[AOV_N] = { "N", FILM_VECTOR, false, 0 },
	[AOV_ALBEDO] = { "albedo", FILM_COLOUR, false, 0 },
	[AOV_OBJECT_ID] = { "object_id", FILM_SCALAR, true, 0 },
};

static int kind_named(const char *name, size_t len)
{
	for (int k = 0; k < AOV_COUNT; k++)
		if (strlen(aov_table[k].name) == len &&
		    strncmp(aov_table[k].name, name, len) == 0)
			return k;
	return -1;
}

bool aov_parse(const char *list, unsigned *mask, char bad[AOV_NAME_MAX])
{
	for (const char *p = list;; p++) {
		size_t len = strcspn(p, ",");
		int k = kind_named(p, len);
		if (k < 0) {
			size_t n = len < AOV_NAME_MAX - 1 ? len : AOV_NAME_MAX - 1;
			memcpy(bad, p, n);
			bad[n] = '\0';
			return false;
		}
		*mask |= 1u << k;
		p += len;
		if (!*p)
			return true;
	}
}

const char *aov_known_names(void)
{
	return "direct, caustics, emission, background, Z, N, albedo, object_id";
}

void aov_add_layers(struct film *f, unsigned mask,
		    struct film_layer *layers[AOV_COUNT])
{
	for (int k = 0; k < AOV_COUNT; k++) {
		layers[k] = NULL;
		if (mask & 1u << k) {
			const struct aov_row *row = &aov_table[k];
			layers[k] = film_add_layer(f, row->name, row->kind,
						   row->full_float);
			assert(layers[k]);	/* AOV_COUNT <= FILM_MAX_LAYERS */
		}
	}
}

//////////////////////////// Object ids ////////////////////////////

static void add_leaves(struct aov_ids *ids, const struct sc_object *o,
		       uint32_t id)
{
	if (ids->n == ids->cap) {
		ids->cap = ids->cap ? 2 * ids->cap : 64;
		ids->leaf = cs_realloc(ids->leaf, ids->cap * sizeof *ids->leaf);
		ids->id = cs_realloc(ids->id, ids->cap * sizeof *ids->id);
	}
	ids->leaf[ids->n] = o;
	ids->id[ids->n++] = id;
	if (o->kind >= OBJ_UNION)
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			add_leaves(ids, o->u.csg.children[i], id);
}

/* Sorts the pairs by address (an insertion sort on the ids' own arrays:
 * a scene's objects number in the thousands at most). */
static void sort_ids(struct aov_ids *ids)
{
	for (size_t i = 1; i < ids->n; i++) {
		const struct sc_object *o = ids->leaf[i];
		uint32_t id = ids->id[i];
		size_t j = i;
		for (; j > 0 && (uintptr_t)ids->leaf[j - 1] > (uintptr_t)o; j--) {
			ids->leaf[j] = ids->leaf[j - 1];
			ids->id[j] = ids->id[j - 1];
		}
		ids->leaf[j] = o;
		ids->id[j] = id;
	}
}

void aov_ids_init(struct aov_ids *ids, const struct sc_scene *scene)
{
	memset(ids, 0, sizeof *ids);
	for (size_t i = 0; i < scene->nobjects; i++)
		add_leaves(ids, scene->objects[i], (uint32_t)i + 1);
	sort_ids(ids);
}

void aov_ids_fini(struct aov_ids *ids)
{
	cs_free(ids->leaf);
	cs_free(ids->id);
	memset(ids, 0, sizeof *ids);
}

/* The id of a hit's leaf; 0 for one the scene's tree does not hold. */
static uint32_t id_of(const struct aov_ids *ids, const struct sc_object *o)
{
	size_t lo = 0, hi = ids->n;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if ((uintptr_t)ids->leaf[mid] < (uintptr_t)o)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo < ids->n && ids->leaf[lo] == o ? ids->id[lo] : 0;
}

//////////////////////////// Data layers ////////////////////////////

static void put(struct film_layer *const layers[AOV_COUNT], enum aov_kind k,
		size_t px, const float *v)
{
	struct film_layer *l = layers[k];
	if (!l)
		return;
	int n = film_layer_channels(l);
	memcpy(l->data + px * (size_t)n, v, (size_t)n * sizeof *v);
}

void aov_data_pixel(const struct trace_scene *ts, const struct aov_ids *ids,
		    const struct camera *cam,
		    struct film_layer *const layers[AOV_COUNT], int x, int y,
		    int width)
{
	size_t px = (size_t)y * (size_t)width + (size_t)x;
	struct ray r;
	struct hit h;
	float z = (float)INFINITY, n[3] = { 0, 0, 0 }, albedo[3] = { 0, 0, 0 };
	float id = 0;
	if (camera_ray(cam, x + 0.5, y + 0.5, &r) && trace_first_hit(ts, &r, &h)) {
		z = (float)v3_length(v3_sub(h.p, r.org));
		struct vec3 ns = v3_dot(h.ns, r.dir) > 0 ? v3_neg(h.ns) : h.ns;
		/* + 0: a negated zero is written as 0, not -0 */
		n[0] = (float)(ns.x + 0.0);
		n[1] = (float)(ns.y + 0.0);
		n[2] = (float)(ns.z + 0.0);
		const struct sc_texture *tex = h.texture ? h.texture
					       : h.obj->texture;
		if (tex && tex->pigment) {
			struct rgbft c = pattern_pigment(tex->pigment, h.p);
			albedo[0] = (float)c.r;
			albedo[1] = (float)c.g;
			albedo[2] = (float)c.b;
		}
		id = (float)id_of(ids, h.obj);
	}
	put(layers, AOV_Z, px, &z);
	put(layers, AOV_N, px, n);
	put(layers, AOV_ALBEDO, px, albedo);
	put(layers, AOV_OBJECT_ID, px, &id);
}
