// args: --loop-limit 10
// An #include counts too: a file including itself in a loop.
#for (I, 1, 100)
  #include "eval_budget_include.inc"
#end
