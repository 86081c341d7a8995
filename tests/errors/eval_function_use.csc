#declare F = function(x) { x * x }
#declare A = F(2, 3);
