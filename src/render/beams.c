/*
 * beams.c: the light pass's side of volumetric caustics (beams.h).  Each
 * stretch of a ray inside media is dimmed by their extinction; where a
 * medium scatters, the stretch is kept for the block, and once the block
 * is traced each of its own stretches becomes a beam whose tube is
 * measured against the stretches of its grid neighbours on the same path
 * (signature): a neighbour's ray, met in the plane across the beam at
 * each end, gives the tube's half-axis there.  Rays are straight within
 * a stretch, so the half-axes vary linearly along it and two ends say
 * all.  Missing neighbours are completed from the unfocused
 * cross-section, as lp_footprint completes a splat's.
 */
#include "cscene.h"

#include <math.h>
#include <string.h>

#include "base/alloc.h"
#include "render/beams.h"
#include "render/media.h"
#include "render/wavefront.h"

/* A stretch that leaves the scene is kept for this many times its
 * distance from the light (the atmosphere's beams must end somewhere). */
#define FAR_FACTOR 4.0
/* The narrowest a tube may get, per side of its unfocused
 * cross-section: at a focus the neighbours' rays cross the beam's and
 * its width there is zero; this bounds the kernel's peak (the 1D kernel
 * then concentrates the light at most 1 / MIN_WIDTH-fold). */
#define MIN_WIDTH 0.02
/* Beams are cut into pieces whose bounds are at most this many times
 * as wide as their tube, and a stretch into at most MAX_PIECES. */
#define PIECE_LENGTH 16.0
#define MAX_PIECES 8
/* A neighbour's ray this far from parallel to the beam's is not its
 * neighbour across the tube (the wavefront folds there). */
#define MIN_COS 0.5

struct stretch_rec {
	uint64_t sig;
	int32_t cell;
	const struct sc_interior *chart;
	struct vec3 org, dir;
	double len;
	double power[3], decay[3];
	double a0, a1;		/* unfocused cross-sections at both ends */
};

struct bm_scratch {
	struct stretch_rec *v;
	size_t n, cap;
	/* stretches sorted by cell: cell c's are order[first[c] ..
	 * first[c + 1]) */
	uint32_t *first, *order;
	size_t cap_first, cap_order;
};

void bm_list_fini(struct bm_list *l)
{
	cs_free(l->v);
	memset(l, 0, sizeof *l);
}

void bm_list_append(struct bm_list *to, struct bm_list *from)
{
	if (!from->n)
		return;
	CS_GROW(to->v, to->cap, to->n + from->n);
	memcpy(to->v + to->n, from->v, from->n * sizeof *from->v);
	to->n += from->n;
	bm_list_fini(from);
}

/* ------------------------------------------------------------ stretches */

static bool interior_media(const struct sc_object *o)
{
	if (o->interior && o->interior->nmedia)
		return true;
	if (o->kind >= OBJ_UNION)
		for (size_t i = 0; i < o->u.csg.nchildren; i++)
			if (interior_media(o->u.csg.children[i]))
				return true;
	return false;
}

bool bm_scene_has_media(const struct sc_scene *s)
{
	if (s->nmedia)
		return true;
	for (size_t i = 0; i < s->nobjects; i++)
		if (interior_media(s->objects[i]))
			return true;
	return false;
}

/* Whether photons scatter in ms: a medium with scattering that does not
 * ignore photons (POV-Ray's ignore_photons). */
static bool scatters_photons(const struct media_set *ms)
{
	for (int i = 0; i < ms->n; i++) {
		const struct sc_media *m = ms->m[i];
		if (!m->ignore_photons && (m->scattering.r != 0 ||
		    m->scattering.g != 0 || m->scattering.b != 0))
			return true;
	}
	return false;
}

struct bm_scratch *bm_scratch_new(void)
{
	return cs_calloc(1, sizeof(struct bm_scratch));
}

void bm_scratch_free(struct bm_scratch *s)
{
	if (!s)
		return;
	cs_free(s->v);
	cs_free(s->first);
	cs_free(s->order);
	cs_free(s);
}

void bm_scratch_reset(struct bm_scratch *s)
{
	s->n = 0;
}

