// wine_glass.csc: a glass of red wine on a white tablecloth, lit from
// behind by a lamp low over the table.  The bowl full of wine is a red
// lens: it throws a red caustic on the cloth in front of the glass, a
// bright crescent where the bowl's curve focuses best, and the stem and
// foot add a small white flare of their own.  The wine's colour is
// absorption (fade_colour with Beer-Lambert fading), so light that
// crosses more wine comes out deeper red, in the picture and on the
// cloth alike.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa wine_glass.csc

#version 3.7;
#include "quality.inc"
#include "shapes.inc"

#declare Height = 2.2;        // the goblet's height
#declare Level = 0.72;        // the wine's surface, as a fraction of it

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 2e6 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

camera {
  location <0.5, 3.4, -6.4>
  look_at <0, 0.95, -0.5>
  angle 38
}

// the lamp, behind the glass and low, so the caustic is long
light_source {
  <-0.6, 3.4, 5>, rgb 1.5
  spotlight point_at <0, 1, 0> radius 22 falloff 32
}

// a soft fill from the camera side, casting neither shadows nor caustics
light_source { <-3, 6, -6>, rgb 0.2 shadowless photons { refraction off reflection off } }

#declare Clear = texture {
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
}

object {
  Goblet(Height)
  texture { Clear }
  interior { ior 1.52 }
  photons { target refraction on reflection on }
  translate 0.001 * y
}

// the wine: the bowl's inner profile up to the level, widened a little so
// that it reaches into the glass wall.  Where two solids overlap, the
// region belongs to the one a ray entered last (as in POV-Ray), so light
// passes from glass straight into wine; with an air gap between them the
// wall would mirror most of it away by total internal reflection.
intersection {
  object { Profile_Sor(Goblet_Inner, Height) scale <1.01, 1, 1.01> translate -0.003 * y }
  plane { y, Level * Height }
  texture { Clear }
  interior { ior 1.34 fade_distance 0.15 fade_power 1001
             fade_colour rgb <0.9, 0.12, 0.14> }
  photons { target refraction on reflection on }
}

// the tablecloth: white linen
plane {
  y, 0
  pigment { rgb <0.85, 0.84, 0.8> }
  normal { bumps 0.05 scale 0.02 }
  finish { ambient 0 diffuse 0.85 }
}
background { rgb <0.06, 0.05, 0.05> }
