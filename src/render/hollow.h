/*
 * hollow: POV-Ray 3.7's rule that media and fog reach a ray only while
 * every object around it is hollow, for the objects cscene gives no
 * interior.  POV-Ray gives every object one, not hollow unless told, so
 * a camera in a plain solid (below a sky plane { y, 1000 }), or a ray
 * past a transparent surface without an interior, sees no media and no
 * fog until it leaves that object again (POV-Ray warns "Camera is inside
 * a non-hollow object").  The tracer keeps these objects beside its
 * stack of interiors (trace_media's plain).
 */
#ifndef CSCENE_HOLLOW_H
#define CSCENE_HOLLOW_H

#include "cscene.h"

#include "accel/world.h"
#include "render/trace.h"

/* The plain solids around a ray starting at p (all of m but plain left
 * as it was). */
void hollow_start(const struct world *w, struct vec3 p, struct trace_media *m);

/* The plain solids of m after the ray passes h's surface (whose object
 * has no interior), entering it by the geometric normal or not, into
 * after. */
void hollow_cross(const struct trace_media *m, const struct hit *h,
		  bool entering, struct trace_media *after);

#endif
