/*
 * scene: the evaluated scene, the plain data the evaluator hands to the
 * compile step and the renderer.  It knows nothing of the AST: every value is
 * final (defaults applied, POV-Ray's camera rules already worked out,
 * transforms composed, textures and interiors pushed down to the leaves of
 * CSG that lack their own).  Everything lives in the scene arena.
 *
 * Units: lengths in scene units, angles in degrees as the user wrote them
 * unless a field says radians, wavelengths in nanometres.
 */
#ifndef CSCENE_SCENE_H
#define CSCENE_SCENE_H

#include "cscene.h"

#include "base/alloc.h"
#include "base/vec.h"
#include "base/xform.h"
#include "scene/pattern_list.h"

/* A POV-Ray colour: red, green, blue, filter, transmit (linear). */
struct rgbft {
	cs_real r, g, b, f, t;
};

/* ------------------------------------------------------------------ glass */

enum sc_glass_kind {
	GLASS_NONE,		/* no glass given: use ior (+ POV-Ray dispersion) */
	GLASS_ND_ABBE,		/* glass 635577 or glass { nd .. abbe .. } */
	GLASS_SELLMEIER,	/* sellmeier { <B1,B2,B3>, <C1,C2,C3> }, lambda in um */
};

struct sc_glass {
	enum sc_glass_kind kind;
	const char *name;	/* catalogue name, or NULL */
	cs_real nd, abbe;	/* n at 587.56 nm and Abbe number V_d */
	cs_real sellmeier_b[3], sellmeier_c[3];	/* C in um^2 */
};

/* ---------------------------------------------------------------- patterns */

/* One pattern engine serves pigments and normals, as in POV-Ray; the
 * kinds are the rows of scene/pattern_list.h. */
enum sc_pattern_kind {
#define SC_PATTERN_ENUM_K(id, name, pov, flags) PAT_##id,
#define SC_PATTERN_ENUM_I(id, name, flags) PAT_##id,
	SC_PATTERNS(SC_PATTERN_ENUM_K, SC_PATTERN_ENUM_I)
#undef SC_PATTERN_ENUM_K
#undef SC_PATTERN_ENUM_I
	PAT__COUNT
};

/* The row of kind k (scene/pattern_list.c); whether it is a block pattern
 * (checker, hexagon, brick) and how many cells it has (0 for others). */
const struct sc_pattern_info *sc_pattern_info(enum sc_pattern_kind k);
bool sc_pattern_is_list(enum sc_pattern_kind k);
int sc_pattern_cells(enum sc_pattern_kind k);

/* An image as image_map, bump_map and image_pattern read it, with its
 * block's modifiers (render/pattern_image.c), in the scene arena. */
struct sc_image {
	const char *name;	/* the file as written, for dump and export */
	const char *format;	/* its format keyword ("png") */
	int width, height;
	/* width * height RGBA, row 0 at the top: colour, as an image_map
	 * shows it (decoded by the gamma); raw, as the file stores it
	 * (bump_map's and image_pattern's values) */
	const float *colour, *raw;
	const uint8_t *index;	/* palette images: each pixel's index */
	int npalette;
	/* filter and transmit per palette index (filter N, v; transmit
	 * from the palette's alpha), and of every pixel (filter all) */
	float *filter, *transmit;
	cs_real filter_all, transmit_all;
	bool has_filter_all, has_transmit_all;
	bool alpha;		/* the file has alpha: transmit 1 - alpha */
	int map_type;		/* 0 planar, 1 spherical, 2 cylindrical, 5 torus */
	int interpolate;	/* 0 none, 2 bilinear, 4 normalised distance */
	bool once;
	cs_real gamma;		/* as written; 0: the file's */
	bool premultiplied;
	/* bump_map and image_pattern: the palette index (use_index, the
	 * default for palette images), the colour's gray, or alpha */
	enum { IMG_USE_DEFAULT, IMG_USE_INDEX, IMG_USE_COLOUR,
	       IMG_USE_ALPHA } use;
};

struct sc_map_entry {		/* colour_map / normal_map entry */
	cs_real value;
	struct rgbft colour;
};

struct sc_pigment;
struct sc_normal;
struct sc_texture;

/* A pigment_map, normal_map or texture_map entry, or the pigment, normal
 * or texture a block pattern (checker, hexagon, brick) gives by index,
 * or an entry of average: exactly one pointer is set, of the kind the
 * pattern's owner is (render/pattern_map.c). */
