// User functions called from the scene language: operators, builtins,
// parameters by name, declared floats taken when the function is made,
// functions calling functions, a colour-valued pigment function; the
// values are POV-Ray 3.7's (tests/cli/fn_values.sh compares more with
// povray itself)
#declare K = 3;
#declare F = function { x*x + y - z/2 }
#declare G = function(a, b) { select(a, b, -b) + max(a, b, K) }
#declare K = 100;
#declare H = function { F(x, y, z) * 2 + (x < y) + (x = 1 & y > 0) }
#debug concat(str(F(1, 2, 3), 0, 6), " ", str(G(-1, 4), 0, 6), " ", str(G(2, 4), 0, 6), " ", str(H(1, 2, 3), 0, 6), "\n")
#declare P = function { pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } }
#declare C = P(0.25, 0, 0);
#debug concat(vstr(5, C, ", ", 0, 3), " ", str(P(0.5, 0, 0).blue, 0, 3), "\n")
// vturbulence: a vector on cscene's noise (its values are not POV-Ray's)
#declare V = vturbulence(2, 0.5, 6, <0.3, 0.2, 1.7>);
#if (vlength(V) > 0 & vlength(V) < 2) #debug "vturbulence: a small displacement\n" #end
