#declare A = array[10000];
#for (I, 0, 9999)
  #declare A[I] = array[100000];
#end
