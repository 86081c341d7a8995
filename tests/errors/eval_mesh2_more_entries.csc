// More vertices than announced, found after the announced ones were read.
mesh2 {
	vertex_vectors { 3, #for (I, 0, 3) <I, I * I, 0>, #end }
	face_indices { 1, <0, 1, 2> }
}
