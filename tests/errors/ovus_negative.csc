// POV-Ray: "Both Ovus radii must be positive"
ovus { -1, 0.5 }
