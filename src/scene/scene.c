/*
 * scene.c: the scene model's defaults, as POV-Ray 3.7 sets them (Camera::Init,
 * Create_Finish, Create_Interior, LightSource, Init_TPat_Fields and the
 * default blend maps of list patterns), and the scene's own lifetime.
 */
#include "cscene.h"

#include <string.h>

#include "scene/scene.h"
#include "scene/tracer.h"

static struct rgbft grey(cs_real v)
{
	return (struct rgbft){ v, v, v, 0, 0 };
}

static struct rgbft rgb(cs_real r, cs_real g, cs_real b)
{
	return (struct rgbft){ r, g, b, 0, 0 };
}

static struct sc_global global_default(void)
{
	struct sc_global g;
	memset(&g, 0, sizeof g);
	g.assumed_gamma = 1;
	g.max_trace_level = 5;
	g.adc_bailout = 1.0 / 255;
	g.ambient_light = grey(1);
	g.irid_wavelength = rgb(0.25, 0.18, 0.14);
	g.spectral_samples = 6;
	g.caustics.max_depth = 10;
	g.caustics.max_rays = 4e6;
	g.caustics.min_power = 1e-4;
	g.caustics.shadow_rays_negative = true;
	g.caustics.view_density = true;
	g.caustics.enabled = true;
	return g;
}

void sc_scene_init(struct sc_scene *s)
{
	memset(s, 0, sizeof *s);
	arena_init(&s->arena);
	s->camera = sc_camera_default();
	s->background = grey(0);
	s->global = global_default();
	s->version = 3.7;
}

void sc_scene_fini(struct sc_scene *s)
{
	for (size_t i = 0; i < s->ninsides; i++)
		sc_inside_free(s->insides[i]);
	cs_free(s->insides);
	cs_free(s->objects);
	cs_free(s->lights);
	arena_fini(&s->arena);
	memset(s, 0, sizeof *s);
}

const char *sc_camera_keyword(enum sc_camera_kind k)
{
	switch (k) {
	case CAM_PERSPECTIVE: return "perspective";
	case CAM_ORTHOGRAPHIC: return "orthographic";
	case CAM_FISHEYE: return "fisheye";
	case CAM_ULTRA_WIDE_ANGLE: return "ultra_wide_angle";
	case CAM_OMNIMAX: return "omnimax";
	case CAM_PANORAMIC: return "panoramic";
	case CAM_CYLINDER_1: return "cylinder 1";
	case CAM_CYLINDER_2: return "cylinder 2";
	case CAM_CYLINDER_3: return "cylinder 3";
	case CAM_CYLINDER_4: return "cylinder 4";
	case CAM_SPHERICAL: return "spherical";
	case CAM_MESH: return "mesh_camera";
	}
	return "perspective";
}

struct sc_camera sc_camera_default(void)
{
	struct sc_camera c;
	memset(&c, 0, sizeof c);
	c.kind = CAM_PERSPECTIVE;
	c.location = v3(0, 0, 0);
	c.direction = v3(0, 0, 1);
	c.right = v3(1.33, 0, 0);
	c.up = v3(0, 1, 0);
	c.sky = v3(0, 1, 0);
	c.angle = 90;
	c.h_angle = 360;
	c.v_angle = 180;
	c.focal_point = v3(0, 0, 1);
	c.blur_samples_min = 4;
	c.blur_samples = 12;
	c.confidence = 0.9;
	c.variance = 1.0 / 128;
	return c;
}

struct sc_finish sc_finish_default(void)
{
	struct sc_finish f;
	memset(&f, 0, sizeof f);
	f.ambient = grey(0.1);
	f.diffuse = 0.6;
	f.brilliance = 1;
	f.phong_size = 40;
	f.roughness = 0.05;
	f.reflection_falloff = 1;
	return f;
}

struct sc_interior sc_interior_default(void)
{
	struct sc_interior in;
	memset(&in, 0, sizeof in);
	in.ior = 1;
	in.dispersion = 1;
	in.dispersion_samples = 7;
	return in;
}

/* A point light; spotlight and cylinder set their own radius, falloff and
 * tightness when named (30, 45, 0 degrees; 0.75, 1, 0 units).  Lights
 * shoot photons by refraction and reflection unless told not to. */
struct sc_light sc_light_default(void)
{
	struct sc_light l;
	memset(&l, 0, sizeof l);
	l.kind = LIGHT_POINT;
	l.colour = grey(1);
	l.point_at = v3(0, 0, 1);
	l.radius = 30;
	l.falloff = 45;
	/* POV-Ray documents 0, but renders no keyword exactly as adaptive 100
	 * (measured with 3.7.0.10), not as adaptive 0. */
	l.adaptive = 100;
	l.photons_refraction = l.photons_reflection = true;
	l.media_interaction = true;
	return l;
}

/* Init_TPat_Fields, plus the default entries of checker (blue, green),
 * hexagon (blue, green, red) and brick (mortar grey 0.5, brick
 * <0.6, 0.15, 0.15>); list patterns have frequency 0 as in POV-Ray. */
struct sc_pattern sc_pattern_default(enum sc_pattern_kind kind)
{
	struct sc_pattern p;
	memset(&p, 0, sizeof p);
	p.kind = kind;
	p.frequency = 1;
	p.wave_type = WAVE_RAMP;
	p.wave_exponent = 1;
	p.octaves = 6;
	p.omega = 0.5;
	p.lambda = 2;
	p.gradient = v3(1, 0, 0);
	p.brick_size = v3(8, 3, 4.5);
	p.mortar = 0.5;
	p.agate_turb = 1;
	p.control0 = p.control1 = 1;
	p.noise_generator = 2;
	p.number_of_waves = 10;
	p.crackle_form = v3(-1, 1, 0);
	p.crackle_metric = 2;
	p.fractal_exponent = 2;
	p.exterior_type = 1;
	p.interior_factor = p.exterior_factor = 1;
	p.xf = xf_identity();
	switch (kind) {
	case PAT_CHECKER:
	case PAT_HEXAGON:
	case PAT_OBJECT:
		p.list[0] = rgb(0, 0, 1);
		p.list[1] = rgb(0, 1, 0);
		p.list[2] = rgb(1, 0, 0);
		p.frequency = 0;
		break;
	case PAT_BRICK:
		p.list[0] = grey(0.5);
		p.list[1] = rgb(0.6, 0.15, 0.15);
		p.frequency = 0;
		break;
	case PAT_MARBLE:
	case PAT_WOOD:
		p.wave_type = WAVE_TRIANGLE;
		break;
	default:
		break;
	}
	return p;
}

struct sc_texture *sc_texture_new_default(struct sc_scene *s)
{
	struct sc_texture *t = ARENA_NEW(&s->arena, struct sc_texture);
	struct sc_pigment *p = ARENA_NEW(&s->arena, struct sc_pigment);
	struct sc_finish *f = ARENA_NEW(&s->arena, struct sc_finish);
	p->pattern = sc_pattern_default(PAT_SOLID);
	p->colour = grey(0);
	*f = sc_finish_default();
	t->pigment = p;
	t->finish = f;
	t->normal = NULL;
	t->xf = xf_identity();
	return t;
}
