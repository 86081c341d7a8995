# Issue 18, files: an output never replaces the scene it is made from; a
# symbolic link is followed (the file it names is replaced, the link
# stays) and a dangling one refused; a character device or a FIFO is
# written in place, never replaced by a regular file; a directory is
# refused; a FIFO as the scene or as an #include is refused at once.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
T=(timeout 20 "$CSCENE")
size=(-q -j 1 -W 8 -H 6 --no-aa)
echo 'camera { location <0, 1, -3> look_at 0 } sphere { 0, 1 pigment { rgb 1 } }' >s.csc
is_png() { [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = "211PNG" ]; }

# the scene as its own output: by default name, by -o, by a hard link
cp s.csc s.png
run "${size[@]}" s.png; expect_status 2
expect_stderr "the output 's.png' is the scene file 's.png'"
cmp -s s.csc s.png || die "cscene s.png replaced its scene"
run "${size[@]}" -o s.png s.png; expect_status 2
ln s.png hard.png
run "${size[@]}" -o hard.png s.png; expect_status 2
cmp -s s.csc s.png || die "-o hard.png replaced its scene"
cp s.csc s.pov
run --export-pov s.pov s.pov; expect_status 2
expect_stderr "the output 's.pov' is the scene file 's.pov'"
cmp -s s.csc s.pov || die "--export-pov s.pov s.pov replaced its scene"
run "${size[@]}" --export-pov same.png -o same.png s.csc; expect_status 2
expect_stderr "-o and --export-pov name the same file 'same.png'"

# a symbolic link is followed, and stays a link
echo old >real.png
ln -s real.png link.png
run "${size[@]}" -o link.png s.csc; expect_status 0
[ -L link.png ] || die "link.png is no longer a symbolic link"
is_png real.png || die "real.png was not written through the link"
ln -s missing.png dangling.png
run "${size[@]}" -o dangling.png s.csc; expect_status 2
expect_stderr "'dangling.png' is a symbolic link to a file that does not exist"
[ -L dangling.png ] && [ ! -e missing.png ] || die "dangling.png was replaced"
ls -a | grep -q '^\..*\.png\.' && die "a temporary was left behind"

# a directory is refused
mkdir d.png
run "${size[@]}" -o d.png s.csc; expect_status 2
expect_stderr "'d.png' is a directory"

# a FIFO is written in place; without a reader it is refused, not waited on
mkfifo fifo.png
cat fifo.png >got.png &
reader=$!
T=(timeout 20 "$CSCENE")
"${T[@]}" "${size[@]}" -o fifo.png s.csc 2>stderr || die "FIFO with a reader: status $?"
wait $reader
[ -p fifo.png ] || die "fifo.png is no longer a FIFO"
is_png got.png || die "the FIFO's reader got no PNG"
"${T[@]}" "${size[@]}" -o fifo.png s.csc 2>"$TEST_TMP/stderr"; status=$?
expect_status 2; expect_stderr "'fifo.png' is a FIFO that no process reads"
[ -p fifo.png ] || die "fifo.png is no longer a FIFO"

# /dev/stdout, a link to /proc/self/fd/1: a pipe is written in place
# (realpath cannot name it), a regular file through the link
"$CSCENE" --export-pov /dev/stdout s.csc | grep -q '^#version 3.7;' ||
	die "--export-pov /dev/stdout into a pipe wrote no scene"
"$CSCENE" --export-pov /dev/stdout s.csc >redirected.pov || die "--export-pov /dev/stdout >file: status $?"
grep -q '^#version 3.7;' redirected.pov || die "--export-pov /dev/stdout >file wrote no scene"
[ -L /dev/stdout ] || die "/dev/stdout is no longer a link"

# a FIFO as the scene or as an include: refused, not waited on
mkfifo f.csc f.inc
"${T[@]}" --check f.csc 2>"$TEST_TMP/stderr"; status=$?
expect_status 2; expect_stderr "cannot read 'f.csc': it is not a regular file"
echo '#include "f.inc"' >inc.csc
"${T[@]}" --check inc.csc 2>"$TEST_TMP/stderr"; status=$?
expect_status 1
expect_stderr "cannot read include file 'f.inc': it is not a regular file"

# devices (needs mknod, so root): written in place, never replaced
if mknod null.png c 1 3 2>/dev/null && mknod full.pov c 1 7; then
	run "${size[@]}" -o null.png s.csc; expect_status 0
	[ -c null.png ] || die "null.png is no longer a device"
	run --export-pov full.pov s.csc; expect_status 2
	expect_stderr "cannot write 'full.pov'"
	expect_stderr "No space left on device"
	[ -c full.pov ] || die "full.pov is no longer a device"
	# an EXR is written with seeks, which a device cannot take
	mknod null.exr c 1 3
	run "${size[@]}" -o null.exr s.csc; expect_status 2
	expect_stderr "OpenEXR is written with seeks, which a device or a FIFO cannot take"
	[ -c null.exr ] || die "null.exr is no longer a device"
fi
exit 0
