// args: -W 48 -H 36
// Every random choice of the eye pass at once: a jittered area light,
// adaptive anti-aliasing (jittered sub-pixel points) look_at <0, 0.6, 0> angle 45 right x*4/3 }
light_source { <-3, 6, -4> color rgb 1
	area_light <1.5, 0, 0>, <0, 0, 1.5>, 3, 3 jitter adaptive 0 }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 }
	finish { reflection 0.2 } }
sphere { <0, 1, 0>, 1
	pigment { color rgbf <1, 1, 1, 0.9> }
	finish { ambient 0 diffuse 0.1 phong 0.8 phong_size 80
		 reflection { 0, 1 fresnel on } conserve_energy }
	interior { glass { nd 1.65 abbe 25 } } }
sphere { <1.8, 0.5, 0.8>, 0.5 pigment { color rgb <0.9, 0.5, 0.2> }
	finish { specular 0.5 roughness 0.03 } }
