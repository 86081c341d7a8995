box { -1, 1 pigment { rgb 1 } cutaway_textures }
