# man/cscene.5 documents every parameter the evaluator accepts, and no
# other: the rows `cscene --list-parameters` prints (lang/schema.c) are
# compared with the manual's lists.  A list documents blocks when a
# comment line
#     .\" parameters: BLOCK [BLOCK ...]
# comes right before its .Bl.  Its items' keywords are the words after
# each Ic on an .It line, leaving out what is written in braces
# (.It Ic photons No { ... No }) and in nested lists, which document
# blocks of their own.  Every row of a block must be a keyword of a list
# naming that block, and every keyword of a list a row of one of the
# blocks it names; every block must be named.  Also run by 'make lint-man'.
cd "$(dirname "$0")/../.." || exit 1
cscene=${CSCENE:-$PWD/build/cscene}
man=${MAN5:-man/cscene.5}
if [ -n "${TEST_TMP:-}" ]; then
	tmp=$TEST_TMP
else
	tmp=$(mktemp -d) || exit 1
	trap 'rm -rf "$tmp"' EXIT
fi
"$cscene" --list-parameters >"$tmp/schema" || { echo "--list-parameters failed"; exit 1; }
[ -s "$tmp/schema" ] || { echo "--list-parameters printed nothing"; exit 1; }

# "LIST BLOCK WORD" for each keyword of each marked list and each block it
# names, and "LIST BLOCK" for each block a marker names (LIST: the line
# of the marker).
awk '
function is_macro(w) { return w ~ /^[A-Z][a-z][a-z]?$/ }
/^\.\\" parameters:/ {
	sub(/^\.\\" parameters:[ \t]*/, "")
	pending = $0
	list = FNR
	next
}
/^\.Bl/ {
	depth++
	if (pending != "") {
		marked[depth] = pending
		id[depth] = list
		n = split(pending, b, " ")
		for (i = 1; i <= n; i++)
			print list, b[i]
		pending = ""
	}
	next
}
/^\.El/ { delete marked[depth]; depth--; next }
/^\.It/ && (depth in marked) {
	n = split(marked[depth], blocks, " ")
	braces = 0
	in_ic = 0
	for (i = 2; i <= NF; i++) {
		w = $i
		if (w == "{") { braces++; continue }
		if (w == "}") { braces--; continue }
		if (is_macro(w)) { in_ic = (w == "Ic"); continue }
		if (!in_ic || braces > 0 || w ~ /^[,.;:()]$/)
			continue
		for (j = 1; j <= n; j++)
			print id[depth], blocks[j], w
	}
}
' "$man" | sort -u >"$tmp/man"

status=0
# each block of the schema is named by a marker
cut -f1 "$tmp/schema" | sort -u >"$tmp/blocks"
awk 'NF == 2 { print $2 }' "$tmp/man" | sort -u >"$tmp/man_blocks"
missing=$(comm -23 "$tmp/blocks" "$tmp/man_blocks")
if [ -n "$missing" ]; then
	echo "$man has no list marked for these blocks:"
	echo "$missing" | sed 's/^/  /'
	status=1
fi
unknown=$(comm -13 "$tmp/blocks" "$tmp/man_blocks")
if [ -n "$unknown" ]; then
	echo "$man marks lists for blocks the schema does not have:"
	echo "$unknown" | sed 's/^/  /'
	status=1
fi

# every row is documented in a list of its block
cut -f1,2 "$tmp/schema" | tr '\t' ' ' | sort -u >"$tmp/rows"
awk 'NF == 3 { print $2, $3 }' "$tmp/man" | sort -u >"$tmp/man_words"
undocumented=$(comm -23 "$tmp/rows" "$tmp/man_words")
if [ -n "$undocumented" ]; then
	echo "parameters that $man does not document (block, keyword):"
	echo "$undocumented" | sed 's/^/  /'
	status=1
fi

# every keyword of a list is a row of one of the list's blocks
awk 'NR == FNR { row[$1 " " $2] = 1; next }
     NF == 3 { k = $1 " " $3; seen[k] = 1; if (row[$2 " " $3]) ok[k] = 1 }
     END { for (k in seen) if (!ok[k]) { split(k, f, " ")
		print "  " f[2] " (in the list marked at line " f[1] ")" } }' \
	"$tmp/rows" "$tmp/man" | sort >"$tmp/extra"
if [ -s "$tmp/extra" ]; then
	echo "$man documents keywords that no block of its list accepts:"
	cat "$tmp/extra"
	status=1
fi
exit $status
