// Distribution 0 takes a mesh a ray (POV-Ray: "Rays per pixel must be
// <= number of meshes for distribution method #0").
#declare M = mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } }
camera { mesh_camera { 2, 0 mesh { M } } }
