# Translation sweep (issues 3, 6): tests/stress/translate.csc, a closed
# glass mesh throwing a caustic on a checkered floor, moved as a whole by
# 1e3 and 1e5 must render the image it renders at the origin, caustic
# included.  Tolerance mrse 1e-6 and maxabs 5e-3 (measured at 1e5: mrse
# 5e-8, maxabs 4.5e-4; with the mesh's corners in world-space floats it
# was mrse 0.013, maxabs 0.59); the caustic alone is mrse 0.7 against the
# image without it, so the comparison covers it.
. "$(dirname "$0")/../stress/lib.bash"
size=(-W 64 -H 48 --no-aa)
render zero.exr translate.csc "${size[@]}"
render none.exr translate.csc "${size[@]}" -D NoCaustics=1
"$IMGDIFF" --metric mrse --tol 0.1 "$TEST_TMP/none.exr" "$TEST_TMP/zero.exr" >/dev/null 2>&1 &&
	fail "the caustic is missing from translate.csc: the test would prove nothing"
render far3.exr translate.csc "${size[@]}" -D TX=1e3 -D TY=-1e3 -D TZ=1e3
render far5.exr translate.csc "${size[@]}" -D TX=1e5 -D TY=1e5 -D TZ=-1e5
for f in far3.exr far5.exr; do
	same "$f" zero.exr mrse 1e-6
	same "$f" zero.exr maxabs 5e-3
done
exit 0
