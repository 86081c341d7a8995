// Issue 16: a weak biconvex lens (f = 4) 2 above the top of a curved
// receiver, a sphere of radius 2: the analytic sphere (Mesh = 0) or a
// tessellated one with smooth normals (Mesh = 1: a latitude-longitude
// mesh2 of 48 x 24 cells, its poles turned away from the caustic).  The
// camera looks straight down; caustics_mesh.sh compares the two
// caustics pixel by pixel.  Before meshes had charts across their faces
// (render/mesh_atlas.c) each triangle was its own chart, and the
// caustic showed the triangles (errors to 35 %).
#version 3.7;
#ifndef (Mesh) #declare Mesh = 0; #end
#ifndef (Spacing) #declare Spacing = 0.008; #end
global_settings { assumed_gamma 1 photons { spacing Spacing }
  caustics { max_depth 3 } }
camera { orthographic location <0, 10, 0> direction <0, -1, 0>
  right -1.2 * x up 1.2 * z }
light_source { <0, 10, 0> color rgb 1 parallel point_at <0, 0, 0>
  photons { reflection off } }
#declare Receiver = texture { pigment { rgb 1 } finish { ambient 0 diffuse 1 } }
#declare Nu = 48; #declare Nv = 24;
#macro Point(I, J)
  <sin(pi * J / Nv) * cos(2 * pi * I / Nu), cos(pi * J / Nv),
   sin(pi * J / Nv) * sin(2 * pi * I / Nu)>
#end
#if (Mesh)
mesh2 {
  vertex_vectors { Nu * (Nv + 1),
    #for (J, 0, Nv) #for (I, 0, Nu - 1) Point(I, J), #end #end }
  normal_vectors { Nu * (Nv + 1),
    #for (J, 0, Nv) #for (I, 0, Nu - 1) Point(I, J), #end #end }
  face_indices { 2 * Nu * (Nv - 1),
    #for (J, 0, Nv - 1) #for (I, 0, Nu - 1)
      #local A = J * Nu + I; #local B = J * Nu + mod(I + 1, Nu);
      #if (J > 0) <A, B, A + Nu>, #end
      #if (J < Nv - 1) <B, B + Nu, A + Nu>, #end
    #end #end }
  scale 2 rotate <90, 10, 0> translate <0, -1, 0> texture { Receiver } }
#else
sphere { 0, 2 rotate <90, 10, 0> translate <0, -1, 0> texture { Receiver } }
#end
intersection { sphere { <0, -0.925, 0>, 4 } sphere { <0, 6.925, 0>, 4 }
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } photons { target refraction on reflection off }
  no_image }
