// The scale sweep's height field: a glass dome (a smooth height field of
// dome.pgm over a glass box, as a merge) on a checkered floor under a
// point light, focusing a caustic, every length times S (-D S=...).
#version 3.7;
#ifndef (S) #declare S = 1; #end
global_settings {
  assumed_gamma 1 max_trace_level 6
  caustics { #ifdef (NoCaustics) off #end density 60000 }
}
camera { location <0, 3.5, -4>*S look_at <0, 0.3, 0>*S angle 55 right x*4/3 }
light_source { <-1, 5, 1>*S color rgb 1 }
plane { y, 0
  pigment { checker color rgb 0.9 color rgb 0.4 scale 0.5*S }
  finish { ambient 0 diffuse 0.7 } }
intersection {
  height_field { pgm "dome.pgm" smooth translate <-0.5, 0, -0.5> }
  box { <-0.45, -1, -0.45>, <0.45, 2, 0.45> }
  scale <2, 0.8, 2>*S translate y*1.2*S
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 phong 0.5 reflection { 0, 1 fresnel on } }
  interior { ior 1.5 } }
