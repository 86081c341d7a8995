# A glass parametric torus is a caster of the light pass as the analytic
# torus is: the same caustic power (--stats, to the light pass's noise) and
# the same image.  Its chart (u along the ring) turns pu x pv into the
# tube, so this also checks that a closed parametric refracts outside in
# (before, its caustic was 6 % short and its far rim black).
. "$(dirname "$0")/lib.sh"
# the sanitizer pass traces a quarter of the rays, whose noise the
# plain pass's 3 % would not hold
rays=600 tol=0.03
sanitized && rays=150 tol=0.1
cat >"$TEST_TMP/gl.pov" <<POV
global_settings { caustics { max_rays $rays } }
camera { location <0, 4, -4> look_at 0 }
light_source { <1, 6, -1> rgb 1 }
plane { y, -1 pigment { rgb 1 } }
#ifdef (PAR)
parametric {
  function { (0.7 + 0.25 * cos(v)) * cos(u) }
  function { 0.25 * sin(v) }
  function { (0.7 + 0.25 * cos(v)) * sin(u) }
  <0, 0>, <2 * pi, 2 * pi>
  contained_by { box { <-1, -0.3, -1>, <1, 0.3, 1> } }
  accuracy 0.002
  pigment { rgbf 1 } interior { ior 1.5 } rotate <-30, 0, 0> }
#else
torus { 0.7, 0.25 pigment { rgbf 1 } interior { ior 1.5 } rotate <-30, 0, 0> }
#end
POV
caustic() {
	sed -n 's/.*of it caustics \([0-9.e+-]*\),.*/\1/p' "$TEST_TMP/stderr"
}
run --no-aa -W 16 -H 12 --stats -o "$TEST_TMP/t.png" "$TEST_TMP/gl.pov"
expect_status 0
torus=$(caustic)
run --no-aa -W 16 -H 12 --stats -D PAR=1 -o "$TEST_TMP/p.png" "$TEST_TMP/gl.pov"
expect_status 0
par=$(caustic)
[ -n "$torus" ] && [ -n "$par" ] || die "no caustics line"
echo "caustic power: torus $torus, parametric $par"
awk -v a="$torus" -v b="$par" -v t="$tol" \
	'BEGIN { d = (b - a) / a; exit !(d < t && d > -t) }' ||
	die "the caustic powers differ by more than $tol"
"$IMGDIFF" --metric mae --tol 0.002 "$TEST_TMP/t.png" "$TEST_TMP/p.png" ||
	die "the images differ"
exit 0
