#!/bin/sh
# make_corpus.sh: the seed corpus and the dictionary of the fuzz harnesses.
#
#   tests/fuzz/make_corpus.sh [OUT]	(OUT: build-fuzz by default)
#
# Seeds are the scenes of the test suite and the standard library, and
# POV-Ray 3.7's include files when the povray package is installed (the
# language's POV-Ray syntax), copied to OUT/seeds under names saying where
# they came from.  The dictionary,
# OUT/fuzz_eval.dict, holds every keyword of src/lang/keywords.def, the
# builtin names of src/lang/builtin.c, the directives and the punctuation,
# so it follows the language as it grows.
set -eu
cd "$(dirname "$0")/../.."
out=${1:-build-fuzz}
mkdir -p "$out/seeds"
for f in tests/parse/*.csc tests/eval/*.csc tests/errors/*.csc \
	 tests/render/*.csc tests/analytic/*.csc tests/bugs/*.csc scenes/*.csc \
	 stdlib/*.inc stdlib/*.csc /usr/share/povray-3.7/include/*.inc; do
	[ -e "$f" ] || continue
	cp "$f" "$out/seeds/$(echo "$f" | tr / _)"
done

dict=$out/fuzz_eval.dict
{
	echo '# keywords (src/lang/keywords.def)'
	sed -n 's/^KW([A-Z_0-9]*, \("[^"]*"\).*/\1/p' src/lang/keywords.def
	echo '# builtin constants and functions (src/lang/builtin.c)'
	grep -o '"[a-z_][a-z_0-9]*"' src/lang/builtin.c | sort -u
	echo '# directives'
	for d in declare local undef if ifdef ifndef elseif else end switch \
		 case range break while for macro include version default \
		 debug warning error fopen read write fclose render statistics; do
		echo "\"#$d \""
	done
	echo '# punctuation, comments, strings and numbers'
	for p in '{' '}' '(' ')' '[' ']' '<' '>' '<=' '>=' '!=' '=' ',' ';' \
		 '+' '-' '*' '/' '?' ':' '&' '|' '!' '.' '/*' '*/' '//' \
		 '\"' '\\\\' '\\u00e9' '1e308' '1e-308' '0.5' '-1' '1e9'; do
		printf '"%s"\n' "$p"
	done
} >"$dict"
echo "$(ls "$out/seeds" | wc -l) seeds in $out/seeds; $(grep -c '^"' "$dict") dictionary entries in $dict"
