#declare T = texture { pigment { rgb 1 } }
#declare N = 1;
texture { pigment { rgbt 0.5 } }
