plane { y, 0 pigment { bozo warp { repeat <1, 1, 0> } } }
