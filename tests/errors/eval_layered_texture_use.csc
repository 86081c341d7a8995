#declare T = texture { pigment { rgb 1 } }
  texture { pigment { rgbt 0.5 } }
sphere { 0, 1 texture { T } }
