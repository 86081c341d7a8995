#declare F = 1;
#read (F, A)
