# caustics { max_rays N } caps the light pass: the prism scene, which
# shoots some 9e4 rays at its draft density, shoots no more than 3e4 when
# told to (and not far fewer), and more again without the cap.  A budget
# below one ray per item-buffer pixel and wavefront (max_rays 100) gets
# that coarsest grid, fewer rays than the 3e4 cap: it used to be ignored,
# and the density's grid shot (a fuzz_render finding, issue 18).
. "$(dirname "$0")/lib.sh"
fail() { echo "$*"; exit 1; }
shot() {
	"$CSCENE" -q --stats -j 1 -W 32 -H 24 --no-aa -D quality=draft \
		-o "$TEST_TMP/mr.png" "$@" 2>&1 >/dev/null |
		sed -n 's/^  rays shot \([0-9]*\),.*/\1/p'
}
printf '#include "prism.csc"\nglobal_settings { caustics { max_rays 3e4 } }\n' \
	>"$TEST_TMP/capped.csc"
capped=$(shot "$TEST_TMP/capped.csc")
printf '#include "prism.csc"\nglobal_settings { caustics { max_rays 100 } }\n' \
	>"$TEST_TMP/tiny.csc"
tiny=$(shot "$TEST_TMP/tiny.csc")
free=$(shot prism.csc)
[ -n "$capped" ] && [ -n "$free" ] || fail "no 'rays shot' line in --stats"
[ "$capped" -le 30000 ] || fail "max_rays 3e4 shot $capped rays"
[ "$capped" -ge 7500 ] || fail "max_rays 3e4 shot only $capped rays"
[ "$free" -gt "$capped" ] || fail "uncapped shot $free, capped $capped"
[ -n "$tiny" ] && [ "$tiny" -lt "$capped" ] ||
	fail "max_rays 100 shot $tiny rays, max_rays 3e4 $capped"
exit 0
