// The power a beam scatters (media_beam_power.sh): a parallel light
// through a 0.2 x 0.2 hole in a black plate at y = 2.2 and a pass-through
// photons target below it, into an atmosphere of isotropic scattering
// 0.01 (no absorption; media_attenuation off, so the beam keeps its
// power).  Below the plate nothing is lit directly; a black wall at z = 1
// ends the view rays.  The orthographic view, 2 x 2 about the beam's
// stretch y = -0.5 .. 1.5, integrates to sigma_s * power * length times
// the view rays' extinction to the beam, exp(-0.01 * 5).  The view
// is off centre by a quarter pixel at 200 x 200: its samples then do not
// lie on the beam's sharp edges, where a sample's value is ambiguous.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <0.0025, 0.5, -5> look_at <0.0025, 0.5, 0>
	right x*2 up y*2 }
light_source { <0, 10, 0> color rgb 1 parallel point_at <0, 0, 0> }
difference {
	box { <-12, 2.2, -12>, <12, 2.3, 12> }
	box { <-0.1, 2, -0.1>, <0.1, 2.5, 0.1> }
	pigment { rgb 0 } finish { ambient 0 diffuse 0 }
}
box { <-0.15, 2, -0.15>, <0.15, 2.1, 0.15>
	pigment { rgbt 1 } finish { ambient 0 diffuse 0 } photons { target } }
// hollow: the camera is in the plane's half-space, where (POV-Ray) a
// solid that is not hollow shuts media off
plane { z, 1 pigment { rgb 0 } finish { ambient 0 diffuse 0 } hollow }
media { scattering { 1, 0.01 } }
