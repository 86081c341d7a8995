#macro Two() 1 2 #end
#declare A = Two();