void bm_segment(const struct bm_config *c, struct bm_scratch *s,
		const struct bm_stretch *st, double power[3])
{
	struct media_set ms;
	media_gather(c->scene, st->media, st->nmedia, &ms);
	bool fogged = st->nmedia == 0 && c->scene->nfogs && st->attenuate;
	if (ms.n == 0 && !fogged)
		return;
	double len = isfinite(st->len) ? st->len
		: FAR_FACTOR * fmax(st->from_light, 1.0);
	const struct ray *r = st->r;
	struct col3 od = st->attenuate
		? media_depth(&ms, r->org, r->dir, 0, len, r->lambda_nm)
		: col3_splat(0);
	if (fogged)
		od = col3_add(od, media_fog_depth(c->scene, r->org, r->dir, len,
						  r->lambda_nm));
	const double od3[3] = { od.r, od.g, od.b };
	double p0[3];
	memcpy(p0, power, sizeof p0);
	for (int k = 0; k < 3; k++)
		power[k] *= exp(-od3[k]);
	if (!s || !(len > 0) || !scatters_photons(&ms) ||
	    fmax(p0[0], fmax(p0[1], p0[2])) <= 0)
		return;
	CS_GROW(s->v, s->cap, s->n + 1);
	struct stretch_rec *e = &s->v[s->n++];
	e->sig = st->sig;
	e->cell = st->cell;
	e->chart = st->nmedia ? st->media[st->nmedia - 1] : NULL;
	e->org = r->org;
	e->dir = r->dir;
	e->len = len;
	for (int k = 0; k < 3; k++) {
		e->power[k] = p0[k];
		e->decay[k] = od3[k] / len;
	}
	double d0 = st->from_light, d1 = st->from_light + len;
	e->a0 = st->parallel ? st->measure : st->measure * d0 * d0;
	e->a1 = st->parallel ? st->measure : st->measure * d1 * d1;
}

/* ---------------------------------------------------------------- block */

static void index_cells(struct bm_scratch *s, size_t ncells)
{
	CS_GROW(s->first, s->cap_first, ncells + 1);
	CS_GROW(s->order, s->cap_order, s->n ? s->n : 1);
	memset(s->first, 0, (ncells + 1) * sizeof *s->first);
	for (size_t i = 0; i < s->n; i++)
		s->first[s->v[i].cell + 1]++;
	for (size_t c = 0; c < ncells; c++)
		s->first[c + 1] += s->first[c];
	for (size_t i = 0; i < s->n; i++)	/* first[c] runs to first[c + 1] */
		s->order[s->first[s->v[i].cell]++] = (uint32_t)i;
	for (size_t c = ncells; c > 0; c--)
		s->first[c] = s->first[c - 1];
	s->first[0] = 0;
}

static const struct stretch_rec *find(const struct bm_scratch *s,
				      uint64_t sig, int32_t cell)
{
	for (uint32_t i = s->first[cell]; i < s->first[cell + 1]; i++)
		if (s->v[s->order[i]].sig == sig)
			return &s->v[s->order[i]];
	return NULL;
}

/* Where neighbour n's ray crosses the plane across e's beam at distance
 * at along it, less that point of e's: a half-axis of the tube there. */
static bool offset_at(const struct stretch_rec *e, const struct stretch_rec *n,
		      double at, struct vec3 *off)
{
	double cosn = v3_dot(n->dir, e->dir);
	if (!(cosn > MIN_COS))
		return false;
	struct vec3 c = v3_madd(e->org, e->dir, at);
	double along = v3_dot(v3_sub(c, n->org), e->dir) / cosn;
	*off = v3_sub(v3_madd(n->org, n->dir, along), c);
	return true;
}

/* The tube's half-axis along one grid axis: central where both
 * neighbours are there, else one-sided (wavefront.c's grid_axis). */
static bool axis_at(const struct stretch_rec *e, const struct stretch_rec *plus,
		    const struct stretch_rec *minus, double at, struct vec3 *a)
{
	struct vec3 p, m;
	bool hp = plus && offset_at(e, plus, at, &p);
	bool hm = minus && offset_at(e, minus, at, &m);
	if (hp && hm)
		*a = v3_scale(v3_sub(p, m), 0.5);
	else if (hp)
		*a = p;
	else if (hm)
		*a = v3_neg(m);
	return hp || hm;
}

/* Some unit vector perpendicular to d. */
static struct vec3 across(struct vec3 d)
{
	struct vec3 t = fabs(d.x) < 0.6 ? v3(1, 0, 0) : v3(0, 1, 0);
	return v3_normalize(v3_cross(d, t));
}

/* The half-axes u, v at distance at along e's beam, completed to
 * cross-section area a0 where the wavefront says nothing (lp_footprint). */
static void tube_at(const struct stretch_rec *e, const struct stretch_rec *nb[4],
		    double at, double a0, struct vec3 *u, struct vec3 *v)
{
	bool hu = axis_at(e, nb[0], nb[1], at, u);
	bool hv = axis_at(e, nb[2], nb[3], at, v);
	double lu = hu ? v3_length(*u) : 0, lv = hv ? v3_length(*v) : 0;
	double tiny = 1e-6 * sqrt(a0);
	if (hu && hv)
		return;
	if (hu && lu > tiny)
		*v = v3_scale(v3_cross(e->dir, *u), a0 / (lu * lu));
	else if (hv && lv > tiny)
		*u = v3_scale(v3_cross(*v, e->dir), a0 / (lv * lv));
	else {
		*u = v3_scale(across(e->dir), sqrt(a0));
		*v = v3_cross(e->dir, *u);
	}
}

