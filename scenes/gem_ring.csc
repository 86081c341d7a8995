// gem_ring.csc: a diamond solitaire ring standing on grey satin under a
// small spotlight.  The round brilliant (brilliant.inc) is cut from the
// catalogue's diamond, whose index (2.42) traps light by total internal
// reflection and whose dispersion splits it: the crown shows fire, sparks
// of spectral colour, and the light leaving through the pavilion throws
// coloured spots on the satin.  The gold band and the four claws mirror
// the stone and the light; gold is a metallic reflection, tinted by the
// metal's colour.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa gem_ring.csc

#version 3.7;
#include "quality.inc"
#include "brilliant.inc"

#declare Band = 0.5;          // the band's radius, to the middle of the metal
#declare Stone = 0.26;        // the stone's girdle radius
#declare Gold = texture {
  pigment { rgb <1, 0.72, 0.33> }
  finish { ambient 0 diffuse 0.15 reflection { 0.8 metallic 1 }
           specular 0.8 roughness 0.004 metallic }
}

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 1.5e7 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

camera {
  location <0.4, 1.9, -4.4>
  look_at <0, 0.5, 0>
  angle 26
}

// the spotlight: small, behind and above the stone, as a jeweller lights it
light_source {
  <0.8, 5, 3>, rgb 1.6
  spotlight point_at <0, 1.1, 0> radius 6 falloff 10
}

// a faint fill from the camera side
light_source { <-3, 4, -5>, rgb 0.12 shadowless photons { refraction off reflection off } }

union {
  // the band, standing on edge in the x-y plane
  torus { Band, 0.05 rotate x * 90 texture { Gold } }
  // the setting: a little cup on top of the band and four claws
  cone { <0, Band, 0>, 0.05, <0, Band + 0.14, 0>, 0.12 texture { Gold } }
  #for (K, 0, 3)
    cylinder { <0.1, Band + 0.1, 0>, <Stone * 0.92, Band + 0.26, 0>, 0.018
               rotate y * (45 + 90 * K) texture { Gold } }
  #end
  // the stone, its table up, its girdle just above the claws' feet
  object {
    Tolkowsky_Brilliant()
    scale Stone
    translate <0, Band + 0.33, 0>
    texture {
      pigment { rgbf 1 }
      finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
    }
    interior { glass "diamond" }
    photons { target refraction on reflection on }
  }
  rotate y * 25
  translate y * 0.055          // the band's lowest point on the satin
}

// grey satin, dark enough to show the coloured spots, light enough to
// hold them
plane {
  y, 0
  pigment { rgb 0.3 }
  normal { bumps 0.1 scale 0.01 }
  finish { ambient 0 diffuse 0.9 }
}
background { rgb 0.25 }     // a grey studio, for the stone to mirror
