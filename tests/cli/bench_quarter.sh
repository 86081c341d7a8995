# shellcheck shell=bash source-path=SCRIPTDIR
# bench/timeerr/summarize's quarter rule (issue 21) on a synthetic case: a
# reference judges a scene's runs only where its own error is at most a
# quarter of the smallest error it judges.  Scene "good" has the light
# tracer's reference (N/2 against N 0.001, its base's half against it
# 0.003: own 0.002) and runs down to mrse 0.01: the rule holds (0.2) and
# its ratios are printed.  Scene "bad" has cscene's own (S against 2S
# 0.0717, the pool's figure of issue 21) and the same runs: every ratio
# it would give is refused.  Over the caustic region "good" fails
# (own 0.004 + 0.01 / 3 against 0.02) while its image ratios stand.
. "$(dirname "$0")/lib.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$TEST_TMP" || exit 1
mkdir refs
conv7() { printf '%s\t30\t0.9\t%s\t20\t0.8\t0.1' "$1" "$2"; }	# MRSE MRSE_CAUSTIC
printf 'good\t1e6\t%s\t%s\t%s\t%s\t9\t%s\n' "$(conv7 0.004 0.008)" "$(conv7 0.001 0.004)" \
	"$(conv7 0.05 0.1)" "$(conv7 0.06 0.2)" "$(conv7 0.003 0.01)" >refs/good.ltconv
printf 'bad\t4\t%s\tno\t60\n' "$(conv7 0.0717 0.207)" >refs/bad.conv
row() {	# SCENE METHOD SETTING WALL MRSE MRSE_CAUSTIC
	printf '%s\t%s\t%s\t%s\t%s\t1\t%s\t30\t0.9\t%s\t20\t0.8\t0.1\t0.5\tno\t96\t72\t2\n' \
		"$1" "$2" "$3" "$4" "$4" "$5" "$6"
}
{
	echo "scene	method	setting	wall_s	cpu_s	peak_mb	mrse	psnr	ssim	mrse_caustic	psnr_caustic	ssim_caustic	caustic_frac	light_s	capped	width	height	threads"
	for s in good bad; do
		row "$s" cscene d1 2 0.02 0.05
		row "$s" cscene d4 8 0.01 0.02
		row "$s" cscene-fixed0.02 d1 2 0.03 0.06
		row "$s" povray low 3 0.04 0.08
	done
} >runs.tsv
echo "kind	x	wall_s	cpu_s	peak_mb	light_s	eye_s" >scaling.tsv
"$root/bench/timeerr/summarize" runs.tsv scaling.tsv refs test >summary.md 2>"$TEST_TMP/stderr" ||
	die "summarize failed"
line() { grep "^| $1 | $2 |" summary.md; }
# the rule's table
line good 'light tracer N/2 vs N' | grep -q '| 0.002 | 0.01 | 0.2 | yes | 0.00733 | 0.02 | 0.367 | no |' ||
	die "quarter table, good: $(line good 'light tracer N/2 vs N')"
line bad 'cscene S vs 2S' | grep -q '| 0.0717 | 0.01 | 7.17 | no | 0.207 | 0.02 | 10.3 | no |' ||
	die "quarter table, bad: $(line bad 'cscene S vs 2S')"
# against POV-Ray: good's image ratios stand, its caustic one and all of bad's are refused
line good low | grep -q '| 0.02 | 0.5 | 2 | 0.667 | 0.08 | refused |$' || die "povray, good: $(line good low)"
line bad low | grep -q '| refused | 2 | refused | 0.08 | refused |$' || die "povray, bad: $(line bad low)"
# fixed against adaptive kernel
line good 0.02 | grep -q '| x1 | 1.5 | refused |$' || die "kernel, good: $(line good 0.02)"
line bad 0.02 | grep -q '| x1 | refused | refused |$' || die "kernel, bad: $(line bad 0.02)"
exit 0
