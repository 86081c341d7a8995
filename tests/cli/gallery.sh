# Every example scene of scenes/ renders at draft quality, 160x120, without
# NaN or Inf, and shows the effect it is there for, checked from its pixels
# in a box given as fractions of the picture (u from the left, v from the
# top):
#   focus U0 U1 V0 V1 R       a caustic: in the box, which holds a shadow
#                             and the light focused into it, the 99th
#                             percentile of the luminance is at least R
#                             times the median
#   spectrum U0 U1 V0 V1      a spectrum: the box holds red, green and blue
#                             (saturated) pixels, in that order from left
#                             to right, each 1 pixel in 400 of the box
#   colours U0 U1 V0 V1 S     dispersion: 1 pixel in 200 of the box is
#                             saturated, over S of the six hue sextants
#   red U0 U1 V0 V1           a red caustic: 1 pixel in 20 of the box is
#                             saturated red
# Each threshold lies between the scene's own figure and the figure of the
# same scene with its light pass turned off (caustics { off }), where glass
# casts plain filtered shadows: e.g. crystal_ball 107 against 1.7, napkin_ring
# 2.9 against 1.2, sun_catcher 2% of the picture saturated against 0.15%.
# A scene of scenes/ without a line in the table below fails the test, so
# a new scene comes with its check.  $GALLERY_SCENES replaces scenes/ (a
# folder of the same scenes with caustics { off } must fail every check
# but gem_ring's colours, the fire that the eye pass alone makes).
scenes=${GALLERY_SCENES:-$(cd "$(dirname "$0")/../../scenes" && pwd)} || exit 1
. "$(dirname "$0")/stdlib_lib.bash"

checks='
aquarium        focus    0.1  0.9  0.55 0.75 2
burning_glass   focus    0.35 0.65 0.55 0.8  3
crystal_ball    focus    0.3  0.8  0.5  0.9  5
flower_vase     focus    0.45 0.75 0.85 1    2.5
gem_ring        focus    0.2  0.8  0.7  1    1.8
gem_ring        colours  0.3  0.7  0    0.25 3
glass_catalogue focus    0.2  0.8  0.55 0.72 2
glass_chess     focus    0.05 0.2  0.8  0.95 2.8
marbles         focus    0.15 0.4  0.7  0.95 3.5
marbles         focus    0.6  0.85 0.65 0.9  1.8
napkin_ring     focus    0.35 0.65 0.55 0.85 2
newton_prism    spectrum 0.05 0.45 0.3  0.5
perfume_bottle  focus    0.2  0.6  0.7  1    4
sun_catcher     colours  0    1    0    1    4
water_glass     focus    0.45 0.65 0.8  1    2
whisky_on_ice   focus    0.4  0.65 0.75 1    4
wine_glass      red      0.4  0.6  0.8  1
'

# inbox IMAGE U0 U1 V0 V1: "luminance hue" for each pixel of the box,
# sorted by luminance; the hue (degrees) is -1 unless the pixel is strongly
# saturated (value at least 0.1, saturation at least 0.5)
inbox() {
	pixels "$1" | awk -v u0="$2" -v u1="$3" -v v0="$4" -v v1="$5" '
		$1 >= u0 && $1 < u1 && $2 >= v0 && $2 < v1 {
			mx = $3 > $4 ? ($3 > $5 ? $3 : $5) : ($4 > $5 ? $4 : $5)
			mn = $3 < $4 ? ($3 < $5 ? $3 : $5) : ($4 < $5 ? $4 : $5)
			h = -1
			if (mx >= 0.1 && (mx - mn) / mx >= 0.5) {
				if (mx == $3) h = (360 + 60 * ($4 - $5) / (mx - mn)) % 360
				else if (mx == $4) h = 120 + 60 * ($5 - $3) / (mx - mn)
				else h = 240 + 60 * ($3 - $4) / (mx - mn)
			}
			print 0.2126 * $3 + 0.7152 * $4 + 0.0722 * $5, h, $1 }' | sort -g
}

# check NAME IMAGE KIND U0 U1 V0 V1 [ARG]: one line of the table; prints
# the figures, and returns 1 when the effect is missing
check() {
	local name=$1 image=$2 kind=$3
	inbox "$image" "$4" "$5" "$6" "$7" | awk -v name="$name" -v kind="$kind" -v arg="${8:-0}" '
		{ l[NR] = $1; if ($2 >= 0) { s++; sx[int($2 / 60)]++
			b = $2 < 40 || $2 >= 330 ? "red" : $2 >= 90 && $2 < 180 ? "green" : \
			    $2 >= 200 && $2 < 300 ? "blue" : ""
			if (b != "") { n[b]++; u[b] += $3 } } }
		END {
			if (kind == "focus") {
				p50 = l[int(NR * 0.5) + 1]; p99 = l[int(NR * 0.99) + 1]
				printf "%s: focus: median %.3f, 99th percentile %.3f (need %s times)\n", name, p50, p99, arg
				exit !(p99 > 0.05 && p99 >= arg * p50)
			}
			if (kind == "colours") {
				for (i = 0; i < 6; i++) if (sx[i] >= NR / 4000) k++
				printf "%s: colours: %d of %d pixels saturated, over %d hue sextants (need %d)\n", name, s, NR, k, arg
				exit !(s >= NR / 200 && k >= arg)
			}
			if (kind == "red") {
				printf "%s: red: %d of %d pixels saturated red\n", name, n["red"], NR
				exit !(n["red"] >= NR / 20)
			}
			if (kind == "spectrum") {
				for (b in n) printf "%s: spectrum: %s: %d pixels, mean u %.3f\n", name, b, n[b], u[b] / n[b]
				if (n["red"] < NR / 400 || n["green"] < NR / 400 || n["blue"] < NR / 400) exit 1
				exit !(u["red"] / n["red"] < u["green"] / n["green"] &&
				       u["green"] / n["green"] < u["blue"] / n["blue"])
			}
			print "unknown check " kind; exit 2
		}'
}

# The sanitizer pass (tests/README) renders each scene at 40x30 and checks
# only that it renders without NaN: memory errors show at any size, the
# effects need the plain build's pixels (at 160x120 the 15 scenes cost it
# 140 s under ASan).
size="160 120" effects=1
sanitized && size="40 30" effects=0

failed=0
for scene in "$scenes"/*.csc; do
	name=$(basename "$scene" .csc)
	lines=$(awk -v n="$name" '$1 == n' <<<"$checks")
	[ -n "$lines" ] || { echo "$name: no check in tests/cli/gallery.sh"; failed=1; continue; }
	# shellcheck disable=SC2086
	render_scene draft $size "$name.exr" -j 1 "$scene"
	[ $effects -eq 1 ] || continue
	while read -r _ kind u0 u1 v0 v1 arg; do
		check "$name" "$name.exr" "$kind" "$u0" "$u1" "$v0" "$v1" "$arg" ||
			{ echo "$name: the $kind check failed"; failed=1; }
	done <<<"$lines"
done
exit $failed
