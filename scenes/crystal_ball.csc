// crystal_ball.csc: a scene lit only by a caustic.  A crystal ball rests
// on a bronze ring in a dark room; the one light is a narrow spotlight
// whose cone just covers the ball, so no light reaches the table except
// what the ball has bent.  The ball is a lens of short focus: past the
// focus the light spreads into a disc with a bright rim (the caustic of
// a sphere's spherical aberration) lying on the table beyond the ball,
// and that disc, and what it lights in turn, is all there is to see.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa crystal_ball.csc

#version 3.7;
#include "quality.inc"

#declare Ball = 0.5;                   // radius
#declare Centre = <0, 0.55, 0>;
#declare Lamp = <-2.8, 3.6, 1.6>;
// the half angle the ball fills as seen from the lamp
#declare Cover = degrees(asin(Ball / vlength(Centre - Lamp)));

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 2e6 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
    // Shadows behind glass: by default cscene lets shadow rays through
    // glass and takes the light back with rays of negative power, as the
    // paper does; here the light is nowhere else, so opaque shadows are
    // exact and cleaner.
    negative_shadows off
  }
}

camera {
  location <1.2, 2.4, -3.6>
  look_at <0.6, 0.3, 0.1>
  angle 40
}

// the only light: its cone ends inside the ball's outline
light_source {
  Lamp, rgb 6
  spotlight point_at Centre radius 0.8 * Cover falloff 0.97 * Cover
}

sphere {
  Centre, Ball
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
  interior { ior 1.46 }            // fused silica
  photons { target refraction on reflection on }
}

// the stand: a bronze ring under the ball
torus {
  0.28, 0.05
  translate y * 0.05
  pigment { rgb <0.7, 0.45, 0.25> }
  finish { ambient 0 diffuse 0.4 reflection { 0.4 metallic 1 } specular 0.5 roughness 0.02 }
}

// the table: a pale cloth; the wall behind
plane {
  y, 0
  pigment { rgb <0.7, 0.66, 0.6> }
  finish { ambient 0 diffuse 0.9 }
}
plane { z, 2.2 pigment { rgb 0.6 } finish { ambient 0 diffuse 0.8 } }
background { rgb 0 }
