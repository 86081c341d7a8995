# Anti-aliasing options, checked on an edge whose coverage is known: an
# orthographic camera sees a white emitting box cover 0.6 of pixel column 4
# (x from 0 to 0.6 of [0, 1]) on black.  sRGB(0.5) = 188, sRGB(0.6) = 203.4.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
cat >edge.csc <<'SCENE'
camera { orthographic location <0, 0, -10> look_at <0, 0, 0>
         right x * 8 up y * 40 }
background { rgb 0 }
box { <-100, -100, 0>, <0.6, 100, 1> pigment { rgb 1 }
      finish { ambient 1 diffuse 0 } }
SCENE
# column STAT OPTIONS...: mean/minima/maxima of column 4, 0-255
column() {
	local stat=$1
	shift
	run -q -W 8 -H 40 -o edge.png "$@" edge.csc
	expect_status 0
	convert edge.png -crop 1x40+4+0 -colorspace gray \
		-format "%[fx:$stat*255]" info:
}
between() { awk -v v="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(v >= lo && v <= hi) }'; }

v=$(column mean --no-aa)
between "$v" 254.5 255 || die "--no-aa: centre samples are white, column is $v"
# unjittered 2x2 strata sample at 0.25 and 0.75: exactly half covered
v=$(column minima --samples 4 --no-jitter); w=$(column maxima --samples 4 --no-jitter)
between "$v" 187.5 188.5 && between "$w" 187.5 188.5 ||
	die "--samples 4 --no-jitter: column from $v to $w, not 188 everywhere"
# jittered strata: pixels differ; 256 of them converge on the coverage
v=$(column minima --samples 4); w=$(column maxima --samples 4)
awk -v a="$v" -v b="$w" 'BEGIN { exit !(b - a > 5) }' ||
	die "--samples 4: every pixel alike ($v..$w), so no jitter"
v=$(column minima --samples 256); w=$(column maxima --samples 256)
between "$v" 199 208 && between "$w" 199 208 ||
	die "--samples 256: column from $v to $w, not near 203.4"

# supersampled pixels: every one at threshold 0, only the edge column at
# the default, none at depth 1 (no level to split into)
supersampled() {
	run -q --stats -W 8 -H 40 -o edge.png "$@" edge.csc
	expect_status 0
	sed -n 's/.*adaptive AA (\([0-9]*\) pixels supersampled).*/\1/p' "$TEST_TMP/stderr"
}
[ "$(supersampled --aa-threshold 0)" = 320 ] || die "--aa-threshold 0 did not split every pixel"
[ "$(supersampled)" = 40 ] || die "default threshold did not split the edge column alone"
[ "$(supersampled --aa-depth 1)" = 0 ] || die "--aa-depth 1 still split pixels"

run --aa-depth 9 edge.csc; expect_status 2; expect_stderr "--aa-depth expects a whole number from 1 to 8, not '9'"
run --aa-threshold x edge.csc; expect_status 2; expect_stderr "--aa-threshold expects a number from 0 to 3, not 'x'"
exit 0
