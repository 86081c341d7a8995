/*
 * pattern_list: the one list of the patterns cscene knows, from which the
 * scene model's enum, the reader's pattern keywords, the dump's and the
 * export's names and the renderer's table of evaluators
 * (render/pattern_kinds.c) are all made.  A new pattern NAME is a row
 * here, a file render/pattern_NAME.c defining `const struct pattern_kind
 * NAME_pattern` (its evaluator and default colour map), and its keyword in
 * lang/keywords.def, as for every word of the language.
 *
 * A row is K(ID, name, "POV-Ray section", flags) for a pattern written as
 * its keyword in a pigment or normal, I(ID, name, flags) for one made
 * some other way (a solid colour, cosine_waves { }, function { },
 * image_map { }).  name is POV-Ray's spelling, and the C name of the
 * pattern's row.
 */
#ifndef CSCENE_PATTERN_LIST_H
#define CSCENE_PATTERN_LIST_H

#include "cscene.h"

/* A pattern's flags. */
enum {
	SC_PATF_LIST2 = 1 << 0,	/* block pattern of two cells (checker, brick) */
	SC_PATF_LIST3 = 1 << 1,	/* block pattern of three cells (hexagon) */
	/* reads its turbulence in its own formula (no turbulence warp) */
	SC_PATF_OWN_TURBULENCE = 1 << 2,
	SC_PATF_TRIANGLE_WAVE = 1 << 3,	/* POV-Ray's default wave is triangle */
	/* the POV-Ray export writes it as its name alone (plus its own
	 * parameters); the others have arguments or blocks of their own */
	SC_PATF_WORD = 1 << 4,
};

#define SC_PATTERNS(K, I) \
	I(SOLID, solid, 0) \
	K(CHECKER, checker, "Checker", SC_PATF_LIST2 | SC_PATF_WORD) \
	K(HEXAGON, hexagon, "Hexagon", SC_PATF_LIST3 | SC_PATF_WORD) \
	K(BRICK, brick, "Brick", SC_PATF_LIST2 | SC_PATF_WORD) \
	K(GRADIENT, gradient, "Gradient", 0) \
	K(RADIAL, radial, "Radial", SC_PATF_WORD) \
	K(ONION, onion, "Onion", SC_PATF_WORD) \
	K(LEOPARD, leopard, "Leopard", SC_PATF_WORD) \
	K(MARBLE, marble, "Marble", SC_PATF_OWN_TURBULENCE | \
	  SC_PATF_TRIANGLE_WAVE | SC_PATF_WORD) \
	K(WOOD, wood, "Wood", SC_PATF_OWN_TURBULENCE | \
	  SC_PATF_TRIANGLE_WAVE | SC_PATF_WORD) \
	K(AGATE, agate, "Agate", SC_PATF_OWN_TURBULENCE | SC_PATF_WORD) \
	K(BOZO, bozo, "Bozo", SC_PATF_WORD) \
	K(GRANITE, granite, "Granite", SC_PATF_WORD) \
	K(SPOTTED, spotted, "Spotted", SC_PATF_WORD) \
	K(WAVES, waves, "Waves", SC_PATF_WORD) \
	K(RIPPLES, ripples, "Ripples", SC_PATF_WORD) \
	K(BUMPS, bumps, "Bumps", SC_PATF_WORD) \
	K(DENTS, dents, "Dents", SC_PATF_WORD) \
	K(WRINKLES, wrinkles, "Wrinkles", SC_PATF_WORD) \
	I(COSINE_WAVES, cosine_waves, 0) \
	K(CRACKLE, crackle, "Crackle", SC_PATF_WORD) \
	K(PLANAR, planar, "Planar", SC_PATF_WORD) \
	K(SPHERICAL, spherical, "Spherical", SC_PATF_WORD) \
	K(CYLINDRICAL, cylindrical, "Cylindrical", SC_PATF_WORD) \
	K(BOXED, boxed, "Boxed", SC_PATF_WORD) \
	K(QUILTED, quilted, "Quilted", SC_PATF_WORD) \
	K(SPIRAL1, spiral1, "Spiral1", 0) \
	K(SPIRAL2, spiral2, "Spiral2", 0) \
	K(MANDEL, mandel, "Mandel", 0) \
	K(JULIA, julia, "Julia", 0) \
	K(MAGNET, magnet, "Magnet", 0) \
	K(DENSITY_FILE, density_file, "Density_File", 0) \
	K(AVERAGE, average, "Average", 0) \
	K(PIGMENT_PATTERN, pigment_pattern, "Pigment Pattern", 0) \
	I(FUNCTION, function, 0) \
	I(IMAGE_MAP, image_map, 0) \
	I(IMAGE_PATTERN, image_pattern, 0) \
	K(SLOPE, slope, "Slope", 0) \
	K(AOI, aoi, "Aoi", SC_PATF_WORD) \
	K(CELLS, cells, "Cells", SC_PATF_WORD) \
	K(OBJECT, object, "Object", SC_PATF_LIST2)

/* What every stage may ask of a pattern kind. */
struct sc_pattern_info {
	const char *name;	/* POV-Ray's spelling */
	const char *pov;	/* its section in POV-Ray's manual; NULL: none */
	unsigned flags;		/* SC_PATF_* */
};

#endif
