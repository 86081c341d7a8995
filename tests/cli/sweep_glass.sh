# sphere_sweep, ovus and lemon as glass in the light pass: each spelt so
# that it is a ball of radius 1 (a b_spline sweep whose first piece starts
# at the ball and whose others stay inside it, a linear sweep from the
# ball to a sphere inside it, an ovus whose top radius is 0, a lemon whose
# circle is centred on its axis) throws the caustic of the glass sphere,
# and the light pass keeps its energy; the b_spline sweep also scaled by
# 1e-4 and 1e5 (every length times S), as tests/cli/stress_scale.sh does
# the sphere (measured: mae 0 at scale 1, mrse ~1e-11 scaled).
. "$(dirname "$0")/lib.sh"
cat >"$TEST_TMP/glass.pov" <<'POV'
#version 3.7;
#ifndef (S) #declare S = 1; #end
global_settings { assumed_gamma 1 photons { count 8000 } }
camera { location <0, 4, -5>*S look_at <0, -0.5, 0>*S angle 40 }
light_source { <1, 6, -1>*S color rgb 1 }
plane { y, -1.5*S pigment { checker rgb 0.8 rgb 0.5 scale S } }
#declare Glass = material { texture { pigment { rgbf <1, 1, 1, 1> } }
  interior { ior 1.5 } }
#switch (Kind)
#case (0) sphere { 0, S material { Glass } } #break
#case (1)
  sphere_sweep { b_spline 5, 0, 1, 0, 1, 0, 1, <0, 0.2, 0>, 0.6,
    <0.1, 0.1, 0>, 0.5 scale S material { Glass } } #break
#case (2)
  sphere_sweep { linear_spline 2, 0, 1, <0.1, 0.3, 0>, 0.5 scale S
    material { Glass } } #break
#case (3) ovus { 1, 0 scale S material { Glass } } #break
#case (4) lemon { y, 0, -y, 0, 1 scale S material { Glass } } #break
#end
POV
render() {	# render OUT KIND [S]
	run -q --no-aa -j 1 -W 64 -H 48 --stats -D Kind="$2" -D S="${3:-1}" \
		-o "$TEST_TMP/$1.exr" "$TEST_TMP/glass.pov"
	expect_status 0
	e=$(sed -n 's/.*(energy error \([^)]*\)).*/\1/p' "$TEST_TMP/stderr")
	awk -v e="$e" 'BEGIN { exit !(e != "" && e + 0 < 1e-6) }' ||
		die "$1: light pass energy error '$e'"
	# most of the power sent ends in the caustic
	p=$(sed -n 's/.*power sent \([^ ,]*\).*/\1/p' "$TEST_TMP/stderr")
	c=$(sed -n 's/.*of it caustics \([^ ,]*\).*/\1/p' "$TEST_TMP/stderr")
	awk -v c="$c" -v p="$p" 'BEGIN { exit !(p > 0 && c / p > 0.5) }' ||
		die "$1: caustic power '$c' of '$p' sent"
}
same() {	# same A B METRIC TOL
	"$IMGDIFF" --metric "$3" --tol "$4" "$TEST_TMP/$1.exr" \
		"$TEST_TMP/$2.exr" >"$TEST_TMP/diff" ||
		die "glass $1 differs from the glass $2: $(cat "$TEST_TMP/diff")"
	echo "$1: $(cat "$TEST_TMP/diff")"
}
render sphere 0
k=1
for name in b_spline linear ovus lemon; do
	render "$name" $k
	same "$name" sphere mrse 1e-9
	k=$((k + 1))
done
for s in 1e-4 1e5; do
	render "b_spline$s" 1 "$s"
	same "b_spline$s" sphere mrse 1e-6
done
exit 0
