// uv_vectors in a mesh triangle are 2-D.
mesh {
	triangle { <0, 0, 0>, <1, 0, 0>, <1, 1, 0> uv_vectors <0, 0>, <1, 0, 0>, <1, 1> }
}
