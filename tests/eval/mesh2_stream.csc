// A mesh2 whose sections are emitted by loops and macros, as streamed
// sections read them: a texture index after some faces, normals by
// normal_indices for the first faces only.  The expected scene is the
// evaluator's from when sections were lists read whole.
#macro Corner(I) <mod(I, 3), div(I, 3), 0.1 * I>, #end
mesh2 {
  vertex_vectors { 9, #for (I, 0, 8) Corner(I) #end }
  normal_vectors { 2, <0, 0, 2>, z + 0.1 * x }
  texture_list { 2, texture { pigment { rgb x } } texture { pigment { rgb y } } }
  face_indices { 5,
    #for (I, 0, 1)
      <3 * I, 3 * I + 1, 3 * I + 4>, #if (I = 1) 1, #end
      <3 * I, 3 * I + 4, 3 * I + 3>,
    #end
    <0, 2, 8> 0
  }
  normal_indices { 2, <0, 1, 0>, #for (I, 0, 2) #if (I = 1) 1 #end #end }
  inside_vector y
  pigment { rgb 1 }
}
