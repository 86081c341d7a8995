// cscene solves polynomials up to order 6
poly { 7, <1, 2, 3> }
