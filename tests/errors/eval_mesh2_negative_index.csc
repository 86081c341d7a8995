// A negative vertex index in a streamed face_indices.
mesh2 {
	vertex_vectors { 3, #for (I, 0, 2) <I, I * I, 0>, #end }
	face_indices { 2, <0, 1, 2>, <0, -1, 2> }
}
