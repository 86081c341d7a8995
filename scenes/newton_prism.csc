// newton_prism.csc: Newton's experiment of 1666.  Sunlight comes into a
// dark room through a small round hole in the window shutter, passes a
// glass prism at the angle of minimum deviation and lands on a white
// screen across the table: not as a round spot but as a long band of
// colours, red (bent least) to violet.  The prism is dense flint, N-SF11
// from the catalogue (Abbe number 25.7, about twice as dispersive as the
// silicate flint of prism.csc), so the band is long.  The beam itself is
// invisible (cscene has no media); a dim lamp shows the room.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa newton_prism.csc

#version 3.7;
#include "quality.inc"
#include "shapes.inc"

#declare N = 1.7847;                    // n_d of N-SF11
#declare Side = 1.0;
#declare Beam_Height = 0.4;
#declare Screen_Distance = 5;           // from the prism to the screen

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 3e10 * Quality_Caustic_Scale  // per steradian, seen from the sun
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

// The prism stands in its own frame (shapes.inc): the minimum-deviation
// ray runs along +x inside it, entering turned by D/2 towards +z and
// leaving turned by D/2 towards -z.  Turning the frame about y by Turn
// sends the outgoing ray along +z, square onto the screen.
#declare D = Prism_Min_Deviation(N, 60);
#declare Tip = Side * cos(radians(30));
#declare Ray_Z = 0.4 * Tip;
#declare Face_X = Side * sin(radians(30)) * (1 - Ray_Z / Tip);
#declare Turn = -(90 + D / 2);
#macro To_World(P) (vrotate(P, y * Turn)) #end
#declare Dir_In = To_World(<cos(radians(D / 2)), 0, sin(radians(D / 2))>);
#declare Entry = To_World(<-Face_X, Beam_Height, Ray_Z>);
#declare Hole = Entry - 2.5 * Dir_In;    // the hole in the shutter

camera {
  location <-3.0, 2.5, -4.0>
  look_at <0.6, 0.5, 1.6>
  angle 50
}

// the sun, in the direction the beam comes from
light_source {
  Entry - 100 * Dir_In, rgb 4
  parallel
  point_at Entry
}

// the room's dim lamp, casting no caustics
light_source { <-2, 4, -1>, rgb 0.3 photons { refraction off reflection off } }

// the window shutter: the wall between the sun and the room, with a
// round hole, turned to face the sun
difference {
  box { <-8, 0, -0.02>, <8, 5, 0.02> }
  cylinder { <0, Beam_Height, -1>, <0, Beam_Height, 1>, 0.07 }
  pigment { rgb <0.2, 0.14, 0.1> }
  finish { ambient 0 diffuse 0.7 }
  rotate y * degrees(atan2(Dir_In.x, Dir_In.z))
  translate <Hole.x, 0, Hole.z>
}

object {
  Dispersing_Prism(60, Side, 0.65)
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 phong 0.6 phong_size 300    // the lamp's glint
           reflection { 0, 1 fresnel on } conserve_energy }
  interior { glass "N-SF11" }
  photons { target refraction on reflection on }
  rotate y * Turn
  translate 0.001 * y
}

// the screen, square to the outgoing beam
box {
  <-1.2, 0, Screen_Distance>, <1.2, 1.6, Screen_Distance + 0.03>
  pigment { rgb 0.9 }
  finish { ambient 0 diffuse 0.9 }
}

// the table, under a white cloth, and the room's dark walls
plane { y, 0 pigment { rgb <0.75, 0.73, 0.68> } finish { ambient 0 diffuse 0.8 } }
background { rgb 0.02 }
