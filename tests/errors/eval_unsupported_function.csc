#declare S = sphere { 0, 1 }
#declare P = inside(S, <0, 5, 0>);