struct sc_blend_entry {
	cs_real value;
	const struct sc_pigment *pigment;
	const struct sc_normal *normal;
	const struct sc_texture *texture;
};

struct sc_slope_entry {		/* slope_map [value <height, slope>] */
	cs_real value, height, slope;
};

struct sc_cosine_wave {		/* height = amplitude*cos(k.p + phase) */
	struct vec3 direction;	/* unit, in pattern space */
	cs_real amplitude, wavelength, phase_radians;
};

struct fn_program;
struct sc_inside;		/* scene/tracer.h */

/* A warp { } of a pattern (render/pattern_warp.c), in the order written;
 * the transforms written before it, since the warp before, are its inner
 * transform (the pattern's xf holds those after the last warp). */
enum sc_warp_kind {
	WARP_TURBULENCE, WARP_REPEAT, WARP_CYLINDRICAL, WARP_SPHERICAL,
	WARP_TOROIDAL, WARP_PLANAR, WARP_BLACK_HOLE,
};

struct sc_warp {
	enum sc_warp_kind kind;
	struct xform inner;
	struct vec3 turbulence;		/* turbulence: amount, octaves... */
	int octaves;
	cs_real omega, lambda;
	/* repeat: the axis (0, 1, 2) and width, the offset per block and
	 * -1 where flip mirrors a coordinate (1 elsewhere) */
	int axis;
	cs_real width;
	struct vec3 offset, flip;
	/* mapping warps: the axis orientation (unit), dist_exp, and the
	 * toroidal warp's major_radius */
	struct vec3 orientation;
	cs_real dist_exp, major_radius;
	/* black_hole: centre and radius, strength, falloff, inverse, type;
	 * repeat's spacing per axis (0: none; repeated when any is not) and
	 * the turbulence moving each copy (in turbulence) */
	struct vec3 centre, spacing;
	cs_real radius, strength, falloff;
	bool inverse, repeated;
	int type;
};

struct sc_pattern {
	enum sc_pattern_kind kind;
	const struct fn_program *fn;	/* PAT_FUNCTION (scene/fn.h) */
	/* list patterns: checker (2), hexagon (3), brick (2: mortar, brick) */
	struct rgbft list[3];
	struct sc_map_entry *map;	/* colour_map, sorted by value; NULL: default */
	size_t nmap;
	struct vec3 gradient;	/* gradient axis */
	struct vec3 brick_size;	/* brick: size and mortar */
	cs_real mortar;
	cs_real frequency, phase;	/* POV-Ray wave modifiers, defaults 1, 0 */
	enum { WAVE_RAMP, WAVE_SINE, WAVE_TRIANGLE, WAVE_SCALLOP,
	       WAVE_CUBIC, WAVE_POLY } wave_type;
	cs_real wave_exponent;	/* poly_wave exponent */
	struct vec3 turbulence;	/* zero: none */
	int octaves;		/* default 6 */
	cs_real omega, lambda;	/* defaults 0.5, 2 */
	/* crackle: value form.x F1 + form.y F2 + form.z F3 + offset, Fi the
	 * i-th nearest distance under metric; solid: one value per cell */
	cs_real agate_turb;		/* agate's turbulence weight, default 1 */
	cs_real control0, control1;	/* quilted's, defaults 1, 1 */
	int arms;			/* spiral1: number of arms */
	int max_iterations;		/* mandel, julia, magnet */
	/* the fractals (render/pattern_fractal.c, pattern_magnet.c): the
	 * exponent of z (mandel, julia; 2..33), magnet's formula 1 or 2 and
	 * whether it is the julia form, julia's c, and POV-Ray's interior and
	 * exterior colourings: types 0..6 and their factors */
	int fractal_exponent, magnet_type;
	bool magnet_julia;
	struct vec2 julia_c;
	int interior_type, exterior_type;
	cs_real interior_factor, exterior_factor;
	/* waves, ripples: how many of POV-Ray's wave sources, 1..10 (its
	 * global number_of_waves, default 10) */
	int number_of_waves;
	/* POV-Ray's noise_generator 1, 2 (the default) or 3 (render/noise.h);
	 * global_settings' where the pattern names none */
	int noise_generator;
	struct vec3 crackle_form;	/* default <-1, 1, 0> */
	cs_real crackle_metric;		/* default 2 */
	cs_real crackle_offset;		/* default 0 */
	bool crackle_solid;
	const struct sc_image *image;	/* PAT_IMAGE_MAP, PAT_IMAGE_PATTERN */
	/* density_file df3 (render/pattern_density_file.c): the file's
	 * voxels in 0..1, x fastest; interpolate 0 none, 1 trilinear */
	const struct sc_df3 *df3;
	int df3_interpolate;
	struct sc_cosine_wave *waves;	/* PAT_COSINE_WAVES */
	size_t nwaves;
	/* a pigment_map, normal_map or texture_map, sorted by value, or a
	 * block pattern's own pigments, normals or textures by index; NULL:
	 * none (colours come from map or list) */
	const struct sc_blend_entry *blend;
	size_t nblend;
	bool blend_list;		/* blend is indexed by a block pattern */
	const struct sc_slope_entry *slope;	/* normals: slope_map; NULL */
	/* pigment_pattern's pigment, in this pattern's space */
	const struct sc_pigment *pigment_pattern;
	/* the object pattern's object, in this pattern's space, and its
	 * inside test (scene/tracer.h) */
	const struct sc_object *object;
	const struct sc_inside *inside;
	size_t nslope;
	/* pattern space -> world: everything that transformed the pattern,
	 * its texture and its object, composed by the evaluator; with
	 * uv_mapping, pattern space -> the uv plane <u, v, 0> instead, and
	 * only the transforms written inside the block after uv_mapping */
	struct xform xf;
	/* uv_mapping: evaluated at the surface's uv coordinates (POV-Ray's
	 * UVCoord of each shape, render/pattern_uv.c); uv_sealed: its block
	 * has ended, and later transforms leave it alone */
	bool uv_mapping, uv_sealed;
	/* slope: the direction (its length the weight) and the slopes that
	 * map to 0 and 1; altitude: the same for the height along it */
	struct vec3 slope_direction, altitude;
	cs_real slope_lo, slope_hi, altitude_lo, altitude_hi;
	const struct sc_warp *warps;	/* warp { }s but a leading turbulence */
	size_t nwarps;
};

