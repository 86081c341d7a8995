# A small ulimit -s does not crash cscene: the evaluation and the render run
# on threads whose stacks cscene sizes itself (src/cli/main.c,
# src/base/parallel.c), so the evaluator's own budgets (1000 AST levels,
# 4 MiB of macro frames) say when a scene nests too deep, at 256 KiB of
# stack as at 8 MiB.  Before, macro_deep_stack died of SIGSEGV at 2 MiB.
. "$(dirname "$0")/lib.sh"
bugs=$(cd "$(dirname "$0")/../bugs" && pwd)
cd "$TEST_TMP" || exit 1

( ulimit -s 256; "$CSCENE" --check "$bugs/macro_deep_stack.csc" ) >stdout 2>stderr
status=$?
expect_status 1
expect_stderr "macro calls use more than 4 MiB of stack in 'M'"

# 990 nested parentheses: within the depth limit, so they evaluate
awk 'BEGIN { s = "#declare A = "; for (i = 0; i < 990; i++) s = s "(";
	s = s "1"; for (i = 0; i < 990; i++) s = s ")"; print s ";";
	print "#if (A != 1) #error \"wrong\" #end" }' >parens.csc
( ulimit -s 256; "$CSCENE" --check parens.csc ) >stdout 2>stderr
status=$?
expect_status 0

# a render whose rays bounce 60 times between two mirrors, on two threads
cat >mirrors.csc <<'SCENE'
global_settings { max_trace_level 60 }
camera { location <0.3, 0.2, -0.5> look_at <0, 0, 1> }
light_source { <0, 0.5, 0> color rgb 1 }
plane { z, 1 pigment { rgb 0.5 } finish { reflection 0.95 } }
plane { z, -1 pigment { rgb 0.5 } finish { reflection 0.95 } }
sphere { 0, 0.2 pigment { rgb <1, 0.2, 0.1> } }
SCENE
( ulimit -s 256; "$CSCENE" -W 32 -H 24 -j 2 -o mirrors.png mirrors.csc ) >stdout 2>stderr
status=$?
expect_status 0
[ -s mirrors.png ] || die "no image written"
exit 0
