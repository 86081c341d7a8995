// An entry that is not a vector, after some that streamed.
mesh2 {
	vertex_vectors { 3, #for (I, 0, 1) <I, I * I, 0>, #end "x" }
	face_indices { 1, <0, 1, 2> }
}
