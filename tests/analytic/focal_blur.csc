// Focal blur's closed form (tests/analytic/focal_blur.sh): a flat white
// disc's image (an emissive sphere of radius 0.1 at depth D) seen by a
// lens of aperture A focused at depth F on a film 1 unit wide at depth 1.
// A point at depth D spreads over a circle of radius (A / 4) |1/F - 1/D|
// (the lens's radius is a quarter of the aperture, as POV-Ray's blur is).
#version 3.7;
#ifndef (A) #declare A = 0; #end
#ifndef (F) #declare F = 5; #end
#ifndef (D) #declare D = 10; #end
global_settings { ambient_light 1 }
camera { perspective location 0 direction z right x up y
  #if (A > 0) aperture A focal_point <0, 0, F> blur_samples 400 #end }
background { rgb 0 }
sphere { <0, 0, D>, 0.1 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
