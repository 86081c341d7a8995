# Shared by the stdlib scene tests (tests/cli/stdlib_*.sh at draft quality,
# tests/heavy/stdlib_*.sh at high quality; sourced, not run by itself):
# render a stdlib scene from a folder that does not hold it (so the include
# path must find it), check the image for NaN and Inf, and check from its
# pixels that the scene shows its effect.  Boxes are given as fractions of
# the picture, so the checks hold at any size.  Skips (77) while cscene is
# not built, or without ImageMagick's convert to read the pixels.
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
[ -x "$CSCENE" ] || { echo "no $CSCENE"; exit 77; }
command -v convert >/dev/null || { echo "no ImageMagick convert"; exit 77; }
cd "$TEST_TMP" || exit 1

# render_scene QUALITY W H OUT.exr ARGS... SCENE: a preset at a size, in
# sRGB's primaries: ImageMagick reads an EXR's channels as they are,
# without its chromaticities, and the checks below take them for sRGB.
render_scene() {
	local quality=$1 w=$2 h=$3 out=$4 aa=()
	shift 4
	[ "$quality" = draft ] && aa=(--no-aa)
	run -q -D quality="$quality" -W "$w" -H "$h" "${aa[@]}" -o "$out" --exr-float \
		--exr-primaries rec709 "$@"
	expect_status 0
	"$IMGDIFF" --check-finite "$out" || die "NaN or Inf in $out"
}

# pixels IMAGE: one line "u v r g b" per pixel, u and v the pixel's place
# as fractions of the width and height (v down), colours linear, clipped
# to [0, 1].
pixels() {
	convert "$1" -depth 16 txt:- | awk -F'[,:() ]+' '
		NR == 1 { split($0, f, /[:,]/); w = f[2]; h = f[3]; next }
		{ print ($1 + 0.5) / w, ($2 + 0.5) / h, $3 / 65535, $4 / 65535, $5 / 65535 }'
}

# luminance IMAGE U0 U1 V0 V1: the sorted luminances of the pixels in the
# box [U0, U1) x [V0, V1), one a line.
luminance() {
	pixels "$1" | awk -v u0="$2" -v u1="$3" -v v0="$4" -v v1="$5" '
		$1 >= u0 && $1 < u1 && $2 >= v0 && $2 < v1 {
			print 0.2126 * $3 + 0.7152 * $4 + 0.0722 * $5 }' | sort -g
}

# percentile P: the P-th percentile of sorted numbers on stdin.
percentile() {
	awk -v p="$1" '{ v[NR] = $1 }
		END { i = int(NR * p / 100) + 1; if (i > NR) i = NR; print v[i] }'
}

# saturated IMAGE V1: "u hue" for each strongly saturated pixel (value at
# least 0.1, saturation at least 0.5) above the fraction V1 of the height.
saturated() {
	pixels "$1" | awk -v v1="$2" '$2 < v1 {
		mx = $3 > $4 ? ($3 > $5 ? $3 : $5) : ($4 > $5 ? $4 : $5)
		mn = $3 < $4 ? ($3 < $5 ? $3 : $5) : ($4 < $5 ? $4 : $5)
		if (mx < 0.1 || (mx - mn) / mx < 0.5) next
		if (mx == $3) h = (360 + 60 * ($4 - $5) / (mx - mn)) % 360
		else if (mx == $4) h = 120 + 60 * ($5 - $3) / (mx - mn)
		else h = 240 + 60 * ($3 - $4) / (mx - mn)
		print $1, h }'
}

# The number of pixels of IMAGE.
npixels() { convert "$1" -format '%[fx:w*h]' info:; }

# check_spectrum IMAGE: the prism's spectrum on the wall (the top 5/12 of
# the picture) runs red, green, blue from left to right (red is deviated
# least); each band needs 1 pixel in 8000.
check_spectrum() {
	saturated "$1" 0.4167 | awk -v need="$(($(npixels "$1") / 8000))" '
		{ b = $2 < 40 || $2 >= 330 ? "red" : $2 >= 90 && $2 < 180 ? "green" : \
		      $2 >= 200 && $2 < 300 ? "blue" : ""
		  if (b != "") { n[b]++; x[b] += $1 } }
		END {
			for (b in n) printf "%s: %d pixels, mean u %.3f\n", b, n[b], x[b] / n[b]
			if (n["red"] < need || n["green"] < need || n["blue"] < need) {
				print "the wall lacks a red, a green or a blue part"; exit 1 }
			if (!(x["red"] / n["red"] < x["green"] / n["green"] &&
			      x["green"] / n["green"] < x["blue"] / n["blue"])) {
				print "the hues are not in spectral order"; exit 1 }
		}' || die "no spectrum from red to blue on the wall"
}

