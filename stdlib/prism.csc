// prism.csc: the paper's prism (Collins, colour plate 4).  A 60 degree
// prism and a sphere of silicate flint glass (glass number 635577) stand on
// a checkered floor in front of a white wall.  A beam of white light from a
// cylinder light, narrowed by a black card to a vertical slit, enters one
// face of the prism at the angle of minimum deviation and leaves dispersed,
// throwing a spectrum on the wall (upper left of the picture): red,
// deviated least, on the left, violet on the right.  The floor seen
// through the prism and the sphere shows colour fringes.  A dim lamp over
// the camera lights the room; it casts no caustics, so that the beam alone
// sets the light pass's ray budget.
//
//   cscene prism.csc                      medium quality, 320x240
//   cscene -D quality=draft -W 320 -H 240 --no-aa prism.csc
//   cscene -D quality=high -W 1280 -H 960 prism.csc
//
// The geometry follows from Snell's law: for n_d = 1.635 the minimum
// deviation of a 60 degree prism is 2 asin(n sin 30) - 60 = 49.7 degrees,
// and the ray inside the prism runs parallel to its base.  The fan from
// 400 to 700 nm is about 2.4 degrees wide (glass 635577 has V_d = 57.7, so
// n(400) - n(700) is about 0.024, and at minimum deviation dD/dn =
// 2 sin 30 / cos 54.85 = 1.74 radians, a degree per 0.01).  The wall
// stands Wall_Distance beyond the prism, so the spectrum is about
// Wall_Distance / 24 long there (a little longer, as the beam meets the
// wall at Exit_Angle).  Seen from the camera it spans about 2 degrees of
// its 28: some 20 pixels at 320x240, 40 at 640x480.

#version 3.7;
#include "quality.inc"
#include "shapes.inc"

// ---------------------------------------------------------------- settings
// -D haze=on fills the room with a thin isotropic haze: the beam shows
// on its way to the prism and the dispersed fan beyond it (the light
// pass's beams); the lamp does not light the haze.
#ifndef (haze) #declare haze = "off"; #end
#declare Hazy = (strcmp(haze, "on") = 0);
#declare Prism_N = 1.635;            // n_d of glass 635577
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
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 8e7 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

// ---------------------------------------------------- the prism's geometry
// In the prism's own frame (shapes.inc) the base lies on z = 0, the apex
// points to +z and the minimum-deviation ray runs along +x at a height
// Ray_Z above the base.  It comes in turned by D/2 towards +z and leaves
// turned by D/2 towards -z.  The frame is turned about y so that the ray
// leaves at Exit_Angle to the wall's normal, towards -x; meeting the wall
// obliquely stretches the spectrum by 1 / cos(Exit_Angle).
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

// ------------------------------------------------------------ camera, light
camera {
  location <-0.3, 2.4, -9.5>
  look_at <-1.2, 0.6, 3>
  angle 28
}

// the beam: a cylinder of white light, narrowed to a slit by a black card
light_source {
  Beam_From
  color rgb 4
  cylinder
  point_at Entry
  radius 0.36        // just covers the slit
  falloff 0.4        // and stays inside the card
  tightness 0
}

// the room's lamp, above and behind the camera
light_source {
  <2, 5, -7>
  color rgb 0.35
  photons { refraction off reflection off }   // the beam alone casts
  media_interaction !Hazy
}

#if (Hazy) media { scattering { 1, 0.1 } } #end

// ------------------------------------------------------------------ objects
#declare Flint = material {
  texture {
    pigment { rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 reflection { 0 1 fresnel on } conserve_energy }
  }
  interior { glass 635577 }
}

object {
  Dispersing_Prism(60, Prism_Side, Prism_Height)
  material { Flint }
  photons { target refraction on reflection on }
  rotate y * Turn
  translate 0.001 * y      // a hair above the floor: no coincident faces
}

sphere {
  <-1.6, 0.55, -1.3>, 0.55
  material { Flint }
  photons { target refraction on reflection on }
}

// the slit card, square to the beam
difference {
  box { <-0.45, 0, -0.01>, <0.45, 1, 0.01> }
  box { <-Slit_Width / 2, Beam_Height - Slit_Height / 2, -1>,
        <Slit_Width / 2, Beam_Height + Slit_Height / 2, 1> }
  pigment { rgb 0.03 }
  finish { ambient 0 diffuse 0.5 }
  rotate y * Card_Turn
  translate <Card_At.x, 0, Card_At.z>
}

// floor: square tiles
plane {
  y, 0
  pigment { checker rgb 0.75 rgb 0.2 scale 0.5 }
  finish { ambient 0 diffuse 0.8 }
}

// back wall: matte white, to catch the spectrum
plane {
  z, Wall_Distance
  pigment { rgb 0.9 }
  finish { ambient 0 diffuse 0.9 }
}
