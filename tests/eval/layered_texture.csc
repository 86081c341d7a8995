// Layered textures, as POV-Ray 3.7 reads them: a #declare of several
// textures and several texture blocks on an object stack each over the
// ones before it (the dump lists a layer's 'below'); a transform of the
// whole moves every layer; an opaque layer hides what was under it, which
// is dropped.  A lower layer with its own finish is lit with the top's,
// which cscene says once.  (POV-Ray renders the same layers: see
// tests/cli/povray_layers.sh.)
#declare T = texture { pigment { rgb <1, 0, 0> } }
	texture { pigment { rgbt <0, 0, 1, 0.5> } }
sphere { 0, 1 texture { T scale 2 } }
sphere { 0, 1 texture { T } texture { pigment { gradient y colour_map { [0 rgbf <1, 1, 1, 0.5>] [1 rgbt 1] } } } translate x }
sphere { 0, 1 texture { T } texture { pigment { rgb 1 } } }
sphere { 0, 1 texture { pigment { rgb 1 } finish { phong 1 } } texture { pigment { rgbt <0, 1, 0, 0.5> } } }
