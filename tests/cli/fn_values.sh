#!/bin/sh
# User functions against POV-Ray 3.7, the oracle: the same script's #debug
# output from both programs must be equal, line for line.  The script
# exercises every operator and builtin of function bodies, functions
# calling functions, parameters by name, declared floats, pattern and
# pigment functions, and each internal function of functions.inc that
# cscene builds (its rows in src/scene/fn_internal.c) at three points.
. "$(dirname "$0")/lib.sh"
command -v povray >/dev/null 2>&1 || exit 77
INC=/usr/share/povray-3.7/include
[ -f "$INC/functions.inc" ] || exit 77
SRC=$PWD/src/scene/fn_internal.c
cd "$TEST_TMP" || exit 1

cat >ops.pov <<'POV'
#declare K = 3;
#declare F = function { x*x + y - z/2 }
#declare G = function(a, b) { select(a, b, -b) + max(a, b, 3) + min(b, a) }
#declare H = function { F(x, y, z) * 2 + (x < y) + (x = 1 & y > 0) + (x >= 2 | z != 3) + (y <= x) }
#declare L = function { pow(x, 2) + K + sin(pi/2) + mod(y, 3) + abs(-z) + floor(2.5) + ceil(x/3) + log(100) + ln(2) + exp(y/7) + sqrt(16) + int(-2.5) + div(y, 2) }
#declare T = function { cos(x) + tan(y/9) + atan2(x, y) + asin(z/9) + acos(x/4) + atan(y) + sinh(x/3) + cosh(z/5) + tanh(y) + asinh(x) + acosh(y) + atanh(z/2) + degrees(x) + radians(y) }
#declare N = function { u + v + (x - 2) - -y }
#declare S = function { select(x, 1, 2, 3) + select(x - 2, 10, 20, 30) }
#declare P = function { pattern { gradient x } }
#declare Q = function { pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } }
#declare R = function { P(x, y, z) + Q(x, y, z).red + Q(x, y, z).blue * 10 + Q(x, y, z).gray }
#debug concat(str(F(1, 2, 3), 0, 9), " ", str(G(-1, 4), 0, 9), " ", str(G(2, 4), 0, 9), " ", str(H(1, 2, 3), 0, 9), "\n")
#debug concat(str(L(2, 7, -1), 0, 9), " ", str(T(1.5, 2, -1), 0, 9), "\n")
#debug concat(str(N(3, 4, 5), 0, 9), " ", str(N(2, 4, 5), 0, 9), " ", str(S(0, 0, 0), 0, 9), " ", str(S(2, 0, 0), 0, 9), "\n")
#debug concat(str(P(0.25, 0, 0), 0, 9), " ", str(R(0.3, 0.5, 0), 0, 9), " ", vstr(5, Q(0, 0.5, 0), ",", 0, 6), "\n")
POV

# every internal function cscene builds, its parameters made up
awk '/internals\[\] = \{/ { on = 1 } on' "$SRC" |
	grep -o 'ROW(f_[a-z0-9_]*, [0-9]*' | sed 's/ROW(//; s/,//' |
	while read -r name n; do
		for p in "0.3,0.7,-0.4" "1.2,-0.5,0.9" "-0.8,0.25,0.6"; do
			args=$p
			i=3
			for v in 0.9 1.3 0.45 0.7 1.1 0.6 0.35 0.8 1.7 0.2; do
				[ "$i" -lt "$n" ] || break
				args="$args,$v"
				i=$((i + 1))
			done
			echo "#debug concat(\"$name \", str($name($args), 0, 9), \"\\n\")"
		done
	done >int.body
[ -s int.body ] || die "no internal function found in $SRC"
{ echo '#include "functions.inc"'; cat int.body; } >int.pov

for s in ops int; do
	povray -D +W1 +H1 +L"$INC" +I$s.pov -O- >/dev/null 2>povray.log
	# POV-Ray's #debug text comes on stderr among its own messages
	grep -E '^(f_[a-z0-9_]+ )?-?[0-9]' povray.log >$s.pov.out
	[ -s $s.pov.out ] || die "povray printed nothing for $s: $(tail -5 povray.log)"
	run --check -I "$INC" $s.pov
	expect_status 0
	grep -E '^(f_[a-z0-9_]+ )?-?[0-9]' "$TEST_TMP/stderr" >$s.out
	diff $s.pov.out $s.out >diff.txt || die "$s: differs from POV-Ray: $(cat diff.txt)"
done
echo "$(wc -l <int.pov) internal-function values and the operators equal POV-Ray's"
