// function { transform { ... } }: a vector function of (x, y, z), the
// point transformed, with transform identifiers and inverse; its
// components in other functions; transforms.inc's vtransform and
// vinv_transform, declared here as there; transform identifiers in a
// pattern function.  transform_functions.out is what POV-Ray 3.7.0.10
// printed for this file (povray -D +W1 +H1); cscene must print the same.
#version 3.7;
#macro vtransform(vec, trans)
   #local fn = function { transform { trans } }
   (fn(vec.x, vec.y, vec.z))
#end
#macro vinv_transform(vec, trans)
   #local fn = function { transform { trans inverse } }
   (fn(vec.x, vec.y, vec.z))
#end
#declare T = transform { rotate <10, 20, 30> translate <1, 2, 3> scale 2 }
#declare TI = transform { T inverse }
#declare V = vtransform(<1, 0.5, -2>, T);
#debug concat("vtransform ", vstr(3, V, ", ", 0, 6), "\n")
#declare W = vinv_transform(V, T);
#debug concat("vinv_transform ", vstr(3, W, ", ", 0, 6), "\n")
#declare F = function { transform { T } }
#declare G = function { transform { TI scale <1, -1, 2> } }
#declare H = function { F(x, y, z).x + G(x, y, z).y * 2 - F(z, y, x).z }
#debug concat("F ", vstr(3, F(1, 2, 3), ", ", 0, 6), "\n")
#debug concat("G ", vstr(3, G(1, 2, 3), ", ", 0, 6), "\n")
#debug concat("H ", str(H(1, 2, 3), 0, 6), "\n")
#declare P = function { pattern { gradient x transform T } }
#declare Q = function { pattern { gradient y transform { T inverse } scale 0.5 } }
#debug concat("P ", str(P(1, 2, 3), 0, 6), " Q ", str(Q(-1, 0.3, 2), 0, 6), "\n")
// "#declare T2 = transform T", the name without braces, as
// transforms.inc's users write it; then in an object and a function
#declare T2 = transform T
#declare T3 = transform TI
#debug concat("T2 ", vstr(3, vtransform(<1, 0.5, -2>, T2), ", ", 0, 6),
	      " T3 ", vstr(3, vtransform(V, T3), ", ", 0, 6), "\n")
#declare S = sphere { 0, 1 transform T2 }
#debug concat("S ", vstr(3, max_extent(S), ", ", 0, 4), "\n")
