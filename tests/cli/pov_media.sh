# Media against POV-Ray 3.7, 64x48 without anti-aliasing: a spotlight's
# cone in scattering atmosphere (lit stretches, media_attenuation and
# media_interaction off), a sphere of patterned density with Mie hazy
# scattering, absorption and emission, Henyey-Greenstein by method 2 and
# Rayleigh by method 1 lit from behind; a density_map of declared
# densities; media and fog behind plain (not hollow) objects without
# interior; POV-Ray's own media1, media4,
# hollow2 (media only where every interior around is hollow) and hollow3
# examples; and the export of one, rendered by POV-Ray.
. "$(dirname "$0")/pov_lib.sh"
scene() { cat >"$TEST_TMP/$1.pov"; }
scene spot <<'POV'
#version 3.7;
camera { location <0, 2, -6> look_at <0, 1, 0> angle 60 }
light_source { <0, 5, 0> color rgb 1 spotlight point_at <0, 0, 0>
  radius 12 falloff 18 media_attenuation on }
light_source { <-5, 5, -5> color rgb 0.3 media_interaction off }
media { scattering { 1, 0.04 } method 3 intervals 10 samples 3 }
plane { y, 0 pigment { rgb 0.6 } }
sphere { <0, 1.2, 0>, 0.4 pigment { rgb <1, 0.3, 0.2> } }
POV
pov_match spot 64 48 0.005
scene blob <<'POV'
#version 3.7;
camera { location <0, 1, -4> look_at <0, 0.8, 0> angle 60 }
light_source { <3, 5, -3> color rgb 1 media_attenuation on }
plane { y, 0 pigment { checker rgb 1 rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { rgbt 1 } hollow
  interior { media { absorption <0.3, 0.6, 0.9> scattering { 2, <0.4, 0.3, 0.2> }
    emission 0.05
    density { spherical color_map { [0 rgb 0] [0.5 rgb 0.8] [1 rgb 1.5] } } } } }
POV
pov_match blob 64 48 0.005
# a density_map of declared densities, as POV-Ray's media5 has
scene dmap <<'POV'
#version 3.7;
camera { location <0, 0, -100> }
plane { z, 50 pigment { checker rgb <1, 1, 0>, rgb 1 scale 20 } finish { ambient 0.2 diffuse 0.8 } hollow }
#declare D1 = density { rgb 0.25 }
#declare D2 = density { rgb 0.6 }
sphere { 0, 2 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } hollow scale 24
  interior { media { emission 0.05 intervals 1 samples 5 method 3
    density { gradient x density_map { [0.5 D1] [0.5 D2] } } } } }
POV
pov_match dmap 64 48 0.02
scene back <<'POV'
#version 3.7;
camera { location <0, 1, -5> look_at <0, 1, 0> angle 50 }
light_source { <0, 1, 6> color rgb 0.4 media_attenuation on }
box { <-1.5, 0, -1>, <1.5, 2, 1> pigment { rgbt 1 } hollow
  interior { media { scattering { 5, 0.3 eccentricity 0.6 } method 2 samples 8
    intervals 4 jitter 0.5 } } }
box { <-1.5, 0, -1>, <-0.5, 2, 1> pigment { rgbt 1 } hollow translate x*4
  interior { media { scattering { 4, 0.3 } absorption 0.1 method 1 samples 4, 16
    intervals 3 } } }
POV
pov_match back 64 48 0.01
# POV-Ray gives every object an interior, hollow only when told: the
# camera in a plain transparent box, a transparent polygon and a
# difference without interior shut media and fog off behind them until
# the ray leaves them again (render/hollow.c)
scene plain <<'POV'
#version 3.7;
camera { location <0, 0, -6> look_at <0, 0, 0> angle 70 }
light_source { <3, 5, -6> rgb 1 }
fog { distance 40 color rgb <0.3, 0.5, 1> }
box { <-9, -9, -9>, <9, 9, -4> pigment { rgbt 1 } }
polygon { 5, <-3, -3, -2>, <0, -3, -2>, <0, 3, -2>, <-3, 3, -2>, <-3, -3, -2>
  pigment { rgbt 1 } }
difference { box { <0.5, -3, -2.5>, <3, 0, 3> } sphere { <1.5, -1.5, -2.5>, 1.2 }
  pigment { rgbt 1 } }
#declare Glow = interior { media { emission 0.3 } }
sphere { <-1.5, 0, 0>, 1.2 pigment { rgbt 1 } hollow interior { Glow } }
sphere { <1.5, 1.5, 0>, 1.2 pigment { rgbt 1 } hollow interior { Glow } }
sphere { <1.5, -1.5, 4>, 1.2 pigment { rgbt 1 } hollow interior { Glow } }
plane { -z, -6 pigment { checker rgb 0.2 rgb 0.5 } }
POV
pov_match plain 64 48 0.01
ex=/usr/share/doc/povray/examples/interior/media
[ -d "$ex" ] || exit 77
for n in media1 media4 hollow2 hollow3; do
	cp "$ex/$n.pov" "$TEST_TMP/$n.pov"
done
pov_match media1 64 48 0.01
# media4 and hollow2 glow brighter than white: POV-Ray clips them
pov_match media4 64 48 0.01 clipped
pov_match hollow2 64 48 0.03 clipped
pov_match hollow3 64 48 0.03
# --export-pov writes media: POV-Ray renders the export as the original
(cd "$TEST_TMP" && "$CSCENE" -q -W 64 -H 48 --export-pov exported.pov blob.pov) ||
	die "export of the media scene failed"
grep -q 'density' "$TEST_TMP/exported.pov" || die "the export has no density"
(cd "$TEST_TMP" && povray +Iexported.pov +W64 +H48 -D -GA +Oexported.png \
	>povray.log 2>&1) || die "povray failed on the export"
mae=$(compare -metric MAE "$TEST_TMP/exported.png" "$TEST_TMP/blob.pov.png" \
	null: 2>&1 | sed -n 's/.*(\(.*\)).*/\1/p')
echo "export: mean absolute difference $mae"
awk -v m="$mae" 'BEGIN { exit !(m <= 0.001) }' ||
	die "POV-Ray's render of the export differs by $mae"
