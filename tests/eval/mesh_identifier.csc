// mesh { M modifiers } and mesh2 { M modifiers } copy a declared mesh
// (POV-Ray's Parse_Object_Id, which the mesh_camera examples use), its
// texture and transforms kept, the modifiers after them; the uv vectors
// of the copy are the mesh's.
#declare M = mesh {
	triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> uv_vectors <0, 0>, <1, 0>, <0, 1> }
	pigment { rgb <1, 0, 0> }
	translate y
}
#declare M2 = mesh2 {
	vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
	uv_vectors { 3, <0, 0>, <0.5, 0>, <0, 0.5> }
	face_indices { 1, <0, 1, 2> }
}
mesh { M translate x }
mesh2 { M2 scale 2 pigment { rgb 1 } }
mesh { M2 }
