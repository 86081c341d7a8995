/*
 * aov: the layers a render writes beside its beauty into a multi-layer
 * OpenEXR (--aov LIST), named as Nuke and Blender read them.
 *
 * Light layers split the beauty by where its light comes from, over every
 * path: direct (the lights, with their shadows and highlights), caustics
 * (the light pass's maps), emission (ambient, emission, a fog's own
 * colour) and background (the sky wherever a ray leaves the scene).  Each
 * is the eye pass run again with only its term summed (trace.h's
 * TRACE_TERM_*), through the same samples and the same rays, so the four
 * add up to the beauty to float rounding; each costs a pass.  Data layers
 * describe the first surface the ray through a pixel's centre sees, one
 * sample a pixel and unfiltered (a normal or an id does not average): Z
 * (the distance from the camera), N (the unit world-space normal, facing
 * the camera), albedo (the pigment's colour) and object_id (1 + the index
 * of the scene's top-level object; 0 for the sky).
 */
#ifndef CSCENE_RENDER_AOV_H
#define CSCENE_RENDER_AOV_H

#include "cscene.h"

#include "image/film.h"
#include "render/camera.h"
#include "render/trace.h"
#include "scene/scene.h"

#define AOV_NAME_MAX FILM_LAYER_NAME_MAX

enum aov_kind {
	AOV_DIRECT, AOV_CAUSTICS, AOV_EMISSION, AOV_BACKGROUND,
	AOV_Z, AOV_N, AOV_ALBEDO, AOV_OBJECT_ID, AOV_COUNT
};

struct aov_row {
	const char *name;	/* the layer's name in the file */
	enum film_layer_kind kind;
	bool full_float;
	unsigned term;		/* light layers: the TRACE_TERM_ summed; else 0 */
};

extern const struct aov_row aov_table[AOV_COUNT];

/* Adds the kinds named in the comma-separated list to *mask (bit 1 << kind).
 * False, with the first unknown name in bad, when one is unknown. */
bool aov_parse(const char *list, unsigned *mask, char bad[AOV_NAME_MAX]);
/* "direct, caustics, ...", for messages. */
const char *aov_known_names(void);

/* Adds to f a layer for each kind of mask, in the table's order, and
 * points layers[kind] at it (NULL for kinds not asked for). */
void aov_add_layers(struct film *f, unsigned mask,
		    struct film_layer *layers[AOV_COUNT]);

/* Top-level object numbers of the leaves a hit may report. */
struct aov_ids {
	const struct sc_object **leaf;	/* sorted by address */
	uint32_t *id;
	size_t n, cap;
};

void aov_ids_init(struct aov_ids *ids, const struct sc_scene *scene);
void aov_ids_fini(struct aov_ids *ids);

/* Writes the data layers of pixel (x, y) of a film width wide. */
void aov_data_pixel(const struct trace_scene *ts, const struct aov_ids *ids,
		    const struct camera *cam,
		    struct film_layer *const layers[AOV_COUNT], int x, int y,
		    int width);

#endif
