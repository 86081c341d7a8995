# POV-Ray's switches and Key=Value options mean what the GNU options of
# the same meaning do (the same image bytes), display and console ones are
# ignored, and what cscene does not have is a usage error naming it.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
mkdir lib
echo '#declare Lib_Colour = rgb <0.2, 0.6, 1>;' >lib/colour.inc
cat >scene.pov <<'SCENE'
#include "colour.inc"
#ifndef (quality) #declare quality = "low"; #end
#debug concat("quality ", quality, " size ", str(image_width, 0, 0), "x", str(image_height, 0, 0), "\n")
camera { location <0, 0, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { 0, 1 pigment { Lib_Colour } }
plane { y, -1 pigment { checker } }
SCENE
run +W40 +H30 +A0.1 +AM2 +R2 -J +Q9 +Iscene.pov +Opov.png Declare=quality=high +Llib -D +WT2 -P +V -X
expect_status 0; expect_stderr "quality high size 40x30"
run -W 40 -H 30 --aa-threshold 0.1 --aa-depth 2 --no-jitter -D quality=high -I lib -j 2 -o gnu.png scene.pov
expect_status 0
cmp -s pov.png gnu.png || die "+W40 +H30 +A0.1 +R2 -J gave another image than the GNU options"
run +W40 +H30 -A +Llib +Onoaa.png scene.pov; expect_status 0
run -W 40 -H 30 --no-aa -I lib -o gnu.png scene.pov; expect_status 0
cmp -s noaa.png gnu.png || die "-A is not --no-aa"
# key forms on the command line, any case; +FN16 and an +O name with no extension
run Width=8 height=6 Library_Path=lib +FN16 +Osixteen scene.pov; expect_status 0
file sixteen.png | grep -q "8 x 6, 16-bit" || die "sixteen.png: $(file sixteen.png)"
run +W8 +H6 +FE +Llib +Oexr scene.pov; expect_status 0
[ -s exr.exr ] || die "+FE +Oexr wrote no exr.exr"
# -D before a scene, the last argument, is the display; -D NAME=VALUE defines
run --check +Llib -D scene.pov; expect_status 0; expect_stderr "quality low"
run --check -I lib -D quality=x scene.pov; expect_status 0; expect_stderr "quality x"
run -V; expect_status 0; expect_stdout "cscene "
run --check -I lib -V +Q4 scene.pov; expect_status 0
expect_stderr "warning: +Q4: cscene has no reduced qualities"

refused() {
	run --check -I lib "$1" scene.pov
	expect_status 2; expect_stderr "$2"
}
refused +AM1 "error: +AM1: cscene's adaptive anti-aliasing is POV-Ray's method 2 (+AM2) only"
refused +J0.5 "error: +J: cscene jitters over the whole sub-pixel (POV-Ray's amount 1.0) only, not 0.5"
refused +SR10 "error: +SR: a POV-Ray option cscene does not have"
refused +UA "error: +UA: a POV-Ray option cscene does not have"
refused +FT "error: +FT: cscene writes PNG (N, N8, N16) and OpenEXR (E) only"
refused -F "error: -F: cscene has no display and always writes the image"
refused +C "error: +C: a POV-Ray option cscene does not have"
refused +GAall.log "error: +G: a POV-Ray option cscene does not have"
refused +ZZ "error: '+ZZ' is not a switch of POV-Ray that cscene knows"
refused Foo=1 "error: 'Foo' is not an option of POV-Ray that cscene knows"
refused +Wabc "error: +W expects a whole number from 1 to 65536, not 'abc'"
refused +KFF0 "error: the final frame 0 (+KFF, Final_Frame) is before the initial frame 1"
refused Pre_Scene_Command=ls "error: Pre_Scene_Command: cscene runs no shell commands"
run +Iscene.pov scene.pov; expect_status 2; expect_stderr "only one scene file may be given"
exit 0
