# man_params.sh can fail: a row the manual lacks, a keyword the schema
# lacks, and a block with no marked list are each reported.
. "$(dirname "$0")/lib.sh"
check=$(dirname "$0")/man_params.sh
man=$(dirname "$0")/../../man/cscene.5

# a finish row with no documentation
cat >"$TEST_TMP/extra_row" <<EOS
#!/bin/sh
"$CSCENE" "\$@" && printf 'finish\tsubsurface\tblock\t-\tReference:Finish#Subsurface Light Transport\n'
EOS
chmod +x "$TEST_TMP/extra_row"
mkdir "$TEST_TMP/a"
out=$(CSCENE=$TEST_TMP/extra_row TEST_TMP=$TEST_TMP/a sh "$check") &&
	{ echo "an undocumented row passed"; exit 1; }
echo "$out" | grep -q '^  finish subsurface$' || { echo "not reported: $out"; exit 1; }

# a keyword documented in the finish list that finish does not take
sed 's/^\.It Ic crand Ar f$/.It Ic crand Ar f , Ic subsurface/' "$man" >"$TEST_TMP/extra.5"
mkdir "$TEST_TMP/b"
out=$(MAN5=$TEST_TMP/extra.5 TEST_TMP=$TEST_TMP/b sh "$check") &&
	{ echo "a keyword no block takes passed"; exit 1; }
echo "$out" | grep -q '^  subsurface (in the list marked at line' ||
	{ echo "not reported: $out"; exit 1; }

# the marker of a block removed
grep -v '^\.\\" parameters: material$' "$man" >"$TEST_TMP/unmarked.5"
mkdir "$TEST_TMP/c"
out=$(MAN5=$TEST_TMP/unmarked.5 TEST_TMP=$TEST_TMP/c sh "$check") &&
	{ echo "an unmarked block passed"; exit 1; }
echo "$out" | grep -q '^  material$' || { echo "not reported: $out"; exit 1; }
exit 0
