// warp { } blocks keep their order and the transforms written before
// each; a leading turbulence warp is the pattern's own turbulence, as in
// POV-Ray; uv_mapping drops the transforms before it and ignores the
// object's after its block.
sphere { 0, 1
	pigment { checker scale 0.5 warp { repeat x flip y offset z } rotate 10*z
		warp { cylindrical orientation y dist_exp 1 } warp { turbulence 0.3 octaves 2 } }
	translate x
}
sphere { 0, 1 pigment { bozo warp { turbulence 0.5 } scale 2 } }
sphere { 0, 1 pigment { scale 3 uv_mapping checker scale 0.25 } translate y }
box { -1, 1 uv_mapping texture { pigment { gradient x } normal { bumps } } scale 2 }
torus { 1, 0.5 pigment { gradient y warp { toroidal major_radius 1 } warp { planar z, 0.5 } } }
