// f_ridged_mf and f_hetero_mf (functions.inc's internal(59) and (29)),
// Musgrave's multifractals, checked by their laws here (their values are
// POV-Ray's: eval/noise_povray, cli/fn_values).  With one octave the ridged one is the
// ridge (offset - |2 noise - 1|)^2 and the hetero one offset + 2 noise - 1;
// a second octave of gain 0 adds nothing to the ridged one.
#declare N = function { internal(76) }
#declare R = function { internal(59) }
#declare H = function { internal(29) }
#declare P = <0.3, 0.7, 1.1>;
#declare S = 2 * N(P.x, P.y, P.z) - 1;
#debug concat(str(abs(R(P.x, P.y, P.z, 0.5, 2, 1, 0.8, 1, 2) - pow(0.8 - abs(S), 2)) < 1e-12, 0, 0), "\n")
#debug concat(str(abs(H(P.x, P.y, P.z, 0.5, 2, 1, 0.7, 0, 2) - (0.7 + S)) < 1e-12, 0, 0), "\n")
#debug concat(str(abs(R(P.x, P.y, P.z, 0.5, 2, 2, 0.8, 0, 2) - pow(0.8 - abs(S), 2)) < 1e-12, 0, 0), "\n")
#debug concat(str(R(P.x, P.y, P.z, 0.07, 2.2, 7, 0.6, 0.9, 1) >= 0, 0, 0), "\n")
