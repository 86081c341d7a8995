# Issue 18, memory past its limit: S = concat(S, 86 characters) 3000 times
# kept every step's string in the scene arena (387 MB for a final string
# of 258 KB) and its temporaries' freed blocks beside it, so the real peak
# was 1.7 times --memory-limit.  A string a symbol no longer holds is now
# freed, and the limit counts the arenas' blocks, not what was handed out
# of them: the loop fits in 64 MiB of address space, and a scene that
# keeps what it makes stops at its --memory-limit with little beyond.
. "$(dirname "$0")/lib.sh"
# the sanitizers reserve terabytes of address space
case $CSCENE in *build-asan/*) exit 77 ;; esac
cd "$TEST_TMP" || exit 1
a86=$(printf '%086d' 0)
cat >grow.csc <<EOF2
#declare S = "x";
#for (I, 0, 2999) #declare S = concat(S, "$a86"); #end
#debug concat(str(strlen(S), 0, 0), "\n")
EOF2
(ulimit -v 65536; "$CSCENE" --check grow.csc) >stdout 2>stderr
status=$?
expect_status 0
expect_stderr "258001"

# the same steps outside a loop, and through a macro's local and argument
cat >steps.csc <<EOF2
#declare S = "x";
#macro Add(T) #local U = concat(T, "$a86"); #declare S = U; #end
EOF2
for i in $(seq 3000); do echo "Add(S)"; done >>steps.csc
echo '#debug concat(str(strlen(S), 0, 0), "\n")' >>steps.csc
(ulimit -v 65536; "$CSCENE" --check steps.csc) >stdout 2>stderr
status=$?
expect_status 0
expect_stderr "258001"

# kept strings: the limit stops it, and the peak stays near the limit
cat >keep.csc <<EOF2
#declare S = "x"; #declare A = array[3001];
#for (I, 0, 3000) #declare S = concat(S, "$a86"); #declare A[I] = S; #end
EOF2
(ulimit -v 131072; "$CSCENE" --check --memory-limit 64 keep.csc) >stdout 2>stderr
status=$?
expect_status 1
expect_stderr "keep.csc:2:19: error: evaluation needs more than 64 MiB of memory"
exit 0
