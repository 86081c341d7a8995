# Adaptive anti-aliasing traces each point of its sub-pixel grid once: a
# point on the edge of two pixels serves both (render.c).  At threshold 0
# every pixel splits, so a 16 x 16 image (one tile) at depth D traces
# exactly (16 * 2^(D-1) + 1)^2 camera rays: 1089 at depth 2, 4225 at 3,
# where tracing the edges once per pixel took 1569 and 5665 (POV-Ray 3.7's
# method 2 reports 289 pixels and 1280 or 5376 samples for the same).
. "$(dirname "$0")/lib.sh"
fail() { echo "$*"; exit 1; }
printf '%s\n' 'camera { location <0, 1, -3> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb 0 scale 0.05 } }' >"$TEST_TMP/aa.csc"
for want in 2:1089 3:4225; do
	d=${want%:*} n=${want#*:}
	got=$("$CSCENE" -q --stats -j 2 -W 16 -H 16 --aa-threshold 0 --aa-depth "$d" \
		-o "$TEST_TMP/aa.png" "$TEST_TMP/aa.csc" 2>&1 >/dev/null |
		sed -n 's/^rays: \([0-9]*\) camera.*/\1/p')
	[ "$got" = "$n" ] || fail "depth $d: $got camera rays, expected $n"
done
exit 0
