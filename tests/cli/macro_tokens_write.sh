# shapes.inc's HF_Square with a file name writes its mesh2 through
# HFCreate_, a macro that works on tokens: its #if (WriteFile) opens a
# #write( whose items run directives (#while, #if) and which a later #if
# closes.  The file cscene writes must be POV-Ray 3.7's, byte for byte,
# and read back as the mesh it describes (its extents as POV-Ray prints them).
. "$(dirname "$0")/lib.sh"
command -v povray >/dev/null 2>&1 || exit 77
inc=/usr/share/povray-3.7/include
[ -e "$inc/shapes.inc" ] || exit 77
cat >"$TEST_TMP/write.pov" <<'POV'
#version 3.7;
#include "shapes.inc"
#declare F = function { x * x - z }
HF_Square(F, off, on, <3, 2>, on, "hf.inc", <-1, 0, -2>, <2, 1, 3>)
POV
(cd "$TEST_TMP" && povray +Iwrite.pov +W1 +H1 -D -GA +L"$inc" >povray.log 2>&1 &&
	mv hf.inc pov_hf.inc) || die "povray failed: $(tail -3 "$TEST_TMP/povray.log")"
cat >>"$TEST_TMP/write.pov" <<'POV'
#declare M = object { #include "hf.inc" }
#debug concat(vstr(3, min_extent(M), ", ", 0, 4), " / ", vstr(3, max_extent(M), ", ", 0, 4), "\n")
POV
(cd "$TEST_TMP" && "$CSCENE" --check -I "$inc" write.pov 2>stderr) ||
	die "cscene failed: $(head -5 "$TEST_TMP/stderr")"
cmp "$TEST_TMP/pov_hf.inc" "$TEST_TMP/hf.inc" || die "the written mesh2 differs from POV-Ray's"
grep -qx -- '-1.0000, -2.7500, -2.0000 / 2.0000, 6.0000, 3.0000' "$TEST_TMP/stderr" ||
	die "the mesh read back has other extents: $(cat "$TEST_TMP/stderr")"
