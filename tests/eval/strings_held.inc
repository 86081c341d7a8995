#declare N = concat("in", "cluded");
#local L = N;
#debug concat(L, "\n")
