// sphere_sweep dumped with its spline, spheres and tolerance (default
// 1e-6, as POV-Ray's); POV-Ray 3.7 renders the same
// (tests/cli/povray_refs/sweeps.pov)
sphere_sweep { cubic_spline 4, <0, 0, 0>, 1, <1, 0, 0>, 0.5 <2, 1, 0>, 0.5, <3, 1, 0>, 1 }
sphere_sweep { linear_spline 2, <0, 0, 0>, 1, <1, 0, 0>, 0.5 tolerance 0.01 }
