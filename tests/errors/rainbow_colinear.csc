// up along the direction leaves the arc no plane, refused as in POV-Ray
rainbow { angle 40 width 5 direction <0, 2, 0> colour_map { [0 rgb 1] [1 rgb 0] } }
