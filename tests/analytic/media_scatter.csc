// Single scattering, closed form: a parallel light straight down (-y) on
// a slab of medium from y = -1 to 1 and z = 0 to 2, with absorption 0.2
// and isotropic scattering 0.3 of extinction 0.5 (sigma_t = 0.35).  The
// camera sees a thin band at y = 0 through the slab; light reaches it
// after 1 unit of medium (media_attenuation), so the view ray gathers
// 0.3 * exp(-0.35) * (1 - exp(-0.35 * 2)) / 0.35 over black.
// -D Phase=5 makes it Henyey-Greenstein of eccentricity 0.4, seen at 90
// degrees to the light: the phase factor (1 - g^2) / (1 + g^2)^1.5
// multiplies the answer.
// -D Wall=1 ends the view rays on a black wall at z = 2 inside a longer
// slab and turns media_attenuation off: the answer stays, as the light
// is dimmed by an interior's media whatever media_attenuation says
// (POV-Ray), and the samples on the wall, which the light grazes, are
// not shadowed by the wall itself.
#version 3.7;
#ifndef (Phase) #declare Phase = 1; #end
#ifndef (Wall) #declare Wall = 0; #end
global_settings { assumed_gamma 1 }
camera { orthographic location <0, 0, -5> look_at <0, 0, 10>
	right x*0.001 up y*0.001 }
light_source { <0, 10, 1> color rgb 1 parallel point_at <0, 0, 1>
	media_attenuation !Wall }
#if (Wall)
box { <-1, -1, 2>, <1, 1, 3> pigment { rgb 0 } finish { ambient 0 diffuse 0 } }
#end
box { <-1, -1, 0>, <1, 1, 2 + Wall>
	pigment { rgbt 1 } finish { ambient 0 diffuse 0 } hollow
	interior { media {
		absorption 0.2
		scattering { Phase, 0.3 extinction 0.5 eccentricity 0.4 }
	} }
}
