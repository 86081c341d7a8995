// Too few entries is reported before the entry that is not a vector.
mesh2 {
	vertex_vectors { 4, #for (I, 0, 1) <I, I * I, 0>, #end "x" }
	face_indices { 1, <0, 1, 2> }
}
