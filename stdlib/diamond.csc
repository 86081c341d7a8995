// diamond.csc: the paper's large diamond (Collins, colour plate 5).  A
// round brilliant of classic Tolkowsky proportions (brilliant.inc), cut
// from the catalogue's diamond (n_d 2.417, strongly dispersive), lies
// tilted towards the camera on a dark cloth.  It is lit as a diamond is
// photographed for its fire: a black studio and a dome of small bright
// lamps around and above the camera, so that the crown shows flashes of
// spectral colour, light split by the stone and returned through the
// crown facets; and a spotlight behind and above it, whose light leaves
// through the pavilion and throws a pattern of focused, coloured spots on
// the cloth in front of the stone.  At high, 800x600, 4.2 % of the
// picture is clearly coloured (HSV saturation over 0.3, value over 0.25:
// tests/tools/colourful), as in a diamond photographed for fire.
//
//   cscene diamond.csc                    medium quality, 320x240
//   cscene -D quality=draft -W 320 -H 240 --no-aa diamond.csc
//   cscene -D quality=high -W 1280 -H 960 diamond.csc

#version 3.7;
#include "quality.inc"
#include "brilliant.inc"

#declare Stone_Size = 1;     // girdle radius
#declare Tilt = 35;          // degrees the table turns towards the camera

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 8e6 * Quality_Caustic_Scale
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
    max_rays Quality_Max_Rays
  }
}

camera {
  location <0, 3.8, -7.5>
  look_at <0, 1.05, 0>
  angle 30
}

// a small, bright source behind and above the stone: its light leaves
// through the pavilion and throws coloured spots on the cloth in front
light_source {
  <1.5, 7, 5>
  color rgb 1.5
  spotlight
  point_at <0, 0.6, 0>
  radius 10
  falloff 16
  tightness 0
}

// Fire needs small, bright sources on a dark ground: light that enters the
// crown, is split by the stone and comes back out through the crown reaches
// the camera in colours only where the stone sees a bright point next to
// darkness, each wavelength finding a lamp or missing it.  A dome of small
// lamps (bright balls, as a studio's spots or a chandelier's bulbs look
// from the stone), 12 degrees apart and each 5 degrees across, stands
// all round the stone up to 78 degrees, less the low ones behind it that
// would stand in the picture; the studio is black between them.  They
// light nothing: the spotlight alone lights the cloth and throws the
// caustics, so the light pass costs what it did.
#declare Lamp_Distance = 9;
#declare Lamp_Ball = sphere { 0, 0.4
  pigment { rgb 1 }
  finish { ambient 0 diffuse 0 emission 3 }
  no_shadow
}
#declare Lamp_I = 0;
#while (Lamp_I < 30)
  #declare Lamp_J = 0;
  #while (Lamp_J < 10)
    #declare Lamp_Azimuth = Lamp_I * 12 + 6 * mod(Lamp_J, 2);
    #declare Lamp_Elevation = 6 + Lamp_J * 8;
    #if (Lamp_Elevation > 40 | abs(Lamp_Azimuth - 180) > 60)
      object {
        Lamp_Ball
        translate vrotate(<0, 0, -Lamp_Distance>, <Lamp_Elevation, Lamp_Azimuth, 0>)
                  + <0, 0.8, 0>
      }
    #end
    #declare Lamp_J = Lamp_J + 1;
  #end
  #declare Lamp_I = Lamp_I + 1;
#end

#declare Stone = object {
  Tolkowsky_Brilliant()
  scale Stone_Size
  rotate x * -Tilt
}

object {
  Stone
  translate -y * min_extent(Stone).y      // resting on the cloth
  texture {
    pigment { rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 reflection { 0 1 fresnel on } conserve_energy }
  }
  interior { glass "diamond" }
  photons { target refraction on reflection on }
}

// the cloth
plane {
  y, 0
  pigment { rgb 0.1 }
  finish { ambient 0 diffuse 0.9 }
}

// a black studio: the crown mirrors darkness between the lamps
background { rgb 0 }
