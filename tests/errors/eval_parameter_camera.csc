camera { location <0, 1, -5> lookat <0, 1, 0> }
