plane { y, 0 pigment { bozo control0 0.5 } }
