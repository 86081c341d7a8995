// A declared sky_sphere, as skies.inc declares its S_Cloud skies: an
// identifier opens sky_sphere { }, which adds the pigments written after it
// and its transforms (POV-Ray 3.7 reads the same; its render of
// skies/s_cloud1.pov is matched in tests/cli/povray_examples_textures.sh).
#declare S = sky_sphere {
  pigment { gradient y color_map { [0 rgb <1, 0.9, 0.7>] [1 rgb <0, 0, 0.4>] } }
  emission 0.5
}
sky_sphere { S pigment { rgbt <1, 1, 1, 0.5> } rotate x * 90 }
