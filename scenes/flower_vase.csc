// flower_vase.csc: a cylindrical glass vase of water with three tulips,
// on a windowsill in the afternoon sun.  A cylinder of water is a lens
// that bends light in one direction only, so it focuses the sun not to a
// point but to a line: a bright stripe runs down the middle of the vase's
// shadow on the sill, and the stems, seen through the water, look wider
// and shifted where they enter it.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa flower_vase.csc

#version 3.7;
#include "quality.inc"

#declare R = 0.4;            // the vase's outer radius
#declare Wall = 0.03;
#declare Height = 1.3;
#declare Level = 1.0;

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 1.2e9 * Quality_Caustic_Scale   // per steradian, seen from the sun
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

camera {
  location <0.6, 2.7, -5.0>
  look_at <0.2, 1.0, 0.2>
  angle 40
}

// the sun, low in the west, behind the vase
light_source {
  <-60, 45, 70>, rgb <1.6, 1.45, 1.2>
  parallel
  point_at <0, 0, 0>
}

// light from the room, casting neither shadows nor caustics
light_source { <2, 5, -6>, rgb 0.22 shadowless photons { refraction off reflection off } }

#declare Clear = texture {
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
}

// the vase: a glass cylinder with a thick base
difference {
  cylinder { <0, 0.001, 0>, <0, Height, 0>, R }
  cylinder { <0, 0.12, 0>, <0, Height + 1, 0>, R - Wall }
  texture { Clear }
  interior { ior 1.52 }
  photons { target refraction on reflection on }
}

// the water, reaching a hair into the glass (where solids overlap, the one
// a ray entered last holds it, so glass meets water without air)
cylinder {
  <0, 0.118, 0>, <0, Level, 0>, R - Wall + 0.005
  texture { Clear }
  interior { ior 1.333 }
  photons { target refraction on reflection on }
}

// three tulips: a stem, and a cup of petals (an egg, open at the top)
#macro Tulip(Lean, Turn, Stem, Colour)
  union {
    cylinder { <0, 0.14, 0>, <0, Stem, 0>, 0.018 pigment { rgb <0.2, 0.45, 0.12> } }
    difference {
      sphere { 0, 1 scale <0.13, 0.19, 0.13> }
      sphere { 0, 1 scale <0.11, 0.18, 0.11> translate 0.03 * y }
      box { <-1, 0.12, -1>, <1, 1, 1> }
      pigment { Colour }
      translate y * (Stem + 0.12)
    }
    finish { ambient 0 diffuse 0.8 }
    rotate <0, 0, Lean>
    rotate y * Turn
  }
#end
Tulip(8, 20, 1.9, rgb <0.9, 0.1, 0.12>)
Tulip(14, 150, 1.7, rgb <0.95, 0.75, 0.1>)
Tulip(10, 270, 2.0, rgb <0.85, 0.25, 0.5>)

// the sill and the wall behind it
box {
  <-3, -0.1, -1.2>, <3, 0, 1.2>
  pigment { rgb <0.9, 0.88, 0.84> }
  finish { ambient 0 diffuse 0.85 }
}
plane { y, -0.1 pigment { rgb 0.3 } finish { ambient 0 diffuse 0.7 } }
background { rgb <0.55, 0.7, 0.9> }
