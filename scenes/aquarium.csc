// aquarium.csc: a small fish tank in the sun.  The water's surface is one
// flat plane whose normal follows a sum of cosine waves (waves.inc), so
// the light pass sees a smooth wavy surface, and the sunlight it bends
// dances over the sand, the pebbles and the back wall as a network of
// bright lines.  The front of the tank is a flat pane: the texture with
// the waves is given to the plane alone, the water's other faces keep a
// flat one, so the tank is seen undistorted.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa aquarium.csc

#version 3.7;
#include "quality.inc"
#include "waves.inc"

#declare W = 1.6;           // half width (x)
#declare D = 0.7;           // half depth (z)
#declare H = 1.5;           // height of the tank
#declare Level = 1.3;       // of the water
#declare Pane = 0.02;       // glass thickness

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 1.5e8 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

camera {
  location <0.3, 2.3, -4.6>
  look_at <0, 0.6, 0>
  angle 44
}

// the sun, high and a little in front of the tank (the wall behind would
// shade it from behind)
light_source {
  <15, 100, -25>, rgb 1.3
  parallel
  point_at <0, 0, 0>
}

// light from the room, casting no caustics
light_source { <-3, 4, -6>, rgb 0.25 shadowless photons { refraction off reflection off } }

#declare Clear = texture {
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
}

// the tank: a glass box with its top open
difference {
  box { <-W - Pane, 0, -D - Pane>, <W + Pane, H, D + Pane> }
  box { <-W, Pane, -D>, <W, H + 1, D> }
  texture { Clear }
  interior { ior 1.5 }
  photons { target refraction on reflection on }
}

// the water, reaching a hair into the glass (where solids overlap, the
// one entered last holds the ray, so glass meets water without air)
intersection {
  box { <-W - Pane / 2, Pane / 2, -D - Pane / 2>, <W + Pane / 2, H, D + Pane / 2>
        texture { Clear } }
  plane { y, Level
          texture { Clear normal { Water_Waves(7, 0.9, 0.2, 0.12, 30) } } }
  interior { ior 1.333 fade_distance 3 fade_power 1001 fade_colour rgb <0.7, 0.95, 0.9> }
  photons { target refraction on reflection on }
}

// sand on the bottom, and pebbles on the sand
box {
  <-W, Pane, -D>, <W, Pane + 0.12, D>
  pigment { granite color_map { [0 rgb <0.75, 0.65, 0.45>] [1 rgb <0.95, 0.85, 0.65>] } scale 0.3 }
  finish { ambient 0 diffuse 0.85 }
}
#declare R = seed(3);
#for (K, 0, 13)
  sphere {
    0, 1
    scale <0.1 + 0.07 * rand(R), 0.06, 0.08 + 0.06 * rand(R)>
    rotate y * 180 * rand(R)
    translate <-W + 0.2 + (2 * W - 0.4) * rand(R), Pane + 0.13, -D + 0.15 + (2 * D - 0.3) * rand(R)>
    pigment { rgb <0.25 + 0.3 * rand(R), 0.25, 0.22> }
    finish { ambient 0 diffuse 0.8 }
  }
#end

// two rocks
sphere { 0, 1 scale <0.32, 0.28, 0.25> rotate y * 20 translate <-0.8, 0.15, 0.3>
         pigment { granite color_map { [0 rgb 0.25] [1 rgb 0.55] } scale 0.4 }
         finish { ambient 0 diffuse 0.8 } }
sphere { 0, 1 scale <0.22, 0.2, 0.2> translate <0.9, 0.13, 0.4>
         pigment { granite color_map { [0 rgb <0.3, 0.25, 0.2>] [1 rgb <0.6, 0.5, 0.4>] } scale 0.4 }
         finish { ambient 0 diffuse 0.8 } }

// the wall behind the tank, and the shelf it stands on
plane { z, 1.6 pigment { rgb <0.8, 0.82, 0.85> } finish { ambient 0 diffuse 0.8 } }
plane { y, 0 pigment { rgb <0.35, 0.3, 0.28> } finish { ambient 0 diffuse 0.8 } }
