// Calls: builtin functions and macros alike, with and without arguments.
#declare A = f();
#declare B = vrotate(<1, 0, 0>, <0, 90, 0>);
#declare C = max(1, min(2, 3)) + abs(-4);
#declare D = g (1);
#declare E = concat("a", str(pi, 0, 2));
#declare F = M(texture { T }, (1 < 2), rgb 1);
// A macro's arguments are arithmetic, as in POV-Ray 3.7 (which says
// "Expected ')', < found instead" to M(1 < 2)), and commas between them
// optional: M(off <1, 2>) passes a float and a vector.  A builtin's are
// full expressions.
#declare G = M(off <1, 2> 3 -1, Obj -y);
#declare H = select(1 < 2, 3, 4);
