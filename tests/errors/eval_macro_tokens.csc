// A macro body where a directive splits a block or a list is read by
// POV-Ray token by token; cscene decides such an #if when the macro is
// called (tests/eval/macro_tokens.csc), which it cannot inside a loop of
// the body: the call is an error there.
#macro Heights(N)
  mesh2 { vertex_vectors { N,
  #local I = 0;
  #while (I < N)
    #if (I = N - 1)
      <I, 0, 0> }
    #else
      <I, 0, 0>,
    #end
    #local I = I + 1;
  #end
  face_indices { 1, <0, 1, 2> } }
#end
#debug "defined\n"
object { Heights(3) }
