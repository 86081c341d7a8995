// A slab of medium 2 units deep (z from 0 to 2) in front of a white
// background, seen straight through by an orthographic camera.  Mode
// (-D Mode=N) picks what the medium does; media_slab.sh knows the answer:
//   1  absorption <0.5, 1, 2>: Beer-Lambert, exp(-sigma * 2)
//   2  the same scaled by density { gradient z scale 4 }, 0 to 1/2 across
//      the slab: exp(-sigma * 1/2)
//   3  absorption 0.5 and emission <0.2, 0.4, 0.8> over a black background:
//      emission * (1 - exp(-1)) / 0.5
//   4  absorption as 1, the camera inside the slab at z = 1: exp(-sigma)
//   5  emission <0.1, 0.2, 0.3> alone, black behind: emission * 2
#version 3.7;
#ifndef (Mode) #declare Mode = 1; #end
global_settings { assumed_gamma 1 }
camera { orthographic location <0, 0, (Mode = 4 ? 1 : -5)> look_at <0, 0, 10>
	right x*1 up y*1 }
background { color rgb (Mode = 3 | Mode = 5 ? 0 : 1) }
box { <-1, -1, 0>, <1, 1, 2>
	pigment { rgbt 1 } finish { ambient 0 diffuse 0 } hollow
	interior {
		media {
			#switch (Mode)
			#case (2)
				absorption <0.5, 1, 2>
				density { gradient z scale 4 }
			#break
			#case (3)
				absorption 0.5 emission <0.2, 0.4, 0.8>
			#break
			#case (5)
				emission <0.1, 0.2, 0.3>
			#break
			#else
				absorption <0.5, 1, 2>
			#end
		}
	}
}
