# shellcheck shell=bash source-path=SCRIPTDIR
# The benchmark pipeline end to end in its tiny mode (bench/run --smoke):
# it exits 0, runs.tsv has its columns and a row per method with finite
# errors in range, the plots and the summary exist, and the metric tool
# finds no error between a reference and itself.  Timings are not checked.
. "$(dirname "$0")/lib.sh"
command -v gnuplot >/dev/null 2>&1 || exit 77
# bench/run builds its metric tool without sanitizers, so it cannot link
# against the sanitizer build's library: benchmarks are not for that build.
case $CSCENE in *build-asan/*) exit 77 ;; esac
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(dirname "$CSCENE")
out=$TEST_TMP/bench
"$root/bench/run" --smoke --build "$build" --out "$out" >"$TEST_TMP/stdout" 2>"$TEST_TMP/stderr"
status=$?
expect_status 0
runs=$out/runs.tsv
[ -s "$runs" ] || die "no runs.tsv"
head -n 1 "$runs" | tr '\t' '\n' >"$TEST_TMP/columns"
for c in scene method setting wall_s cpu_s peak_mb mrse psnr ssim mrse_caustic \
	psnr_caustic ssim_caustic caustic_frac; do
	grep -qx "$c" "$TEST_TMP/columns" || die "runs.tsv lacks the column $c"
done
methods="cscene cscene-fixed cscene-samples"
command -v povray >/dev/null 2>&1 && methods="$methods povray"
for m in $methods; do
	awk -F'\t' -v m="$m" 'NR > 1 && index($2, m) == 1 && $4 > 0 && $7 >= 0 &&
		$9 > 0 && $9 <= 1 && $13 > 0 { ok = 1 } END { exit !ok }' "$runs" ||
		die "runs.tsv has no good row of $m"
done
for f in lens.mrse.png lens.mrse.svg lens.mrse_caustic.png lens.mrse_caustic.svg; do
	[ -s "$out/plots/$f" ] || die "no plot $f"
done
[ "$(head -c 4 "$out/plots/lens.mrse.png" | od -An -c | tr -d ' ')" = '211PNG' ] ||
	die "lens.mrse.png is not a PNG"
grep -q '<svg' "$out/plots/lens.mrse.svg" || die "lens.mrse.svg is not SVG"
for h in '## References' '## Against POV-Ray' '## Scaling exponents'; do
	grep -qF "$h" "$out/summary.md" || die "summary.md lacks '$h'"
done
grep -q '^| triangles |' "$out/summary.md" || die "summary.md has no triangle exponent"
awk -F'\t' 'NR > 1 && $1 == "cscene" && $4 > 0 && $10 >= 0 { ok = 1 } END { exit !ok }' \
	"$out/converge.tsv" || die "converge.tsv has no good cscene row"
grep -qF '## Convergence on the ball lens' "$out/summary.md" || die "summary.md lacks the convergence sweep"
self=$("$build/bench/timeerr/errmetric" "$out/refs/lens.exr" "$out/refs/lens.exr" "$out/refs/lens.off.exr") ||
	die "errmetric failed"
# shellcheck disable=SC2086
set -- $self
[ "$1" = 0 ] && [ "$3" = 1 ] || die "the reference against itself: mrse $1, ssim $3"
exit 0
