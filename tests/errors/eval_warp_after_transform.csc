plane { y, 0 pigment { bozo scale 2 warp { turbulence 1 } } }
