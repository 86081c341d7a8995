// POV-Ray 3.7's noise, value for value: the three noise_generators,
// f_noise3d (the scene's generator, 2 here), f_snoise3d, vturbulence, the
// noise patterns through pattern functions (with turbulence, octaves,
// omega, lambda and each generator) and the fractals f_ridged_mf,
// f_hetero_mf and f_ridge, at 50 points.  noise_povray.out is what
// POV-Ray 3.7.0.10 printed for this file (povray -D +W1 +H1, generated
// once); cscene must print the same.
// functions.inc's names, declared here as there; POV-Ray builds
// f_ridged_mf's table of octave weights at its first call and keeps it for
// later calls with other parameters: a second function for the second set
#declare f_hetero_mf = function { internal(29) }
#declare f_ridge = function { internal(58) }
#declare f_ridged_mf = function { internal(59) }
#declare Ridged2 = function { internal(59) }
#declare f_noise3d = function { internal(76) }
#declare f_noise_generator = function { internal(78) }
#declare f_snoise3d = function { 2 * f_noise3d(x, y, z) - 1 }
#declare Pts = array[50] {
  <0, 0, 0>,
  <-1, -2, -3>,
  <0.5, -0.5, 0.25>,
  <60.874, 34.914, 96.793>,
  <-3546.972, -599.452, -3377.327>,
  <0.65, -0.706, 0.51>,
  <-2.552, 1.122, -0.978>,
  <-3.815, 13.696, -19.256>,
  <-263.529, 249.02, 5.356>,
  <-4090.22, 4871.34, 4467.13>,
  <-0.62, -0.123, -0.584>,
  <-1.125, 0.729, -2.019>,
  <7.873, -17.946, -13.151>,
  <189.419, -59.689, -48.696>,
  <959.71, -232.318, -1154.186>,
  <-0.751, 0.362, 0.748>,
  <2.858, 0.982, -0.862>,
  <-5.475, 7.605, 6.951>,
  <-231.701, -159.017, -82.007>,
  <113.505, 3101.071, 0.121>,
  <-0.755, 0.516, -0.112>,
  <0.114, -1.667, -0.437>,
  <-4.47, 10.877, -15.895>,
  <29.983, -193.17, 117.537>,
  <-4631.539, -2234.524, -1558.215>,
  <0.219, -0.717, -0.065>,
  <-1.747, -1.309, -0.142>,
  <18.35, -0.759, 18.236>,
  <-199.462, 254.55, -81.484>,
  <-3107.677, 2485.278, 4120.419>,
  <-0.789, -0.371, 0.433>,
  <-0.949, -1.55, -2.948>,
  <-18.399, 4.763, 19.353>,
  <299.097, 2.16, -285.654>,
  <-1775.436, 2874.021, 3319.543>,
  <0.223, -0.433, 0.044>,
  <-0.136, 0.762, -1.424>,
  <17.867, 15.773, -13.514>,
  <-125.207, 223.902, -133.017>,
  <4439.037, 151.72, 1959.714>,
  <0.328, -0.457, -0.344>,
  <-1.47, 1.1, 1.165>,
  <-14.731, 15.457, -3.187>,
  <-155.261, -38.833, 287.687>,
  <599.318, 1247.387, 4199.341>,
  <0.739, 0.417, -0.132>,
  <0.531, 2.406, 1.735>,
  <3.207, -6.101, -5.261>,
  <141.501, 37.996, -289.733>,
  <2101.313, 4038.063, 2977.313>
}
#declare Bozo = function { pattern { bozo turbulence 0.5 } }
#declare Bozo1 = function { pattern { bozo turbulence <0.3, 0.6, 0.9> octaves 3 omega 0.7 lambda 2.5 noise_generator 1 } }
#declare Bozo3 = function { pattern { bozo noise_generator 3 turbulence 0.4 } }
#declare Granite = function { pattern { granite } }
#declare Granite1 = function { pattern { granite noise_generator 1 } }
#declare Granite3 = function { pattern { granite noise_generator 3 } }
#declare Wrinkles = function { pattern { wrinkles } }
#declare Wrinkles1 = function { pattern { wrinkles noise_generator 1 } }
#declare Dents = function { pattern { dents } }
#declare Agate = function { pattern { agate } }
#declare Agate1 = function { pattern { agate agate_turb 0.7 noise_generator 1 } }
#declare Marble = function { pattern { marble turbulence 0.8 } }
#declare Marble3 = function { pattern { marble turbulence 1.2 octaves 4 noise_generator 3 } }
#declare Wood = function { pattern { wood turbulence 0.1 } }
#declare Spotted = function { pattern { spotted noise_generator 1 } }
#declare Bumps = function { pattern { bumps warp { turbulence 0.5 octaves 2 } } }
#declare I = 0;
#while (I < 50)
  #declare P = Pts[I];
  #debug concat(str(f_noise_generator(P.x, P.y, P.z, 1), 0, 6), " ", str(f_noise_generator(P.x, P.y, P.z, 2), 0, 6), " ", str(f_noise_generator(P.x, P.y, P.z, 3), 0, 6), " ", str(f_noise3d(P.x, P.y, P.z), 0, 6), " ", str(f_snoise3d(P.x, P.y, P.z), 0, 6), "\n")
  #debug concat("  ", vstr(3, vturbulence(2, 0.5, 6, P), " ", 0, 6), " ", vstr(3, vturbulence(2.2, 0.6, 3, P), " ", 0, 6), "\n")
  #if (I < 20)
    #debug concat("  ", str(Bozo(P.x, P.y, P.z), 0, 6), " ", str(Bozo1(P.x, P.y, P.z), 0, 6), " ", str(Bozo3(P.x, P.y, P.z), 0, 6), " ", str(Granite(P.x, P.y, P.z), 0, 6), "\n")
    #debug concat("  ", str(Granite1(P.x, P.y, P.z), 0, 6), " ", str(Granite3(P.x, P.y, P.z), 0, 6), " ", str(Wrinkles(P.x, P.y, P.z), 0, 6), " ", str(Wrinkles1(P.x, P.y, P.z), 0, 6), "\n")
    #debug concat("  ", str(Dents(P.x, P.y, P.z), 0, 6), " ", str(Agate(P.x, P.y, P.z), 0, 6), " ", str(Agate1(P.x, P.y, P.z), 0, 6), " ", str(Marble(P.x, P.y, P.z), 0, 6), "\n")
    #debug concat("  ", str(Marble3(P.x, P.y, P.z), 0, 6), " ", str(Wood(P.x, P.y, P.z), 0, 6), " ", str(Spotted(P.x, P.y, P.z), 0, 6), " ", str(Bumps(P.x, P.y, P.z), 0, 6), "\n")
    #debug concat("  ", str(f_ridged_mf(P.x, P.y, P.z, 0.5, 2, 6, 1, 2, 2), 0, 6), " ", str(Ridged2(P.x, P.y, P.z, 0.7, 2.3, 4.5, 0.9, 1.5, 3), 0, 6), " ", str(f_hetero_mf(P.x, P.y, P.z, 0.5, 2, 6, 0.7, 1, 2), 0, 6), " ", str(f_hetero_mf(P.x, P.y, P.z, 0.8, 2.1, 3.6, 0.5, 2, 1), 0, 6), " ", str(f_ridge(P.x, P.y, P.z, 2, 5.5, 0.5, 0.3, 0.6, 2), 0, 6), "\n")
  #end
  #declare I = I + 1;
#end
