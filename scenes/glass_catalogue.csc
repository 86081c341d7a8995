// glass_catalogue.csc: five balls of the same size, each of a different
// material from the glass catalogue (glass.inc), in a row under one lamp:
// water, N-BK7 crown, F2 flint, N-SF11 dense flint and diamond.  A ball
// is a lens of focal length n R / (2 (n - 1)) from its centre: the higher
// its index, the shorter.  Water's focus lies far beyond the ball, so its
// spot in the shadow is wide and far out; the flints' spots are smaller and
// closer in; diamond (n 2.42) focuses inside itself, and its light leaves
// spread so wide that its shadow stays dark.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa glass_catalogue.csc

#version 3.7;
#include "quality.inc"

#declare Names = array[5] { "water", "N-BK7", "F2", "N-SF11", "diamond" }

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 3e6 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

camera {
  location <0, 4.2, -5.6>
  look_at <0, 0, -0.1>
  angle 42
}

// the lamp: low and behind the balls, so each ball's focus falls on the
// floor in front of it, towards the camera
light_source { <0, 4, 6>, rgb 1.8 }

// a dim fill from the camera side, casting neither shadows nor caustics
light_source { <0, 5, -6>, rgb 0.2 shadowless photons { refraction off reflection off } }

// the balls, 0.35 in radius, 1 apart, on a white floor
#for (I, 0, 4)
  sphere {
    <I - 2, 0.35, 0>, 0.35
    pigment { rgbf 1 }
    finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
    interior { glass Names[I] }
    photons { target refraction on reflection on }
  }
#end

plane {
  y, 0
  pigment { checker rgb 0.8, rgb 0.65 scale 0.5 }
  finish { ambient 0 diffuse 0.85 }
}
background { rgb <0.35, 0.38, 0.42> }
