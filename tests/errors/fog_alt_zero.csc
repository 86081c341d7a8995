// a ground fog of altitude 0 would divide by zero
fog { fog_type 2 distance 1 fog_alt 0 }
