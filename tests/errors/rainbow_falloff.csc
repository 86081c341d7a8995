// an arc that fades from past its own end, refused as POV-Ray refuses it
rainbow { angle 40 width 5 direction z arc_angle 90 falloff_angle 120
  colour_map { [0 rgb 1] [1 rgb 0] } }
