// args: -I /usr/share/povray-3.7/include
// Macros that work on tokens: an #if that opens a block or an argument
// list in one branch, closed after it, as POV-Ray's directives allow
// (they work on tokens).  shapes.inc's HF_Square builds its mesh2 through
// HFCreate_, whose #if (WriteFile) opens either a #write( or a mesh2 {.
// macro_tokens.out is what POV-Ray 3.7.0.10 printed for this file
// (povray -D +W1 +H1 +L/usr/share/povray-3.7/include); cscene must print
// the same.
#version 3.7;
#include "shapes.inc"
#macro Shape(Kind, R)
  #if (Kind = 0)
    sphere { <1, 2, 3>,
  #elseif (Kind = 1)
    box { <1, 2, 3> - R, <1, 2, 3> +
  #else
    cylinder { <1, 2, 3>, <1, 2, 3> + y, 
  #end
  R }
#end
#macro Pair()
  #ifndef (Merge)
    union {
  #else
    #if (Merge) merge { #else intersection { #end
  #end
    Shape(0, 1) Shape(1, 0.5)
  }
#end
#macro Show(Name, O)
  #debug concat(Name, " ", vstr(3, min_extent(O), ", ", 0, 4), " / ",
		vstr(3, max_extent(O), ", ", 0, 4), "\n")
#end
#declare K = 0;
#while (K < 3)
  Show(concat("Shape ", str(K, 0, 0)), Shape(K, 0.25))
  #declare K = K + 1;
#end
Show("union", Pair())
#declare Merge = 1;
Show("merge", Pair())
#declare Merge = 0;
Show("intersection", Pair())
#declare F = function { x * x - z }
Show("HF_Square", HF_Square(F, off, off, <8, 6>, on, "", <-1, 0, -2>, <2, 1, 3>))
Show("HF_Sphere", HF_Sphere(F, off, on, <6, 5>, off, "", <0, 1, 0>, 2, 0.5))
