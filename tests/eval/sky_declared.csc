// #declare S = sky_sphere { } and sky_sphere { S ... } (skysph2.pov): the
// copy gets the pigments and transforms written after the identifier.
#declare S = sky_sphere { pigment { rgb <0.2, 0.4, 0.8> } rotate 90 * x }
sky_sphere { S pigment { gradient y colour_map { [0 rgbt 1] [1 rgbt <1, 1, 1, 0.5>] } } scale 2 }
camera { location -5 * z look_at 0 }
