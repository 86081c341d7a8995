# sphere_sweep, ovus and lemon as glass in the light pass: each spelt so
# that it is a ball of radius 1 (a linear sweep between two equal spheres
# at one place, an ovus whose top radius is 0, a lemon whose circle is
# centred on its axis) throws the caustic of the glass sphere, and the
# light pass keeps its energy.
. "$(dirname "$0")/lib.sh"
scene() {	# scene NAME OBJECT
	cat >"$TEST_TMP/$1.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1 photons { count 20000 } }
camera { location <0, 4, -5> look_at <0, -0.5, 0> angle 40 }
light_source { <1, 6, -1> color rgb 1 }
plane { y, -1.5 pigment { rgb 0.8 } }
$2 pigment { rgbf <1, 1, 1, 1> } interior { ior 1.5 } }
POV
	run -q --no-aa -j 1 -W 64 -H 48 --stats -o "$TEST_TMP/$1.png" \
		"$TEST_TMP/$1.pov"
	expect_status 0
	e=$(sed -n 's/.*(energy error \([^)]*\)).*/\1/p' "$TEST_TMP/stderr")
	awk -v e="$e" 'BEGIN { exit !(e != "" && e + 0 < 1e-6) }' ||
		die "$1: light pass energy error '$e'"
	c=$(sed -n 's/.*of it caustics \([^ ,]*\).*/\1/p' "$TEST_TMP/stderr")
	awk -v c="$c" 'BEGIN { exit !(c + 0 > 0.1) }' ||
		die "$1: caustic power '$c'"
}
scene sphere 'sphere { 0, 1'
scene sweep 'sphere_sweep { linear_spline 2, 0, 1, 0, 1'
scene ovus 'ovus { 1, 0'
scene lemon 'lemon { y, 0, -y, 0, 1'
for k in sweep ovus lemon; do
	"$IMGDIFF" --metric mae --tol 0.001 "$TEST_TMP/$k.png" \
		"$TEST_TMP/sphere.png" >"$TEST_TMP/diff" ||
		die "glass $k differs from the glass sphere: $(cat "$TEST_TMP/diff")"
	echo "$k: $(cat "$TEST_TMP/diff")"
done
exit 0
