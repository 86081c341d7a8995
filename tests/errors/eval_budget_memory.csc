// Arrays count against the memory budget (4 GiB) when declared, before
// their elements are allocated: 1000 arrays of 1e5 elements each would
// take 4.8 GB.
#declare A = array[1000];
#for (I, 0, 999)
  #declare A[I] = array[100000];
#end
