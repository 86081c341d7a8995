// the projection comes first in a camera, as in POV-Ray
camera { location 0 fisheye }
