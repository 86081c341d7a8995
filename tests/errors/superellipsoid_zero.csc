// POV-Ray's exponents e and n must be positive
superellipsoid { <0, 1> }
