// Two in-range scales whose product is not: the object's box would be
// infinite in the float BVH.
sphere { 0, 1 scale 1e30 scale 1e30 }
