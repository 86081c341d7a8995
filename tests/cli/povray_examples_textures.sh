# shellcheck shell=bash source-path=SCRIPTDIR
# POV-Ray 3.7's own texture examples (Debian's povray-examples) render in
# cscene as in POV-Ray: each scene of MATCH is rendered by both at 80 x 60
# without anti-aliasing, in its own folder with POV-Ray's includes, and
# must be within a mean absolute difference of 0.03 per channel
# (imgdiff's mae).  The maps (pigment_map, normal_map, texture_map,
# slope_map, average, block patterns of textures, pigment_pattern) are
# what most of them hold up.  The scenes that do not match yet are in
# DIFFER (they read; their mae, measured at 80 x 60, is in the manual's
# COMPATIBILITY) and FAIL (they do not read yet) with the reason.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
examples=/usr/share/doc/povray/examples
includes=/usr/share/povray-3.7/include
[ -d "$examples/textures" ] && [ -d "$includes" ] || exit 77

# scenes that match (mae measured at 80 x 60 when written)
MATCH="
textures/pigments/interp.pov		0.002
textures/patterns/densfile.pov		0
textures/patterns/fractals1.pov		0.001
textures/patterns/spiral2.pov		0
textures/patterns/brick.pov		0
textures/patterns/fractals3.pov		0
textures/patterns/gradient.pov		0.002
textures/patterns/hexagon.pov		0.003
textures/patterns/leopard.pov		0.003
textures/patterns/mandel.pov		0.003
textures/patterns/marble.pov		0.003
textures/patterns/onion.pov		0.003
textures/patterns/quilted.pov		0.019
textures/patterns/radial.pov		0.003
textures/patterns/ripples.pov		0.003
textures/patterns/spiral1.pov		0.003
textures/patterns/spotted.pov		0.012
textures/patterns/wrinkles.pov		0.025
textures/pigments/dodec2.pov		0.010
textures/pigments/pigmap.pov		0.018
textures/pigments/spiral1a.pov		0.00004
textures/pigments/txtravg.pov		0.020
textures/pigments/txtrmap.pov		0.014
textures/pigments/checker2.pov		0.005
textures/pigments/skies/s_cloud1.pov	0.016
textures/interior_texture.pov		0.006
textures/pigments/irid.pov		0.024
advanced/infinitybox.pov		0.002
textures/normals/normavg.pov		0
textures/normals/normmap.pov		0.026
textures/normals/slopemap.pov		0
incdemo/woods/wood_1.pov		0.015
incdemo/woods/wood_5.pov		0.016
incdemo/woods/woods1.pov		0.029
incdemo/stones/benediti.pov		0.017
incdemo/stones/pinkmarb.pov		0.009
textures/patterns/slopemt_36.pov	0.026
textures/patterns/agate.pov		0
textures/patterns/bozo.pov		0
textures/patterns/bumps.pov		0
textures/patterns/dents.pov		0
textures/patterns/granite.pov		0
textures/patterns/pigment_pattern.pov	0.006
textures/pigments/filtfun.pov		0.001
textures/pigments/skies/stars.pov	0
textures/pigments/warp1.pov		0
textures/pigments/blkhole.pov		0
incdemo/texture1.pov			0.005
textures/noise_generator.pov		0
"

# scenes that render but differ, and why
DIFFER="
textures/patterns/crackle1.pov		crackle: cscene's cell points are not POV-Ray's
textures/patterns/crackle2.pov		crackle: cscene's cell points are not POV-Ray's
textures/patterns/crackle_solid.pov	crackle: cscene's cell points are not POV-Ray's
textures/patterns/quilt2.pov		quilted as a normal: POV-Ray's own quilted() normal is not cscene's
textures/pigments/crack1.pov		crackle: cscene's cell points are not POV-Ray's
textures/pigments/transmitfx.pov	text: glyph outlines
incdemo/woods/cedar.pov			no assumed_gamma: POV-Ray's gamma for old scenes
incdemo/stones/stones1.pov		layers lit by the top layer's finish (mae 0.032)
templates/Basic_Scenes/Squared_plane_XY_2D.pov	layers lit by the top layer's finish
advanced/diffract.pov			irid: a thin film's rings differ from POV-Ray's (mae 0.094)
textures/patterns/slopemt_37.pov	the slope bands' edges (mae 0.034)
textures/pigments/warp2.pov		the gamma macro's average of pigment functions (mae 0.056); wood and the repeat warps match to the pixel
"

# scenes cscene does not read yet: the feature they lack
FAIL="
textures/patterns/tiling.pov		tiling
textures/pigments/matmap.pov		material_map
"

# render NAME FILE: both programs, in the scene's folder; prints the mae
# or "failed: WHY" and returns 1 when either failed.
render() {
	local name=$1 file=$examples/$2 dir
	dir=$(dirname "$file")
	(cd "$dir" && povray +I"$(basename "$file")" +W80 +H60 -D -GA \
		+O"$TEST_TMP/$name.pov.png" >"$TEST_TMP/$name.povray.log" 2>&1) ||
		{ echo "povray failed"; return 1; }
	(cd "$dir" && "$CSCENE" -q --no-aa -W 80 -H 60 -I "$includes" \
		-o "$TEST_TMP/$name.png" "$(basename "$file")" \
		>/dev/null 2>"$TEST_TMP/$name.stderr") ||
		{ echo "cscene failed: $(grep -m 1 'error:' "$TEST_TMP/$name.stderr")"; return 1; }
	"$IMGDIFF" --metric mae "$TEST_TMP/$name.png" "$TEST_TMP/$name.pov.png" |
		sed -n 's/.*mae \([^ ]*\).*/\1/p'
}

# match FILE MEASURED: one line, "ok ..." or "FAIL ..."
match() {
	local file=$1 measured=$2 name mae
	name=$(basename "$file" .pov)
	mae=$(render "$name" "$file") || { echo "FAIL $file: $mae"; return; }
	if awk -v m="$mae" 'BEGIN { exit !(m <= 0.03) }'; then
		echo "ok   $file: mae $mae (was $measured)"
	else
		echo "FAIL $file: mae $mae > 0.03 (was $measured)"
	fi
}

# four scenes at a time: POV-Ray sleeps through most of its start-up
bad=0 i=0
while read -r file measured; do
	[ -n "$file" ] || continue
	match "$file" "$measured" >"$TEST_TMP/result.$i" &
	i=$((i + 1))
	[ $((i % 4)) -eq 0 ] && wait
done <<<"$MATCH"
wait
for ((k = 0; k < i; k++)); do
	cat "$TEST_TMP/result.$k"
	grep -q '^FAIL' "$TEST_TMP/result.$k" && bad=1
done

# (only read, to keep the test short)
while read -r file why; do
	[ -n "$file" ] || continue
	if (cd "$(dirname "$examples/$file")" && "$CSCENE" --check -I "$includes" \
		"$(basename "$file")" >/dev/null 2>&1); then
		echo "differs $file: $why"
	else
		echo "FAIL $file: no longer reads (listed as differing: $why)"
		bad=1
	fi
done <<<"$DIFFER"

# a listed failure that reads now belongs in MATCH or DIFFER
while read -r file why; do
	[ -n "$file" ] || continue
	if (cd "$(dirname "$examples/$file")" && "$CSCENE" --check -I "$includes" \
		"$(basename "$file")" >/dev/null 2>&1); then
		echo "FAIL $file: reads now (listed as lacking $why); move it"
		bad=1
	else
		echo "lacks $file: $why"
	fi
done <<<"$FAIL"
exit $bad
