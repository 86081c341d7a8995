// A split #if (tests/errors/eval_macro_tokens.csc) whose condition the
// body sets before it: cscene decides the #if at the call, where POV-Ray
// decides it when it comes to it, so it refuses rather than guess.
#macro Piece(Round)
  #local Box = !Round;
  #if (Box) box { -1, #else sphere { 0, #end 1 }
#end
object { Piece(1) }
