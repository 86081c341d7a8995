// crystal.csc: the paper's crystal glass (Collins, colour plate 3).  Three
// pieces of lead crystal, a goblet, a vase and a tumbler (sor profiles
// from shapes.inc), stand on a table under one lamp behind them,
// and each throws its own pattern of focused light across the table
// towards the camera: rings from the walls, bright cusps from the thick
// bases and the stem, and coloured edges where the crystal disperses.
//
//   cscene crystal.csc                    medium quality, 320x240
//   cscene -D quality=draft -W 320 -H 240 --no-aa crystal.csc
//   cscene -D quality=high -W 1280 -H 960 crystal.csc

#version 3.7;
#include "quality.inc"
#include "shapes.inc"

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 4e5 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
    max_rays Quality_Max_Rays
  }
}

camera {
  location <0.6, 3.4, -7>
  look_at <0.1, 0.6, 0>
  angle 44
}

// the lamp, behind the glasses and to the left
light_source {
  <-2.5, 8, 5.5>
  color rgb 1.3
  spotlight
  point_at <0, 0.5, 0>
  radius 25
  falloff 35
  tightness 0
}

// a dim fill from the camera side
light_source {
  <3, 5, -8>
  color rgb 0.12
  photons { refraction off reflection off }   // the lamp alone casts
}

#declare Crystal = material {
  texture {
    pigment { rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 reflection { 0 1 fresnel on } conserve_energy }
  }
  interior { glass "lead crystal" }
}

object {
  Goblet(2.2)
  material { Crystal }
  photons { target refraction on reflection on }
  translate <-1.7, 0.001, 0.4>      // a hair above the table
}

object {
  Vase(2.0)
  material { Crystal }
  photons { target refraction on reflection on }
  translate <0.3, 0.001, 1.1>
}

object {
  Tumbler(1.1)
  material { Crystal }
  photons { target refraction on reflection on }
  translate <1.7, 0.001, -0.2>
}

// the table: a pale, matte cloth
plane {
  y, 0
  pigment { rgb <0.62, 0.6, 0.56> }
  finish { ambient 0 diffuse 0.9 }
}

background { rgb 0.02 }
