# Fuzzer findings (tests/bugs): each NAME.csc, run through --check, must give
# exactly the exit status and stderr recorded in NAME.ok (first line
# "exit N", then the stderr; "exit N head K" compares only the first K
# lines, for messages whose notes depend on the build, such as how many
# macro frames fit in the stack budget under a sanitizer; "... args OPTS"
# adds cscene options, e.g. a lower --loop-limit to reach a limit sooner).  The scenes run from tests/bugs, so messages
# name them as NAME.csc, with the standard library off the include path.
. "$(dirname "$0")/lib.sh"
bugs=$(cd "$(dirname "$0")/../bugs" && pwd)
cd "$bugs" || exit 1
bad=0
for csc in *.csc; do
	[ -e "$csc" ] || continue
	ok=${csc%.csc}.ok
	read -ra args <<<"$(sed -n '1s/^exit .* args //p' "$ok")"
	CSCENE_PATH= timeout 20 "$CSCENE" --check "${args[@]}" "$csc" \
		>/dev/null 2>"$TEST_TMP/stderr"
	status=$?
	want=$(sed -n '1s/^exit \([0-9]*\).*/\1/p' "$ok")
	lines=$(sed -n '1s/^exit [0-9]* head \([0-9]*\).*/\1/p' "$ok")
	[ -n "$lines" ] && head -n "$lines" "$TEST_TMP/stderr" >"$TEST_TMP/head" \
		&& mv "$TEST_TMP/head" "$TEST_TMP/stderr"
	if [ "$status" != "$want" ]; then
		echo "$csc: exit status $status, expected $want"
		bad=1
	fi
	if ! sed 1d "$ok" | diff -u - "$TEST_TMP/stderr" >"$TEST_TMP/diff"; then
		echo "$csc: stderr differs from $ok"
		sed -n '1,20p' "$TEST_TMP/diff"
		bad=1
	fi
done
exit $bad
