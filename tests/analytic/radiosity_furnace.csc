// The furnace: a camera inside a closed sphere whose every point emits e
// and reflects diffusely with albedo a, lit by nothing else.  The light
// everywhere inside is e (1 + a + a^2 + ... + a^N) for N interreflections,
// e / (1 - a) in the limit (radiosity_furnace.sh).  Every gathered ray
// sees the same, so the estimate has no noise at any count.
#version 3.7;
#ifndef (Albedo) #declare Albedo = 0.5; #end
#ifndef (Limit) #declare Limit = 20; #end
#ifndef (Bailout) #declare Bailout = 1e-9; #end
global_settings {
	assumed_gamma 1
	adc_bailout Bailout
	radiosity { count 4 recursion_limit Limit }
}
camera { location <0, 0, 0> look_at <0, 0, 1> }
sphere { 0, 10
	pigment { rgb 1 }
	finish { ambient 0.3 diffuse Albedo emission 0.25 }
}