struct sc_pigment {
	struct sc_pattern pattern;	/* PAT_SOLID uses colour */
	struct rgbft colour;
	/* quick_color is parsed and ignored by POV-Ray's renderer too */
};

/* A df3 density file: sx * sy * sz values in 0..1, x fastest, then y. */
struct sc_df3 {
	const char *name;
	int sx, sy, sz;
	const float *values;
};

struct sc_normal {
	struct sc_pattern pattern;
	cs_real amount;		/* bump height, POV-Ray's default 0.5 for bumps */
	cs_real bump_size;	/* bump_size: replaces amount, as in POV-Ray */
	/* accuracy: the sampling distance of patterns without a normal of
	 * their own (POV-Ray's Delta, default 0.02; 0 here means that) */
	cs_real accuracy;
};

struct sc_finish {
	struct rgbft ambient;	/* default 0.1 */
	struct rgbft emission;	/* default 0 */
	cs_real diffuse;	/* default 0.6 */
	/* diffuse A, B: B lights the side away from a light (POV-Ray 3.7's
	 * backside illumination); default 0 */
	cs_real diffuse_back;
	cs_real brilliance;	/* default 1 */
	cs_real phong, phong_size;	/* 0, 40 */
	cs_real specular, roughness;	/* 0, 0.05 */
	bool metallic;
	struct rgbft reflection_min, reflection_max;	/* reflection { } */
	cs_real reflection_falloff;	/* default 1 */
	bool reflection_fresnel;	/* reflection { fresnel on } */
	bool conserve_energy;
	bool reflection_metallic;
	/* irid { AMOUNT thickness T turbulence U }: thin-film interference
	 * tinting the diffuse light (shade_irid); amount 0: none */
	cs_real irid, irid_thickness, irid_turbulence;
};

struct sc_texture {
	struct sc_pigment *pigment;
	struct sc_finish *finish;
	struct sc_normal *normal;	/* NULL: flat */
	/* POV-Ray's layered texture: the layer under this one (written
	 * before it), seen through this one's filter and transmit; NULL: the
	 * bottom layer.  Never below a layer that is opaque everywhere. */
	struct sc_texture *below;
	/* texture_map, a block pattern of textures or average: the texture
	 * is its entries (pattern->blend) blended; NULL: a plain texture */
	const struct sc_pattern *pattern;
	/* transforms applied to the texture as a whole (already composed
	 * into its pigment's and normal's pattern xf; kept for export) */
	struct xform xf;
};

