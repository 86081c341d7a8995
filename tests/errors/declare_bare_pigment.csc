// only a transform takes its name without braces (POV-Ray: "{" expected)
#declare P = pigment { rgb 1 }
#declare Q = pigment P
