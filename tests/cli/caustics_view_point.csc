// Issue 22's slab (tests/analytic/caustics_slab_view.csc) under a point
// light: the floor under the glass slab is seen near and far, so a ray
// grid graded by what each item buffer column and row of the light asks
// (raygrid.h) shoots fewer rays than one as dense as the nearest floor
// asks.  caustics_view_point.ref.exr is this scene shot uniformly
// (-D View_Density=0: 3.5 M rays, the ray budget's) at 64 x 48, --no-aa.
// -D Disp=1 makes the slab dispersive, shot as three wavefronts on one
// graded grid (caustics_view_point_disp.ref.exr: its render when a
// dispersed light was only pruned, its grid uniform).
#version 3.7;
#ifndef (View_Density) #declare View_Density = 1; #end
#ifndef (Disp) #declare Disp = 0; #end
global_settings { assumed_gamma 1 #if (Disp) spectral_samples 3 #end
  photons { spacing 0.04 }
  caustics { view_density View_Density } }
camera { location <0, 4, -6> look_at <0, 0, 0> angle 50 }
light_source { <0, 30, 0> color rgb 1 }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0.6 } }
box { <-10, 8, -20>, <10, 9, 20>
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 #if (Disp) dispersion 1.05 #end } }
