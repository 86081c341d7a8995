# POV-Ray .ini files: Key=Value lines, switches, [Section]s read after the
# unlabelled lines, comments (';' and '//'), quoted values, an .ini named
# by another; mistakes at FILE:LINE:COL with the line and a caret; and
# POV-Ray's own ini files from Debian's povray package, unchanged.
. "$(dirname "$0")/lib.sh"
cd "$TEST_TMP" || exit 1
mkdir lib
echo '#declare Lib_Colour = rgb <0.2, 0.6, 1>;' >lib/colour.inc
cat >scene.pov <<'SCENE'
#include "colour.inc"
#ifndef (quality) #declare quality = "low"; #end
#debug concat("quality ", quality, " size ", str(image_width, 0, 0), "x", str(image_height, 0, 0), " clock ", str(clock, 0, 2), "\n")
camera { location <0, 0, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { <clock, 0, 0>, 1 pigment { Lib_Colour } }
SCENE
cat >size.ini <<'INI'
Height=30	; the size.ini this names
INI
cat >render.ini <<'INI'
; render.ini: the unlabelled lines first
Input_File_Name = scene.pov   ; a comment
Library_Path="lib"            // another
Width=40
size
+A0.1 +R2 -J

[Draft]
Declare=quality=draft
Antialias=Off

[big frames]
Width = 64
Initial_Frame=1
Final_Frame=2
Output_File_Name=big.png
INI
run --check render.ini; expect_status 0; expect_stderr "quality low size 40x30 clock 0.00"
run --check 'render.ini[draft]'; expect_status 0; expect_stderr "quality draft size 40x30"
run 'render.ini[Big Frames]'; expect_status 0
[ -s big1.png ] && [ -s big2.png ] || die "render.ini[Big Frames] did not write big1.png big2.png"
run render.ini +Oini.png; expect_status 0
run -W 40 -H 30 --aa-threshold 0.1 --aa-depth 2 --no-jitter -I lib -o gnu.png scene.pov; expect_status 0
cmp -s ini.png gnu.png || die "render.ini gave another image than its GNU options"
# options after the .ini override it
run --check render.ini +W20; expect_status 0; expect_stderr "size 20x30"

run --check 'render.ini[Final]'; expect_status 2
expect_stderr "error: the .ini file 'render.ini' has no section [Final]"
run --check nothere.ini scene.pov; expect_status 2
expect_stderr "error: cannot read the .ini file 'nothere.ini': No such file or directory"

# mistakes: exact messages with the place
printf 'Width=40\n  Height = 3x0 ; bad\n' >bad.ini
run --check bad.ini scene.pov; expect_status 2
cat >want <<'EOF2'
cscene: bad.ini:2:12: error: Height expects a whole number from 1 to 65536, not '3x0'
    2 |   Height = 3x0 ; bad
      |            ^~~
Try 'cscene --help' for more information.
EOF2
diff want "$TEST_TMP/stderr" || die "bad.ini's message"
printf '[S]\n+W10 +SR3\n' >sw.ini
run --check 'sw.ini[S]' scene.pov; expect_status 2
expect_stderr "cscene: sw.ini:2:6: error: +SR: a POV-Ray option cscene does not have"
printf 'Widht=10\n' >key.ini
run --check key.ini scene.pov; expect_status 2
expect_stderr "cscene: key.ini:1:1: error: 'Widht' is not an option of POV-Ray that cscene knows"
printf 'missing\n' >nest.ini
run --check nest.ini scene.pov; expect_status 2
expect_stderr "cscene: nest.ini:1:1: error: cannot find the .ini file 'missing'"
printf 'loop\n' >loop.ini
run --check loop.ini scene.pov; expect_status 2
expect_stderr "ini files name each other more than 10 deep"

# POV-Ray's own, unchanged, at a tiny size given after them
ini=/usr/share/povray-3.7/ini
[ -r $ini/quickres.ini ] || { echo "povray's ini files are not installed"; exit 77; }
run --check -I lib "$ini/quickres.ini[160x120, AA 0.3]" scene.pov
expect_status 0; expect_stderr "size 160x120"
run -I lib "$ini/quickres.ini[160x120, AA 0.3]" +W16 +H12 +Oquick.png scene.pov; expect_status 0
run -I lib -W 16 -H 12 --aa-threshold 0.3 -o gnu.png scene.pov; expect_status 0
cmp -s quick.png gnu.png || die "quickres.ini[160x120, AA 0.3] is not --aa-threshold 0.3"
run --check -I lib "$ini/quickres.ini[160x120, No AA]" scene.pov; expect_status 0
expect_stderr "size 160x120"
run --check -I lib $ini/res120.ini scene.pov; expect_status 0; expect_stderr "size 120x90"
run --check -I lib $ini/povray.ini scene.pov; expect_status 0; expect_stderr "size 800x600"
run --check -I lib $ini/low.ini scene.pov; expect_status 0
expect_stderr "low.ini:4:9: warning: Quality: cscene has no reduced qualities"
# those that ask for what cscene lacks say so at the line
run --check -I lib $ini/slow.ini scene.pov; expect_status 2
expect_stderr "slow.ini:8:15: error: Jitter_Amount: cscene jitters over the whole sub-pixel"
run --check -I lib $ini/allanim.ini scene.pov; expect_status 2
expect_stderr "allanim.ini:2:21: error: Fatal_Error_Command: cscene runs no shell commands"
exit 0
