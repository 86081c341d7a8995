# tests/run itself: a pattern selects by the names the summary prints
# (unit/t_alloc), and a pattern that selects nothing fails instead of
# reporting "0 passed, 0 failed".
build=$(dirname "$CSCENE")
build=${build#"$PWD"/}
out=$TEST_TMP/out
tests/run --build "$build" --jobs 1 unit/t_alloc >"$out" 2>&1
status=$?
last=$(tail -n 1 "$out")
case $last in
[1-9]*" passed, 0 failed"*) ;;
*) echo "unit/t_alloc should select the alloc unit tests; got: $last (status $status)"; exit 1 ;;
esac
tests/run --build "$build" --jobs 1 no-test-has-this-name >"$out" 2>&1
status=$?
if [ $status -ne 1 ] || ! grep -q 'no test matches no-test-has-this-name' "$out"; then
	echo "a pattern that selects nothing should fail; status $status:"
	cat "$out"
	exit 1
fi
exit 0
