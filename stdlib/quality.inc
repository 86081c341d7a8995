// quality.inc: the quality presets of the stdlib scenes, chosen on the
// command line with -D quality=draft, -D quality=medium or -D quality=high
// (medium when quality is not defined).  The file only declares numbers; a
// scene reads them in its global_settings:
//
//   #include "quality.inc"
//   global_settings {
//     max_trace_level Quality_Trace_Level
//     spectral_samples Quality_Spectral_Samples
//     caustics {
//       density My_Density * Quality_Caustic_Scale
//       max_depth Quality_Caustic_Depth
//       min_power Quality_Min_Power
//       max_rays Quality_Max_Rays
//     }
//   }
//
//   Quality_Caustic_Scale     multiplies the scene's own caustics density
//                             (rays per steradian as seen from the light,
//                             which depends on the scene's size, so each
//                             scene picks its medium value): 0.25, 1, 3
//                             (from draft to medium the ray spacing halves)
//   Quality_Caustic_Depth     caustics max_depth, the specular bounces a
//                             light-pass ray may take: 8, 12, 16
//   Quality_Min_Power         caustics min_power, the relative power below
//                             which a light-pass ray ends: 1e-2, 1e-3, 3e-4
//                             (a reflection off glass keeps 4%: draft
//                             keeps one reflection per path, medium two)
//   Quality_Max_Rays          caustics max_rays, the ray traces the light
//                             pass may take at most (its memory follows
//                             runs of its own, not this): 4e6, 2e7, 1e8,
//                             above what the stdlib scenes ask (prism
//                             2.3e6, 1.4e7, 6.9e7), a cap for absurd asks
//   Quality_Spectral_Samples  wavelengths per dispersive split: 4, 6 (the
//                             paper's choice), 10
//   Quality_Trace_Level       eye-pass max_trace_level: 8, 12, 16
//
// Image size and anti-aliasing are set on the command line, not in the
// scene.  The sizes and flags the presets are meant for:
//
//   draft    -W 320 -H 240 --no-aa    a few seconds on 2 cores
//   medium   -W 640 -H 480            adaptive anti-aliasing (the default)
//   high     -W 1280 -H 960           adaptive anti-aliasing
//
// e.g.  cscene -D quality=draft -W 320 -H 240 --no-aa pool.csc

#ifndef (Quality_Inc_Included)
#declare Quality_Inc_Included = 1;

#ifndef (quality)
  #declare quality = "medium";
#end

#if (strcmp(quality, "draft") = 0)
  #declare Quality_Caustic_Scale = 0.25;
  #declare Quality_Caustic_Depth = 8;
  #declare Quality_Min_Power = 1e-2;
  #declare Quality_Max_Rays = 4e6;
  #declare Quality_Spectral_Samples = 4;
  #declare Quality_Trace_Level = 8;
#elseif (strcmp(quality, "medium") = 0)
  #declare Quality_Caustic_Scale = 1;
  #declare Quality_Caustic_Depth = 12;
  #declare Quality_Min_Power = 1e-3;
  #declare Quality_Max_Rays = 2e7;
  #declare Quality_Spectral_Samples = 6;
  #declare Quality_Trace_Level = 12;
#elseif (strcmp(quality, "high") = 0)
  #declare Quality_Caustic_Scale = 3;
  #declare Quality_Caustic_Depth = 16;
  #declare Quality_Min_Power = 3e-4;
  #declare Quality_Max_Rays = 1e8;
  #declare Quality_Spectral_Samples = 10;
  #declare Quality_Trace_Level = 16;
#else
  #error concat("quality must be draft, medium or high, not '", quality, "'")
#end

#end
