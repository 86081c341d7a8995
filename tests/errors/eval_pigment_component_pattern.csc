sphere { 0, 1 pigment { bozo filter 0.5 } }
