// args: --loop-limit 5000
// The budget is for the whole evaluation: two loops of 100 iterations
// each are within a per-loop limit of 5000, but 10000 together are not.
#for (I, 1, 100)
  #for (J, 1, 100)
  #end
#end
