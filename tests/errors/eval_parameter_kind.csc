cylinder { 0, y, 0.5 opne }
