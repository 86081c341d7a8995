// The translation sweep's scene: a glass octahedron, a closed mesh of 8
// triangles, on a checkered floor under a point light, with the caustic
// it throws.  Everything (camera, light, floor, mesh) is moved by
// T = <TX, TY, TZ> (-D TX=... and so on).  Far from the origin float corners would quantise a
// 1-unit mesh (spacing 0.008 at 1e5); the image must not change.
#version 3.7;
#ifndef (TX) #declare TX = 0; #end
#ifndef (TY) #declare TY = 0; #end
#ifndef (TZ) #declare TZ = 0; #end
#declare T = <TX, TY, TZ>;
global_settings {
  assumed_gamma 1 max_trace_level 8
  caustics { #ifdef (NoCaustics) off #end density 60000 }
}
camera { location <0, 2.5, -3> + T look_at <0, 0.5, 0> + T angle 50 right x*4/3 }
light_source { <-2, 5, 2> + T color rgb 1 }
plane { y, 0
  pigment { checker color rgb 0.9 color rgb 0.4 scale 0.25 }
  finish { ambient 0 diffuse 0.7 }
  translate T }
#declare P = array[6] { <1, 0, 0>, <-1, 0, 0>, <0, 1, 0>, <0, -1, 0>, <0, 0, 1>, <0, 0, -1> };
mesh {
  #for (I, 0, 1) #for (J, 2, 3) #for (K, 4, 5)
    triangle { P[I], P[J], P[K] }
  #end #end #end
  inside_vector <0.3, 0.2, 0.1>
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 phong 0.5 reflection { 0, 1 fresnel on } }
  interior { ior 1.5 }
  scale 0.6 rotate <20, 30, 0> translate <0, 0.65, 0>
  translate T
}
