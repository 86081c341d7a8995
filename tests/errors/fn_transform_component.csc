// a transform function gives a vector: a float function takes a component
#declare F = function { transform { scale 2 } }
#declare G = function { F(x, y, z) + 1 }