/* POV-Ray 3.7's media { } (render/media.c): what a ray meets per unit of
 * length, each coefficient times the product of the density blocks'
 * colours at the point.  Extinction is absorption + extinction *
 * scattering; in-scattered light is scattering * phase * light, POV-Ray's
 * phase with mean near 1 over the sphere (not 1/4pi: cscene.5). */
enum sc_scattering_kind {
	SCATTER_ISOTROPIC = 1, SCATTER_MIE_HAZY, SCATTER_MIE_MURKY,
	SCATTER_RAYLEIGH, SCATTER_HENYEY_GREENSTEIN,
};

struct sc_media {
	struct rgbft absorption, emission, scattering;	/* default 0 */
	enum sc_scattering_kind scattering_kind;	/* default isotropic */
	cs_real eccentricity;		/* Henyey-Greenstein's g, default 0 */
	cs_real extinction;		/* scattering's share, default 1 */
	/* density { }: pigments whose rgb is the density; all multiply */
	const struct sc_pigment **density;
	size_t ndensity;
	int method;			/* 1..3, default 3 */
	int intervals;			/* default 1 */
	int samples_min, samples_max;	/* default 10, 10 */
	cs_real confidence, variance, ratio;	/* 0.9, 1/128, 0.9 */
	cs_real jitter;			/* default 0 */
	int aa_level;			/* default 3 */
	cs_real aa_threshold;		/* default 0.1 */
	bool ignore_photons;
	struct xform xf;		/* transforms written in the block */
};

struct sc_interior {
	cs_real ior;			/* default 1 */
	cs_real dispersion;		/* POV-Ray: 1 means none */
	int dispersion_samples;		/* POV-Ray default 7 */
	struct sc_glass glass;		/* kind NONE unless glass was given */
	cs_real fade_distance, fade_power;	/* Beer-Lambert; 0: off */
	struct rgbft fade_colour;
	cs_real caustics;		/* POV-Ray's fake caustics; parsed only */
	const struct sc_media *media;	/* media { } in order; all apply */
	size_t nmedia;
	/* the object's hollow, kept here as POV-Ray keeps it: media apply
	 * only where every interior around the ray is hollow */
	bool hollow;
};

/* POV-Ray's per-object photons { } block: marks caustic casters. */
struct sc_photons {
	bool target;
	cs_real spacing_mult;	/* target SPACING_MULT; default 1 */
	bool refraction, reflection;
	bool collect;		/* default on */
	bool pass_through;
};

/* ----------------------------------------------------------------- objects */

enum sc_object_kind {
	OBJ_SPHERE, OBJ_BOX, OBJ_PLANE, OBJ_CYLINDER, OBJ_CONE, OBJ_DISC,
	OBJ_TORUS, OBJ_TRIANGLE, OBJ_POLYGON, OBJ_MESH, OBJ_PRISM, OBJ_LATHE,
	OBJ_SOR, OBJ_POLY, OBJ_SUPERELLIPSOID, OBJ_ISOSURFACE, OBJ_PARAMETRIC,
	OBJ_HEIGHT_FIELD,
	OBJ_BLOB, OBJ_JULIA,
	OBJ_SPHERE_SWEEP, OBJ_LEMON, OBJ_OVUS,
	OBJ_UNION, OBJ_MERGE, OBJ_INTERSECTION, OBJ_DIFFERENCE,
};

/* julia_fractal's iterated function (geom/julia_fractal.c) */
enum sc_julia_func { JULIA_SQR, JULIA_CUBE, JULIA_RECIPROCAL };

/* sphere_sweep's spline through its spheres (geom/sphere_sweep.c) */
enum sc_sweep_spline { SWEEP_LINEAR, SWEEP_B_SPLINE, SWEEP_CUBIC };

enum sc_spline_kind { SPLINE_LINEAR, SPLINE_QUADRATIC, SPLINE_CUBIC,
		      SPLINE_BEZIER };

