// A declared density (media4.pov) is a value of its own, not a pigment.
#declare D = density { spherical colour_map { [0 rgb 0] [1 rgb 1] } }
#declare D2 = density { D scale 2 }
sphere { 0, 1 pigment { D2 } }
