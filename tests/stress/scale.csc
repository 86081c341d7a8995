// The scale sweep's scene: a glass sphere on a checkered floor under a
// point light, and the caustic the sphere focuses on the floor; with
// -D Blob=1 the sphere is a blob of one component, with -D Julia=1 a
// Julia set (c = 0: the unit ball).  Every
// length is multiplied by S (-D S=...): the camera, the light, the
// objects and the checker.  The light has no fade, so its irradiance
// does not depend on distance and the image must not depend on S.
#version 3.7;
#ifndef (S) #declare S = 1; #end
global_settings {
  assumed_gamma 1 max_trace_level 6
  caustics { #ifdef (NoCaustics) off #end density 60000 }
}
camera { location <0, 3.5, -4>*S look_at <0, 0.3, 0>*S angle 55 right x*4/3 }
light_source { <-3, 5, 3>*S color rgb 1 }
plane { y, 0
  pigment { checker color rgb 0.9 color rgb 0.4 scale 0.5*S }
  finish { ambient 0 diffuse 0.7 } }
#declare Glass = material {
  texture {
    pigment { color rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 phong 0.5 reflection { 0, 1 fresnel on } } }
  interior { ior 1.5 } }
#ifdef (Blob)
// the same sphere as a blob: (1 - r^2 / 2)^2 = 0.25 at r = 1
blob { threshold 0.25 sphere { 0, sqrt(2), 1 } scale S translate <0, 1, 0>*S
  material { Glass } }
#elseif (defined(Julia))
// the same sphere as a Julia set: c = 0 keeps the unit ball (to 1e-10)
julia_fractal { <0, 0, 0, 0> quaternion sqr max_iteration 12 precision 50
  scale S translate <0, 1, 0>*S material { Glass } }
#else
sphere { <0, 1, 0>*S, S material { Glass } }
#end