/* mesh and mesh2 both become this indexed form. */
struct sc_mesh {
	struct vec3 *vertices;
	size_t nvertices;
	struct vec3 *normals;		/* NULL when no face is smooth */
	size_t nnormals;
	uint32_t (*faces)[3];		/* vertex indices */
	uint32_t (*face_normals)[3];	/* normal indices, or NULL */
	size_t nfaces;
	/* Per-face texture: index into textures, or none (object's texture). */
	struct sc_texture **textures;
	size_t ntextures;
	int32_t *face_texture;		/* -1: the object's texture; NULL: all -1 */
	/* uv_mapping's coordinates at the corners (uv_vectors): indices
	 * into uvs per face, UINT32_MAX (or face_uvs NULL) for <0, 0>, as
	 * POV-Ray gives a face without them (geom/mesh_uv.c) */
	struct vec2 *uvs;
	size_t nuvs;
	uint32_t (*face_uvs)[3];
	bool has_inside_vector;		/* inside_vector given: mesh is a solid */
	struct vec3 inside_vector;
};

/* A blob's component (geom/blob.c): strength * (1 - r^2 / radius^2)^2
 * within radius of its centre, or of its axis from a to b (a cylinder,
 * with hemispheres on its ends), r measured in its own space. */
/* contained_by { box { lo, hi } } or { sphere { centre, radius } } of an
 * isosurface or a parametric (geom/container.c) */
struct sc_container {
	bool sphere;
	struct vec3 lo, hi, centre;
	cs_real radius;
};

struct sc_blob_component {
	bool cylinder;
	struct vec3 a, b;		/* the centre is a */
	cs_real radius, strength;
	struct xform xf;		/* its own space -> the blob's */
	int texture;			/* in the blob's textures, or -1 */
};

struct sc_object {
	enum sc_object_kind kind;
	struct cs_span span;		/* where the object was written */
	union {
		struct { struct vec3 centre; cs_real radius; } sphere;
		struct { struct vec3 corner1, corner2; } box;
		/* points with dot(p, normal) < distance*|normal| are inside */
		struct { struct vec3 normal; cs_real distance; } plane;
		struct { struct vec3 base, cap; cs_real radius; bool open; } cylinder;
		struct { struct vec3 base, cap; cs_real base_radius, cap_radius;
			 bool open; } cone;
		struct { struct vec3 centre, normal; cs_real radius, hole_radius; } disc;
		/* in the x-z plane about the y axis */
		struct { cs_real major, minor; } torus;
		/* triangle and smooth_triangle (smooth: normals given) */
		struct { struct vec3 v[3], n[3]; bool smooth; } triangle;
		/* polygon: its points, sub-polygons closed by repeating
		 * their first point, as POV-Ray reads them */
		struct { struct vec3 *points; size_t npoints; } polygon;
		struct sc_mesh mesh;
		/* prism: linear_sweep between heights h1, h2 along y */
		struct { enum sc_spline_kind spline; bool conic_sweep, open;
			 cs_real h1, h2; struct vec2 *points; size_t npoints;
		       } prism;
		/* a profile of (radius, height) points revolved about y */
		struct { enum sc_spline_kind spline; struct vec2 *points;
			 size_t npoints; bool open; } profile;
		/* poly, cubic, quartic, quadric: f(x, y, z) = 0 of order 2..6,
		 * its (order+1)(order+2)(order+3)/6 coefficients in POV-Ray's
		 * order (geom/polynomial.c) */
		struct { int order; cs_real *coef; } poly;
		/* (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1 */
		struct { cs_real e, n; } superellipsoid;
		/* f(x, y, z) = threshold inside its container (a box
		 * lo..hi, or a sphere about centre), inside where f is
		 * below (geom/isosurface.c) */
		struct { const struct fn_program *fn; bool open;
			 struct sc_container box;
			 cs_real threshold, accuracy, max_gradient;
			 int max_trace; bool all_intersections;
			 bool evaluate; cs_real eval[3]; } iso;
		/* parametric: the points (fn[0], fn[1], fn[2]) of (u, v) in
		 * uv_lo..uv_hi within its container, a surface with no
		 * inside; precompute's depth (0: none) and axes (bit i:
		 * axis i) (geom/parametric.c) */
		struct { const struct fn_program *fn[3];
			 struct vec2 uv_lo, uv_hi; struct sc_container box;
			 cs_real accuracy, max_gradient;
			 int precompute_depth, precompute_axes; } parametric;
		/* height_field: heights in 0..1 of a grid of width x height
		 * points over the unit square of x-z, point (i, j) at
		 * x = i / (width - 1), z = j / (height - 1), heights[j *
		 * width + i] (geom/height_field.c); the image as written,
		 * or the function fn it was made from (name NULL) */
		struct { const char *name, *format; int width, height;
			 const float *heights; cs_real water_level;
			 bool smooth, gray16;
			 const struct fn_program *fn; } height_field;
		/* blob: the surface where the components' sum is threshold */
		struct { struct sc_blob_component *c; size_t n;
			 cs_real threshold; struct sc_texture **textures;
			 size_t ntextures; } blob;
		/* julia_fractal: the slice slice . q = slice_dist (slice
		 * unit) of a 4-D Julia set of q -> func(q) + c
		 * (geom/julia_fractal.c) */
		struct { cs_real c[4], slice[4], slice_dist, precision;
			 int max_iteration; bool hypercomplex;
			 enum sc_julia_func func; } julia;
		/* sphere_sweep: the spheres (centre c[i], radius r[i]) swept
		 * along a spline (geom/sphere_sweep.c) */
		struct { enum sc_sweep_spline spline; struct vec3 *c;
			 cs_real *r; size_t n; cs_real tolerance; } sphere_sweep;
		/* lemon: an arc of radius inner revolved about base..apex,
		 * capped by discs (geom/lemon.c) */
		struct { struct vec3 base, apex; cs_real base_radius,
			 apex_radius, inner; bool open; } lemon;
		/* ovus: POV-Ray 3.7's egg (geom/ovus.c) */
		struct { cs_real bottom, top; } ovus;
		struct { struct sc_object **children; size_t nchildren; } csg;
	} u;
	/* Object space -> WORLD, for every object including CSG children:
	 * a transform applied to a CSG is composed into each child (as
	 * POV-Ray does), so a CSG node itself always has has_xf false and
	 * the identity here. */
	struct xform xf;
	bool has_xf;			/* false: xf is the identity */
	struct sc_texture *texture;	/* never NULL after evaluation */
	/* what a ray hitting the surface from inside sees (POV-Ray's
	 * interior_texture); NULL: texture */
	struct sc_texture *interior_texture;
	struct sc_interior *interior;	/* NULL: no interior (not glass) */
	struct sc_photons photons;
	bool inverse;			/* inside and outside swapped */
	bool no_shadow, no_image, no_reflection, hollow;
	bool double_illuminate;
	/* light_group: the group (1, 2, ...) whose lights alone light it,
	 * with the scene's other lights too when global_lights; 0: none */
	int light_group;
	bool global_lights;
	/* clipped_by: of the surface only what is inside this (world
	 * transforms like the object's) stays; NULL: none */
	struct sc_object *clip;
};

