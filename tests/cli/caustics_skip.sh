# The light pass runs only where a caster can focus light onto a receiver
# (caustics.h, casters.c): mirrors that are flat or convex seen from
# outside (the spheres, plane and box here) spread the light they reflect
# and get no pass; a concave mirror (a sphere subtracted from a box, a
# sphere with a light inside, an open cylinder) or glass does; and so does
# a photons { target }, which is POV-Ray's way to ask for one.  Nothing to
# receive the power (every surface a caster or diffuse 0): no pass.
. "$(dirname "$0")/lib.sh"
fail() { echo "$*"; exit 1; }
pass_of() {	# SCENE_TEXT: "skipped" or "ran"
	printf '%s\n' "global_settings { assumed_gamma 1 caustics { max_rays 2e4 } }
camera { location <0, 3, -6> look_at <0, 0.5, 0> }
light_source { <3, 6, -4> color rgb 1 }
#declare M = finish { diffuse 0.2 reflection 0.6 }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 } finish { diffuse 0.7 reflection 0.2 } }
$1" >"$TEST_TMP/s.csc"
	"$CSCENE" -q --stats -j 1 -W 16 -H 12 --no-aa -o "$TEST_TMP/s.png" \
		"$TEST_TMP/s.csc" 2>&1 >/dev/null | grep -q '^light pass: skipped' &&
		echo skipped || echo ran
}
expect() {	# WANT WHAT SCENE_TEXT
	local got
	got=$(pass_of "$3")
	[ "$got" = "$1" ] || fail "$2: light pass $got, expected $1"
}
expect skipped "convex mirrors" '
#for (I, 0, 4) sphere { <I - 2, 0.5, 0>, 0.4 pigment { rgb 1 } finish { M } } #end
box { <-1, 0, 1>, <1, 1, 1.2> pigment { rgb 1 } finish { M } }
cylinder { <2, 0, 1>, <2, 1, 1>, 0.3 pigment { rgb 1 } finish { M } }'
expect skipped "an ellipsoid and a mirror disc" '
sphere { 0, 1 scale <1, 0.3, 2> rotate 30*y pigment { rgb 1 } finish { M } }
disc { <0, 2, 2>, -z, 1 pigment { rgb 1 } finish { M } }'
expect ran "a glass sphere" '
sphere { <0, 1, 0>, 0.5 pigment { rgbf 1 } interior { ior 1.5 } }'
expect ran "a concave mirror" '
difference { box { <-1, 0, 0>, <1, 1, 0.5> } sphere { <0, 1.5, -0.5>, 1.2 }
  pigment { rgb 1 } finish { M } }'
expect ran "a light inside a mirror ball" '
sphere { <3, 6, -4>, 1 pigment { rgb 1 } finish { M } }'
expect ran "an open cylinder" '
cylinder { <0, 0, 0>, <0, 1, 0>, 0.5 open pigment { rgb 1 } finish { M } }'
expect ran "a torus" '
torus { 1, 0.2 translate y pigment { rgb 1 } finish { M } }'
expect ran "a photons target" '
sphere { <0, 0.5, 0>, 0.4 pigment { rgb 1 } finish { M } photons { target } }'
# nothing receives: the floor a mirror, the glass alone besides it
printf '%s\n' 'global_settings { assumed_gamma 1 caustics { max_rays 2e4 } }
camera { location <0, 3, -6> look_at <0, 0.5, 0> }
light_source { <3, 6, -4> color rgb 1 }
plane { y, 0 pigment { rgb 1 } finish { diffuse 0 reflection 1 } }
sphere { <0, 1, 0>, 0.5 pigment { rgbf 1 } finish { diffuse 0 } interior { ior 1.5 } }' \
	>"$TEST_TMP/n.csc"
"$CSCENE" -q --stats -j 1 -W 16 -H 12 --no-aa -o "$TEST_TMP/n.png" "$TEST_TMP/n.csc" 2>&1 \
	>/dev/null | grep -q '^light pass: skipped' || fail "no receiver: the light pass ran"
exit 0
