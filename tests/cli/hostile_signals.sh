# Issue 18, signals: SIGINT, SIGTERM, SIGHUP, SIGALRM and SIGUSR1 stop every
# phase cleanly (status 2, no image, no temporary, the old image kept): the
# evaluation of a script that would run for hours within a second, and the
# write itself (the signal comes once the temporary exists).  A file size
# limit (SIGXFSZ) and a reader that goes away (SIGPIPE) are I/O errors,
# status 2, with nothing left behind.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
no_temp() { ls -a | grep -q '^\..*\.png\.' && die "$1: a temporary was left behind"; true; }
# stop PID SIG BOUND: sends SIG to the background job PID and waits for it
# (killed after BOUND seconds), setting status and ms, the time it took
stop() {
	local pid=$1 sig=$2 bound=$3 start watchdog
	kill -"$sig" "$pid"
	start=$(date +%s%N)
	(sleep "$bound"; kill -KILL "$pid" 2>/dev/null) >/dev/null 2>&1 &
	watchdog=$!
	wait "$pid"
	status=$?
	kill $watchdog 2>/dev/null
	ms=$((($(date +%s%N) - start) / 1000000))
}

# evaluation: a loop of 10^12 iterations, stopped within a second
echo '#declare I = 0; #while (1) #declare I = I + 1; #end' >forever.csc
for sig in INT TERM HUP ALRM USR1; do
	"$CSCENE" --check --loop-limit 1000000000000 forever.csc 2>"$TEST_TMP/stderr" &
	pid=$!
	sleep 1	# evaluating by then, even under a sanitizer on a loaded machine
	stop $pid $sig 5
	expect_status 2
	expect_stderr "forever.csc:1:"
	expect_stderr "evaluation interrupted"
	[ $ms -le 1000 ] || die "SIG$sig: the evaluation took $ms ms to stop"
done

# the write: a signal once the temporary exists keeps the image out
echo 'camera { location <0, 1, -3> look_at 0 } background { rgb 0.5 }' >bg.csc
for sig in TERM HUP ALRM USR1; do
	echo "old image" >out.png
	"$CSCENE" -q -j 2 -W 2000 -H 2000 --no-aa -o out.png bg.csc 2>"$TEST_TMP/stderr" &
	pid=$!
	for _ in $(seq 2000); do
		ls -a | grep -q '^\.out\.png\.' && break
		sleep 0.01
	done
	stop $pid $sig 30
	expect_status 2
	[ "$(cat out.png)" = "old image" ] || die "SIG$sig during the write: out.png was replaced"
	no_temp "SIG$sig during the write"
done

# heavy pixels: a 5000 x 5000 area light's penumbra is 25 M shadow rays in
# one pixel, and its grid was cleared at every shading point; TERM
# outlived the render by minutes.  It stops within seconds now (a second
# on an idle machine; the bound allows for a loaded one).
cat >area.csc <<'SCENE'
camera { location <0, 2, -5> look_at 0 }
light_source { <0, 5, 0> color rgb 1 area_light <4, 0, 0>, <0, 0, 4>, 5000, 5000 }
plane { y, -1 pigment { rgb 1 } }
sphere { 0, 1 pigment { rgb <1, 0, 0> } }
SCENE
"$CSCENE" -q -j 2 -W 64 -H 48 -o area.png area.csc 2>"$TEST_TMP/stderr" &
pid=$!
sleep 2
stop $pid TERM 60
expect_status 2
expect_stderr "interrupted: no image written"
[ $ms -le 5000 ] || die "SIGTERM in heavy pixels: the render took $ms ms to stop"
[ ! -e area.png ] || die "area.png was written"

# noise, so that a PNG of it is larger than ulimit -f or a pipe's buffer
cat >noise.csc <<'SCENE'
camera { location <0, 0, -3> look_at 0 }
plane { z, 1 pigment { granite scale 0.01 } finish { ambient 1 diffuse 0 } }
SCENE

# ulimit -f: EFBIG, not death by SIGXFSZ with the temporary left
(ulimit -f 1; "$CSCENE" -q -W 100 -H 100 --no-aa -o big.png noise.csc) 2>"$TEST_TMP/stderr"
status=$?
expect_status 2; expect_stderr "cannot write 'big.png': File too large"
[ ! -e big.png ] || die "big.png was written past ulimit -f"
no_temp "ulimit -f"

# a FIFO whose reader leaves after 10 bytes: EPIPE, not death by SIGPIPE
mkfifo fifo.png
head -c 10 fifo.png >/dev/null &
timeout 20 "$CSCENE" -q -W 300 -H 300 --no-aa -o fifo.png noise.csc 2>"$TEST_TMP/stderr"
status=$?
expect_status 2; expect_stderr "cannot write 'fifo.png': Broken pipe"
# SIGPIPE from outside is ignored: the render goes on to its image
"$CSCENE" -q -W 64 -H 48 --no-aa -o pipe.png bg.csc 2>"$TEST_TMP/stderr" &
pid=$!
sleep 0.2
kill -PIPE $pid
wait $pid
status=$?
expect_status 0
no_temp "SIGPIPE"
exit 0
