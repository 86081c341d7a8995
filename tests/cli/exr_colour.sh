# OpenEXR output is scene-referred BT.2020 (--exr-primaries rec709: sRGB's
# own primaries) and says so in its chromaticities attribute: ImageMagick,
# reading the raw channels, sees sRGB red as BT.2087's (0.6274, 0.0691,
# 0.0164); exrheader (Debian's openexr), where installed, lists the
# primaries and the D65 white; the dispersed spectrum of gamut_spectrum.csc
# keeps its out-of-sRGB colours (R below -0.1, where a PNG must map them)
# and reads back the same from either file.
. "$(dirname "$0")/lib.sh"
aovcheck=$(dirname "$IMGDIFF")/aovcheck
[ -x "$aovcheck" ] || { echo "no $aovcheck"; exit 77; }
cd "$TEST_TMP" || exit 1
cat >red.csc <<'SCENE'
global_settings { ambient_light 1 assumed_gamma 1 }
camera { location <0, 0, -3> look_at 0 }
plane { z, 1 pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }
SCENE
raw() { convert "$1" -format '%[fx:u.r] %[fx:u.g] %[fx:u.b]' info:; }
near() {	# near "A B C" "X Y Z" TOL
	awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { split(a, x, " "); split(b, y, " ")
		for (i = 1; i <= 3; i++) if ((x[i] - y[i])^2 > t^2) exit 1 }'
}
for p in rec2020 rec709; do
	run -q -W 8 -H 8 --no-aa --exr-float --exr-primaries $p red.csc -o red-$p.exr
	expect_status 0
	got=$("$aovcheck" at red-$p.exr beauty 3 3)
	near "$got" "1 0 0" 1e-6 || die "$p: red reads back as $got"
done
if command -v convert >/dev/null; then
	got=$(raw red-rec2020.exr)
	near "$got" "0.6274 0.0691 0.0164" 2e-4 || die "red is $got in the BT.2020 file"
	got=$(raw red-rec709.exr)
	near "$got" "1 0 0" 2e-4 || die "red is $got in the BT.709 file"
fi
if command -v exrheader >/dev/null; then
	exrheader red-rec2020.exr >h2020 || die "exrheader cannot read it"
	grep -q "^chromaticities (type chromaticities)" h2020 || die "no chromaticities"
	for want in "red   (0.708 0.292)" "green (0.17 0.797)" "blue  (0.131 0.046)" \
		    "white (0.3127 0.329)"; do
		grep -qF "$want" h2020 || die "exrheader lacks '$want'"
	done
	exrheader red-rec709.exr | grep -qF "red   (0.64 0.33)" ||
		die "the BT.709 file does not say so"
fi
run --exr-primaries p3 red.csc -o x.exr
expect_status 2
expect_stderr "--exr-primaries expects rec2020 or rec709, not 'p3'"

scene=$(dirname "$0")/gamut_spectrum.csc
case $scene in /*) ;; *) scene=$OLDPWD/$scene ;; esac
for p in rec2020 rec709; do
	run -q -D quality=draft -W 120 -H 60 --no-aa --exr-float --exr-primaries $p \
		"$scene" -o spectrum-$p.exr
	expect_status 0
done
lo=$("$aovcheck" range spectrum-rec2020.exr beauty | cut -d' ' -f1)
awk -v v="$lo" 'BEGIN { exit !(v < -0.1) }' ||
	die "the spectrum has no colour outside sRGB in the file (lowest $lo)"
"$IMGDIFF" --metric maxabs --tol 1e-5 spectrum-rec2020.exr spectrum-rec709.exr ||
	die "the spectrum differs between the BT.2020 and the BT.709 file"
exit 0
