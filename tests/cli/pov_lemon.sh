# lemon (POV-Ray 3.8's; POV-Ray 3.7 has none) against POV-Ray 3.7's
# isosurface of the same solid: the inner branch of a spindle torus,
# (sqrt(x^2 + z^2) - h)^2 + (y - v)^2 < inner^2, cut by the planes of its
# discs, h and v the circle's centre that lemon.c computes for these radii
# (POV-Ray's Compute_Lemon_Data); whole, and in a difference.  Then a
# lemon whose circle is centred on its axis, and the exports of both, in
# cscene against spheres and the originals.
. "$(dirname "$0")/lib.sh"
command -v povray >/dev/null 2>&1 || exit 77
head='#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.5, -4.5> look_at <0, 0, 0> angle 45 }
light_source { <3, 5, -4> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, -1.2 pigment { checker rgb 1 rgb 0.5 } }'
iso='isosurface {
    function { pow(sqrt(x * x + z * z) + 0.8655218632691255, 2) +
      pow(y - 0.05577609316345633, 2) - 2.25 }
    contained_by { box { <-0.7, -1, -0.7>, <0.7, 1, 0.7> } }
    accuracy 1e-6 max_gradient 4'
cat >"$TEST_TMP/iso.pov" <<POV
$head
$iso pigment { rgb <1, 0.9, 0.2> } rotate z * 40 translate x * -0.8 }
difference {
  $iso }
  box { <-1, 0.3, -1>, <0, 2, 0> }
  pigment { rgb <0.3, 1, 0.3> } rotate x * -20 translate x * 0.9
}
POV
cat >"$TEST_TMP/lemon.pov" <<POV
$head
lemon { <0, 1, 0>, 0.3, <0, -1, 0>, 0.2, 1.5
  pigment { rgb <1, 0.9, 0.2> } rotate z * 40 translate x * -0.8 }
difference {
  lemon { <0, 1, 0>, 0.3, <0, -1, 0>, 0.2, 1.5 }
  box { <-1, 0.3, -1>, <0, 2, 0> }
  pigment { rgb <0.3, 1, 0.3> } rotate x * -20 translate x * 0.9
}
POV
# the circle on the axis: a ball of radius 1 about the origin
cat >"$TEST_TMP/ball.pov" <<POV
$head
lemon { <0, 1, 0>, 0, <0, -1, 0>, 0, 1 pigment { rgb 1 } }
POV
cat >"$TEST_TMP/sphere.pov" <<POV
$head
sphere { 0, 1 pigment { rgb 1 } }
POV
(cd "$TEST_TMP" && povray +Iiso.pov +W64 +H48 -D -GA +Oiso.png \
	>povray.log 2>&1) || die "povray failed: $(tail -3 "$TEST_TMP/povray.log")"
check() {	# check A B TOL: cscene's renders of A.pov and B.pov agree
	for s in "$1" "$2"; do
		[ -f "$TEST_TMP/$s.png" ] && continue
		run -q --no-aa -j 1 -W 64 -H 48 -o "$TEST_TMP/$s.png" \
			"$TEST_TMP/$s.pov"
		expect_status 0
	done
	"$IMGDIFF" --metric mae --tol "$3" "$TEST_TMP/$1.png" \
		"$TEST_TMP/$2.png" >"$TEST_TMP/diff" ||
		die "$1 differs from $2: $(cat "$TEST_TMP/diff")"
	echo "$1 against $2: $(cat "$TEST_TMP/diff")"
}
check lemon iso 0.001
check ball sphere 0.0005
for s in lemon ball; do
	run -q -W 64 -H 48 --export-pov "$TEST_TMP/$s.back.pov" "$TEST_TMP/$s.pov"
	expect_status 0
	grep -q '^lemon {' "$TEST_TMP/$s.back.pov" || die "no lemon in $s's export"
	check "$s.back" "$s" 0
done
exit 0
