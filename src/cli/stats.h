/*
 * stats: printing the statistics a render gathered (struct render_stats,
 * the light pass's among them); the passes only count.
 */
#ifndef CSCENE_STATS_H
#define CSCENE_STATS_H

#include "cscene.h"

#include <stdio.h>

#include "render/render.h"

void stats_print(FILE *f, const struct render_stats *s);

#endif
