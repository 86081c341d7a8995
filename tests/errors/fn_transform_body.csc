// function { transform { } } takes transforms only
#declare F = function { transform { scale 2 pigment { rgb 1 } } }