# check_contrast IMAGE U0 U1 V0 V1 WHAT: the brightest 5% of the box are
# at least 1.6 times its median, as a caustic network makes them.
check_contrast() {
	luminance "$1" "$2" "$3" "$4" "$5" >"$TEST_TMP/box"
	local p50 p95
	p50=$(percentile 50 <"$TEST_TMP/box") p95=$(percentile 95 <"$TEST_TMP/box")
	echo "$6 luminance: median $p50, 95th percentile $p95"
	awk -v a="$p95" -v b="$p50" 'BEGIN { exit !(b > 0 && a >= 1.6 * b) }' ||
		die "no caustic network on the $6 (95th percentile $p95, median $p50)"
}

# check_sky IMAGE: from under the water, Snell's window shows the sky: at
# least 5% of the top 7/24 of the picture is sky blue.
check_sky() {
	local sky
	sky=$(pixels "$1" | awk '$2 < 0.2917 { n++; if ($5 > 1.6 * $3 && $5 > 0.3) s++ }
		END { printf "%.3f", s / n }')
	echo "sky-blue share of the top rows: $sky"
	awk -v s="$sky" 'BEGIN { exit !(s >= 0.05) }' ||
		die "no sky seen through the surface from below (share $sky)"
}

# check_fire IMAGE: the diamond's fire: in the top 60% of the picture, 1
# pixel in 800 strongly saturated, spread over three of the six hue
# sextants at least.
check_fire() {
	saturated "$1" 0.6 | awk -v need="$(($(npixels "$1") / 800))" '
		{ n++; sextant[int($2 / 60)]++ }
		END {
			for (s = 0; s < 6; s++) if (sextant[s] >= need / 10) hues++
			printf "%d saturated pixels over %d hue sextants\n", n, hues
			exit !(n >= need && hues >= 3)
		}' || die "the diamond shows no fire"
}

# check_focus IMAGE: the glasses focus light on the table (the lower half
# of the picture): 0.2% of it is over 1.4 times its median.
check_focus() {
	luminance "$1" 0 1 0.5 1 >"$TEST_TMP/table"
	local p50 share
	p50=$(percentile 50 <"$TEST_TMP/table")
	share=$(awk -v m="$p50" '$1 > 1.4 * m { n++ } END { printf "%.4f", n / NR }' "$TEST_TMP/table")
	echo "table luminance: median $p50; share over 1.4 times it: $share"
	awk -v s="$share" 'BEGIN { exit !(s >= 0.002) }' ||
		die "no focused light on the table (share $share)"
}

# check_colourful IMAGE PERCENT ARGS...: at least PERCENT of the pixels
# are clearly coloured (tests/tools/colourful: HSV saturation over 0.3,
# value over 0.25, as shown); ARGS go to the tool (a box, --layer...).
check_colourful() {
	local img=$1 need=$2 tool
	shift 2
	tool=$(dirname "$IMGDIFF")/colourful
	[ -x "$tool" ] || die "no $tool"
	"$tool" --min "$need" "$@" "$img" || die "under $need % clearly coloured pixels in $img"
}

# check_fan IMAGE SPAN: the prism's spectrum, in the caustics layer of an
# EXR rendered with --aov caustics (without the glass's own fringes), left
# of the prism (the left 70 % of the picture), spreads over SPAN of the
# picture's width at least: from the wall's foot across the floor.
check_fan() {
	local tool
	tool=$(dirname "$IMGDIFF")/colourful
	[ -x "$tool" ] || die "no $tool"
	"$tool" --layer caustics --min-span "$2" "$1" 0 0.7 0 1 ||
		die "the spectrum spans under $2 of the width"
}

# check_tint IMAGE U0 U1 V0 V1 RATIO: the water absorbs red: in the box
# the mean blue is at least RATIO times the mean red (the tiles are
# white).
check_tint() {
	local ratio
	ratio=$(pixels "$1" | awk -v u0="$2" -v u1="$3" -v v0="$4" -v v1="$5" '
		$1 >= u0 && $1 < u1 && $2 >= v0 && $2 < v1 { r += $3; b += $5 }
		END { printf "%.3f", (r > 0 ? b / r : 0) }')
	echo "blue over red in the water: $ratio"
	awk -v a="$ratio" -v b="$6" 'BEGIN { exit !(a >= b) }' ||
		die "the water is not tinted (blue over red $ratio, want $6)"
}
