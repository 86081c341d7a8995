// A uv index past the uv_vectors.
mesh2 {
	vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <1, 1, 0> }
	uv_vectors { 2, <0, 0>, <1, 1> }
	face_indices { 1, <0, 1, 2> }
	uv_indices { 1, <0, 1, 2> }
}
