#declare G = glass { nd 1.52 abe 64 }
