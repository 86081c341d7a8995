# shellcheck shell=bash source-path=SCRIPTDIR
# uv_mapping on meshes renders as POV-Ray 3.7's renders of the same files,
# made here: uv_vectors in mesh triangles (flat, smooth, and none: <0, 0>
# at every corner), mesh2 uv_vectors with uv_indices, and one a vertex
# without them; a mesh with its own BVH (inside_vector) and an image_map.
# Then --export-pov's mesh2 of them renders in POV-Ray as the original.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
head='#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0.5, 0.5, -3> look_at <0.5, 0.5, 0> angle 40 }
light_source { <5, 10, -10> rgb 1 }
background { rgb 0.2 }
#default { finish { ambient 0.3 } }
#declare C = pigment { uv_mapping checker rgb <1,0,0> rgb <0,0,1> scale 0.25 }'
cat >"$TEST_TMP/tile.pov" <<SCENE
$head
camera { orthographic location <0.5, 0.5, -1> look_at <0.5, 0.5, 0> right x up y }
plane { z, 0 pigment { checker rgb <1, 0.2, 0> rgb <0, 0.3, 1> scale 0.25 }
	finish { ambient 1 diffuse 0 } }
SCENE
(cd "$TEST_TMP" && povray +Itile.pov +W32 +H32 -D -GA +Otile.png >povray.log 2>&1) ||
	die "povray failed on the image: $(tail -3 "$TEST_TMP/povray.log")"
i=0
for body in \
	'mesh { triangle { <0,0,0>, <1,0,0>, <1,1,0> uv_vectors <0,0>, <1,0>, <1,1> }
		smooth_triangle { <0,0,0>, <-0.3,0,-1>, <1,1,0>, <0,0,-1>, <0,1,0>, <0.3,0,-1>
			uv_vectors <0,0>, <1,1>, <0,1> }
		triangle { <0,1,0>, <1,1,0>, <0.5,1.3,0> }
		pigment { C } rotate <20, 30, 0> }' \
	'mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }
		uv_vectors { 3, <0,0>, <2,0>, <0,2> }
		face_indices { 2, <0,1,2>, <0,2,3> }
		uv_indices { 2, <0,1,2>, <0,2,1> }
		texture { pigment { C } } rotate 10*z }' \
	'mesh2 { vertex_vectors { 5, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0>, <0.5,0.5,-0.5> }
		uv_vectors { 5, <0,0>, <1,0>, <1,1>, <0,1>, <0.5,0.5> }
		face_indices { 6, <0,1,4>, <1,2,4>, <2,3,4>, <3,0,4>, <0,1,2>, <0,2,3> }
		inside_vector z
		uv_mapping pigment { image_map { png "tile.png" } } rotate <-20, 20, 0> }'; do
	i=$((i + 1))
	printf '%s\n%s\n' "$head" "$body" >"$TEST_TMP/mesh$i.pov"
	povray_match "mesh$i" 80 60
	(cd "$TEST_TMP" && "$CSCENE" -q -W 80 -H 60 --export-pov "x$i.pov" "mesh$i.pov") ||
		die "export of mesh$i failed"
	(cd "$TEST_TMP" && povray +I"x$i.pov" +W80 +H60 -D -GA +O"x$i.png" >povray.log 2>&1) ||
		die "povray failed on the export of mesh$i: $(tail -5 "$TEST_TMP/povray.log")"
	"$IMGDIFF" --metric mae --tol 0.002 "$TEST_TMP/x$i.png" "$TEST_TMP/mesh$i.pov.png" \
		>"$TEST_TMP/imgdiff.out" ||
		die "mesh$i exported differs from POV-Ray's render: $(cat "$TEST_TMP/imgdiff.out")"
done
exit 0
