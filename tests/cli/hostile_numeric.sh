# Issue 18, numbers: scenes that overflowed to infinity or NaN crashed the
# renderer (a write past the BVH traversal stack).  Now the evaluator
# refuses them at their place (tests/bugs/camera_*.csc hold the messages),
# a ray the float box tests cannot take misses everything instead of
# looping, --clock takes only finite numbers, and an EXR never holds an
# infinity (values past the channel's range are clamped to it).
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
size=(-q -j 1 -W 16 -H 12 --no-aa)
light='light_source { <0, 10, -10> rgb 1 }'
for cam in 'location <0, 2, -5> look_at 0 scale 1e39' \
	'location <0, 1e308 * 10, -5> look_at 0' \
	'location <0, val("inf") - val("inf"), -5> look_at 0'; do
	echo "camera { $cam } $light sphere { 0, 1 pigment { rgb 1 } }" >cam.csc
	run "${size[@]}" -o cam.png cam.csc
	expect_status 1; expect_stderr "cam.csc:1:"
	[ ! -e cam.png ] || die "camera { $cam }: an image was written"
done

# Boxes past float's range (a CSG's scales compose after the evaluator's
# check) and a reflection off a plane towards them: rendered, not crashed.
cat >far.csc <<SCENE
camera { location <0, 2, -5> look_at 0 }
$light
union { sphere { 0, 1 pigment { rgb 1 } scale 1e30 } scale 1e30 }
sphere { <0, 1e38, 0>, 1e37 pigment { rgb 1 } }
plane { y, -1 pigment { rgb 1 } finish { reflection 1 } }
SCENE
run "${size[@]}" -o far.png far.csc; expect_status 0

echo 'sphere { 0, 1 }' >s.csc
for c in nan inf -inf 1e999; do
	run --check --clock "$c" s.csc; expect_status 2
	expect_stderr "--clock expects a finite number, not '$c'"
done

# rgb 1e300 is finite in the scene, but past half's and float's range
cat >bright.csc <<SCENE
camera { location <0, 2, -5> look_at 0 }
light_source { <0, 10, -10> rgb 1e300 }
sphere { 0, 1 pigment { rgb 1 } }
SCENE
for fmt in "" --exr-float; do
	run "${size[@]}" $fmt -o bright.exr bright.csc; expect_status 0
	"$IMGDIFF" --check-finite bright.exr >/dev/null ||
		die "bright.exr $fmt holds an infinity"
done
# Far from the origin or very small, a surface's secondary rays start a
# visible distance off it (world_hit_origin's offset grows with the
# coordinates): shadows vanished without a word.  Now a warning names the
# object; at 1e6 and at scale 1e-8 all is well and nothing is said.
cat >far.csc <<'SCENE'
#declare P = <O, O, O>;
camera { location <0, 2, -5>*S + P look_at P }
light_source { <2, 5, -3>*S + P color rgb 1 }
plane { y, (-S + O) pigment { rgb 1 } }
sphere { P, S pigment { rgb <1, 0, 0> } finish { reflection 0.3 } }
SCENE
for v in "S=1 O=1e6" "S=1e-8 O=0"; do
	run "${size[@]}" -D ${v% *} -D ${v#* } -o far.png far.csc; expect_status 0
	grep -q warning "$TEST_TMP/stderr" && die "$v: a precision warning"
done
for v in "S=1 O=1e10" "S=1e-12 O=0"; do
	run "${size[@]}" -D ${v% *} -D ${v#* } -o far.png far.csc; expect_status 0
	expect_stderr "far.csc:5:1: warning: this object is"
	expect_stderr "its shadows and reflections lose precision"
done
exit 0
