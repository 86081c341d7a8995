#rendr "x"
