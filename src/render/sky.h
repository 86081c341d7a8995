/*
 * sky: what a ray that leaves the scene sees, POV-Ray 3.7's ComputeSky:
 * the sky_sphere's pigments in the ray's direction, the last one on top,
 * each letting the ones under it through by its filter and transmit, and
 * the background under them all.  The light pass never asks: the sky
 * lights nothing.
 */
#ifndef CSCENE_SKY_H
#define CSCENE_SKY_H

#include "cscene.h"

#include "base/vec.h"
#include "scene/scene.h"

/* The sky's colour in direction dir (unit length); transmit: how much of
 * what is behind the sky shows through it (POV-Ray's alpha). */
struct rgbft sky_colour(const struct sc_scene *s, struct vec3 dir);

#endif
