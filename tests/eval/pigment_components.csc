// A colour component after a pigment's colour changes it, as POV-Ray 3.7
// reads 'pigment { White filter 0.95 }' (interior/crystal.pov); POV-Ray
// reads this file without error (povray +W8 +H6 -D).
#declare White = rgb 1;
sphere { 0, 1 pigment { White filter 0.95 } }
sphere { 0, 1 pigment { White transmit 0.5 red 0.2 green 0.3 blue 0.4 } }
