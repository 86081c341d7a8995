// warp { turbulence ... } before any transform is the pattern's own
// turbulence, as in POV-Ray 3.7: its renders of 'warp { turbulence 0.6 }'
// and of 'turbulence 0.6' on this gradient are identical (mae 0, povray
// +W64 +H48), and both planes below dump alike.
plane { y, 0 pigment { gradient x warp { turbulence 0.6 octaves 3 omega 0.4 lambda 3 } scale 2 } }
plane { y, 0 pigment { gradient x turbulence 0.6 octaves 3 omega 0.4 lambda 3 scale 2 } }
