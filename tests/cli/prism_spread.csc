// prism_spread.csc: a narrow white beam through a 60 degree prism of glass
// 517642 onto a dark wall, seen square to the wall where the spectrum
// lands, for tests/cli/prism_spread.sh (issue 16.1): the spectrum six
// traced wavelengths draw must be the one 32 draw.  -D Samples=N sets the
// spectral samples, -D Density the light pass's rays per steradian.

#version 3.7;
#include "quality.inc"
#include "shapes.inc"
#ifndef (Samples) #declare Samples = 6; #end
#ifndef (Density) #declare Density = 8e7; #end

#declare Prism_N = 1.517;            // n_d of glass 517642
#declare Prism_Side = 1.2;
#declare Prism_Height = 1.0;
#declare Beam_Height = 0.5;          // height of the slit's middle
#declare Slit_Width = 0.04;
#declare Slit_Height = 0.7;
#declare Wall_Distance = 10;         // from the prism to the back wall
#declare Exit_Angle = 20;            // the beam's angle to the wall's normal
#declare Light_Distance = 6;         // from the beam's light to the prism

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Samples
  caustics {
    density Density * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

// the prism's frame, as in stdlib/prism.csc
#declare D = Prism_Min_Deviation(Prism_N, 60);
#declare Tip = Prism_Side * cos(radians(30));
#declare Half_Base = Prism_Side * sin(radians(30));
#declare Ray_Z = 0.35 * Tip;
#declare Face_X = Half_Base * (1 - Ray_Z / Tip);  // where that ray meets a face
#declare Turn = -(90 + D / 2) - Exit_Angle;
#macro To_World(P) (vrotate(P, y * Turn)) #end
#declare Dir_In = To_World(<cos(radians(D / 2)), 0, sin(radians(D / 2))>);
#declare Entry = To_World(<-Face_X, Beam_Height, Ray_Z>);
#declare Beam_From = Entry - Light_Distance * Dir_In;
#declare Card_At = Entry - 0.8 * Dir_In;
#declare Card_Turn = degrees(atan2(Dir_In.x, Dir_In.z));
// where the minimum-deviation ray meets the wall
#declare Dir_Out = To_World(<cos(radians(D / 2)), 0, -sin(radians(D / 2))>);
#declare Exit = To_World(<Face_X, Beam_Height, Ray_Z>);
#declare Spot = Exit + Dir_Out * ((Wall_Distance - Exit.z) / Dir_Out.z);
camera { location Spot - 1.5 * z look_at Spot angle 40 }
light_source {
  Beam_From
  color rgb 1                        // no part of the spectrum clips to white
  cylinder
  point_at Entry
  radius 0.36
  falloff 0.4
  tightness 0
}
#declare Flint = material {
  texture {
    pigment { rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 reflection { 0 1 fresnel on } conserve_energy }
  }
  interior { glass 517642 }
}
object {
  Dispersing_Prism(60, Prism_Side, Prism_Height)
  material { Flint }
  photons { target refraction on reflection on }
  rotate y * Turn
}
difference {
  box { <-0.45, 0, -0.01>, <0.45, 1, 0.01> }
  box { <-Slit_Width / 2, Beam_Height - Slit_Height / 2, -1>,
        <Slit_Width / 2, Beam_Height + Slit_Height / 2, 1> }
  pigment { rgb 0.03 }
  finish { ambient 0 diffuse 0.5 }
  rotate y * Card_Turn
  translate <Card_At.x, 0, Card_At.z>
}
plane {
  z, Wall_Distance
  pigment { rgb 0.9 }
  finish { ambient 0 diffuse 0.9 }
}
