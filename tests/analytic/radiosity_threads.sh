# The radiosity cache gives the same bytes on one thread and on two and
# three: a tile sees the pretrace's finished passes and its own records,
# never another tile's of the same pass (render/radiosity.h), and the
# tiles' records join the cache in tile order.
. "$(dirname "$0")/common.bash"
scene=$here/radiosity_box.csc
for j in 1 2 3; do
	render "j$j.exr" "$scene" -W 72 -H 54 -j $j
done
for j in 2 3; do
	cmp -s "$TEST_TMP/j1.exr" "$TEST_TMP/j$j.exr" || {
		echo "radiosity: 1 and $j threads gave different images"
		"$IMGDIFF" "$TEST_TMP/j1.exr" "$TEST_TMP/j$j.exr"
		exit 1
	}
done
