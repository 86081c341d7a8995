// uv_indices must have one entry a face (POV-Ray: "Number of uv indices
// must equal number of faces").
mesh2 {
	vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0> }
	uv_vectors { 2, <0, 0>, <1, 1> }
	face_indices { 2, <0, 1, 2>, <0, 2, 3> }
	uv_indices { 1, <0, 1, 1> }
}
