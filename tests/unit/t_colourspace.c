/*
 * t_colourspace: the laws of the output colour spaces.  Oklab and the
 * BT.709 <-> BT.2020 matrices invert each other and keep white white; the
 * gamut mapping leaves sRGB colours alone and brings every other colour
 * into [0, 1]^3 with its luminance (where in [0, 1]) and its OkLCh hue,
 * among them the spectral colours at every 5 nm, which clipping each
 * channel would shift in luminance and hue.
 */
#include "cscene.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "image/colourspace.h"
#include "spectral/spectrum.h"

static double hue_deg(const double rgb[3], double *chroma)
{
	double lab[3];
	cspace_srgb_to_oklab(rgb, lab);
	*chroma = hypot(lab[1], lab[2]);
	return atan2(lab[2], lab[1]) * 180 / CS_PI;
}

static double hue_diff(double a, double b)
{
	return fabs(fmod(a - b + 540, 360) - 180);
}

/* The linear sRGB of a spectral line at lambda, scaled to luminance y. */
static void spectral_colour(double lambda_nm, double y, double rgb[3])
{
	cs_real xyz[3], c[3];
	spec_cie_xyz(lambda_nm, xyz);
	spec_xyz_to_rgb(xyz, c);
	double lum = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
	for (int i = 0; i < 3; i++)
		rgb[i] = c[i] * y / lum;
}

static void t_oklab_round_trip(void **state)
{
	(void)state;
	double white[3] = { 1, 1, 1 }, lab[3], back[3];
	cspace_srgb_to_oklab(white, lab);
	assert_true(fabs(lab[0] - 1) < 1e-4 && hypot(lab[1], lab[2]) < 1e-4);
	for (int i = 0; i < 1000; i++) {
		double c[3] = { (i % 10) / 9.0 - 0.2, (i / 10 % 10) / 9.0,
				(i / 100) / 9.0 + 0.1 };
		cspace_srgb_to_oklab(c, lab);
		cspace_oklab_to_srgb(lab, back);
		for (int k = 0; k < 3; k++)
			assert_true(fabs(back[k] - c[k]) < 1e-6);
	}
}

static void t_rec2020_round_trip(void **state)
{
	(void)state;
	double white[3] = { 1, 1, 1 }, w[3], red[3] = { 1, 0, 0 }, r[3], back[3];
	cspace_709_to_2020(white, w);
	for (int k = 0; k < 3; k++)
		assert_true(fabs(w[k] - 1) < 1e-12);
	/* BT.2087: sRGB red is (0.6274, 0.0691, 0.0164) in BT.2020 */
	cspace_709_to_2020(red, r);
	assert_true(fabs(r[0] - 0.6274) < 1e-4 && fabs(r[1] - 0.0691) < 1e-4 &&
		    fabs(r[2] - 0.0164) < 1e-4);
	cspace_2020_to_709(r, back);
	for (int k = 0; k < 3; k++)
		assert_true(fabs(back[k] - red[k]) < 1e-9);
}

/* Display P3 through XYZ (the derivation any other primaries take): white
 * stays white, and P3 red is sRGB (1.2249, -0.0421, -0.0196). */
static void t_other_primaries(void **state)
{
	(void)state;
	const struct cspace_chromaticities p3 = {
		0.680f, 0.320f, 0.265f, 0.690f, 0.150f, 0.060f, 0.3127f, 0.3290f
	};
	double m[3][3];
	assert_true(cspace_matrix_to_srgb(&p3, m));
	assert_false(cspace_matrix_to_srgb(&cspace_rec709, m));
	assert_true(cspace_matrix_to_srgb(&p3, m));
	for (int i = 0; i < 3; i++)
		assert_true(fabs(m[i][0] + m[i][1] + m[i][2] - 1) < 1e-6);
	assert_true(fabs(m[0][0] - 1.2249) < 1e-3 && fabs(m[1][0] + 0.0421) < 1e-3 &&
		    fabs(m[2][0] + 0.0196) < 1e-3);
}

static void t_inside_unchanged(void **state)
{
	(void)state;
	for (int i = 0; i < 1331; i++) {
		double c[3] = { (i % 11) / 10.0, (i / 11 % 11) / 10.0,
				(i / 121) / 10.0 };
		double m[3] = { c[0], c[1], c[2] };
		cspace_map_to_srgb(m);
		for (int k = 0; k < 3; k++)
			assert_true(m[k] == c[k]);
	}
}

/* Every 5 nm from 400 to 700 at luminances 0.05 .. 0.95: inside, the
 * same luminance to 1e-6, the same hue to 0.5 degrees. */
static void t_spectral_lines(void **state)
{
	(void)state;
	int outside = 0;
	for (double nm = 400; nm <= 700; nm += 5) {
		for (double y = 0.05; y < 1; y += 0.1) {
			double c[3], m[3], ch0, ch1;
			spectral_colour(nm, y, c);
			for (int k = 0; k < 3; k++)
				m[k] = c[k];
			cspace_map_to_srgb(m);
			for (int k = 0; k < 3; k++)
				assert_true(m[k] >= 0 && m[k] <= 1);
			assert_true(fabs(cspace_luminance(m) - y) < 1e-6);
			double h0 = hue_deg(c, &ch0), h1 = hue_deg(m, &ch1);
			if (ch1 > 1e-3)
				assert_true(hue_diff(h0, h1) < 0.5);
			assert_true(ch1 <= ch0 + 1e-9);
			outside += c[0] < 0 || c[1] < 0 || c[2] < 0 || c[0] > 1 ||
				   c[1] > 1 || c[2] > 1;
		}
	}
	/* the lines are outside sRGB, so the mapping did something */
	assert_true(outside > 500);
}

/* Clipping each channel, for comparison: it moves a 500 nm line's
 * luminance by more than 10 % and its hue by more than 5 degrees. */
static void t_clipping_would_fail(void **state)
{
	(void)state;
	double c[3], clip[3], ch;
	spectral_colour(500, 0.3, c);
	for (int k = 0; k < 3; k++)
		clip[k] = c[k] < 0 ? 0 : c[k] > 1 ? 1 : c[k];
	assert_true(fabs(cspace_luminance(clip) - 0.3) > 0.03);
	assert_true(hue_diff(hue_deg(c, &ch), hue_deg(clip, &ch)) > 5);
}

static void t_ends_of_the_range(void **state)
{
	(void)state;
	double bright[3] = { 3, 1.5, -0.2 }, dark[3] = { -0.3, 0.01, 0.02 };
	double nan[3] = { NAN, 0.5, 0.5 };
	cspace_map_to_srgb(bright);
	cspace_map_to_srgb(dark);
	cspace_map_to_srgb(nan);
	for (int k = 0; k < 3; k++) {
		assert_true(bright[k] == 1);
		assert_true(dark[k] == 0);
		assert_true(nan[k] == 0);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(t_oklab_round_trip),
		cmocka_unit_test(t_rec2020_round_trip),
		cmocka_unit_test(t_other_primaries),
		cmocka_unit_test(t_inside_unchanged),
		cmocka_unit_test(t_spectral_lines),
		cmocka_unit_test(t_clipping_would_fail),
		cmocka_unit_test(t_ends_of_the_range),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