/* ------------------------------------------------------------------ camera */

/* POV-Ray's projections (render/camera.c); CAM_CYLINDER_1..4 in order. */
enum sc_camera_kind { CAM_PERSPECTIVE, CAM_ORTHOGRAPHIC, CAM_FISHEYE,
		      CAM_ULTRA_WIDE_ANGLE, CAM_OMNIMAX, CAM_PANORAMIC,
		      CAM_CYLINDER_1, CAM_CYLINDER_2, CAM_CYLINDER_3,
		      CAM_CYLINDER_4, CAM_SPHERICAL, CAM_MESH };

/* mesh_camera (render/camera_mesh.c, read by lang/ev_mesh_camera.c):
 * rays leave the faces of its meshes along their normals, POV-Ray 3.7's
 * distribution 0 (pixel i: face i, ray k: mesh k), 1 (pixel i, ray k:
 * face i + k * all faces of all meshes), 2 (the meshes side by side) or
 * 3 (the face of meshes[0] at the pixel's uv, smooth: with the
 * interpolated normal). */
struct sc_mesh_camera {
	const struct sc_object *const *meshes;	/* OBJ_MESH, own transforms */
	size_t nmeshes;
	const size_t *face_end;	/* faces of meshes 0..i together */
	int rays_per_pixel, distribution;
	cs_real max_distance;	/* read, as POV-Ray 3.7 does nothing with it */
	bool smooth;
	/* distribution 3: the faces of meshes[0] whose uv box meets cell
	 * (i, j) of a grid x grid cover of [0, 1]^2, in face order: faces
	 * cell_start[j * grid + i] .. cell_start[that + 1] of cell_faces */
	int grid;
	const uint32_t *cell_start, *cell_faces;
};

/* Final vectors after POV-Ray's rules (look_at, angle, sky, transforms).
 * A primary ray for image coordinates (sx, sy) in [-0.5, 0.5] (sy up) is
 * direction + sx*right + sy*up from location (perspective). */
