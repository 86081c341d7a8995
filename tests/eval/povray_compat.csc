// POV-Ray 3.7's syntax that cscene's item grammar once refused, each
// checked against POV-Ray 3.7 (povray +I this.csc -D: the same #debug
// output, apart from the deprecation warnings' form).
#version 3.7;
// Commas between vector components may be left out (woods.inc); the
// expression is greedy, so <1 -1 0> is <1-1, 0>.
#declare A = < -1 0 2 >;
#declare B = <1 -1 0>;
#declare C = <1, 2 3>;
#debug concat(vstr(3, A, ",", 0, 1), " | ", vstr(2, B, ",", 0, 1), " | ",
              vstr(3, C, ",", 0, 1), " | ", str(vlength(<3 4>), 0, 1), "\n")
// #else between clauses of a #switch runs when none before it matched,
// and falls through into the next clause until #break.
#macro Pick(V)
  #switch (V)
    #case (1) #debug "one "
    #else #debug "else "
    #case (2) #debug "two "
    #break
    #case (3) #debug "three "
  #end
  #debug "\n"
#end
Pick(1)
Pick(2)
Pick(3)
Pick(4)
// #if inside parentheses gives a value (math.inc's Interpolate).
#macro Lerp(T, Method)
  (#if (Method != 0)
     pow(T, Method)
   #else
     #local F = (1 - cos(T * pi)) * 0.5;
     F
   #end)
#end
#debug concat(str(Lerp(0.25, 2), 0, 6), " ", str(Lerp(0.25, 0), 0, 6), " ",
              str(2 * (#if (1) 3 #else 4 #end), 0, 1), "\n")
// #if choosing the opening of a block (shapes.inc's Bevelled_Text).
#macro Group(UseMerge)
  #if (UseMerge)
    merge {
  #else
    union {
  #end
    sphere { 0, 1 }
    sphere { x, 1 }
  }
#end
#declare U = Group(0);
#declare M = Group(1);
#debug concat(vstr(3, max_extent(U), ",", 0, 1), " ",
              vstr(3, min_extent(M), ",", 0, 1), "\n")
// A deprecated identifier warns where it is used (glass_old.inc); with
// 'once' only the first time.
#declare deprecated once "Old is deprecated" Old = 3;
#declare deprecated "Old2 is deprecated" Old2 = 4;
#debug concat(str(Old + Old + Old2, 0, 0), "\n")
// Declaring what cscene lacks is no error until it is used: a function
// (functions.inc, math.inc), a layered texture (textures.inc), the file
// directives in a macro never called (strings.inc).
#declare F = function(x, y) { x * x + y }
#declare G = function { pigment { rgb 1 } }
#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt 0.5 } }
#macro Save(S)
  #fopen Out "out.txt" write
  #write (Out, S, "\n", uint8 65)
  #read (Out, S)
  #fclose Out
#end
#ifdef (F) #ifdef (T) #debug "declared\n" #end #end
// A semicolon between items is ignored (meshmaker.inc's FindPoint).
#macro Point(U) #local P = U * x; P + y; #end
#declare Q = Point(2);
#debug concat(vstr(3, Q, ",", 0, 1), "\n")
