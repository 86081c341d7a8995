// A ball lens in haze (media_beam_lens.sh): a parallel light through a
// round hole of radius 0.1 in a black plate onto a glass ball (radius 1,
// ior 1.5, centred at the origin), in an atmosphere of isotropic
// scattering 0.01.  The light pass's beams carry the focused cone below
// the ball (paraxial focus at y = -1.5); nothing else lights the haze
// there.  The orthographic view from -z sees x in [-0.2, 0.2] and y in
// [-2, -1]; a black wall at z = 1 ends its rays.
#version 3.7;
global_settings { assumed_gamma 1 photons { spacing 0.004 } }
camera { orthographic location <0.00125, -1.5, -5> look_at <0.00125, -1.5, 0>
	right x*0.4 up y*1 }
light_source { <0, 10, 0> color rgb 1 parallel point_at <0, 0, 0> }
difference {
	box { <-12, 2.2, -12>, <12, 2.3, 12> }
	cylinder { <0, 2, 0>, <0, 2.5, 0>, 0.1 }
	pigment { rgb 0 } finish { ambient 0 diffuse 0 }
}
sphere { 0, 1 pigment { rgbf 1 } finish { ambient 0 diffuse 0 }
	interior { ior 1.5 } }
// hollow: the camera is in the plane's half-space, where (POV-Ray) a
// solid that is not hollow shuts media off
plane { z, 1 pigment { rgb 0 } finish { ambient 0 diffuse 0 } hollow }
media { scattering { 1, 0.01 } }
