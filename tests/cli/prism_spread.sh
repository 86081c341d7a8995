# A narrow white beam through a 60 degree prism (prism_spread.csc, issue
# 16.1): the spectrum the light pass draws from the default six traced
# wavelengths must be the one 32 draw: its luminance spread along the wall
# (the second moment of the columns' luminance, and the width holding the
# middle 90 % of it) within 5 % of the 32-wavelength one, its luminance
# centroid within 1 px, and in the PNG the hue running one way along it
# with no step between neighbouring columns above 3 times the median step.
# Before the splats swept each stratum's parts between the wavelengths'
# hits, a gaussian widened across the gap to the next wavelength spread
# six wavelengths' spectrum 40 % wider (sd 11.9 px against 8.5; now 8.57
# against 8.50, centroid 0.27 px off, steps 2.4 times the median).
. "$(dirname "$0")/lib.sh"
tools=$(dirname "$IMGDIFF")
[ -x "$tools/hueprofile" ] && [ -x "$tools/pixdump" ] ||
	{ echo "no $tools/hueprofile or pixdump"; exit 77; }
scene=$(dirname "$0")/prism_spread.csc
density=2e7
sanitized && density=5e6
args=(-q -D quality=draft -D Density=$density -W 240 -H 60 --no-aa "$scene")
for n in 6 32; do
	run "${args[@]}" -D Samples=$n --exr-float -o "$TEST_TMP/s$n.exr"
	expect_status 0
done
run "${args[@]}" -D Samples=6 --png16 -o "$TEST_TMP/s6.png"
expect_status 0
# centroid, second-moment sd and 90 % width of the columns' luminance
spread() {
	"$tools/pixdump" "$1" | awk '
	{ col[$1] += 0.2126 * $3 + 0.7152 * $4 + 0.0722 * $5; if ($1 > w) w = $1 }
	END {
		for (x = 0; x <= w; x++) { s += col[x]; m += col[x] * (x + 0.5) }
		c = m / s
		for (x = 0; x <= w; x++) v += col[x] * (x + 0.5 - c) ^ 2
		lo = hi = -1
		for (x = 0; x <= w; x++) {
			p = a; a += col[x]
			if (lo < 0 && a >= 0.05 * s) lo = x + (0.05 * s - p) / col[x]
			if (hi < 0 && a >= 0.95 * s) hi = x + (0.95 * s - p) / col[x]
		}
		printf "%.4f %.4f %.4f\n", c, sqrt(v / s), hi - lo
	}'
}
read -r c6 sd6 w6 <<<"$(spread "$TEST_TMP/s6.exr")"
read -r c32 sd32 w32 <<<"$(spread "$TEST_TMP/s32.exr")"
echo "6 wavelengths: centroid $c6 sd $sd6 w90 $w6; 32: $c32 $sd32 $w32"
awk -v c6="$c6" -v c32="$c32" -v s6="$sd6" -v s32="$sd32" -v w6="$w6" -v w32="$w32" '
function abs(x) { return x < 0 ? -x : x }
BEGIN { exit !(s32 > 3 && abs(c6 - c32) <= 1 && abs(s6 / s32 - 1) <= 0.05 &&
	       abs(w6 / w32 - 1) <= 0.05) }' ||
	die "six wavelengths' spectrum is not the 32 wavelengths' one"
hue=$("$tools/hueprofile" --max-reversals 0 0 239 0 59 "$TEST_TMP/s6.png" \
	"$TEST_TMP/s6.exr") || die "the spectrum's hue turns back: $hue"
echo "$hue"
echo "$hue" | awk '{
	for (i = 1; i < NF; i++) {
		if ($i == "step") big = $(i + 1) + 0
		if ($i == "median") med = $(i + 1) + 0
	}
	exit !(med > 0 && big <= 3 * med) }' ||
	die "a step of the spectrum's hue is above 3 times the median"
exit 0
