# SIGINT or SIGTERM during a render stops it cleanly: status 2, a message, and the
# image that was there before is left untouched (no partial file); in the
# light pass too, within a second or two.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
cat >slow.csc <<'SCENE'
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 area_light x, z, 8, 8 jitter }
#for (I, 0, 40) sphere { <mod(I, 7) - 3, 0, div(I, 7)>, 0.4 pigment { rgb 1 } finish { reflection 0.5 } } #end
plane { y, -0.5 pigment { checker } }
SCENE
echo "old image" >out.png
"$CSCENE" -W 800 -H 600 --samples 16 -o out.png slow.csc 2>stderr &
pid=$!
sleep 1
kill -TERM $pid
wait $pid
status=$?
[ $status -eq 2 ] || { cat stderr; echo "status $status, expected 2"; exit 1; }
grep -q "interrupted: no image written" stderr || { cat stderr; exit 1; }
[ "$(cat out.png)" = "old image" ] || { echo "out.png was changed"; exit 1; }
ls -a | grep -q '^\.out\.png\.' && { echo "a temporary was left behind"; exit 1; }

# a light pass of some 3e6 rays (a minute) under a lens
cat >lens.csc <<'SCENE'
global_settings { caustics { density 2e7 max_rays 1e9 } }
camera { location <0, 3, -4> look_at 0 }
light_source { <0, 6, 0> color rgb 1 }
sphere { <0, 2, 0>, 1 pigment { rgbf 1 } interior { ior 1.5 } }
plane { y, 0 pigment { rgb 1 } }
SCENE
"$CSCENE" -q -j 2 -W 64 -H 48 -o out.png lens.csc 2>stderr &
pid=$!
sleep 2
kill -INT $pid
start=$(date +%s)
wait $pid
status=$?
[ $status -eq 2 ] || { cat stderr; echo "light pass: status $status, expected 2"; exit 1; }
[ $(($(date +%s) - start)) -le 5 ] || { echo "light pass took over 5 s to stop"; exit 1; }
[ "$(cat out.png)" = "old image" ] || { echo "out.png was changed by the light pass run"; exit 1; }
exit 0
