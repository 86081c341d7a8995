// POV-Ray 3.7's other projections: their angle does not rescale the
// direction (only a perspective or orthographic camera's does), cylinder
// takes its type 1..4, spherical's second angle defaults to half the first.
// POV-Ray 3.7 renders these the same (tests/cli/pov_cameras.sh).
camera { cylinder 3 angle 120 location <0, 1, -3> look_at <0, 1, 0> }
camera { spherical angle 200 location <0, 1, -3> look_at <0, 1, 0> }
