union { sphere { 0, 1 } sphere { x, 1 } split_unoin off }
