// POV-Ray 3.7 knows fog types 1 and 2 only
fog { fog_type 3 distance 1 }
