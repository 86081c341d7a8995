// A ball lens (n = 1.5, radius 1) focusing a parallel beam on a floor,
// caustics_lens.csc's, and a camera that looks at its focus (Away = 0) or
// at the floor 30 units aside (Away = 1), where no light of the lens
// lands.  View = 0 sets caustics { view_density off }: the light pass
// shoots the lens uniformly wherever the camera looks.
#version 3.7;
#ifndef (Away) #declare Away = 0; #end
#ifndef (View) #declare View = 1; #end
global_settings { assumed_gamma 1 photons { spacing 0.008 }
  caustics { view_density View } }
camera { orthographic location <30 * Away, 10, 0> direction -y
  right -3 * x up 3 * z }
light_source { <0, 10, 0> color rgb 1 parallel point_at <0, 0, 0> }
plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }
sphere { <0, 1.5, 0>, 1
  pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } no_image }
