# Issue 18, more hostile input: full and read-only file systems, closed
# and full standard output, concurrent exports, symbolic link loops in the
# include path, empty CSCENE_PATH entries, 10^5 includes, few file
# descriptors, a closed stderr and a foreign locale.  The ones that failed
# before: an OpenEXR write whose header found the disk full hung for ever
# (OpenEXRCore's error handler deadlocked on its own lock, and TERM could
# not end it), and a dump or --help to /dev/full or a closed stdout
# exited 0 with nothing written.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
echo 'camera { location <0, 1, -3> look_at 0 } light_source { <2, 4, -3> rgb 1 } sphere { 0, 1 pigment { rgb 1 } }' >s.csc
no_temps() { ! ls -a "$1" | grep -q '^\..*\.[A-Za-z0-9]\{6\}$' || die "a temporary was left in $1"; }

# standard output full or closed: an I/O error
for args in "--dump-scene s.csc" "--help"; do
	"$CSCENE" $args >/dev/full 2>stderr; status=$?
	expect_status 2; expect_stderr "cannot write standard output: No space left on device"
done
"$CSCENE" --dump-scene s.csc >&- 2>stderr; status=$?
expect_status 2; expect_stderr "cannot write standard output"
run --export-pov /dev/full s.csc
expect_status 2; expect_stderr "No space left on device"

# a full and a read-only file system (root can mount a small tmpfs)
if mkdir mnt && mount -t tmpfs -o size=8k tmpfs mnt 2>/dev/null; then
	head -c 100000 /dev/zero >mnt/fill 2>/dev/null
	status=0
	timeout -s KILL 20 "$CSCENE" -q -W 8 -H 8 -o mnt/i.exr s.csc 2>stderr || status=$?
	expect_status 2; expect_stderr "cannot write 'mnt/i.exr': No space left on device"
	run -q -W 8 -H 8 -o mnt/i.png s.csc
	expect_status 2; expect_stderr "No space left on device"
	rm mnt/fill; echo old >mnt/e.pov
	for i in $(seq 300); do echo "sphere { <$i, 0, 0>, 1 }"; done >big.csc
	cat s.csc >>big.csc
	run --export-pov mnt/e.pov big.csc
	expect_status 2; expect_stderr "No space left on device"
	[ "$(cat mnt/e.pov)" = old ] || die "a failed export changed the old file"
	no_temps mnt
	umount mnt && mount -t tmpfs -o ro tmpfs mnt
	run --export-pov mnt/e.pov s.csc
	expect_status 2; expect_stderr "Read-only file system"
	run -q -W 8 -H 8 -o mnt/e.png s.csc
	expect_status 2; expect_stderr "Read-only file system"
	umount mnt
fi

# four exports to one file at once: one whole export, no temporary
"$CSCENE" --export-pov one.pov s.csc 2>stderr || die "export failed"
for i in 1 2 3 4; do "$CSCENE" --export-pov same.pov s.csc 2>>stderr & done
wait
cmp -s one.pov same.pov || die "concurrent exports left a mixed file"
no_temps .

# a symbolic link loop in the include path, and empty path entries
mkdir loop && ln -s a loop/b && ln -s b loop/a
echo '#include "a"' >li.csc
run --check -I loop li.csc
expect_status 1; expect_stderr "cannot read include file 'a': Too many levels of symbolic links"
CSCENE_PATH=":$PWD/loop::" run --check li.csc
expect_status 1; expect_stderr "Too many levels of symbolic links"
echo '#declare N = N + 1;' >one.inc
echo '#declare N = 0; #include "one.inc" #debug str(N, 0, 0)' >e.csc
CSCENE_PATH="::" run --check e.csc
expect_status 0; expect_stderr "1"

# 10^4 includes of one small file with 64 file descriptors: an include
# that kept its file open would run out after ~60 (10^5 cost 40 s under ASan
# and proved no more)
{ echo '#declare N = 0;'; for i in $(seq 10000); do echo '#include "one.inc"'; done
  echo '#debug concat(str(N, 0, 0), "\n")'; } >many.csc
(ulimit -n 64; "$CSCENE" --check many.csc) 2>"$TEST_TMP/stderr"; status=$?
expect_status 0; expect_stderr "10000"

# few file descriptors: a chain of 30 includes opens one at a time
for i in $(seq 30); do echo "#include \"c$((i + 1)).inc\"" >c$i.inc; done
echo 'sphere { 0, 1 }' >c31.inc
echo '#include "c1.inc"' >chain.csc
(ulimit -n 8; "$CSCENE" -q -W 8 -H 8 -o chain.png chain.csc) 2>stderr; status=$?
expect_status 0

# stderr closed: the image is still the image, the status still says
"$CSCENE" -q -W 8 -H 8 -o closed.png s.csc 2>&-; status=$?
expect_status 0
[ "$(head -c 4 closed.png | tail -c 3)" = PNG ] || die "closed.png is no PNG"
echo 'sphere { 0 }' >bad.csc
"$CSCENE" --check bad.csc 2>&-; status=$?
expect_status 1

# numbers do not follow the locale (cscene never calls setlocale)
"$CSCENE" --dump-scene -D R=1.5 s.csc >c.txt 2>stderr || die "dump failed"
LC_ALL=de_DE.UTF-8 LC_NUMERIC=de_DE.UTF-8 "$CSCENE" --dump-scene -D R=1.5 s.csc >de.txt 2>stderr
cmp -s c.txt de.txt || die "the locale changed the scene"

# a file read only through --allow-read is quoted by its token, never by
# its lines; the scene's own include still is by its line
mkdir secret scene
printf 'root:*:20228:0:99999:7:::\n' >secret/shadow
echo '#include "../secret/shadow"' >scene/s.csc
cd scene || exit 1	# the current directory may be read anyway
run --check --allow-read ../secret s.csc
cd .. || exit 1
expect_status 1; expect_stderr "    1 | ...:..."
grep -q 20228 stderr && die "the file's line was quoted"
printf 'root:*:20228:0\n' >scene/own.inc
echo '#include "own.inc"' >scene/o.csc
run --check scene/o.csc
expect_status 1; expect_stderr "    1 | root:*:20228:0"

# a directory or an empty file as the scene
run --check .
expect_status 2; expect_stderr "it is a directory"
: >empty.csc
run --check empty.csc
expect_status 0
exit 0
