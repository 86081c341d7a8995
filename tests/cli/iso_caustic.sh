# A glass isosurface of the sphere's function is a caster of the light
# pass as the analytic sphere is: the same caustic power (--stats) and the
# same image, pixel for pixel.
. "$(dirname "$0")/lib.sh"
cat >"$TEST_TMP/gl.pov" <<'POV'
global_settings { photons { count 3000 } }
camera { location <0, 4, -4> look_at 0 }
light_source { <0, 6, 0> rgb 1 }
plane { y, -1 pigment { rgb 1 } }
#ifdef (ISO)
isosurface { function { sqrt(x*x + y*y + z*z) - 0.8 } contained_by { box { -1, 1 } }
  pigment { rgbf 1 } interior { ior 1.5 } }
#else
sphere { 0, 0.8 pigment { rgbf 1 } interior { ior 1.5 } }
#end
POV
run --no-aa -W 48 -H 36 --stats -o "$TEST_TMP/s.png" "$TEST_TMP/gl.pov"
expect_status 0
grep 'of it caustics' "$TEST_TMP/stderr" >"$TEST_TMP/s.txt" || die "no caustics line"
run --no-aa -W 48 -H 36 --stats -D ISO=1 -o "$TEST_TMP/i.png" "$TEST_TMP/gl.pov"
expect_status 0
grep 'of it caustics' "$TEST_TMP/stderr" >"$TEST_TMP/i.txt" || die "no caustics line"
diff "$TEST_TMP/s.txt" "$TEST_TMP/i.txt" || die "the caustic powers differ"
cmp -s "$TEST_TMP/s.png" "$TEST_TMP/i.png" || die "the images differ"
cat "$TEST_TMP/i.txt"
