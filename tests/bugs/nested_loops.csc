#for (I, 1, 10000)
#for (J, 1, 10000)
#for (K, 1, 10000)
#end
#end
#end
