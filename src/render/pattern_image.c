/*
 * pattern_image.c: POV-Ray 3.7's image patterns (imageutil.cpp): where a
 * pattern-space point falls on the image under map_type (0 planar: the
 * unit square of x-y, repeated; 1 spherical: longitude and latitude about
 * the origin; 2 cylindrical: the angle about y and y in 0..1; 5 torus: the
 * angles about y and about the unit circle of the x-z plane), the pixel or
 * the bilinear blend of four there (interpolate 2 and 4), and then
 * image_map's colour with its filter and transmit, image_pattern's gray
 * (or alpha) and bump_map's slope, which POV-Ray takes from a triangle of
 * three heights one pixel apart.  once leaves the outside of the image
 * clear (image_map) or at 0.
 */
#include "cscene.h"

#include <math.h>

#include "render/pattern_kinds.h"

/* POV-Ray's GREY_SCALE weights (colour.h). */
#define GRAY_R 0.297
#define GRAY_G 0.589
#define GRAY_B 0.114
#define POV_EPSILON 1e-10

/* The angle of (x, z) from +x, counter-clockwise seen from +y, over 2 pi:
 * POV-Ray's theta of its spherical and cylindrical maps. */
static cs_real turn_of(cs_real x, cs_real z, cs_real len)
{
	if (z == 0)
		return x > 0 ? 0 : 0.5;
	cs_real theta = acos(fmax(-1, fmin(1, x / len)));
	if (z < 0)
		theta = 2 * CS_PI - theta;
	return theta / (2 * CS_PI);
}

static cs_real wrap01(cs_real v)
{
	v -= floor(v);
	return v < 1 ? v : 0;
}

/* The image coordinates (u right, v up, both 0..1) of p; false where the
 * map has no point for it (the centre, once's outside). */
static bool map_pos(const struct sc_image *im, struct vec3 p, cs_real *u,
		    cs_real *v)
{
	cs_real len;
	switch (im->map_type) {
	case 1:
		len = v3_length(p);
		if (len == 0)
			return false;
		p = v3_scale(p, 1 / len);
		*v = 0.5 + asin(fmax(-1, fmin(1, p.y))) / CS_PI;
		len = sqrt(p.x * p.x + p.z * p.z);
		*u = len == 0 ? 0 : turn_of(p.x, p.z, len);
		break;
	case 2:
		len = sqrt(p.x * p.x + p.z * p.z);
		if (len == 0)
			return false;
		*u = turn_of(p.x, p.z, len);
		*v = p.y;
		break;
	case 5: {
		len = sqrt(p.x * p.x + p.z * p.z);
		if (len == 0)
			return false;
		*u = turn_of(p.x, p.z, len);
		cs_real x = len - 1, r = sqrt(x * x + p.y * p.y);
		if (r == 0)
			return false;
		cs_real phi = acos(fmax(-1, fmin(1, -x / r)));
		if (p.y > 0)
			phi = 2 * CS_PI - phi;
		*v = phi / (2 * CS_PI);
		break;
	}
	default:
		*u = p.x;
		*v = p.y;
		break;
	}
	if (im->once && (*u < 0 || *u > 1 || *v < 0 || *v > 1))
		return false;
	*u = wrap01(*u);
	*v = wrap01(*v);
	return true;
}

/* Pixel (x, y) of an image of w x h, wrapped, or held at the edge when
 * the image is once. */
static size_t pixel_at(const struct sc_image *im, long x, long y)
{
	long w = im->width, h = im->height;
	if (im->once) {
		x = x < 0 ? 0 : x >= w ? w - 1 : x;
		y = y < 0 ? 0 : y >= h ? h - 1 : y;
	} else {
		x = ((x % w) + w) % w;
		y = ((y % h) + h) % h;
	}
	return (size_t)y * (size_t)w + (size_t)x;
}

/* One pixel's RGBFT from the samples src (colour or raw). */
static struct rgbft pixel_rgbft(const struct sc_image *im, const float *src,
				size_t i)
{
	const float *s = src + 4 * i;
	struct rgbft c = { (cs_real)s[0], (cs_real)s[1], (cs_real)s[2], 0, 0 };
	if (im->index) {
		c.f = (cs_real)im->filter[im->index[i]];
		c.t = (cs_real)im->transmit[im->index[i]];
	} else if (im->alpha) {
		c.t = 1 - (cs_real)s[3];
	}
	if (im->has_filter_all)
		c.f = im->filter_all;
	if (im->has_transmit_all)
		c.t = im->transmit_all;
	return c;
}

static struct rgbft mix(struct rgbft a, struct rgbft b, cs_real t)
{
	return (struct rgbft){ a.r + t * (b.r - a.r), a.g + t * (b.g - a.g),
			       a.b + t * (b.b - a.b), a.f + t * (b.f - a.f),
			       a.t + t * (b.t - a.t) };
}

