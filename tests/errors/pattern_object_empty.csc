// the object pattern needs its object
sphere { 0, 1 pigment { object { } } }
