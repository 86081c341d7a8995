// A macro argument that is a lone identifier is passed by reference, as in
// POV-Ray 3.7: what the macro leaves in the parameter, by #local or
// #declare, element by element in an array, goes back to the caller's
// name, also a caller's #local; an expression is passed by value.
// POV-Ray 3.7 prints the same lines (checked).  tracevines.pov grows its
// vines by this.
#macro SetL(A) #local A = 5; #end
#macro SetD(A) #declare A = 7; #end
#macro Outer()
  #local Q = 1;
  SetL(Q)
  #debug concat("after local-set Q=", str(Q, 0, 0), "\n")
  #local R = 1;
  SetD(R)
  #debug concat("after declare-set R=", str(R, 0, 0), "\n")
#end
Outer()
#declare G = 1;
SetL(G)
#debug concat("global G after local-set=", str(G, 0, 0), "\n")
#macro SetE(A) #declare A[1] = 9; #end
#declare Arr = array[3] {1, 2, 3}
SetE(Arr)
#debug concat("Arr[1]=", str(Arr[1], 0, 0), "\n")
#macro Swap(A, B) #local T = A; #local A = B; #local B = T; #end
#declare X = 1; #declare Y = 2;
Swap(X, Y)
#debug concat("X=", str(X, 0, 0), " Y=", str(Y, 0, 0), "\n")
#macro Inc(A) #local A = A + 1; #end
#macro Outer2() #local Z = 10; Inc(Z) Inc(Z) #debug concat("Z=", str(Z, 0, 0), "\n") #end
Outer2()
#declare S = "a";
#macro App(Q) #local Q = concat(Q, "b"); #end
App(S) App(S)
#debug concat("S=", S, "\n")
#macro Expr(A) #local A = 5; #end
#declare W = 1;
Expr(W + 0)
#debug concat("W=", str(W, 0, 0), "\n")
#macro Gone(A) #undef A #end
#declare U = 3;
Gone(U)
#debug concat("U=", str(U, 0, 0), "\n")
