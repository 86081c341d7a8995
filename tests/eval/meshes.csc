// mesh (flat and smooth triangles, per-triangle textures, inside_vector)
// and mesh2 (vertex_vectors, normal_vectors, texture_list, face_indices
// with texture indices, normal_indices) become one indexed mesh; a flat
// face in a mesh that has smooth ones gets its geometric normal; a corner
// shared by triangles is one vertex (the first mesh has four).
#declare Red = texture { pigment { rgb <1, 0, 0> } }
mesh {
	triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
	smooth_triangle { <1, 0, 0>, <0, 0, -1>, <1, 1, 0>, <0, 1, -1>, <0, 1, 0>, <1, 0, -1> texture { Red } }
	inside_vector <0, 0, 1>
	translate x
}
mesh2 {
	vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0> }
	normal_vectors { 4, -z, -z, <0, 0, -2>, <1, 0, -1> }
	texture_list { 2, texture { pigment { rgb 1 } }, texture { Red } }
	face_indices { 2, <0, 1, 2>, 1, <0, 2, 3> }
	normal_indices { 1, <0, 1, 2> }
	pigment { rgb <0, 0, 1> }
}
mesh2 {
	vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
	normal_vectors { 3, z, z, z }
	face_indices { 1, <0, 1, 2> }
}
