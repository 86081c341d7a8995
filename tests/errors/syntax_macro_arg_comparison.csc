// A comparison in a macro argument needs parentheses, as in POV-Ray 3.7
// ("Expected ')', = found instead").
#macro M(A) #end
M(1 = 2)
