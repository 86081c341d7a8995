// A ball lens: a glass sphere (n = 1.5, radius 1) under a parallel beam
// from straight above, its centre at the paraxial focal distance
// n R / (2 (n - 1)) = 1.5 over a white floor (the wall of issue 19).  The
// camera looks straight down through the sphere (no_image) with an
// orthographic view 3 wide, so each pixel is (3 / width)^2 of floor and
// its value is the irradiance relative to the direct light's.  Geometric
// optics with Fresnel gives the power within radius r of the focus
// (caustics_lens.sh).  Spacing sets POV-Ray's photons { spacing }.  Tilt
// (degrees) tilts the view toward -z with the same pixel-to-floor
// mapping, so that at 75 or more the sphere hides no part of r < 1.4 and
// may be seen (POV-Ray shoots no photons at a no_image target: bench/run
// renders its comparison so); 0, the default, looks straight down.
// Reflect = 1 makes it the lens of issue 19 as a user writes it, default
// glass: reflected wavefronts too, inside and out, to the default depth
// (the analytic values then leave out what reflections bring).
#version 3.7;
#ifndef (Spacing) #declare Spacing = 0.004; #end
#ifndef (Max_Rays) #declare Max_Rays = 4e6; #end
#ifndef (Reflect) #declare Reflect = 0; #end
global_settings { assumed_gamma 1 photons { spacing Spacing }
  caustics { #if (!Reflect) max_depth 2 #end max_rays Max_Rays } }
#ifndef (Tilt) #declare Tilt = 0; #end
#declare A = radians(Tilt);
camera { orthographic location 10 * <0, cos(A), -sin(A)>
  direction <0, -cos(A), sin(A)> right -3 * x
  up 3 * cos(A) * <0, sin(A), cos(A)> }
light_source { <0, 10, 0> color rgb 1 parallel point_at <0, 0, 0>
  photons { reflection Reflect } }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }
sphere { <0, 1.5, 0>, 1
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 }
  photons { target refraction on reflection Reflect }
  #if (Tilt = 0) no_image #end
}
