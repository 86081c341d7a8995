# Issue 18, reading: after POV-Ray's I/O restrictions, a scene reads only
# under its own directory, the current one, the include path (-I,
# CSCENE_PATH, the stdlib) and --allow-read directories; realpath keeps
# "../" and symbolic links from leading out; file_exists() sees only what
# may be read.  #debug and #warning text loses its terminal escapes.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
mkdir -p scene inc elsewhere
echo '#declare Secret = 1;' >elsewhere/secret.inc
echo '#declare Mine = 1;' >scene/mine.inc
echo '#declare Lib = 1;' >inc/lib.inc
ln -s ../elsewhere/secret.inc scene/link.inc
outside="it is outside the scene's directory, the current one and the include path (see --allow-read)"

echo '#include "/etc/passwd"' >scene/passwd.csc
run --check scene/passwd.csc; expect_status 1
expect_stderr "passwd.csc:1:1: error: cannot read include file '/etc/passwd': $outside"
grep -q "root:" "$TEST_TMP/stderr" && die "/etc/passwd was quoted"
run --check --allow-read /etc scene/passwd.csc; expect_status 1
expect_stderr "/etc/passwd:1:"

cd scene || exit 1
for name in ../elsewhere/secret.inc link.inc "$TEST_TMP/elsewhere/secret.inc"; do
	echo "#include \"$name\"" >escape.csc
	run --check escape.csc; expect_status 1
	expect_stderr "cannot read include file '$name': $outside"
	run --check --allow-read ../elsewhere escape.csc; expect_status 0
done
# the scene's directory (from elsewhere too), the current one, -I
echo '#include "mine.inc" #include "lib.inc" #debug "ok\n"' >ok.csc
run --check -I ../inc ok.csc; expect_status 0; expect_stderr "ok"
cd .. || exit 1
run --check -I inc scene/ok.csc; expect_status 0; expect_stderr "ok"
CSCENE_PATH=$TEST_TMP/inc run --check scene/ok.csc; expect_status 0

cat >scene/exists.csc <<'SCENE'
#debug concat(str(file_exists("/etc/passwd"), 0, 0), " ",
	str(file_exists("mine.inc"), 0, 0), " ",
	str(file_exists("../elsewhere/secret.inc"), 0, 0), "\n")
SCENE
cd scene || exit 1
run --check exists.csc; expect_status 0; expect_stderr "0 1 0"
run --check --allow-read / exists.csc; expect_status 0; expect_stderr "1 1 1"
cd .. || exit 1

# terminal escapes: colour, a window title, clear screen, carriage return
printf '#debug "a\033[31mb\033]0;title\007c\033[2Jd\re\\n"\n#warning "w\033[1mx"\n' >esc.csc
run --check esc.csc; expect_status 0
grep -q "$(printf '\033')" "$TEST_TMP/stderr" && die "an escape reached the terminal"
grep -q "$(printf '\r')" "$TEST_TMP/stderr" && die "a carriage return reached the terminal"
expect_stderr "abcde"; expect_stderr "warning: wx"
exit 0
