// POV-Ray 3.7 turns an ovus whose top radius is at least twice its bottom
// radius into its top sphere, with a warning; POV-Ray 3.8 raises a lemon's
// inner radius too small to reach both rims to the least that does, with
// a warning (here 0.5 for rims of 0 over an axis of 1)
ovus { 0.5, 1 }
lemon { <0, 1, 0>, 0, <0, 0, 0>, 0, 0.1 }
