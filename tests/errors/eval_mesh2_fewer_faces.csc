// Five faces announced, one given: the texture index after it is not a face.
mesh2 {
	vertex_vectors { 3, #for (I, 0, 2) <I, I * I, 0>, #end }
	texture_list { 1, texture { pigment { rgb 1 } } }
	face_indices { 2, <0, 1, 2>, 0 }
}
