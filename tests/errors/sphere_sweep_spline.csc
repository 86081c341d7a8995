// POV-Ray: "Invalid type of interpolation": the spline comes first
sphere_sweep { 2, <0, 0, 0>, 1, <1, 0, 0>, 1 }
