// pool.csc: the paper's swimming pool (Collins, colour plates 1 and 2,
// after Watt 1990).  A pool of white tiles under the sun, its water
// tinted aqua by absorption (in both passes); the water's surface is a
// single plane whose normal is a sum of overlapping cosine waves (Max
// 1981; waves.inc), so the light pass traces a smooth surface and throws a
// sharp caustic network on the floor and the walls, with no tessellation
// to amplify.
//
//   cscene pool.csc                       from above, medium quality
//   cscene -D view=below pool.csc         from under the water, looking up
//   cscene -D quality=draft -W 320 -H 240 --no-aa pool.csc
//
// From below, the camera is inside the water: the renderer finds that the
// water solid contains it, so rays start in the water's medium.  The
// surface seen from under water is a mirror (total internal reflection)
// beyond the critical angle, asin(1 / 1.333) = 48.6 degrees from the
// normal, showing the floor's network again, and a window onto the sky
// inside it.  (POV-Ray starts every camera ray in air, so the same view
// exported to POV-Ray shows the sky through the whole surface.)
//
// The water is the intersection of the pool's box with the half-space
// below the plane y = Water_Level (a plane is a half-space), a little
// larger than the pool so that its sides hide inside the walls.

#version 3.7;
#include "quality.inc"
#include "waves.inc"

#ifndef (view)
  #declare view = "above";
#end

// ---------------------------------------------------------------- settings
#declare Pool_X = 3;            // half length
#declare Pool_Z = 2;            // half width
#declare Pool_Depth = 1.2;
#declare Water_Level = -0.1;    // below the deck at y = 0
#declare Tile = 0.25;

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 1.6e8 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
    max_rays Quality_Max_Rays
  }
}

// ------------------------------------------------------------ camera, light
#if (strcmp(view, "below") = 0)
  camera {
    location <0.4, -0.95, -Pool_Z + 0.15>
    look_at <0, -0.25, 1>
    angle 80
  }
#elseif (strcmp(view, "above") = 0)
  camera {
    location <0, 5.5, -6.5>
    look_at <0, -Pool_Depth, 0.2>
    angle 48
  }
#else
  #error concat("view must be above or below, not '", view, "'")
#end

// the sun: parallel light, high in the sky
light_source {
  <-25, 100, -40>
  color rgb 1.4
  parallel
  point_at <0, 0, 0>
}

background { rgb <0.45, 0.65, 0.95> }

// ------------------------------------------------------------------ objects
#declare Tiles = texture {
  pigment {
    brick rgb <0.3, 0.34, 0.36>, rgb <0.86, 0.88, 0.88>
    brick_size <Tile, Tile, Tile>
    mortar 0.012
  }
  finish { ambient 0.05 diffuse 0.85 }
}

#declare Deck = texture {
  pigment {
    brick rgb <0.3, 0.28, 0.25>, rgb <0.62, 0.56, 0.48>
    brick_size <4 * Tile, 4 * Tile, 2 * Tile>
    mortar 0.02
  }
  finish { ambient 0.05 diffuse 0.8 }
}

// the deck with the pool cut out of it: the cut takes the tiles
difference {
  box { <-Pool_X - 3, -Pool_Depth - 0.5, -Pool_Z - 3>,
        <Pool_X + 3, 0, Pool_Z + 3>
        texture { Deck } }
  box { <-Pool_X, -Pool_Depth, -Pool_Z>, <Pool_X, 1, Pool_Z>
        texture { Tiles } }
}

// the water
intersection {
  box { <-Pool_X - 0.01, -Pool_Depth - 0.01, -Pool_Z - 0.01>,
        <Pool_X + 0.01, 1, Pool_Z + 0.01> }
  plane { y, Water_Level }
  texture {
    pigment { rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 reflection { 0 1 fresnel on } conserve_energy }
    normal { Water_Waves(8, 0.9, 0.25, 0.2, 20) }
  }
  // Water absorbs red most (Pope and Fry 1997: about 0.35 per metre at
  // 650 nm, 0.05 at 550, 0.01 at 450); a pool's plaster and the sky make
  // it look stronger.  Exponential fade (fade_power over 1000: POV-Ray's
  // Beer-Lambert) with a unit of one metre, in both passes: the sunlight
  // reaching the floor and the view back up through the water both take
  // on the tint, so the white tiles look aqua under the deep water and the
  // caustic net turns cyan.
  interior {
    glass "water"
    fade_distance 1
    fade_power 1001
    fade_colour <0.5, 0.86, 0.95>
  }
  photons { target refraction on reflection on }
}
