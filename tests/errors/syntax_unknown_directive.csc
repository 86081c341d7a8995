#render "x"
