// water_glass.csc: a glass of water with a silver spoon in it, on a
// table, lit by one lamp behind it.  The water and the thick base of the
// glass act together as a lens: the glass throws a bright, curved
// caustic on the table in front of it, inside its own shadow.  Seen
// through the water, the spoon breaks at the surface and its handle looks
// thicker below it, as a straw does in a drink.
//
// The water is a second solid inside the glass: the glass's inner profile
// (shapes.inc, Tumbler_Inner), cut off at the water level by a plane and
// widened a little so that it reaches into the glass wall.  Where two
// solids overlap, the region belongs to the one a ray entered last (as in
// POV-Ray), so light passes from glass straight into water, as it does
// where they touch; with an air gap between them the wall would mirror
// much of it away by total internal reflection.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa water_glass.csc

#version 3.7;
#include "quality.inc"
#include "shapes.inc"

#declare Height = 1.6;        // the tumbler's height
#declare Level = 0.7;         // the water's height, as a fraction of it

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
  location <0.4, 2.6, -5.1>
  look_at <0, 0.5, 0.3>
  angle 36
}

// the lamp: behind the glass, a little to the left and quite low
light_source {
  <-1.2, 2.6, 4.5>, rgb 1.5
  spotlight point_at <0, 0.6, 0> radius 20 falloff 30
}

// a dim fill from the camera side
light_source { <3, 5, -6>, rgb 0.18 shadowless photons { refraction off reflection off } }

#declare Clear = texture {
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
}

// the glass
object {
  Tumbler(Height)
  texture { Clear }
  interior { ior 1.52 }          // no dispersion: one ray per path
  photons { target refraction on reflection on }
  translate 0.001 * y          // a hair above the table
}

// the water
intersection {
  object { Profile_Sor(Tumbler_Inner, Height) scale <1.01, 1, 1.01> translate -0.003 * y }
  plane { y, Level * Height }
  texture { Clear }
  interior { ior 1.333 }
  photons { target refraction on reflection on }
}

// the spoon: a long handle and a shallow bowl (a flattened sphere), in
// polished silver, leaning against the rim
union {
  cylinder { <0, 0, 0>, <0, 2.0, 0>, 0.025 }
  sphere { 0, 1 scale <0.09, 0.02, 0.14> rotate x * 90 translate -0.12 * y }
  pigment { rgb <0.9, 0.9, 0.92> }
  finish { ambient 0 diffuse 0.1 reflection { 0.85 metallic 1 }
           specular 0.7 roughness 0.005 }
  rotate z * -16
  translate <-0.2, 0.36, 0.05>
}

// the table: pale oak
plane {
  y, 0
  pigment { wood color_map { [0 rgb <0.55, 0.4, 0.25>] [1 rgb <0.72, 0.56, 0.38>] }
            turbulence 0.15 scale 0.2 rotate y * 90 }
  finish { ambient 0 diffuse 0.8 }
}
background { rgb <0.1, 0.1, 0.12> }
