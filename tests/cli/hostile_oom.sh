# Issue 18, out of memory: an allocation that fails anywhere in a small
# render (CSCENE_FAIL_ALLOC=K fails the K-th, src/base/alloc.c) ends the
# run with status 2 and a message, never an abort, a partial image or a
# temporary left behind; and an image too large for the address space
# (ulimit -v) is the same error.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
case $CSCENE in *build-asan/*) exit 77 ;; esac	# ASan has its own allocator limits
echo 'camera { location <0, 1, -3> look_at 0 } light_source { <2, 4, -3> rgb 1 } sphere { 0, 1 pigment { rgb 1 } }' >s.csc
failed=0
for k in $(seq 0 90); do
	CSCENE_FAIL_ALLOC=$k "$CSCENE" -q -j 1 -W 8 -H 6 --no-aa -o k.png s.csc 2>"$TEST_TMP/stderr"
	status=$?
	case $status in
	0) ;;
	2) expect_stderr "cscene: fatal: out of memory"
	   [ ! -e k.png ] || die "allocation $k failed: an image was written"
	   failed=$((failed + 1)) ;;
	*) die "allocation $k failed: status $status" ;;
	esac
	ls -a | grep -q '^\.k\.png\.' && die "allocation $k failed: a temporary was left behind"
	rm -f k.png
done
[ $failed -ge 20 ] || die "only $failed of the first 90 allocations are needed: the test proves little"

(ulimit -v 1000000; "$CSCENE" -q -W 16384 -H 16384 -o big.png s.csc) 2>"$TEST_TMP/stderr"
status=$?
expect_status 2; expect_stderr "out of memory"
[ ! -e big.png ] || die "big.png was written"
exit 0
