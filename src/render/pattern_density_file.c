/*
 * pattern_density_file: POV-Ray's density_file pattern, a df3 file's
 * voxels over the unit cube (0 outside it): the voxel the point is in
 * (interpolate 0), or trilinear between the voxel and the next ones along
 * each axis, wrapping round at the far faces (interpolate 1), as POV-Ray
 * 3.6 and 3.7 compute it.  lang/ev_density_file.c reads the file.
 */
#include "cscene.h"

#include <math.h>

#include "render/pattern_kinds.h"

static cs_real voxel(const struct sc_df3 *d, int x, int y, int z)
{
	return (cs_real)d->values[((size_t)z * (size_t)d->sy + (size_t)y) * (size_t)d->sx +
			 (size_t)x];
}

static cs_real nearest(const struct sc_df3 *d, struct vec3 p)
{
	int x = (int)(p.x * d->sx), y = (int)(p.y * d->sy), z = (int)(p.z * d->sz);
	if (x < 0 || x >= d->sx || y < 0 || y >= d->sy || z < 0 || z >= d->sz)
		return 0;
	return voxel(d, x, y, z);
}

static cs_real trilinear(const struct sc_df3 *d, struct vec3 p)
{
	cs_real xx = p.x * d->sx, yy = p.y * d->sy, zz = p.z * d->sz;
	int x1 = (int)xx, y1 = (int)yy, z1 = (int)zz;
	if (x1 >= d->sx || y1 >= d->sy || z1 >= d->sz)
		return 0;
	int x2 = (x1 + 1) % d->sx, y2 = (y1 + 1) % d->sy, z2 = (z1 + 1) % d->sz;
	xx -= floor(xx), yy -= floor(yy), zz -= floor(zz);
	cs_real xi = 1 - xx, yi = 1 - yy;
	cs_real near = (voxel(d, x1, y1, z1) * xi + voxel(d, x2, y1, z1) * xx) * yi +
		       (voxel(d, x1, y2, z1) * xi + voxel(d, x2, y2, z1) * xx) * yy;
	cs_real far = (voxel(d, x1, y1, z2) * xi + voxel(d, x2, y1, z2) * xx) * yi +
		      (voxel(d, x1, y2, z2) * xi + voxel(d, x2, y2, z2) * xx) * yy;
	return near * (1 - zz) + far * zz;
}

static cs_real density_file(const struct sc_pattern *pat, struct vec3 p)
{
	const struct sc_df3 *d = pat->df3;
	if (!d || !(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1 && p.z >= 0 &&
		    p.z < 1))
		return 0;
	return pat->df3_interpolate == 1 ? trilinear(d, p) : nearest(d, p);
}

const struct pattern_kind density_file_pattern = { .value = density_file };
