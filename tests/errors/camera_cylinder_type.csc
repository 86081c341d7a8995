// POV-Ray has cylinder cameras 1 to 4
camera { cylinder 5 angle 90 }
