// napkin_ring.csc: the coffee-cup caustic.  A polished silver napkin ring
// lies on a linen tablecloth in low evening sun.  Light that enters the
// ring is reflected off its inner wall, and the reflected rays crowd
// together along a curve, the nephroid of a circle lit by parallel light,
// with its bright cusp halfway between the wall and the centre.  Mirrors
// cast caustics as glass does: the light pass follows reflections too.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa napkin_ring.csc

#version 3.7;
#include "quality.inc"

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 5e8 * Quality_Caustic_Scale   // per steradian, seen from the sun's location
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

camera {
  location <0, 4.2, -3.4>
  look_at <0, 0, 0.15>
  angle 38
}

// the sun: parallel light, 15 degrees above the table, from behind
light_source {
  <0, sin(radians(15)), cos(radians(15))> * 100
  color rgb <1.3, 1.15, 0.95>
  parallel
  point_at <0, 0, 0>
}

// a dim, cool sky light from above, casting no caustics
light_source {
  <-3, 8, -4>, rgb <0.16, 0.18, 0.22>
  photons { refraction off reflection off }
}

// the ring: a tube of silver, radius 1, wall 0.05, 0.3 tall.  A metallic
// reflection takes the metal's colour; diffuse 0 so it shows only what it
// mirrors.
difference {
  cylinder { <0, 0.001, 0>, <0, 0.3, 0>, 1 }
  cylinder { <0, -1, 0>, <0, 1, 0>, 0.95 }
  pigment { rgb <0.95, 0.93, 0.9> }
  finish { ambient 0 diffuse 0.05 reflection { 0.9 metallic 1 }
           specular 0.6 roughness 0.005 }
  photons { target reflection on refraction off }
}

// the tablecloth: linen, a faint weave
plane {
  y, 0
  pigment { rgb <0.82, 0.78, 0.72> }
  normal { bumps 0.08 scale 0.02 }
  finish { ambient 0 diffuse 0.85 }
}
background { rgb <0.08, 0.07, 0.06> }
