// glass_chess.csc: chessmen of clear and smoked glass on a board, in
// the light of a low window.  Each piece is a solid of revolution (a sor
// through a turned profile); solid glass pieces are thick lenses, and
// each throws its own small caustic, a bright core in its shadow, across
// the squares, the smoked ones a grey one, dimmed by absorption.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa glass_chess.csc

#version 3.7;
#include "quality.inc"

// a pawn's profile, <radius, height> for a piece 1 tall; the first and
// last points only shape the ends, as in POV-Ray's sor
#declare Pawn_Profile = array[12] {
  <0.36, -0.05>, <0.36, 0>, <0.35, 0.08>, <0.27, 0.14>, <0.2, 0.2>,
  <1.14, 0.35>, <0.11, 0.5>, <0.2, 0.58>, <0.1, 0.63>, <0.19, 0.8>,
  <0.01, 1.0>, <0, 1.05>
}

#macro Pawn(Height)
  sor {
    12,
    #for (K, 0, 11)
      Pawn_Profile[K] * Height #if (K < 11) , #end
    #end
  }
#end

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 2.5e6 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

camera {
  location <-1.2, 3.4, -4.6>
  look_at <0.3, 0.4, 0.4>
  angle 38
}

// the window light: low, from behind on the right
light_source {
  <4, 3, 5>, rgb 1.7
  spotlight point_at <0, 0.3, 0> radius 18 falloff 28
}

// the room, dim, casting neither shadows nor caustics
light_source { <-3, 6, -6>, rgb 0.22 shadowless photons { refraction off reflection off } }

#declare Polished = texture {
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
}
#declare Clear = material { texture { Polished } interior { ior 1.52 } }
#declare Smoked = material {
  texture { Polished }
  interior { ior 1.52 fade_distance 0.3 fade_power 1001 fade_colour rgb <0.3, 0.3, 0.32> }
}

// a row of pawns of each colour, on the squares (each 0.5 across)
#for (K, 0, 3)
  object { Pawn(0.8) material { Clear } photons { target refraction on reflection on }
           translate <-0.75 + 0.5 * K, 0.001, -0.25> }
  object { Pawn(0.8) material { Smoked } photons { target refraction on reflection on }
           translate <-0.75 + 0.5 * K, 0.001, 0.75> }
#end

// the board: light and dark squares
box {
  <-2, -0.1, -1.5>, <2, 0, 1.5>
  pigment { checker rgb <0.85, 0.8, 0.7>, rgb <0.3, 0.2, 0.15> scale 0.5 }
  finish { ambient 0 diffuse 0.85 }
}
plane { y, -0.1 pigment { rgb <0.25, 0.2, 0.18> } finish { ambient 0 diffuse 0.7 } }
background { rgb 0.05 }
