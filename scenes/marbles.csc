// marbles.csc: coloured glass marbles on a white board under a low lamp.
// Each marble is a ball lens: it gathers the lamp's light and focuses it
// into a bright spot on the board behind it, tinted by the marble's own
// colour, inside the marble's shadow.  The colour comes from absorption in
// the glass (fade_colour), so the thick middle of a marble is deeper in
// colour than its rim, and so is the light it focuses.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa marbles.csc

#version 3.7;
#include "quality.inc"

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 2e6 * Quality_Caustic_Scale   // rays per steradian from the lamp
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

camera {
  location <0, 2.2, -4.2>
  look_at <0, 0.2, 0.6>
  angle 40
}

// the lamp: low and in front, so the shadows and the caustics fall behind
// the marbles, towards the camera's view
light_source { <-2.5, 2.5, 5>, rgb 1.6 }

// a dim fill above, casting no caustics
light_source { <2, 6, 1>, rgb 0.15 photons { refraction off reflection off } }

// Marble(Where, Colour): a glass ball of radius 0.3 resting on the board.
// Absorption: fade_power 1001 and up is Beer-Lambert, light keeping a
// fraction fade_colour of itself over each fade_distance it travels.
#macro Marble(Where, Colour)
  sphere {
    <Where.x, 0.3, Where.z>, 0.3
    pigment { rgbf 1 }
    finish { ambient 0 diffuse 0 phong 0.6 phong_size 120
             reflection { 0, 1 fresnel on } conserve_energy }
    interior { ior 1.52 fade_distance 0.3 fade_power 1001 fade_colour Colour }
    photons { target refraction on reflection on }
  }
#end

Marble(<-1.0, 0, 0.2>, rgb <1, 0.25, 0.15>)
Marble(<-0.2, 0, 0.9>, rgb <0.3, 0.5, 1>)
Marble(< 0.5, 0, 0.1>, rgb <0.25, 1, 0.35>)
Marble(< 1.2, 0, 0.8>, rgb <1, 0.8, 0.2>)
Marble(<-0.4, 0, -0.6>, rgb 1)                 // a clear one

// the board: a matte white, to show the colours
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0 diffuse 0.9 } }
background { rgb 0.05 }