static void put(float out[3], struct vec3 a)
{
	out[0] = (float)a.x;
	out[1] = (float)a.y;
	out[2] = (float)a.z;
}

/* The tube at distance at along e: its three half-axes and least sigma. */
struct tube {
	struct vec3 a[3];
	double min_sigma;
};

static struct tube tube_of(const struct stretch_rec *e,
			   const struct stretch_rec *nb[6], double at)
{
	struct tube t;
	double f = e->len > 0 ? at / e->len : 0;
	double a0 = sqrt(e->a0) * (1 - f) + sqrt(e->a1) * f;
	a0 *= a0;	/* the unfocused side grows linearly along the ray */
	tube_at(e, nb, at, a0, &t.a[0], &t.a[1]);
	if (!axis_at(e, nb[4], nb[5], at, &t.a[2]))
		t.a[2] = v3(0, 0, 0);
	t.min_sigma = LP_SIGMA_PER_SPACING * MIN_WIDTH * sqrt(a0);
	return t;
}

static double tube_radius(const struct tube *t)
{
	double s2 = 0;
	for (int i = 0; i < 3; i++)
		s2 += v3_dot(t->a[i], t->a[i]);
	return fmax(sqrt(s2), t->min_sigma);
}

/* A beam of e from at0 to at1, its tube t0 at at0 and t1 at at1. */
static void emit_piece(const struct stretch_rec *e, double at0, double at1,
		       const struct tube *t0, const struct tube *t1,
		       struct bm_list *out)
{
	CS_GROW(out->v, out->cap, out->n + 1);
	struct bm_beam *b = &out->v[out->n++];
	b->chart = e->chart;
	put(b->org, v3_madd(e->org, e->dir, at0));
	put(b->dir, e->dir);
	b->len = (float)(at1 - at0);
	for (int k = 0; k < 3; k++) {
		b->power[k] = (float)(e->power[k] * exp(-e->decay[k] * at0));
		b->decay[k] = (float)e->decay[k];
	}
	b->min_sigma[0] = (float)t0->min_sigma;
	b->min_sigma[1] = (float)t1->min_sigma;
	for (int i = 0; i < 3; i++) {
		put(b->axis0[i], t0->a[i]);
		put(b->axis1[i], t1->a[i]);
	}
}

/* The stretch as beams whose bounds are at most PIECE_LENGTH times as
 * wide as their tube (at most MAX_PIECES of them): a long beam askew to
 * the axes has bounds of much empty space, which the eye pass's rays
 * would search. */
static void emit(const struct stretch_rec *e, const struct stretch_rec *nb[6],
		 struct bm_list *out)
{
	struct tube t0 = tube_of(e, nb, 0), t1 = tube_of(e, nb, e->len);
	double r = fmin(tube_radius(&t0), tube_radius(&t1));
	double along = fmax(fabs(e->dir.x), fmax(fabs(e->dir.y), fabs(e->dir.z)));
	double askew = sqrt(fmax(0.0, 1 - along * along));
	double want = ceil(e->len * askew / (PIECE_LENGTH * r));
	int n = !(want >= 1) ? 1 : want > MAX_PIECES ? MAX_PIECES : (int)want;
	double at = 0;
	for (int i = 1; i <= n; i++) {
		double next = e->len * i / n;
		struct tube t = i == n ? t1 : tube_of(e, nb, next);
		emit_piece(e, at, next, &t0, &t, out);
		t0 = t;
		at = next;
	}
}

void bm_block(struct bm_scratch *s, const struct bm_region *g,
	      struct bm_list *out)
{
	if (!s->n)
		return;
	int32_t plane = g->w * g->h;
	index_cells(s, (size_t)plane * (size_t)g->nwaves);
	for (size_t i = 0; i < s->n; i++) {
		const struct stretch_rec *e = &s->v[i];
		int32_t wave = e->cell / plane, local = e->cell % plane;
		int32_t lx = local % g->w, ly = local / g->w;
		if (lx < g->ox0 || ly < g->oy0 || lx >= g->ox1 || ly >= g->oy1)
			continue;
		const struct stretch_rec *nb[6] = {
			lx + 1 < g->w ? find(s, e->sig, e->cell + 1) : NULL,
			lx > 0 ? find(s, e->sig, e->cell - 1) : NULL,
			ly + 1 < g->h ? find(s, e->sig, e->cell + g->w) : NULL,
			ly > 0 ? find(s, e->sig, e->cell - g->w) : NULL,
			wave + 1 < g->nwaves ? find(s, e->sig, e->cell + plane) : NULL,
			wave > 0 ? find(s, e->sig, e->cell - plane) : NULL,
		};
		emit(e, nb, out);
	}
}
