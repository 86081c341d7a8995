// magnet takes its formula, then mandel or julia.
plane { y, 0 pigment { magnet 1 bozo 30 } }
