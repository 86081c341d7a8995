// perfume_bottle.csc: a cut-glass perfume bottle with a gold cap on a
// dressing table, lit by a lamp behind it.  The bottle is a heavy
// octagonal prism of lead crystal (without its dispersion, which
// would only add colour noise at draft quality), hollowed out, holding rose-coloured
// perfume; its flat facets split the lamp's light into separate beams,
// so the caustic on the table in front of it is a fan of pink and white
// bands, one per facet, and not the single smooth focus a round glass
// makes.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa perfume_bottle.csc

#version 3.7;
#include "quality.inc"

#declare Sides = 8;

// Octagon(R, Y0, Y1): a regular octagonal prism of radius R (to the
// corners) from height Y0 to Y1, its axis along y.
#macro Octagon(R, Y0, Y1)
  prism {
    linear_sweep linear_spline Y0, Y1, Sides + 1,
    #for (K, 0, Sides)
      <R * cos(radians(22.5 + 45 * K)), R * sin(radians(22.5 + 45 * K))>
      #if (K < Sides) , #end
    #end
  }
#end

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
  location <0.8, 2.6, -5.0>
  look_at <0, 0.6, -0.3>
  angle 36
}

// the lamp, behind the bottle and to the right
light_source {
  <1.2, 3, 4.5>, rgb 1.6
  spotlight point_at <0, 0.6, 0> radius 18 falloff 28
}

// a dim fill from the front, casting neither shadows nor caustics
light_source { <-3, 5, -5>, rgb 0.2 shadowless photons { refraction off reflection off } }

#declare Clear = texture {
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
}

// the bottle: an octagon with a thick base and walls, and a short neck
difference {
  union {
    Octagon(0.55, 0, 1.1)
    cylinder { <0, 1.05, 0>, <0, 1.3, 0>, 0.16 }
  }
  Octagon(0.45, 0.2, 1.0)
  cylinder { <0, 0.9, 0>, <0, 1.4, 0>, 0.09 }
  texture { Clear }
  interior { ior 1.55 }          // lead crystal, its dispersion left out
  photons { target refraction on reflection on }
  rotate y * 10
  translate 0.001 * y
}

// the perfume: filling the hollow to 0.75, reaching a hair into the glass
// (where solids overlap, the one entered last holds the ray)
intersection {
  Octagon(0.455, 0.198, 1.0)
  plane { y, 0.75 }
  texture { Clear }
  interior { ior 1.36 fade_distance 0.5 fade_power 1001 fade_colour rgb <1, 0.45, 0.6> }
  photons { target refraction on reflection on }
  rotate y * 10
}

// the cap: brushed gold over the neck
cylinder {
  <0, 1.22, 0>, <0, 1.62, 0>, 0.2
  pigment { rgb <1, 0.75, 0.4> }
  finish { ambient 0 diffuse 0.3 reflection { 0.5 metallic 1 }
           specular 0.6 roughness 0.02 metallic }
}

// the dressing table: pale marble
plane {
  y, 0
  pigment { marble turbulence 0.6
            color_map { [0 rgb <0.85, 0.83, 0.8>] [0.85 rgb <0.8, 0.78, 0.76>] [1 rgb <0.68, 0.66, 0.64>] }
            scale 0.8 rotate y * 30 }
  finish { ambient 0 diffuse 0.8 }
}
background { rgb <0.16, 0.12, 0.13> }
