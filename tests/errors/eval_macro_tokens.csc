// A macro body where a directive splits a block or a list is read by
// POV-Ray token by token; cscene defines the macro (so shapes.inc runs)
// and reports the body's syntax errors when it is called.
#macro Heights(ToFile)
  #if (ToFile)
    #write (F, "mesh2 { vertex_vectors { 3,",
  #else
    mesh2 { vertex_vectors { 3,
  #end
  <0, 0, 0>, <1, 0, 0>, <0, 1, 0>
  #if (ToFile)
    "} }")
  #else
    } face_indices { 1, <0, 1, 2> } }
  #end
#end
#debug "defined\n"
object { Heights(0) }
