// whisky_on_ice.csc: whisky on the rocks.  Three ice cubes float in a
// tumbler of whisky on a bar, under a lamp behind.  Three transparent
// media nest here: glass, whisky and ice, and each light path takes the
// index and the absorption of whichever it is in, so the ice looks clear
// where it sticks out of the drink and amber below, and the caustic the
// glass throws on the bar is amber, broken up by the cubes.
//
// Each cube is a rounded box, a merge (a union without inner surfaces)
// of boxes, cylinders and spheres.  The whisky reaches into the glass
// wall and the cubes into the whisky: where solids overlap, the one a ray
// entered last holds it, so each meets the next without an air gap.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa whisky_on_ice.csc

#version 3.7;
#include "quality.inc"
#include "shapes.inc"

#declare Height = 1.2;        // the tumbler's
#declare Level = 0.55;        // the whisky's surface, as a fraction of it

// Ice_Cube(S, R): a cube of side S centred on the origin, its edges
// rounded with radius R.
#macro Ice_Cube(S, R)
  #local A = S / 2 - R;
  merge {
    box { <-A - R, -A, -A>, <A + R, A, A> }
    box { <-A, -A - R, -A>, <A, A + R, A> }
    box { <-A, -A, -A - R>, <A, A, A + R> }
    #for (I, -1, 1, 2) #for (J, -1, 1, 2)
      cylinder { <-A, I * A, J * A>, <A, I * A, J * A>, R }
      cylinder { <I * A, -A, J * A>, <I * A, A, J * A>, R }
      cylinder { <I * A, J * A, -A>, <I * A, J * A, A>, R }
      #for (K, -1, 1, 2) sphere { <I * A, J * A, K * A>, R } #end
    #end #end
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
  location <0.3, 2.4, -4.4>
  look_at <0, 0.4, -0.2>
  angle 36
}

// the lamp over the bar, behind the glass
light_source {
  <-0.8, 2.8, 3.5>, rgb 1.8
  spotlight point_at <0, 0.4, 0> radius 20 falloff 30
}

// a dim fill from the front, casting neither shadows nor caustics
light_source { <2, 4, -5>, rgb 0.2 shadowless photons { refraction off reflection off } }

#declare Clear = texture {
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
}

object {
  Tumbler(Height)
  texture { Clear }
  interior { ior 1.52 }
  photons { target refraction on reflection on }
  translate 0.001 * y
}

intersection {
  object { Profile_Sor(Tumbler_Inner, Height) scale <1.01, 1, 1.01> translate -0.003 * y }
  plane { y, Level * Height }
  texture { Clear }
  interior { ior 1.36 fade_distance 0.4 fade_power 1001 fade_colour rgb <0.95, 0.55, 0.18> }
  photons { target refraction on reflection on }
}

#declare Ice = material {
  texture { Clear }
  interior { ior 1.31 }
}
object { Ice_Cube(0.3, 0.04) material { Ice } photons { target refraction on reflection on }
         rotate <8, 25, -5> translate <-0.12, Level * Height, -0.08> }
object { Ice_Cube(0.28, 0.04) material { Ice } photons { target refraction on reflection on }
         rotate <-12, 70, 10> translate <0.15, Level * Height - 0.02, 0.1> }
object { Ice_Cube(0.26, 0.04) material { Ice } photons { target refraction on reflection on }
         rotate <20, 10, 30> translate <0.02, Level * Height - 0.2, 0.12> }

// the bar: dark polished wood
plane {
  y, 0
  pigment { wood color_map { [0 rgb <0.25, 0.12, 0.05>] [1 rgb <0.4, 0.2, 0.08>] }
            turbulence 0.1 scale 0.15 rotate y * 90 }
  finish { ambient 0 diffuse 0.75 }
}
background { rgb <0.04, 0.03, 0.02> }
