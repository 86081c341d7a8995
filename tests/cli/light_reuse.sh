# An animation's light pass is the previous frame's where nothing it reads
# changed (render/lp_reuse.h), and traced again where anything did: a
# light moved (even by 1e-9), a caster's glass, the camera (the pass
# adapts its rays and maps to the view).  Every frame is the same bytes as
# the frame rendered alone.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
# CHANGE is what the clock moves
scene() {
	cat <<SCENE
#declare Light = <2, 4, -3>;
#declare Eye = <0, 1, -4>;
#declare Ior = 1.5;
#declare Sky = 0.4;
$1
camera { location Eye look_at 0 }
light_source { Light color rgb 1 }
background { rgb Sky }
sphere { <0, 0.5, 0>, 0.5 pigment { rgbf 1 } interior { ior Ior } }
plane { y, 0 pigment { rgb 0.8 } }
global_settings { caustics { density 5e4 } }
SCENE
}
# check NAME REUSED CHANGE: frames 1..3 reuse the light pass REUSED times,
# and frame 3 is the frame alone
check() {
	scene "$3" >"$1.pov"
	run --stats -W 32 -H 24 +KFI1 +KFF3 +O"$1.png" "$1.pov"
	expect_status 0
	n=$(grep -c "the previous frame's maps" "$TEST_TMP/stderr")
	[ "$n" -eq "$2" ] || die "$1: light pass reused $n times, expected $2"
	run -W 32 -H 24 +KFI1 +KFF3 +SF3 +EF3 +O"$1-alone.png" "$1.pov"
	expect_status 0
	cmp -s "$1"3.png "$1"-alone3.png ||
		die "$1: frame 3 differs from the frame rendered alone"
}
check sky 2 '#declare Sky = 0.4 + 0.1 * clock;'
check light 0 '#declare Light = <2 + clock, 4, -3>;'
check nudge 0 '#declare Light = <2 + 1e-9 * clock, 4, -3>;'
check glass 0 '#declare Ior = 1.5 + 0.1 * clock;'
check camera 0 '#declare Eye = <clock, 1, -4>;'
cmp -s sky1.png sky2.png && die "the sky did not change the image"
exit 0
