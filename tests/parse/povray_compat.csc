// POV-Ray syntax read since session 2: the trees they make.
#declare A = < -1 0 2 >;
#declare B = <1 -1 0>;
#declare C = <1, 2 3>;
#declare deprecated once "old" D = 1;
#local deprecated "old" E = 2;
#declare F = function(x, y) { x * y }
#declare G = function { 1 }
#declare H = (#if (A.x < 0) 1 #else #local K = 2; K #end);
#if (D) merge { #else union { #end sphere { 0, 1 } }
#switch (D) #case (1) #else #case (2) #break #end
#fopen Out "f.txt" write
#write (Out, "x", uint8 3)
#read (Out, V)
#fclose Out
#macro Pair(A B,) A + B #end
#macro Split(ToFile)
  #if (ToFile) #write (F, "{", #else sphere { #end 0, 1
  #if (ToFile) "}") #else } #end
#end
