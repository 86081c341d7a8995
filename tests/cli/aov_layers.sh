# --aov writes named layers into one multi-layer OpenEXR: the light layers
# (direct, caustics, emission, background) add up to the beauty within
# float rounding, with adaptive anti-aliasing and with jittered samples
# in fog, and in scattering and emitting media and under radiosity (whose
# sampling decides on the whole light);
# the beauty is the same bytes as without --aov; a scene without glass has
# a caustics layer of zeros; Z of a plane 5 units before an orthographic
# camera is 5 exactly, N faces the camera, object_id numbers the objects.
# exrheader (Debian's openexr), where installed, lists the channels.
. "$(dirname "$0")/lib.sh"
aovcheck=$(dirname "$IMGDIFF")/aovcheck
[ -x "$aovcheck" ] || { echo "no $aovcheck"; exit 77; }
cd "$TEST_TMP" || exit 1
all=direct,caustics,emission,background,Z,N,albedo,object_id
cat >glass.csc <<'SCENE'
global_settings { assumed_gamma 1 ambient_light 1 caustics { density 3e4 } }
camera { location <0, 2, -5> look_at <0, 0.6, 0> angle 50 }
light_source { <3, 6, -2> color rgb 1 }
light_source { <-4, 5, -3> color rgb 0.3 area_light x, z, 3, 3 jitter adaptive 1 }
background { color rgb <0.1, 0.2, 0.4> }
#ifdef (Fog) fog { distance 8 color rgb <0.5, 0.5, 0.6> } #end
sphere { <0, 1, 0>, 1
  pigment { rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 reflection { 0.05 } }
  interior { glass 517642 }
}
sphere { <1.8, 0.5, 1>, 0.5 pigment { rgb <0.8, 0.3, 0.2> }
  finish { ambient 0.1 phong 0.5 emission 0.1 } }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } finish { ambient 0.05 diffuse 0.8 } }
SCENE
run -q -W 48 -H 36 --exr-float --aov "$all" glass.csc -o aov.exr
expect_status 0
run -q -W 48 -H 36 --exr-float glass.csc -o plain.exr
expect_status 0
"$IMGDIFF" --metric maxabs --tol 0 aov.exr plain.exr >/dev/null ||
	die "--aov changed the beauty"
"$aovcheck" sum aov.exr direct caustics emission background ||
	die "the light layers do not add up to the beauty (adaptive AA)"
for l in direct caustics emission background; do
	range=$("$aovcheck" range aov.exr $l) || die "no layer $l"
	awk -v r="$range" 'BEGIN { split(r, v, " "); exit !(v[2] > 0) }' ||
		die "layer $l is black: $range"
done
run -q -W 32 -H 24 --samples 4 -D Fog=1 --exr-float \
	--aov direct,caustics,emission,background glass.csc -o jit.exr
expect_status 0
"$aovcheck" sum jit.exr direct caustics emission background ||
	die "the light layers do not add up to the beauty (--samples 4, fog)"
if command -v exrheader >/dev/null; then
	exrheader aov.exr >header.txt || die "exrheader cannot read the file"
	for c in caustics.R direct.G emission.B background.R N.X albedo.G Z object_id; do
		grep -q "^ *$c, " header.txt || die "exrheader lists no channel $c"
	done
fi

cat >plane.csc <<'SCENE'
camera { orthographic location <0, 0, 0> look_at <0, 0, 1> right x * 4 up y * 3 }
light_source { <0, 0, -10> color rgb 1 }
plane { z, 5 pigment { rgb <0.2, 0.4, 0.6> } }
SCENE
run -q -W 16 -H 12 --no-aa --aov caustics,Z,N,albedo,object_id plane.csc -o plane.exr
expect_status 0
[ "$("$aovcheck" range plane.exr caustics)" = "0 0" ] ||
	die "a scene without glass has caustics: $("$aovcheck" range plane.exr caustics)"
[ "$("$aovcheck" range plane.exr Z)" = "5 5" ] ||
	die "Z of the plane is not 5: $("$aovcheck" range plane.exr Z)"
[ "$("$aovcheck" at plane.exr N 3 7)" = "0 0 -1" ] ||
	die "N does not face the camera: $("$aovcheck" at plane.exr N 3 7)"
[ "$("$aovcheck" range plane.exr object_id)" = "1 1" ] ||
	die "object_id is not 1: $("$aovcheck" range plane.exr object_id)"
albedo=$("$aovcheck" at plane.exr albedo 8 6)
awk -v a="$albedo" 'BEGIN { split(a, v, " ")
	exit !(v[1] > 0.19 && v[1] < 0.21 && v[3] > 0.59 && v[3] < 0.61) }' ||
	die "albedo is not the pigment: $albedo"

# media and radiosity split too: media's adaptive sampling and the gathered
# rays follow the beauty's light, each layer keeping its own part
cat >media.csc <<'SCENE'
#version 3.7;
global_settings { assumed_gamma 1 radiosity { count 12 recursion_limit 2 } }
camera { location <0, 2, -6> look_at <0, 1, 0> angle 60 }
light_source { <0, 5, 0> color rgb 1 spotlight point_at <0, 0, 0>
  radius 12 falloff 18 media_attenuation on }
light_source { <3, 4, -4> color rgb 0.4 }
media { scattering { 1, 0.04 } emission 0.02 method 3 intervals 6 samples 3 }
plane { y, 0 pigment { rgb 0.6 } }
sphere { <0, 1.2, 0>, 0.4 pigment { rgb <1, 0.3, 0.2> } hollow
  interior { media { scattering { 2, 0.3 } method 1 samples 4, 12 } } }
SCENE
run -q -W 24 -H 18 --exr-float --aov direct,caustics,emission,background \
	media.csc -o media.exr
expect_status 0
"$aovcheck" sum media.exr direct caustics emission background ||
	die "the light layers do not add up to the beauty (media, radiosity)"

run -q --aov caustics plane.csc -o plane.png
expect_status 2
expect_stderr "--aov writes its layers into OpenEXR only"
run -q --aov caustics,shadow plane.csc -o plane.exr
expect_status 2
expect_stderr "--aov: unknown layer 'shadow'"
exit 0
