/*
 * dump: the evaluated scene as readable, stable, line-oriented text (what
 * cscene --dump-scene prints and tests/eval/NAME.scene holds).  Numbers are
 * printed with %.6g, so the text is the same on every platform; -0 and
 * magnitudes below 1e-12 print as 0.  Fields equal to their POV-Ray default are left out of finishes,
 * interiors, patterns and flags; everything else is shown.
 */
#ifndef CSCENE_DUMP_H
#define CSCENE_DUMP_H

#include "cscene.h"

#include <stdio.h>

#include "scene/scene.h"

void sc_scene_dump(FILE *f, const struct sc_scene *s);

/* The fogs, the camera (when camera is true), the lights and the objects
 * as sc_scene_dump writes them, but with every number exact (%a) and
 * without the globals, the sky or the rainbows: the text of the light
 * pass's content hash (render/lp_reuse.c).  Not reentrant. */
void sc_scene_dump_exact(FILE *f, const struct sc_scene *s, bool camera);

#endif
