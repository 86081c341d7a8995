// clipped_by: the clip moves with the transforms after it, not with those
// before it (here the sphere's translate y); several objects clip as
// their intersection; POV-Ray 3.7 renders the same (tests/cli/pov_clip.sh).
sphere { 0, 1 translate y clipped_by { plane { y, 1 } box { -2, 2 } } scale 2 }
