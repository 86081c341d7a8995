// Extreme indices of refraction: a glass sphere of index N (-D N=...)
// over a checkered floor under a point light, casting its caustic.  At
// N = 1.0001 the sphere barely bends light (deflections of 1e-4 rad,
// Fresnel reflectance 2.5e-9), so the image must be the one at N = 1.
// The sphere is a photons target so that it is a caster at N = 1 too
// (a clear ball of index 1 bends nothing and is no caster of its own:
// the eye pass would light the floor through it by shadow rays, without
// the spreading behind a pass-through caster that caustics.h describes,
// mrse 0.07 from the light pass's image); at N = 4 (reflectance 0.36 at normal incidence, a critical angle of
// 14.5 degrees) only finiteness is asked.
#version 3.7;
#ifndef (N) #declare N = 1.5; #end
#ifndef (Negative) #declare Negative = 1; #end
global_settings { assumed_gamma 1 max_trace_level 10 caustics { density 60000 negative_shadows Negative } }
camera { location <0, 3.5, -4> look_at <0, 0.3, 0> angle 55 right x*4/3 }
light_source { <-3, 5, 3> color rgb 1 }
plane { y, 0
  pigment { checker color rgb 0.9 color rgb 0.4 scale 0.5 }
  finish { ambient 0 diffuse 0.7 } }
sphere { <0, 1, 0>, 1
  pigment { color rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
  interior { ior N }
  photons { target } }
