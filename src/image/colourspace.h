/*
 * colourspace: the colour spaces a film's linear sRGB (Rec. 709 primaries,
 * D65 white) values are written in.  PNG is display-referred sRGB, so colours
 * outside its gamut (a dispersed spectrum's, with negative channels) are
 * mapped into it keeping their hue and luminance (cspace_map_to_srgb); EXR
 * is scene-referred and keeps every colour, in the wider Rec. 2020 primaries
 * (cspace_709_to_2020) with the chromaticities the file declares.
 */
#ifndef CSCENE_IMAGE_COLOURSPACE_H
#define CSCENE_IMAGE_COLOURSPACE_H

#include "cscene.h"

/* CIE 1931 xy of the red, green and blue primaries and of the white point,
 * in the order of OpenEXR's chromaticities attribute. */
struct cspace_chromaticities {
	float red_x, red_y, green_x, green_y, blue_x, blue_y, white_x, white_y;
};

/* ITU-R BT.709 (sRGB's primaries) and ITU-R BT.2020, both with D65 white. */
extern const struct cspace_chromaticities cspace_rec709, cspace_rec2020;

/* Relative luminance Y of linear sRGB (BT.709's weights, D65 white 1). */
double cspace_luminance(const double rgb[3]);

/* Linear sRGB to and from Björn Ottosson's Oklab (2020). */
void cspace_srgb_to_oklab(const double rgb[3], double lab[3]);
void cspace_oklab_to_srgb(const double lab[3], double rgb[3]);

/* Linear BT.709 to linear BT.2020 and back (ITU-R BT.2087 matrices); white
 * (1, 1, 1) stays white. */
void cspace_709_to_2020(const double in[3], double out[3]);
void cspace_2020_to_709(const double in[3], double out[3]);

/* The matrix from linear RGB in primaries c to linear sRGB, through CIE
 * XYZ (SMPTE RP 177's derivation; no chromatic adaptation, so a white
 * other than D65 maps to a tinted sRGB).  Returns false, leaving m alone,
 * when c is BT.709 exactly (nothing to convert) or degenerate. */
bool cspace_matrix_to_srgb(const struct cspace_chromaticities *c,
			   double m[3][3]);

/* Maps linear sRGB rgb into the display gamut [0, 1]^3, in place.  Colours
 * inside are unchanged.  Outside, the hue (OkLCh h) and the luminance Y are
 * kept and the chroma is reduced to the most the gamut holds at that hue
 * and luminance; Y is first clamped to [0, 1], so an over-exposed colour
 * goes to white and one of negative luminance to black.  NaN gives black. */
void cspace_map_to_srgb(double rgb[3]);

#endif
