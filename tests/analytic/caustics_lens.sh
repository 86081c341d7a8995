# Issue 19: a ball lens at its paraxial focus (caustics_lens.csc) must
# converge.  Geometric optics with Fresnel gives the power within r =
# 0.25, 0.5, 1, 1.4 of the focus (times the direct irradiance; at 1.4 the
# lit ring outside the shadow adds pi (1.4^2 - 1)); encircled --edge 1,1
# adds what the pixels' averaging of the shadow's unit step at r = 1 puts
# inside the circles (+0.40 % at r = 1 here).  The rendered power, with
# the issue's 300 x 300 adaptive AA, must not grow away from them as the
# photon spacing S shrinks (each radius's |error| at S/2 at most 0.1
# percentage points above that at S) and must be within 0.5 % from S =
# 0.002 on; it is within 0.14 % at every point (0.08 % from 0.002 on).
# Before the maps were bounded by the pixels (viewgrid.h) the focus's
# texels outran the eye pass's samples: -0.73, -0.18, +1.93 % at r = 0.25
# for S = 0.008, 0.004, 0.002 (+11 % at 0.001).  The denser points
# (0.001, 0.0005) are bench/run's lens sweep (timeerr/converge).
. "$(dirname "$0")/common.bash"
encircled=$(dirname "$IMGDIFF")/encircled
want=1.7834,2.2239,2.4980,5.5772
spacings="0.008 0.004 0.002"
# the sanitizer build checks the binning's memory, not the convergence:
# one spacing (a minute and a half for all three on a loaded machine)
case $CSCENE in *build-asan/*) spacings=0.008 ;; esac
prev=
for s in $spacings; do
	render "lens$s.exr" "$here/caustics_lens.csc" -W 300 -H 300 -j 2 \
		-D Spacing=$s
	"$encircled" --span 3 --want $want --edge 1,1 --tol 1 "$TEST_TMP/lens$s.exr" \
		0.25 0.5 1 1.4 >"$TEST_TMP/lens$s.txt" || {
		echo "encircled failed on S = $s"; cat "$TEST_TMP/lens$s.txt"; exit 1; }
	errs=$(awk '{ e = $8; sub(/^\+/, "", e); printf "%s ", e }' "$TEST_TMP/lens$s.txt")
	echo "S = $s: errors (%) at r = .25 .5 1 1.4: $errs"
	awk -v s=$s -v errs="$errs" -v prev="$prev" 'BEGIN {
		n = split(errs, e, " "); split(prev, p, " "); bad = 0
		for (i = 1; i <= n; i++) {
			a = e[i] < 0 ? -e[i] : e[i]
			if (s <= 0.002 && a > 0.5) {
				printf "S = %s, radius %d: |error| %s %% > 0.5 %%\n", s, i, a; bad = 1 }
			if (prev != "") {
				b = p[i] < 0 ? -p[i] : p[i]
				if (a > b + 0.1) {
					printf "S = %s, radius %d: error rose from %s to %s %%\n", s, i, p[i], e[i]; bad = 1 }
			}
		}
		exit bad }' || exit 1
	prev=$errs
done
# the light pass traces and splats in batches of blocks (caustics.c):
# S = 0.002 has four, and one thread must give the bytes of two
case $CSCENE in *build-asan/*) exit 0 ;; esac
render lens1.exr "$here/caustics_lens.csc" -W 300 -H 300 -j 1 -D Spacing=0.002
cmp -s "$TEST_TMP/lens1.exr" "$TEST_TMP/lens0.002.exr" || {
	echo "1 and 2 threads gave different images at S = 0.002"
	"$IMGDIFF" "$TEST_TMP/lens1.exr" "$TEST_TMP/lens0.002.exr"
	exit 1
}
