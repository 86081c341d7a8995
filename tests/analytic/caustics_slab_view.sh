# Issue 22: the light pass shoots no denser than the image needs and only
# where the camera looks.  The slab of caustics_slab_view.csc asked for
# 3.7 M rays (the budget cut them) when the pass shot it uniformly; with
# the view's importance it must shoot fewer than 450 k, and the floor
# must still show the slab's transmission 0.923077 to 0.001 (mae 0.0006
# of 0.6 times it, over the pixels: they were within 1.3e-6 uniform).
# The camera sees the floor near and far: a grid as dense everywhere as
# the nearest floor asks shot 818 k rays and was flat to 1.7e-3 (maxabs);
# the grid whose columns and rows are each as dense as their own seen
# pixels ask (raygrid.h) shoots 319 k and must be flat to 1e-3, so no
# seam shows where its density changes.
. "$(dirname "$0")/common.bash"
flat want.exr 0.553846 0.553846 0.553846 -W 160 -H 120
render slab.exr "$here/caustics_slab_view.csc" -W 160 -H 120 -j 2 --stats
same slab.exr want.exr mae 0.0006
same slab.exr want.exr maxabs 0.001
rays=$(awk '/rays shot/ { sub(/,/, "", $3); print $3 }' "$TEST_TMP/slab.exr.err")
echo "rays shot: $rays"
[ -n "$rays" ] && [ "$rays" -gt 0 ] && [ "$rays" -lt 450000 ] || {
	echo "the slab took $rays rays, not fewer than 450 k"; exit 1; }
