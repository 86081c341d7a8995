// A small closed room for the radiosity cache's tests (radiosity_threads.sh,
// cli/radiosity_cache.sh): a white box with a red and a green wall, a block,
// lit by one light under the ceiling, so that most of what a wall shows is
// interreflected.  -D Bound=..., -D Always=1, -D Start=..., -D End=...
// steer the cache.
#version 3.7;
#ifndef (Bound) #declare Bound = 0.5; #end
#ifndef (Always) #declare Always = 0; #end
#ifndef (Start) #declare Start = 0.08; #end
#ifndef (End) #declare End = 0.02; #end
global_settings {
	assumed_gamma 1
	radiosity {
		count 40 recursion_limit 2 nearest_count 5 error_bound Bound
		pretrace_start Start pretrace_end End always_sample Always
	}
}
camera { location <0, 1, -2.9> look_at <0, 1, 0> angle 60 }
light_source { <0, 1.9, 0> color rgb 1 }
#declare Wall = finish { ambient 0 diffuse 0.8 };
box { <-1, 0, -3>, <1, 2, 1> hollow pigment { rgb 0.9 } finish { Wall } }
box { <-1, 0, -3>, <-0.99, 2, 1> pigment { rgb <0.8, 0.1, 0.1> } finish { Wall } }
box { <0.99, 0, -3>, <1, 2, 1> pigment { rgb <0.1, 0.8, 0.1> } finish { Wall } }
box { <-0.3, 0, -0.3>, <0.3, 0.8, 0.3> rotate 20 * y pigment { rgb 0.9 }
	finish { Wall } }
