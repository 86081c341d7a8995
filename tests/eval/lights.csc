// light_source: point, spotlight (radius 30, falloff 45 unless given),
// cylinder (0.75, 1), parallel, area lights, fades, shadowless, photons,
// looks_like (moved to the light, and drawn among the objects),
// transforms moving location, point_at and the area axes, and a light
// inside a union moved with it.
light_source { <0, 10, 0> colour rgb 1 }
light_source { <0, 10, 0>, rgb <1, 0.5, 0> spotlight point_at <0, 0, 0> tightness 10 }
light_source { <0, 10, 0>, 1 spotlight radius 10 falloff 20 point_at y }
light_source { <5, 5, 0>, rgb 2 cylinder point_at <5, 0, 0> radius 0.5 }
light_source { <0, 0, -100>, rgb 1 parallel point_at 0 shadowless }
light_source {
	<0, 4, 0>, rgb 1
	area_light <1, 0, 0>, <0, 0, 1>, 5, 5 adaptive 1 jitter circular orient
	fade_distance 2 fade_power 2
	photons { refraction off reflection on }
	looks_like { sphere { 0, 0.1 pigment { rgb 1 } } }
	rotate <0, 0, 90>
}
union {
	sphere { 0, 1 }
	light_source { <0, 2, 0>, rgb 1 }
	translate <10, 0, 0>
}