struct sc_camera {
	enum sc_camera_kind kind;
	struct vec3 location, direction, right, up, sky;
	/* Whether the scene gave right (else POV-Ray's default <1.33,0,0>).
	 * Neither POV-Ray 3.7 nor cscene fits right to the image aspect. */
	bool right_given;
	/* the projections other than perspective and orthographic: their
	 * angle in degrees (default 90); spherical's two (360, 180) */
	cs_real angle, h_angle, v_angle;
	/* normal { }: perturbs each ray's direction, the pattern taken at
	 * the ray's screen point <sx, sy, 0> (render/camera.h); NULL: none */
	const struct sc_normal *normal;
	/* focal blur (render/camera.h): the lens's diameter (0: none),
	 * the point in focus, the samples per pixel, and POV-Ray's
	 * confidence and variance */
	cs_real aperture;
	struct vec3 focal_point;
	int blur_samples_min, blur_samples;
	cs_real confidence, variance;
	const struct sc_mesh_camera *mesh;	/* CAM_MESH's; else NULL */
	struct cs_span span;
};

/* ------------------------------------------------------------------ lights */

enum sc_light_kind { LIGHT_POINT, LIGHT_SPOT, LIGHT_CYLINDER, LIGHT_PARALLEL };

struct sc_light {
	enum sc_light_kind kind;
	int light_group;	/* lights only its light_group's objects; 0 */
	struct vec3 location;
	struct rgbft colour;
	struct vec3 point_at;		/* default <0,0,1> */
	cs_real radius, falloff, tightness;	/* spot/cylinder: 30, 45, 0 */
	/* area_light axis1, axis2, size1, size2; size1 == 0: not an area */
	struct vec3 area_axis1, area_axis2;
	int area_size1, area_size2;
	int adaptive;
	bool jitter, circular, orient;
	cs_real fade_distance, fade_power;	/* 0: no fade */
	bool shadowless;
	bool photons_refraction, photons_reflection;	/* light's photons {} */
	struct sc_object *looks_like;	/* NULL */
	struct sc_object *projected_through;	/* NULL */
	/* media_attenuation (default off): media along the shadow ray dim
	 * the light; media_interaction (default on): media scatter it */
	bool media_attenuation, media_interaction;
	struct cs_span span;
};

/* ------------------------------------------------------------ the scene */

/* global_settings { caustics { ... } }: cscene's light-pass settings.  A
 * POV-Ray photons { spacing | count } block is mapped onto density. */
struct sc_caustics {
	cs_real density;	/* rays per steradian; 0: derive a default */
	cs_real photon_spacing;	/* from photons { spacing }; 0: unset */
	long photon_count;	/* from photons { count }; 0: unset */
	int max_depth;		/* default 10 */
	cs_real max_rays;	/* ray traces per pass (all lights); default 4e6 */
	cs_real pass_rays;	/* ray traces held at once; 0: the pass's own */
	cs_real min_power;	/* relative power threshold, default 1e-4 */
	bool fixed_kernel;	/* fixed-radius splats (comparison) */
	cs_real fixed_radius;
	bool shadow_rays_negative;	/* paper's negative-power shadows */
	bool view_density;	/* rays only as dense as the view needs */
	bool enabled;		/* false only when caustics { off } */
};

/* global_settings { radiosity { } }: POV-Ray 3.7's parameters, all read;
 * render/radiosity.c says which it uses and how. */
struct sc_radiosity {
	bool enabled;			/* the block was given */
	int count, count_max;		/* 35, 1600 */
	int nearest_count, nearest_min;	/* 5, 1 */
	cs_real error_bound;		/* 1.8 */
	int recursion_limit;		/* 2 */
	cs_real low_error_factor;	/* 0.5 */
	cs_real gray_threshold;		/* 0 */
	cs_real minimum_reuse, maximum_reuse;	/* 0.015, 0.2 */
	cs_real brightness;		/* 1 */
	cs_real adc_bailout;		/* 0.01 */
	bool always_sample;		/* off */
	cs_real pretrace_start, pretrace_end;	/* 0.08, 0.04 */
	cs_real max_sample;		/* below 0: none (default) */
	bool normal, media, subsurface;	/* off */
};

