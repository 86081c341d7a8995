# shellcheck shell=bash source-path=SCRIPTDIR
# #fopen, #write and #read through the binary: a scene writes a file in its
# directory (write, then append) and reads it back; the text written is
# POV-Ray 3.7's (%g floats, "<a,b,c> " vectors: compared with povray's own
# output of the same scene when povray is installed).  Writing outside the
# scene's and the current directory, and reading outside what a scene may
# read, are errors.
. "$(dirname "$0")/lib.sh"
cat >"$TEST_TMP/io.pov" <<'SCENE'
#fopen F "out.txt" write
#write (F, "a\n", 1.5, ",", 1/3, ",", <1, 2.5, 3>, "\n", 100000000, ",", -0.0000123, "\n")
#fclose F
#fopen F "out.txt" append
#write (F, "\"s\",", 3, "\n")
#fclose F
#fopen F "out.txt" read
#read (F, S)
SCENE
(cd "$TEST_TMP" && "$CSCENE" --check io.pov >stdout 2>stderr)
status=$?
# the file's first value is no float, vector or string: POV-Ray stops too
expect_status 1
expect_stderr "#read: a float, vector or string expected in the file"
printf 'a\n1.5,0.333333,<1,2.5,3> \n1e+08,-1.23e-05\n"s",3\n' >"$TEST_TMP/expected"
cmp -s "$TEST_TMP/out.txt" "$TEST_TMP/expected" || die "out.txt: $(cat "$TEST_TMP/out.txt")"
if command -v povray >/dev/null 2>&1; then
	mkdir "$TEST_TMP/pov"
	cp "$TEST_TMP/io.pov" "$TEST_TMP/pov/"
	(cd "$TEST_TMP/pov" && povray +Iio.pov +W8 +H6 -D -GA >log 2>&1)
	cmp -s "$TEST_TMP/pov/out.txt" "$TEST_TMP/out.txt" ||
		die "POV-Ray wrote $(cat "$TEST_TMP/pov/out.txt")"
fi
printf '#fopen F "../outside.txt" write\n' >"$TEST_TMP/w.pov"
(cd "$TEST_TMP" && "$CSCENE" --check w.pov >stdout 2>stderr)
status=$?
expect_status 1
expect_stderr "is outside the scene's directory and the current one"
[ ! -e "$TEST_TMP/../outside.txt" ] || die "wrote outside"
printf '#fopen F "/etc/hostname" read\n' >"$TEST_TMP/r.pov"
(cd "$TEST_TMP" && "$CSCENE" --check r.pov >stdout 2>stderr)
status=$?
expect_status 1
expect_stderr "is outside the directories a scene may read"
run --check --allow-read /etc "$TEST_TMP/r.pov"
expect_status 0
exit 0
