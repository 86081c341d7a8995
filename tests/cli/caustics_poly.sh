# A glass quadric sphere is a caster of the light pass like the glass
# sphere it equals: the same caustic energy, to the digits --stats prints.
. "$(dirname "$0")/lib.sh"
scene() {
	cat >"$TEST_TMP/$1.csc" <<CSC
global_settings { caustics { max_rays 3e4 } }
camera { location <0, 4, -5> look_at <0, 0, 0> }
light_source { <0, 6, 0> color rgb 1 spotlight point_at 0 radius 20 falloff 25 }
$2 material { texture { pigment { rgbf 1 } } interior { ior 1.5 } } }
plane { y, 0 pigment { rgb 1 } }
CSC
	(cd "$TEST_TMP" && "$CSCENE" -q -W 16 -H 12 --stats "$1.csc" -o "$1.png" \
		2>"$1.stats") || die "render of $1 failed"
	grep 'of it caustics' "$TEST_TMP/$1.stats" | sed 's/,.*//'
}
a=$(scene sphere 'sphere { <0, 1.2, 0>, 1')
b=$(scene quadric 'quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 translate y * 1.2')
echo "sphere: $a"
echo "quadric: $b"
[ -n "$a" ] || die "no caustic energy in --stats"
case $a in *" 0") die "the glass sphere threw no caustic" ;; esac
[ "$a" = "$b" ] || die "the quadric's caustic differs from the sphere's"
exit 0
