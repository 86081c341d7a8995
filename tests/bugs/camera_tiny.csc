// A camera 6e-6 units from what it looks at was refused as "location and
// look_at must be different points", an absolute test, while the same
// view made with scale 1e-6 rendered (issue 18).
camera { location <0, 2e-6, -5e-6> look_at 0 }
sphere { 0, 1e-6 }
