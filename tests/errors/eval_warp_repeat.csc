plane { y, 0 pigment { bozo warp { repeat x } } }
