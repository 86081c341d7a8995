// args: --loop-limit 1000
// Macro calls count against the same budget as loop iterations: this
// tree of calls is only 20 deep, but has 2^21 - 1 calls.
#macro Tree(N)
  #if (N > 0) Tree(N - 1) Tree(N - 1) #end
#end
Tree(20)
