// A location beyond float's range, written directly.
camera { location <0, 1e39, -5> look_at 0 }
sphere { 0, 1 }
