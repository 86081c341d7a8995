// object { LIGHT MODIFIERS } (desk.pov's lamp): a light_source is an object
// in POV-Ray, so object { } copies it and its modifiers move it.
#declare L = light_source { <0, 1, 0> rgb 1 }
object { L translate 2 * x }
object { light_source { 0, rgb <1, 0.5, 0> } rotate 90 * z translate <0, 0, 3> }
camera { location -5 * z look_at 0 }
