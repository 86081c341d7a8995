// POV-Ray 3.7's syntax that example scenes use and cscene once refused,
// each checked against POV-Ray 3.7 (povray +I this.csc -D +W1 +H1: the
// same #debug output).
#version 3.7;
// Commas between array elements are optional, a trailing one too
// (tiling.pov, allpatterns.pov, lemon.inc); expressions are greedy.
#declare A = array[3] { 1 2, 6 -1, };
#declare B = array[2][2] { {1 2} {3 4} };
#declare C = array[2] { "one" "two" };
#declare D = array[2] { <1, 2> <3, 4> };
#debug concat(str(A[0], 0, 0), " ", str(A[1], 0, 0), " ", str(A[2], 0, 0), " ",
              str(B[1][0], 0, 0), " ", C[1], " ", vstr(2, D[1], ",", 0, 0), "\n")
// A trailing comma in a vector (float4.pov's rgb<0.2,0.1,0.5,>).
#declare V = <1, 2, 3,>;
#debug concat(vstr(3, V, ",", 0, 0), "\n")
// A macro's arguments: commas optional (o_shapes.pov's "off off <100,100>"),
// and an argument that is no number ends where it ends (shapes.pov's
// "Align_Object(Center_Object(...) -y, <0, 0, 0>)").
#macro Three(P, Q, R)
  #debug concat(str(P, 0, 0), " ", vstr(2, Q, ",", 0, 0), " ", str(R, 0, 0), "\n")
#end
Three(off <100, 100> 7)
#macro Pair(O, D)
  #debug concat(vstr(3, max_extent(O), ",", 0, 0), " ", vstr(3, D, ",", 0, 0), "\n")
#end
#declare Ball = sphere { 0, 1 }
Pair(Ball -y)
Pair(Ball + 2 * x)
// #declare's value may come from a directive, which POV-Ray reads as
// tokens: #ifdef (whiltile.pov), #if, #include (meshcam_ortho_demo.pov).
#declare S =
#ifdef (NOT_DEFINED)
  1;
#else
  2;
#end
#declare T = #if (S = 2) "two"; #else "other"; #end
#declare M = #include "pov_tokens.inc"
#debug concat(str(S, 0, 0), " ", T, " ", vstr(3, max_extent(M), ",", 0, 0), "\n")
// POV-Ray 3.1's "default { }" is #default.
default { finish { ambient 0.3 } }
// A colour without a base: components set on black (whiltile.pov).
#declare P = pigment { gradient y colour_map { [0 blue 0.4] [1 red 1 green 0.5] } }
#debug "done\n"
