// POV-Ray's internal fonts are not built into cscene: name a ttf file
text { internal 1 "cscene" 1, 0 }
