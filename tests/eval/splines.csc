// spline { } and S(t): POV-Ray 3.7's four kinds, their ends held, an
// entry whose parameter is taken already ignored, floats promoted and
// short vectors padded, a copy with more entries.  The output is
// POV-Ray's (povray -D +W1 +H1 on this file prints the same lines).
#declare L = spline { linear_spline 0, <0,0,0> 1, <1,2,0> 3, <2,0,4> 4, <0,1,1> }
#declare Q = spline { quadratic_spline 0, <0,0,0> 1, <1,2,0> 3, <2,0,4> 4, <0,1,1> }
#declare C = spline { cubic_spline -1, <1,1,0> 0, <0,0,0> 1, <1,2,0> 3, <2,0,4> 4, <0,1,1> 6, <3,3,3> }
#declare N = spline { natural_spline 0, <0,0,0> 1, <1,2,0> 3, <2,0,4> 4, <0,1,1> }
#declare T = array[7] { -1, 0.5, 1, 1.7, 2.5, 3.6, 5 }
#for (i, 0, 6)
#debug concat(str(T[i], 0, 2), " L ", vstr(3, L(T[i]), ",", 0, 6), " Q ", vstr(3, Q(T[i]), ",", 0, 6), "\n")
#debug concat(str(T[i], 0, 2), " C ", vstr(3, C(T[i]), ",", 0, 6), " N ", vstr(3, N(T[i]), ",", 0, 6), "\n")
#end
#declare F = spline { 0, 1  1, 3  2, 2 }
#declare G = spline { linear_spline 0, <1,2>  1, <3,4,5> }
#declare H = spline { G 0.5, <9,9,9> 1, <0,0,0> }
#debug concat(str(F(0.5).y, 0, 3), " ", vstr(3, G(0.5), ",", 0, 3), " ", vstr(3, H(0.25), ",", 0, 3), " ", vstr(3, H(1), ",", 0, 3), "\n")
// a spline function: a vector of t, its components read in functions
#declare SF = function { spline { cubic_spline -0.001, <0, 0, 0> 0.25, <0.25, 0.5, 0>
                                  0.5, <0.5, 0.1, 0> 0.75, <0.75, 0.9, 0> 1.001, <1, 0, 0> } }
#declare P = function { SF(x).y * 2 + SF(y).x }
#debug concat(vstr(3, SF(0.3), ",", 0, 6), " ", str(P(0.6, 0.4, 0), 0, 6), "\n")
