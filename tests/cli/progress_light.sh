# The light pass shows progress as the eye pass does (issue 18: the pool
# at high was silent for its first 6 s): with --progress (or a terminal)
# a "light pass" bar counts its blocks to 100 %; without, nothing.
. "$(dirname "$0")/lib.sh"
here=$(cd "$(dirname "$0")/../.." && pwd) || exit 1
cd "$TEST_TMP" || exit 1
run --progress -j 2 -W 48 -H 36 -D quality=draft -o pool.png "$here/stdlib/pool.csc"
expect_status 0
tr '\r' '\n' <stderr >bars
grep -q '^light pass \[=*\] 100%' bars || die "no light pass bar reaching 100 %"
grep -q '^render \[=*\] 100%' bars || die "no render bar"
# the light pass's bar comes before the render's
[ "$(grep -n '^light pass' bars | head -1 | cut -d: -f1)" -lt \
  "$(grep -n '^render' bars | head -1 | cut -d: -f1)" ] || die "bars out of order"
run -j 2 -W 48 -H 36 -D quality=draft -o pool.png "$here/stdlib/pool.csc"
expect_status 0
grep -q 'light pass \[' stderr && die "a bar without --progress on a pipe"
exit 0
