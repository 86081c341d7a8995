// the object pattern has two entries: outside and inside
#declare S = sphere { 0, 1 }
sphere { 0, 1 pigment { object { S rgb 1, rgb 0, rgb 0.5 } } }
