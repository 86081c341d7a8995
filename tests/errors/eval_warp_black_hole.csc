plane { y, 0 pigment { bozo warp { black_hole <0, 0, 0>, 1 } } }
