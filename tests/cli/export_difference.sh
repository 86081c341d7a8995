# shellcheck shell=bash source-path=SCRIPTDIR
# A glass difference exports so that POV-Ray sees its hole as air: POV-Ray
# copies a CSG's interior into every child, which would make the
# subtracted sphere glass too, so the interior is written once, on the
# first child (export_pov.c, "Interiors").  A thin glass shell before a
# checker wall then renders in POV-Ray as in cscene (mrse under 0.05; with
# the hole filled the wall is seen through a solid ball lens, mrse ~2);
# a union around the difference and a subtracted child with an interior
# of its own keep theirs.
. "$(dirname "$0")/export_lib.sh"
cat >"$TEST_TMP/shell.csc" <<'SCENE'
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 10 caustics { off } }
camera { location <0, 0, -4> look_at <0, 0, 0> angle 40 }
light_source { <-3, 4, -5> color rgb 1 }
plane { z, 3 pigment { checker rgb 1, rgb 0.1 scale 0.5 } finish { ambient 0.4 diffuse 0.6 } }
union {
  difference {
    sphere { 0, 1 }
    sphere { 0, 0.95 }
    sphere { <0, 2, 0>, 0.1 interior { ior 1.2 } }
  }
  pigment { rgbf <1, 1, 1, 0.97> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.5 }
}
SCENE
export_scene shell
interiors=$(grep -c 'interior {' "$TEST_TMP/shell.pov")
[ "$interiors" -eq 2 ] || die "the export has $interiors interiors, not 2 (the first child's, the third's)"
grep -q 'ior 1.2' "$TEST_TMP/shell.pov" || die "the subtracted child's own interior was lost"
have_povray || exit 0
command -v convert >/dev/null 2>&1 || exit 0
compare=$(dirname "$0")/../../scenes/compare
CSCENE=$CSCENE IMGDIFF=$IMGDIFF "$compare" -W 48 -H 36 -j 1 "$TEST_TMP/shell.csc" \
	"$TEST_TMP/out" >"$TEST_TMP/stdout" 2>"$TEST_TMP/stderr"
status=$?
expect_status 0
mrse=$(awk '/difference/ { for (i = 1; i < NF; i++) if ($i == "mrse") print $(i + 1) }' "$TEST_TMP/stdout")
[ -n "$mrse" ] || die "compare printed no mrse"
awk -v m="$mrse" 'BEGIN { exit !(m < 0.05) }' ||
	die "POV-Ray's render of the exported glass shell differs from cscene's: mrse $mrse"
exit 0
