// sun_catcher.csc: a sun catcher, a cut crystal hung in a window, throws
// little rainbows across the room.  A beam of sunlight (a cylinder light,
// as wide as the crystal) comes in from the window on the left; the
// crystal, a round brilliant (brilliant.inc) cut from dense flint glass,
// splits it into dozens of beams, one per facet path, and dispersion
// fans each out into a short spectrum on the walls and the floor.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa sun_catcher.csc

#version 3.7;
#include "quality.inc"
#include "brilliant.inc"

#declare At = <0, 1.6, 0>;        // where the crystal hangs
#declare Size = 0.3;             // its girdle radius

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 1.5e7 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
    negative_shadows off        // opaque shadows: the beam lights nothing else
  }
}

camera {
  location <-1.4, 1.3, -3.4>
  look_at <0.6, 1.3, 0.6>
  angle 58
}

// the sunbeam from the window, slanting down, just covering the crystal
light_source {
  At + <-6, 1.2, -1>, rgb 24
  cylinder point_at At radius 0.17 falloff 0.2 tightness 0
}

// the room's daylight, dim, casting no caustics
light_source { <-1, 4, -3>, rgb <0.3, 0.28, 0.25> shadowless photons { refraction off reflection off } }

// the crystal, its table turned towards the beam, on a thread
union {
  object {
    Tolkowsky_Brilliant()
    scale Size
    rotate <0, -40, 55>
    pigment { rgbf 1 }
    finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
    interior { glass "N-SF11" }
    photons { target refraction on reflection on }
  }
  cylinder { <0, Size, 0>, <0, 3, 0>, 0.004 pigment { rgb 0.9 } }
  translate At
}

// the room: a floor, a back wall and a right-hand wall, white
#declare Wall = texture { pigment { rgb <0.85, 0.8, 0.7> } finish { ambient 0 diffuse 0.85 } }
plane { y, 0 pigment { rgb <0.6, 0.5, 0.4> } finish { ambient 0 diffuse 0.8 } }
plane { z, 2 texture { Wall } }
plane { x, 2.5 texture { Wall } }
background { rgb 0 }
