// a sky_sphere takes pigments, emission and transforms only
sky_sphere { pigment { rgb 1 } colour rgb 1 }
