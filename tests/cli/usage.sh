# --help and --version answer on stdout with status 0; misuse gives status 2
# and a pointer to --help.
. "$(dirname "$0")/lib.sh"
run --help;            expect_status 0; expect_stdout "usage: cscene [options] FILE"
run -h;                expect_status 0; expect_stdout "--output FILE"
run --version;         expect_status 0; expect_stdout "cscene "
run;                   expect_status 2; expect_stderr "cscene: error: no scene file given"
run a.csc b.csc;       expect_status 2; expect_stderr "only one scene file may be given"
run --no-such-option x.csc; expect_status 2; expect_stderr "Try 'cscene --help'"
run -W 0 x.csc;        expect_status 2; expect_stderr "--width expects a whole number from 1 to 65536, not '0'"
run -j many x.csc;     expect_status 2; expect_stderr "--threads expects a whole number"
run -D novalue x.csc;  expect_status 2; expect_stderr "-D expects NAME=VALUE, not 'novalue'"
run --clock abc x.csc; expect_status 2; expect_stderr "--clock expects a finite number, not 'abc'"
exit 0
