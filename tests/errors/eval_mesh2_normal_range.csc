// normal_indices beyond the normals: found when the mesh is put together.
mesh2 {
	vertex_vectors { 3, #for (I, 0, 2) <I, I * I, 0>, #end }
	normal_vectors { 2, y, z }
	face_indices { 1, <0, 1, 2> }
	normal_indices { 1, <0, 1, 2> }
}
