// Strings that symbols hold are freed when the symbol no longer holds them
// (issue 18): values still in flight keep theirs until the statement ends.
#declare S = "a";
#macro Redeclare() #declare S = "b"; "c" #end
#declare T = concat(S, Redeclare(), S);
#debug concat(T, "\n")
#macro Local() #local X = concat("lo", "cal"); X #end
#declare Y = Local();
#debug concat(Y, Local(), "\n")
#declare S = S;
#declare S = concat(S, S);
#debug concat(S, "\n")
#undef S
#declare S = "again";
#debug concat(S, "\n")
#declare A = array[2] { S, T };
#declare S = "other";
#debug concat(A[0], A[1], S, "\n")
#macro Arg(P) #declare P = concat(P, "!"); #declare S = P; P #end
#debug concat(Arg(S), S, "\n")
#declare I = "loop";
#for (I, 1, 2) #declare W = concat("w", str(I, 0, 0)); #end
#debug concat(W, str(I, 0, 0), "\n")
#declare N = "strings_held.inc";
#include N
#debug concat(N, "\n")
#declare K = 0;
#while (K < 3) #declare S = concat(S, str(K, 0, 0)); #declare K = K + 1; #end
#debug concat(S, "\n")
