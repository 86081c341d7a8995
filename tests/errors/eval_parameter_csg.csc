difference { box { -1, 1 } sphere { 0, 1.2 } inverce }
