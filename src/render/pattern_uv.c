/*
 * pattern_uv: the surface a pattern is evaluated on, as uv_mapping reads
 * it: POV-Ray's uv coordinates of the hit, which each shape defines
 * (geom's shape_uv; the world point's x and y where a shape has none, as
 * POV-Ray's default UVCoord).
 */
#include "cscene.h"

#include "render/pattern.h"

struct vec2 pattern_surface_uv(const struct pattern_surface *s)
{
	return world_hit_uv(s->hit);
}
