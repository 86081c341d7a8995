# Radiosity against POV-Ray 3.7 without anti-aliasing: an emitting sphere
# and a sunlit floor lighting a wall and a box (ambient dropped under
# radiosity, emission kept; brightness and gray_threshold), POV-Ray's
# Cornell box at its own settings (count 200, recursion_limit 3) and
# radiosity2; and the export of the first, rendered by POV-Ray.
. "$(dirname "$0")/pov_lib.sh"
cat >"$TEST_TMP/glow.pov" <<'POV'
#version 3.7;
global_settings { radiosity { count 300 recursion_limit 2 error_bound 0.3
  brightness 1.2 gray_threshold 0.2 } }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> angle 60 }
light_source { <2, 4, -3> color rgb 0.6 }
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0.5 diffuse 0.7 } }
plane { z, 2 pigment { rgb <0.8, 0.8, 0.3> } finish { ambient 0 diffuse 0.7 } }
sphere { <-0.8, 0.6, 0>, 0.6 pigment { rgb 1 }
  finish { ambient 0 diffuse 0 emission <1, 0.3, 0.1> } }
box { <0.3, 0, -0.4>, <1.3, 1.2, 0.6> pigment { rgb <0.3, 0.5, 1> }
  finish { ambient 0 diffuse 0.8 } }
POV
pov_match glow 48 36 0.01
ex=/usr/share/doc/povray/examples/radiosity
[ -d "$ex" ] || exit 77
cp "$ex/cornell.pov" "$ex/radiosity2.pov" "$TEST_TMP/"
pov_match cornell 32 24 0.01
pov_match radiosity2 48 36 0.02
(cd "$TEST_TMP" && "$CSCENE" -q -W 48 -H 36 --export-pov exported.pov glow.pov) ||
	die "export of the radiosity scene failed"
grep -q 'recursion_limit 2' "$TEST_TMP/exported.pov" ||
	die "the export has no radiosity"
(cd "$TEST_TMP" && povray +Iexported.pov +W48 +H36 -D -GA +Oexported.png \
	>povray.log 2>&1) || die "povray failed on the export"
mae=$(compare -metric MAE "$TEST_TMP/exported.png" "$TEST_TMP/glow.pov.png" \
	null: 2>&1 | sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
# POV-Ray's radiosity differs between two runs of one scene (its threads
# fill the cache in no fixed order: 6e-4 measured), so the export gets
# three times that
awk -v m="$mae" 'BEGIN { exit !(m <= 0.002) }' ||
	die "POV-Ray's render of the export differs by $mae"
