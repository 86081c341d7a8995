// stdlib/colors.inc's colour-space macros against POV-Ray 3.7's
// colors.inc: the same #debug output from povray and from cscene (the
// test runs without -I, so the standard library's colors.inc is used).
#include "colors.inc"
#macro Show(C) vstr(5, C, ",", 0, 4) #end
#declare Cs = array[6] { <0.2, 0.4, 0.6, 0.1, 0.2>, <1, 0, 0, 0, 0>,
                         <0.9, 0.9, 0.2, 0, 0.5>, <0.5, 0.5, 0.5, 0, 0>,
                         <0.1, 0.8, 0.3, 0, 0>, <0.7, 0.1, 0.9, 0.3, 0> }
#for (I, 0, 5)
  #declare C = Cs[I];
  #declare HSL = CRGB2HSL(C);
  #declare HSV = CRGB2HSV(C);
  #debug concat(Show(HSL), " ", Show(CHSL2RGB(HSL)), "\n")
  #debug concat(Show(HSV), " ", Show(CHSV2RGB(HSV)), "\n")
#end
#debug concat(Show(CHSL2RGB(<200, 0.5, 0.7, 0, 0>)), " ",
              Show(CHSV2RGB(<-30, 1, 0.5, 0, 0>)), " ",
              Show(CHSV2RGB(<400, 0.25, 1, 0, 0>)), "\n")
#debug concat(Show(SpicyPink), " ", Show(Very_Light_Purple), " ",
              Show(Mica), " ", Show(NewMidnightBlue), "\n")
