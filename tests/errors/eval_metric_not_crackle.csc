plane { y, 0 pigment { bozo metric 2 } }
