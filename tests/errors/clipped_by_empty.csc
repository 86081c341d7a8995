// clipped_by needs an object
sphere { 0, 1 clipped_by { } }