struct sc_global {
	cs_real assumed_gamma;	/* default 1 (POV-Ray 3.7 with #version 3.7) */
	int max_trace_level;	/* default 5 */
	cs_real adc_bailout;	/* default 1/255 */
	struct rgbft ambient_light;	/* default 1 */
	struct rgbft irid_wavelength;	/* default <0.25, 0.18, 0.14> */
	int spectral_samples;	/* default 6 */
	struct sc_caustics caustics;
	struct sc_radiosity radiosity;
	bool photons_given;	/* POV-Ray photons {} seen in global_settings */
	bool assumed_gamma_given;
	/* POV-Ray 3.7's gamma mode None, for a scene of #version below 3.7
	 * without assumed_gamma: its colours are the image's values as
	 * written, so the film holds their sRGB decoding (render.c) */
	bool gamma_none;
};

/* sky_sphere { PIGMENT... [emission COLOUR] TRANSFORMS }: what rays that
 * leave the scene see, in their direction (render/sky.c). */
struct sc_sky {
	const struct sc_pigment **pigments;	/* in the block's order */
	size_t npigments;
	struct rgbft emission;	/* default 1 */
	struct xform xf;	/* the block's transforms */
};

/* fog { ... } (render/fog.c); POV-Ray's fog_type 1 and 2. */
enum sc_fog_kind { FOG_CONSTANT = 1, FOG_GROUND = 2 };

struct sc_fog {
	enum sc_fog_kind kind;	/* default constant */
	cs_real distance;	/* where 1/e of the light is left; default 0 */
	struct rgbft colour;	/* filter and transmit as POV-Ray reads them */
	struct vec3 turbulence;	/* zero: none */
	cs_real turb_depth;	/* default 0.5 */
	int octaves;		/* default 6 */
	cs_real omega, lambda;	/* defaults 0.5, 2 */
	cs_real offset, alt;	/* ground fog: defaults 0, 1 */
	struct vec3 up;		/* ground fog's up, unit; default y */
};

/* rainbow { ... } (render/rainbow.c): POV-Ray 3.7's, a colour_map laid
 * in rings around the antisolar direction, over what rays outside solids
 * see far away. */
struct sc_rainbow {
	cs_real angle, width;	/* degrees: the bow's middle and its width */
	cs_real distance;	/* depth where 1/e of what is behind shows; 1e7 */
	cs_real jitter;		/* noise on the map's index; default 0 */
	struct vec3 direction;	/* the antisolar direction, unit */
	struct vec3 up, right;	/* unit, perpendicular to direction */
	cs_real arc_angle;	/* degrees of the arc; default 360 */
	cs_real falloff_angle;	/* degrees where it begins to fade; default
				 * arc_angle */
	bool arc_given;		/* POV-Ray fades only an arc it was given */
	struct sc_map_entry *map;	/* the colour_map, sorted */
	size_t nmap;
};

struct sc_scene {
	struct arena arena;	/* owns everything below */
	struct sc_camera camera;
	bool camera_given;
	struct rgbft background;	/* default black */
	const struct sc_sky *sky;	/* NULL: none */
	struct sc_fog *fogs;	/* in scene order; all apply */
	size_t nfogs;
	struct sc_rainbow *rainbows;	/* in scene order; averaged */
	size_t nrainbows;
	struct sc_media *media;	/* the atmosphere's media, in scene order */
	size_t nmedia;
	struct sc_global global;
	struct sc_light *lights;
	size_t nlights;
	struct sc_object **objects;	/* top-level objects, in scene order */
	size_t nobjects;
	/* the object patterns' inside tests, which sc_scene_fini frees */
	struct sc_inside **insides;
	size_t ninsides, cap_insides;
	cs_real clock;
	cs_real version;		/* from #version; default 3.7 */
	size_t nmacros_called, ntokens;	/* for --stats */
};

/* The words that open a camera of kind k in POV-Ray ("cylinder 3"). */
const char *sc_camera_keyword(enum sc_camera_kind k);

/* Defaults, as POV-Ray 3.7 sets them. */
void sc_scene_init(struct sc_scene *s);
void sc_scene_fini(struct sc_scene *s);
struct sc_camera sc_camera_default(void);
struct sc_finish sc_finish_default(void);
struct sc_interior sc_interior_default(void);
struct sc_light sc_light_default(void);
struct sc_pattern sc_pattern_default(enum sc_pattern_kind kind);
/* A texture with POV-Ray's default pigment (black), finish and no normal;
 * in the scene arena. */
struct sc_texture *sc_texture_new_default(struct sc_scene *s);

#endif
