// prism.csc: the paper's prism (Collins, colour plate 4).  A 60 degree
// prism and a sphere of silicate flint glass (glass number 635577) stand on
// a checkered floor in front of a white wall.  A beam of white light from a
// cylinder light, narrowed by a black card to a vertical slit, enters one
// face of the prism and leaves dispersed.  Lit as a photographer would
// show it: the prism is turned away from minimum deviation towards grazing
// exit, where the fan is twice as wide, and the beam falls gently, so that
// the spectrum fans out from the prism across the floor and climbs the
// wall's foot (left of the picture), red, deviated least, on the left.  A
// pin spot on the sphere throws its focus on the floor at its foot.  The
// floor seen through the prism and the sphere shows colour fringes.  A dim
// lamp over the camera lights the room and casts no caustics.
//
//   cscene prism.csc                      medium quality, 320x240
//   cscene -D quality=draft -W 320 -H 240 --no-aa prism.csc
//   cscene -D quality=high -W 1280 -H 960 prism.csc
//
// The geometry follows from Snell's law (below).  Glass 635577 has V_d =
// 57.7, so n(400) - n(700) is about 0.024; at minimum deviation (49.7
// degrees for n_d 1.635) that makes a fan of 2.0 degrees from 420 to 680
// nm, at Incidence 42 (exit 73 degrees) 4.1 degrees.  The wall meets the
// beam at Exit_Angle, which stretches the spectrum there by
// 1 / cos(Exit_Angle); on the floor each wavelength is a line from where
// the slit's lowest rays land (0.15 / tan(Beam_Drop) from the prism) to
// the wall.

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
#declare Incidence = 42;             // degrees to the entry face's normal
#declare Beam_Height = 0.5;          // height of the slit's middle
#declare Beam_Drop = 3.5;            // degrees the beam falls to the floor
#declare Slit_Width = 0.04;
#declare Slit_Height = 0.7;
#declare Wall_Distance = 7;          // from the prism to the back wall
#declare Exit_Angle = 40;            // the beam's angle to the wall's normal
#declare Light_Distance = 6;         // from the beam's light to the prism

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 8e7 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
    max_rays Quality_Max_Rays
  }
}

// ---------------------------------------------------- the prism's geometry
// In the prism's own frame (shapes.inc) the base lies on z = 0, the apex
// points to +z and the entry face's inward normal points along <cos -30, 0,
// sin -30>.  The beam comes in at Incidence to that normal, turned by
// Incidence - 30 degrees from +x towards +z, and leaves deviated by D
// (Snell's law at both faces).  A photographer turns the prism away from
// minimum deviation (Incidence 54.85), towards grazing exit: the fan
// widens as dD/dn = sin 60 / (cos r1 cos i2) grows, from 1.74 radians at
// minimum deviation to 3.3 at Incidence 42 (exit 73 degrees), so the
// spectrum is about twice as wide for the same throw.  The frame is turned about
// y so that the beam leaves at Exit_Angle to the wall's normal, towards
// -x; meeting the wall obliquely stretches the spectrum by
// 1 / cos(Exit_Angle).  The beam falls by Beam_Drop degrees: the slit's
// sheet of light meets the floor along a line from the prism to the wall,
// each wavelength's sheet its own line, so the spectrum fans out across
// the floor and climbs the wall's foot.
#declare R1 = degrees(asin(sin(radians(Incidence)) / Prism_N));
#declare D = Incidence + degrees(asin(Prism_N * sin(radians(60 - R1)))) - 60;
#declare Tip = Prism_Side * cos(radians(30));
#declare Half_Base = Prism_Side * sin(radians(30));
#declare Ray_Z = 0.45 * Tip;
#declare Face_X = Half_Base * (1 - Ray_Z / Tip);  // where that ray meets a face
#declare Exit_Heading = Incidence - 30 - D;       // degrees from +x, in the frame
#declare Turn = -(90 - Exit_Heading) - Exit_Angle;
#macro To_World(P) (vrotate(P, y * Turn)) #end
#declare Dir_Flat = To_World(<cos(radians(Incidence - 30)), 0, sin(radians(Incidence - 30))>);
#declare Dir_In = vnormalize(Dir_Flat - y * tan(radians(Beam_Drop)));
#declare Entry = To_World(<-Face_X, Beam_Height, Ray_Z>);
#declare Beam_From = Entry - Light_Distance * Dir_In;
#declare Card_At = Entry - 0.8 * Dir_In;
#declare Card_Turn = degrees(atan2(Dir_In.x, Dir_In.z));

// ------------------------------------------------------------ camera, light
camera {
  location <-1.2, 3.2, -7.5>
  look_at <-2.1, 0.3, 3>
  angle 48
}

// the beam: a cylinder of white light, narrowed to a slit by a black card
light_source {
  Beam_From
  color rgb 12
  cylinder
  point_at Entry
  radius 0.36        // just covers the slit
  falloff 0.4        // and stays inside the card
  tightness 0
}

// the room's lamp, above and behind the camera: dim, so the spectrum
// stands out
light_source {
  <2, 5, -7>
  color rgb 0.2
  photons { refraction off reflection off }   // the beam alone casts
  media_interaction !Hazy
}

// a pin spot on the sphere, high on the left and a little behind it: the
// sphere focuses it to a bright caustic on the floor at its foot, towards
// the camera (a ball lens of n 1.635 focuses nR / 2(n - 1) = 1.29 R from
// its centre).  Far and narrow, so the sphere fills little of its sky and
// its share of the light pass stays small next to the beam's.
#declare Ball_At = <-3.3, 0.55, -2>;
light_source {
  Ball_At + 18 * vnormalize(<-0.4, 0.85, 0.35>)
  color rgb 0.8
  spotlight
  point_at Ball_At
  radius 2.5
  falloff 3.5
  tightness 0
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
  Ball_At, 0.55
  material { Flint }
  photons { target refraction on reflection on }
}

// the slit card, square to the beam
difference {
  box { <-0.45, 0, -0.01>, <0.45, 1, 0.01> }
  box { <-Slit_Width / 2, Card_At.y - Slit_Height / 2, -1>,
        <Slit_Width / 2, Card_At.y + Slit_Height / 2, 1> }
  pigment { rgb 0.03 }
  finish { ambient 0 diffuse 0.5 }
  rotate y * Card_Turn
  translate <Card_At.x, 0, Card_At.z>
}

// floor: square tiles
plane {
  y, 0
  pigment { checker rgb 0.75 rgb 0.4 scale 0.5 }
  finish { ambient 0 diffuse 0.8 }
}

// back wall: matte white, to catch the spectrum; hollow, as the camera is
// in its half-space, where a solid that is not hollow hides the haze
plane {
  z, Wall_Distance
  pigment { rgb 0.9 }
  finish { ambient 0 diffuse 0.9 }
  hollow
}
