// burning_glass.csc: a magnifying glass held over a printed page in the
// sun.  The lens gathers the sunlight that falls on it, a disc 1 across,
// into a spot a few hundredths across on the paper, surrounded by the
// lens's shadow: the spot is many times brighter than the sunlit page.
// Its blue rim is the lens's chromatic aberration: N-BK7 bends blue more
// than red, so blue comes to its focus first.  The lens is the
// intersection of two spheres (a biconvex lens); its focal length is about
// R / (2 (n - 1)) for surfaces of radius R, so it is held that high above
// the page.
//
//   cscene -D quality=draft -W 320 -H 240 --no-aa burning_glass.csc

#version 3.7;
#include "quality.inc"

#declare R = 1.8;              // radius of both lens surfaces
#declare Lens_Radius = 0.5;
#declare N = 1.5168;           // N-BK7 at the d line
#declare Focus = R / (2 * (N - 1));
#declare Sag = R - sqrt(R * R - Lens_Radius * Lens_Radius);

global_settings {
  assumed_gamma 1
  max_trace_level Quality_Trace_Level
  spectral_samples Quality_Spectral_Samples
  caustics {
    density 2e9 * Quality_Caustic_Scale   // per steradian, seen from the sun
    max_depth Quality_Caustic_Depth
    min_power Quality_Min_Power
  }
}

camera {
  location <1.6, 4.6, -3.0>
  look_at <0, 0.6, 0.4>
  angle 42
}

// the sun, high and a little behind
light_source {
  <-8, 100, 12>, rgb 1.1
  parallel
  point_at <0, 0, 0>
}

// sky light, casting no caustics
light_source { <5, 10, -10>, rgb 0.2 photons { refraction off reflection off } }

// the magnifier: the lens, a brass rim and a wooden handle, tilted a
// little towards the camera, held at the focal length from the page along
// the sun's rays (which come 8 degrees off the vertical), a little less,
// as a thick lens focuses a little short of the thin lens's formula
union {
  intersection {
    sphere { <0, Sag - R, 0>, R }
    sphere { <0, R - Sag, 0>, R }
    pigment { rgbf 1 }
    finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
    interior { glass "N-BK7" }
    photons { target refraction on reflection on }
  }
  torus {
    Lens_Radius + 0.03, 0.04
    pigment { rgb <0.85, 0.62, 0.3> }
    finish { ambient 0 diffuse 0.3 specular 0.8 roughness 0.01
             reflection { 0.5 metallic 1 } }
  }
  cylinder {
    <Lens_Radius + 0.06, 0, 0>, <Lens_Radius + 1.3, 0, 0>, 0.07
    pigment { wood color_map { [0 rgb <0.35, 0.17, 0.07>] [1 rgb <0.55, 0.3, 0.12>] }
              turbulence 0.2 scale 0.05 rotate y * 90 }
    finish { ambient 0 diffuse 0.7 specular 0.3 }
  }
  rotate <5, -30, 0>
  translate <0, 0.95 * Focus, 0.2>
}

// the page: rows of dark dashes, like lines of print, on white paper.  A
// brick pattern in the x-y plane, turned to lie on the x-z plane.
box {
  <-1.5, -0.01, -1.6>, <1.5, 0, 2.6>
  pigment {
    brick rgb 0.92, rgb 0.35
    brick_size <0.22, 0.09, 1>
    mortar 0.055
    translate z * 0.3     // off the mortar between layers
    rotate x * 90
  }
  finish { ambient 0 diffuse 0.85 }
}

// the desk under the page
plane {
  y, -0.01
  pigment { wood color_map { [0 rgb <0.3, 0.15, 0.06>] [1 rgb <0.5, 0.28, 0.12>] }
            turbulence 0.1 scale 0.3 rotate y * 90 }
  finish { ambient 0 diffuse 0.7 }
}
background { rgb <0.5, 0.6, 0.75> }