/* The colour at pixel coordinates (x right, y down from the top, in
 * pixels), nearest or bilinear; the palette index of the pixel in *index. */
static struct rgbft colour_at(const struct sc_image *im, const float *src,
			      cs_real x, cs_real y, int *index)
{
	long ix = (long)floor(x), iy = (long)floor(y);
	size_t i = pixel_at(im, ix, iy);
	*index = im->index ? im->index[i] : 0;
	if (im->interpolate == 0)
		return pixel_rgbft(im, src, i);
	cs_real fx = x - 0.5, fy = y - 0.5;
	long x0 = (long)floor(fx), y0 = (long)floor(fy);
	cs_real tx = fx - (cs_real)x0, ty = fy - (cs_real)y0;
	struct rgbft a = mix(pixel_rgbft(im, src, pixel_at(im, x0, y0)),
			     pixel_rgbft(im, src, pixel_at(im, x0 + 1, y0)), tx);
	struct rgbft b = mix(pixel_rgbft(im, src, pixel_at(im, x0, y0 + 1)),
			     pixel_rgbft(im, src, pixel_at(im, x0 + 1, y0 + 1)),
			     tx);
	return mix(a, b, ty);
}

static cs_real gray(struct rgbft c)
{
	return GRAY_R * c.r + GRAY_G * c.g + GRAY_B * c.b;
}

struct rgbft pattern_image_colour(const struct sc_image *im, struct vec3 p)
{
	cs_real u, v;
	if (!map_pos(im, p, &u, &v))
		return (struct rgbft){ 1, 1, 1, 0, 1 };
	int index;
	return colour_at(im, im->colour, u * im->width,
			 (1 - v) * im->height, &index);
}

/* The height a pixel gives bump_map and image_pattern. */
static cs_real height_of(const struct sc_image *im, struct rgbft c, int index)
{
	switch (im->use) {
	case IMG_USE_ALPHA:
		return 1 - c.t;
	case IMG_USE_INDEX:
		return im->index ? index / 255.0 : gray(c);
	case IMG_USE_COLOUR:
		return gray(c);
	case IMG_USE_DEFAULT:
		break;
	}
	return im->index ? index / 255.0 : gray(c);
}

cs_real pattern_image_value(const struct sc_image *im, struct vec3 p)
{
	cs_real u, v;
	if (!map_pos(im, p, &u, &v))
		return 0;
	int index;
	struct rgbft c = colour_at(im, im->raw, u * im->width,
				   (1 - v) * im->height, &index);
	return height_of(im, c, index);
}

static cs_real image_pattern(const struct sc_pattern *pat, struct vec3 p)
{
	return pattern_image_value(pat->image, p);
}

const struct pattern_kind image_pattern_pattern = { .value = image_pattern };

struct vec3 pattern_image_bump(const struct sc_image *im, cs_real amount,
			       struct vec3 p, struct vec3 n)
{
	cs_real u, v;
	if (!map_pos(im, p, &u, &v))
		return n;
	/* three heights: here, one pixel left and up, one right and up */
	cs_real x = u * im->width, y = (1 - v) * im->height;
	int i1, i2, i3;
	struct rgbft c1 = colour_at(im, im->raw, x, y, &i1);
	struct rgbft c2 = colour_at(im, im->raw, x - 1, y - 1, &i2);
	struct rgbft c3 = colour_at(im, im->raw, x + 1, y - 1, &i3);
	cs_real h1 = height_of(im, c1, i1), h2 = height_of(im, c2, i2),
		h3 = height_of(im, c3, i3);
	/* POV-Ray: the palette's indices themselves, unless blended */
	if (im->index && im->use != IMG_USE_COLOUR && im->use != IMG_USE_ALPHA &&
	    im->interpolate == 0)
		h1 = i1, h2 = i2, h3 = i3;
	else if (im->index && im->use != IMG_USE_ALPHA)
		h1 = gray(c1), h2 = gray(c2), h3 = gray(c3);
	struct vec3 p1 = v3(0, amount * h1, 0), p2 = v3(-1, amount * h2, 1),
		    p3 = v3(1, amount * h3, 1);
	struct vec3 b = v3_normalize(v3_cross(v3_sub(p3, p2), v3_sub(p1, p2)));
	/* the bump's y along n, its x and z in the plane across n */
	struct vec3 yp = n, xp = v3_cross(n, v3(0, 1, 0)), zp;
	if (v3_length(xp) < POV_EPSILON) {
		bool up = fabs(n.y - 1) < POV_EPSILON;
		yp = v3(0, up ? 1 : -1, 0);
		xp = v3(1, 0, 0);
		zp = v3(0, 0, up ? 1 : -1);
	} else {
		zp = v3_normalize(v3_cross(xp, yp));
		xp = v3_normalize(xp);
	}
	struct vec3 out = v3_add(v3_add(v3_scale(xp, b.x), v3_scale(yp, b.y)),
				 v3_scale(zp, b.z));
	return v3_normalize(out);
}
