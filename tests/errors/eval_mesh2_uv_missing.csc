// More than one uv vector, not one a vertex, and no uv_indices.
mesh2 {
	vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <1, 1, 0> }
	uv_vectors { 2, <0, 0>, <1, 1> }
	face_indices { 1, <0, 1, 2> }
}
