// A texture index beyond the texture_list, after faces that streamed.
mesh2 {
	vertex_vectors { 3, #for (I, 0, 2) <I, I * I, 0>, #end }
	texture_list { 1, texture { pigment { rgb 1 } } }
	face_indices { 3, <0, 1, 2>, 0, <0, 1, 2>, <0, 2, 1>, 1 }
}
