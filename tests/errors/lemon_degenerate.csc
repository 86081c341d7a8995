// POV-Ray: "Degenerate lemon": its apex is its base
lemon { <0, 1, 0>, 0.2, <0, 1, 0>, 0.2, 1 }
