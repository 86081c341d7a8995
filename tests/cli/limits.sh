# --loop-limit and --memory-limit bound the whole evaluation: the same
# script passes under the defaults and stops with the limit named, at the
# line that crossed it, under a lower one.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
cat >work.csc <<'SCENE'
#declare N = 0;
#for (I, 1, 300) #for (J, 1, 300) #declare N = N + 1; #end #end
SCENE
run --check work.csc; expect_status 0
run --check --loop-limit 50000 work.csc; expect_status 1
expect_stderr "work.csc:2:"
expect_stderr "evaluation stopped after 50000 loop iterations, macro calls and includes"

# 400 000 floats: some MiB, over a 1 MiB limit, well under the default
cat >memory.csc <<'SCENE'
#declare A = array[400000];
#declare A[0] = 1;
SCENE
run --check memory.csc; expect_status 0
run --check --memory-limit 1 memory.csc; expect_status 1
expect_stderr "memory.csc:1:"
expect_stderr "evaluation needs more than 1 MiB of memory (the limit; see --memory-limit)"
run --check --memory-limit 0 memory.csc; expect_status 2
expect_stderr "--memory-limit expects a whole number from 1 to"
exit 0
