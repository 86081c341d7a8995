// a function calling an unknown one: the compile stopped with its arrays
// on the heap, a leak (fuzz_render)
#declare F = function { x + 1 }
#declare P = function { F(x, y, z) * 2 + G0(y) }
