# Caustic light from the illumination maps is a source of indirect light:
# a glass ball focuses a lamp onto the floor, and under radiosity the
# light of that caustic reaches the wall behind, so the wall's caustics
# layer (--aov) gains where the maps alone give it almost nothing.
# Negative shadows are off: with them the ball's shadow is the caustics
# layer's too, and its sum nearly cancels.
. "$(dirname "$0")/lib.sh"
aovcheck=$(dirname "$IMGDIFF")/aovcheck
[ -x "$aovcheck" ] || { echo "no $aovcheck"; exit 77; }
cd "$TEST_TMP" || exit 1
cat >ball.csc <<'SCENE'
#version 3.7;
global_settings { assumed_gamma 1 caustics { density 2e4 negative_shadows off }
#if (Rad) radiosity { count 30 recursion_limit 1 error_bound 1 } #end
}
camera { location <0, 1.5, -4> look_at <0, 1.5, 2> angle 60 }
light_source { <0, 6, 0> color rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { glass 517642 } photons { target refraction on reflection off } }
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0 diffuse 0.8 } }
plane { z, 2 pigment { rgb 0.8 } finish { ambient 0 diffuse 0.8 } }
SCENE
for r in 0 1; do
	run -q -W 32 -H 24 -D Rad=$r --exr-float --aov caustics ball.csc \
		-o "ball$r.exr"
	expect_status 0
done
# the wall's top corners, far from the splats of the ball's caustic
for x in 0 31; do
	maps=$("$aovcheck" at ball0.exr caustics $x 0 | cut -d' ' -f2)
	both=$("$aovcheck" at ball1.exr caustics $x 0 | cut -d' ' -f2)
	echo "wall at $x: caustics $maps from the maps, $both with radiosity"
	awk -v a="$maps" -v b="$both" 'BEGIN { exit !(b > 1.5 * a && b > 0) }' ||
		die "radiosity does not pass the caustic on: $maps -> $both"
done
