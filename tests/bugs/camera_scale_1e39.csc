// A camera scaled by 1e39 put its rays' origins beyond float's range and
// the BVH traversal overran its stack (SIGSEGV).
camera { location <0, 2, -5> look_at 0 scale 1e39 }
sphere { 0, 1 }
