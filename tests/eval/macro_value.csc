// A macro called inside an expression stands for the one value its body
// produces.  POV-Ray 3.7 substitutes the body's tokens instead, so there
// Ret() * 10 reads R + 1 * 10 and gives 12; cscene gives 30, as if the
// body were parenthesised.  A lone identifier is passed by reference, as
// in POV-Ray: SetTo(V) changes V to 99 (macro_by_reference has more).
// Not comparable with POV-Ray 3.7 by design (the difference above).
#macro Ret() #local R = 2; R + 1 #end
#declare X = Ret() * 10;
#debug concat(str(X, 0, 0), "\n")
#macro SetTo(P) #declare P = 99; #debug concat("inside P=", str(P, 0, 0), "\n") #end
#declare V = 1;
SetTo(V)
#debug concat("V=", str(V, 0, 0), "\n")
