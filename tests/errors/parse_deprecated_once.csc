#declare deprecated twice "old" A = 1;
