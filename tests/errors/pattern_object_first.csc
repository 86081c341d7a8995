// the object pattern starts with its object, not a colour
sphere { 0, 1 pigment { object { rgb 1, rgb 0 } } }
