# The PNG of a dispersed spectrum (gamut_spectrum.csc: the prism's beam on
# a dark wall, outside sRGB almost everywhere) keeps the luminance of the
# linear render within 1 % wherever that is below 1, and the hue runs along
# it without a kink (a change of the hue's step between neighbouring
# columns) above 0.6 degrees.  Clipping each channel at zero, as cscene did
# before, is 13.9 % off in luminance and bends the hue by 0.95 degrees
# where red crosses zero; the gamut mapping measures 0.01 % and 0.34.
# Since six wavelengths draw the spectrum of 32 (issue 16.1) it is 30 %
# narrower and its hue turns faster per column: at 240 columns its own
# course kinks by 1.2 to 1.5 degrees (32 wavelengths, before too), so it
# is measured at 480, where the mapped spectrum's largest kink is 0.38.
. "$(dirname "$0")/lib.sh"
hueprofile=$(dirname "$IMGDIFF")/hueprofile
[ -x "$hueprofile" ] || { echo "no $hueprofile"; exit 77; }
scene=$(dirname "$0")/gamut_spectrum.csc
args=(-q -D quality=draft -W 480 -H 120 --no-aa "$scene")
run "${args[@]}" --exr-float -o "$TEST_TMP/spectrum.exr"
expect_status 0
run "${args[@]}" --png16 -o "$TEST_TMP/spectrum.png"
expect_status 0
"$hueprofile" --max-kink 0.6 --lum-tol 0.01 --max-reversals 0 0 479 0 119 \
	"$TEST_TMP/spectrum.png" "$TEST_TMP/spectrum.exr" ||
	die "the PNG's spectrum is not mapped into sRGB keeping hue and luminance"
exit 0
