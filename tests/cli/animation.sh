# POV-Ray's animation: +KFI1 +KFF3 writes anim1.png ... anim3.png, each
# frame evaluated anew with its clock (the images differ as the clock
# moves a sphere); names are zero-padded to the final frame's digits
# (pool09..pool11 of 24), as povray itself names them (compared when
# povray is installed); --dump-scene prints each frame, --export-pov
# writes one file a frame; a stop during a frame keeps the frames done and
# writes no part of the others.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
cat >scene.pov <<'SCENE'
camera { location <0, 0, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { <clock * 2 - 1, 0, 0>, 0.6 pigment { rgb <1, 0.5, 0.2> } }
plane { z, 1 pigment { rgb 0.5 } }
SCENE
run +W160 +H120 +KFI1 +KFF3 +Oanim.png scene.pov
expect_status 0
for f in 1 2 3; do [ -s anim$f.png ] || die "anim$f.png not written"; done
[ -e anim.png ] && die "anim.png written besides the frames"
cmp -s anim1.png anim2.png && die "frames 1 and 2 are the same image"
cmp -s anim2.png anim3.png && die "frames 2 and 3 are the same image"
# frame 2 is the still at its clock, 0.5
run -W 160 -H 120 --clock 0.5 -o still.png scene.pov; expect_status 0
cmp -s anim2.png still.png || die "frame 2 differs from the still at clock 0.5"

run +W8 +H6 +KFF24 +SF9 +EF11 +Opool.png scene.pov; expect_status 0
[ "$(ls pool*.png | tr '\n' ' ')" = "pool09.png pool10.png pool11.png " ] ||
	die "frames named $(ls pool*.png)"
run +W8 +H6 +KFI8 +KFF9 +KC +Ocyc scene.pov; expect_status 0
[ "$(ls cyc*.png | tr '\n' ' ')" = "cyc08.png cyc09.png " ] ||
	die "cyclic frames named $(ls cyc*.png)"

if command -v povray >/dev/null; then
	mkdir pov && cd pov || exit 1
	for args in "+KFI1 +KFF3 +Oanim.png" "+KFF24 +SF9 +EF11 +Opool.png" \
		    "+KFI8 +KFF9 +KC +Ocyc" "+KFI0 +KFF10 +SF9 +Os"; do
		rm -f ./*.png
		povray +W8 +H6 -D $args ../scene.pov >/dev/null 2>&1 ||
			die "povray $args failed"
		want=$(ls)
		rm -f ./*.png
		run +W8 +H6 $args ../scene.pov; expect_status 0
		[ "$(ls)" = "$want" ] || die "$args: cscene wrote $(ls), povray $want"
	done
	cd .. || exit 1
fi

run --dump-scene +KFI1 +KFF3 scene.pov; expect_status 0
[ "$(grep -c '^frame [123]$' "$TEST_TMP/stdout")" -eq 3 ] || die "--dump-scene lacks the frames"
expect_stdout "clock 0.5"
run +W8 +H6 +KFI1 +KFF2 --export-pov ex.pov scene.pov; expect_status 0
[ -s ex1.pov ] && [ -s ex2.pov ] || die "--export-pov did not write ex1.pov ex2.pov"
cmp -s ex1.pov ex2.pov && die "the exported frames are the same"
run --check -q +KFI1 +KFF2 scene.pov; expect_status 0
ls *.png | grep -q '^scene' && die "--check wrote an image"

# a stop during frame 2 of 3: frame 1 stays, nothing of 2 or 3
cat >slow.pov <<'SCENE'
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 area_light x, z, 8, 8 jitter }
#for (I, 0, 40) sphere { <mod(I, 7) - 3, 0, div(I, 7)>, 0.4 pigment { rgb 1 } finish { reflection 0.5 } } #end
sphere { <clock, 1, 0>, 0.3 pigment { rgb 1 } }
SCENE
"$CSCENE" -q +W8 +H6 +KFI1 +KFF3 +Oslow.png slow.pov 2>/dev/null || die "slow.pov fails"
rm -f slow*.png
# (a frame takes ~0.95 s on two idle cores: the stop comes at most 0.2 s
# into frame 2; at --samples 8 a frame took 0.24 s, and frame 2 was
# sometimes written before the stop came)
"$CSCENE" -q -j 2 +W200 +H150 --samples 32 +KFI1 +KFF3 +Oslow.png slow.pov 2>stderr &
pid=$!
i=0
while [ ! -e slow1.png ] && [ $i -lt 1200 ]; do sleep 0.05; i=$((i + 1)); done
sleep 0.1
kill -INT $pid
wait $pid
status=$?
[ $status -eq 2 ] || { cat stderr; die "stopped animation: status $status, expected 2"; }
grep -q "interrupted" stderr || { cat stderr; die "no 'interrupted' message"; }
[ -s slow1.png ] || die "frame 1 was lost"
[ -e slow2.png ] || [ -e slow3.png ] && die "a frame after the stop was written"
ls -a | grep -q '^\.slow' && die "a temporary was left behind"
exit 0
