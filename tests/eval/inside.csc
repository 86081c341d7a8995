// inside(OBJECT, POINT) while the scene is read: the same #debug output as
// POV-Ray 3.7 (povray -D +W1 +H1) on primitives, CSG, inverse, a plane.
#declare S = sphere { 0, 1 scale <2, 1, 1> translate x }
#declare D = difference { box { -1, 1 } sphere { 0, 0.5 } }
#declare I = sphere { 0, 1 inverse }
#declare U = union { box { -1, 0 } cylinder { 0, 2 * y, 0.5 } rotate 90 * z }
#declare T = torus { 1, 0.25 }
#declare C = cone { 0, 1, y, 0 }
#declare P = plane { y, 1 }
#macro Show(O, V) str(inside(O, V), 0, 0) #end
#debug concat(Show(S, <2.9, 0, 0>), Show(S, <3.1, 0, 0>), Show(S, -0.9 * x),
              Show(D, 0), Show(D, 0.9), Show(I, 0), Show(I, 2),
              Show(U, <-1, 0.2, 0>), Show(U, <-1, -0.2, 0>), Show(U, <0.5, 0.5, 0.5>),
              Show(T, x), Show(T, 0), Show(C, 0.1 * y), Show(C, 0.9 * y + 0.5 * x),
              Show(P, 0), Show(P, 2 * y), "\n")
