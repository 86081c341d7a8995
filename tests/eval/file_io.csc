// args: -I tests/eval
// #fopen ... read and #read: floats, vectors and strings separated by
// commas, each read into a variable (declared); after the last
// value the handle is undefined, so that #while (defined(F)) reads the
// whole file.  POV-Ray 3.7 prints the same for this file (checked with
// povray +W8 +H6 -D, the data file beside it).
#fopen F "file_io.data" read
#read (F, A, B, C)
#debug concat(str(A, 0, 1), " <", vstr(3, B, ", ", 0, 1), "> ", C, "\n")
#declare N = 0;
#while (defined(F))
	#read (F, V)
	#declare N = N + 1;
#end
#debug concat("then ", str(N, 0, 0), " more, the last <", vstr(2, V, ", ", 0, 1), ">\n")
#fopen F "file_io.data" read
#fclose F
#debug concat("closed: ", str(defined(F), 0, 0), "\n")
