# Issue 18, exit statuses and messages: -D of a keyword, or of a number
# that is not finite, is a usage error (2), as is an empty scene name; a scene that is no regular file, or larger than 2 GiB, says so, an unreadable scene or
# include says "Permission denied" (not "cannot find"); bvh_bench --help
# prints its usage instead of spinning on a grid of 0.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
echo 'sphere { 0, 1 }' >s.csc
run --check -D sphere=1 s.csc; expect_status 2
expect_stderr "-D sphere: not a name a scene can declare"
run --check -D 1x=1 s.csc; expect_status 2
for v in nan inf -inf 1e999; do
	run --check -D "A=$v" s.csc; expect_status 2
	expect_stderr "-D A: '$v' is not a finite number"
done
run --check -D A=1.5 s.csc; expect_status 0
run --check ""; expect_status 2; expect_stderr "the scene file name is empty"

run --check /dev/null; expect_status 2
expect_stderr "cannot read '/dev/null': it is not a regular file"
run --check . ; expect_status 2

# a scene over the 2 GiB a source may have: refused before it is read,
# as an I/O error (a sparse file: no disk is used)
truncate -s 3G huge.csc || exit 77
start=$(date +%s)
run --check huge.csc; expect_status 2
expect_stderr "cannot read 'huge.csc': it is larger than a scene may be (2 GiB)"
echo '#include "huge.csc"' >huge_inc.csc
run --check huge_inc.csc; expect_status 1
expect_stderr "cannot read include file 'huge.csc': File too large"
[ $(($(date +%s) - start)) -le 3 ] || die "the 3 GB scene was read"
rm -f huge.csc

# a loop of symbolic links is no missing file
ln -s loop2.csc loop1.csc; ln -s loop1.csc loop2.csc
run --check loop1.csc; expect_status 2
expect_stderr "cannot read 'loop1.csc': Too many levels of symbolic links"
echo '#include "loop1.csc"' >loop_inc.csc
run --check loop_inc.csc; expect_status 1
expect_stderr "cannot read include file 'loop1.csc': Too many levels of symbolic links"

# unreadable files: as root, read them as nobody, in a directory nobody
# may enter ($TEST_TMP's parents are private)
pub=$(mktemp -d) || exit 1
trap 'rm -rf "$pub"' EXIT
chmod 755 "$pub"
cd "$pub" || exit 1
echo 'sphere { 0, 1 }' >noread.csc
echo '#include "noread.csc"' >inc.csc
chmod 000 noread.csc
as_user=()
if [ "$(id -u)" -eq 0 ]; then
	command -v setpriv >/dev/null || exit 77
	as_user=(setpriv --reuid=nobody --regid=nogroup --clear-groups)
fi
"${as_user[@]}" "$CSCENE" --check noread.csc 2>"$TEST_TMP/stderr"; status=$?
expect_status 2; expect_stderr "cannot read 'noread.csc': Permission denied"
"${as_user[@]}" "$CSCENE" --check inc.csc 2>"$TEST_TMP/stderr"; status=$?
expect_status 1
expect_stderr "cannot read include file 'noread.csc': Permission denied"

bench=$(dirname "$CSCENE")/bench/bvh_bench
if [ -x "$bench" ]; then
	timeout 10 "$bench" --help >/dev/null 2>"$TEST_TMP/stderr"; status=$?
	expect_status 0; expect_stderr "usage: bvh_bench [grid]"
	timeout 10 "$bench" 0 >/dev/null 2>&1; status=$?
	expect_status 2
fi
exit 0
