# The radiosity cache honours POV-Ray's parameters, read off --stats: a
# room's gathers are a small part of its lookups; a tighter error_bound
# gathers more, and always_sample on more still (the final pass gathers
# where it found too little instead of making do); the pretrace runs from
# pretrace_start to pretrace_end halving its step (0.1 to 0.01 of 48 px:
# 4.8, 2.4, 1.2 and 1 px, as POV-Ray counts them).
. "$(dirname "$0")/lib.sh"
scene=$(dirname "$0")/../analytic/radiosity_box.csc
# stats NAME OPTIONS...: sets passes, lookups and gathers
stats() {
	local name=$1
	shift
	run -q --stats -W 48 -H 36 "$scene" -o "$TEST_TMP/$name.png" "$@"
	expect_status 0
	local line
	line=$(grep '^radiosity:' "$TEST_TMP/stdout" "$TEST_TMP/stderr" |
	       sed 's/^[^:]*://')
	[ -n "$line" ] || die "--stats says nothing of radiosity"
	passes=$(echo "$line" | sed -n 's/^radiosity: \([0-9]*\) pretrace.*/\1/p')
	lookups=$(echo "$line" | sed -n 's/.* \([0-9]*\) lookups.*/\1/p')
	gathers=$(echo "$line" | sed -n 's/.* \([0-9]*\) gathers in all.*/\1/p')
	echo "$name: $passes passes, $lookups lookups, $gathers gathers"
}
stats loose -D Bound=1
[ "$((gathers * 10))" -lt "$lookups" ] ||
	die "the cache is hardly used: $gathers gathers for $lookups lookups"
loose=$gathers
stats tight -D Bound=0.25
[ "$gathers" -gt "$((loose * 3 / 2))" ] ||
	die "error_bound 0.25 gathers $gathers times, 1 gathers $loose times"
stats always -D Bound=1 -D Always=1
[ "$gathers" -gt "$loose" ] ||
	die "always_sample on gathers $gathers times, off $loose times"
stats steps -D Start=0.1 -D End=0.01
[ "$passes" = 4 ] || die "pretrace 0.1 to 0.01 at 48 px ran $passes passes, not 4"
stats one -D Start=0.04 -D End=0.04
[ "$passes" = 1 ] || die "pretrace 0.04 to 0.04 ran $passes passes, not 1"
