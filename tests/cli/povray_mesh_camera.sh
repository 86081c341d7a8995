# shellcheck shell=bash source-path=SCRIPTDIR
# mesh_camera renders as POV-Ray 3.7's renders of the same files, made
# here: each face of a strip of faces sees its own grey on a plane, so
# the image shows which face each pixel took under distribution 0 (two
# rays a pixel: the mean of two meshes), 1 (the faces of both meshes in
# a row, rays past the last not shot), 2 (the meshes side by side); then
# distribution 3 through a curved, smooth uv mesh looking at a scene, the
# mesh placed by a transform and its rays started off the faces; and
# --export-pov's scene of it renders in POV-Ray as the original.
. "$(dirname "$0")/povray_match_lib.sh"
have_povray || exit 77
strip='#version 3.7;
global_settings { assumed_gamma 1 }
background { rgb 0 }
plane { z, 1 pigment { gradient x colour_map { [0 rgb 0] [1 rgb 1] } scale 64 }
	finish { ambient 1 diffuse 0 } }
#declare A = mesh { #for (I, 0, 23) triangle { <I+0.5, 0, 0>, <I+0.5, 1, 0>, <I+0.6, 0, 0> } #end }
#declare B = mesh { #for (I, 32, 51) triangle { <I+0.5, 0, 0>, <I+0.5, 1, 0>, <I+0.6, 0, 0> } #end }'
i=0
for cam in '2 0' '2 1' '1 2'; do
	i=$((i + 1))
	printf '%s\ncamera { mesh_camera { %s mesh { A } mesh { B } } location <0, 0, 0.01> }\n' \
		"$strip" "$cam" >"$TEST_TMP/strip$i.pov"
	povray_match "strip$i" 6 4 0.002
done
cat >"$TEST_TMP/uv.pov" <<'SCENE'
#version 3.7;
global_settings { assumed_gamma 1 }
light_source { <5, 10, -10> rgb 1 }
background { rgb <0.2, 0.3, 0.4> }
sphere { <0, 1, 0>, 1 pigment { checker rgb <1,0,0> rgb 1 scale 0.5 } }
plane { y, 0 pigment { checker rgb 0.2 rgb 0.8 } }
// a 4 x 3 grid of quads bent over a sphere of radius 2 about the origin,
// uv over the unit square, normals the sphere's
#declare R = 2;
#macro P(I, J) vnormalize(<(I - 2) / 2, (1.5 - J) / 2, 1.6>) * R #end
#declare M = mesh {
	#for (J, 0, 2) #for (I, 0, 3)
		#local A = P(I, J); #local B = P(I + 1, J);
		#local C = P(I + 1, J + 1); #local D = P(I, J + 1);
		smooth_triangle { A, A, B, B, C, C
			uv_vectors <I/4, 1 - J/3>, <(I+1)/4, 1 - J/3>, <(I+1)/4, 1 - (J+1)/3> }
		smooth_triangle { A, A, C, C, D, D
			uv_vectors <I/4, 1 - J/3>, <(I+1)/4, 1 - (J+1)/3>, <I/4, 1 - (J+1)/3> }
	#end #end
}
camera {
	mesh_camera { 1 3 mesh { M rotate 15*x translate <0, 2, -5> } smooth }
	location <0, 0, 0.01>
}
SCENE
# the first row and last column differ a little (POV-Ray 3.7.0 seems to
# take two uv there; see render/camera_mesh.c)
povray_match uv 80 60 0.005
# --export-pov declares the meshes and names them in the mesh_camera
(cd "$TEST_TMP" && "$CSCENE" -q -W 80 -H 60 --export-pov x.pov uv.pov) ||
	die "export failed"
(cd "$TEST_TMP" && povray +Ix.pov +W80 +H60 -D -GA +Ox.png >povray.log 2>&1) ||
	die "povray failed on the export: $(tail -5 "$TEST_TMP/povray.log")"
"$IMGDIFF" --metric mae --tol 0.0005 "$TEST_TMP/x.png" "$TEST_TMP/uv.pov.png" \
	>"$TEST_TMP/imgdiff.out" ||
	die "the export renders otherwise in POV-Ray: $(cat "$TEST_TMP/imgdiff.out")"
exit 0
