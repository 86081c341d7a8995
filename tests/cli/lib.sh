# Shared by the CLI test scripts: run cscene, capture status/stdout/stderr.
# $CSCENE and $TEST_TMP come from tests/run.
run() {
	"$CSCENE" "$@" >"$TEST_TMP/stdout" 2>"$TEST_TMP/stderr"
	status=$?
}
die() {
	echo "$*"
	echo "--- stdout"; cat "$TEST_TMP/stdout"
	echo "--- stderr"; cat "$TEST_TMP/stderr"
	exit 1
}
expect_status() { [ "$status" -eq "$1" ] || die "exit status $status, expected $1"; }
expect_stderr() { grep -qF -- "$1" "$TEST_TMP/stderr" || die "stderr lacks '$1'"; }
expect_stdout() { grep -qF -- "$1" "$TEST_TMP/stdout" || die "stdout lacks '$1'"; }
# In the sanitizer pass (make test-asan sets TEST_SANITIZED=1; tests/README)
sanitized() { [ "${TEST_SANITIZED:-0}" = 1 ]; }
