// Volumetric caustics against single scattering in closed form: the slab
// of media_scatter.csc made a photons target, so that its light arrives
// by the light pass's beams (beams.h) instead of the eye pass's direct
// in-scattering (the casters block that for points in media with beams).
// The view ray at y = 0 gathers 0.3 * exp(-0.35) * (1 - exp(-0.7)) / 0.35,
// times the phase factor for -D Phase=5.
#version 3.7;
#ifndef (Phase) #declare Phase = 1; #end
global_settings { assumed_gamma 1 }
camera { orthographic location <0, 0, -5> look_at <0, 0, 10>
	right x*0.001 up y*0.001 }
light_source { <0, 10, 1> color rgb 1 parallel point_at <0, 0, 1>
	media_attenuation on }
box { <-1, -1, 0>, <1, 1, 2>
	pigment { rgbt 1 } finish { ambient 0 diffuse 0 } hollow
	photons { target }
	interior { media {
		absorption 0.2
		scattering { Phase, 0.3 extinction 0.5 eccentricity 0.4 }
	} }
}
