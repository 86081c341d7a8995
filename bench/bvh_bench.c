/*
 * bvh_bench: cscene's BVH beside Embree 3 on the same procedural mesh and
 * the same rays, on one thread.  The mesh is a terrain of bumps, about one
 * million triangles; the rays are primary rays from a camera above it
 * (coherent) and diffuse bounce rays from their hits (incoherent, origins
 * offset as the renderer offsets them).  Prints build Mtriangles/s and
 * trace Mrays/s for closest hit and any hit, the ratio cscene/Embree, how
 * often the two agree on the hit, and the size of each BVH.
 *
 * Times are CPU time of the thread; rays go in chunks that alternate the
 * engines, each chunk timed as its best over REPEATS passes, so that a busy
 * machine disturbs both alike.
 *
 * Fair terms: Embree gets one thread (threads=1), RTC_SCENE_FLAG_NONE,
 * medium build quality (its default) and rtcIntersect1/rtcOccluded1 per
 * ray, as cscene traces one ray at a time.  cscene's build time includes
 * turning the indexed mesh into its compact triangles.  Embree picks its
 * widest kernels at run time (AVX-512 where there is), cscene its AVX2
 * path (the first line says whether); the library is built with the
 * Makefile's CFLAGS (-O2, no -march).
 *
 * Usage: bvh_bench [grid]  (grid^2 * 2 triangles; default 708)
 */
#include "cscene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <embree3/rtcore.h>

#include "accel/bvh.h"
#include "accel/world.h"
#include "base/alloc.h"

#define NRAYS 1000000
#define REPEATS 3		/* default passes; BENCH_REPEATS overrides */

/* CPU time of this thread: the machine may be shared, and both engines
 * run on this one thread. */
static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Wall time, for the builds on two threads. */
static double wall(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static uint64_t rng_state = 0x853c49e6748fea9bull;

static double rnd(void)
{
	rng_state ^= rng_state << 13;
	rng_state ^= rng_state >> 7;
	rng_state ^= rng_state << 17;
	return (double)(rng_state >> 11) * 0x1p-53;
}

struct terrain {
	float *v;		/* xyz per vertex */
	unsigned *idx;		/* three per triangle */
	size_t nverts, ntris;
};

/* Height of the bumps: a grid of rounded hills plus a slow swell. */
static double height(double x, double z)
{
	double b = sin(x * 9) * sin(z * 9);
	return 0.08 * b * b * b + 0.05 * sin(x * 1.3 + z * 0.7) +
	       0.01 * sin(x * 53) * cos(z * 47);
}

static struct terrain make_terrain(int n)
{
	struct terrain t;
	t.nverts = (size_t)(n + 1) * (size_t)(n + 1);
	t.ntris = 2 * (size_t)n * (size_t)n;
	t.v = cs_malloc(sizeof *t.v * 3 * t.nverts);
	t.idx = cs_malloc(sizeof *t.idx * 3 * t.ntris);
	for (int j = 0; j <= n; j++)
		for (int i = 0; i <= n; i++) {
			double x = -2 + 4.0 * i / n, z = -2 + 4.0 * j / n;
			float *p = &t.v[3 * ((size_t)j * (n + 1) + i)];
			p[0] = (float)x, p[1] = (float)height(x, z), p[2] = (float)z;
		}
	size_t k = 0;
	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++) {
			unsigned a = (unsigned)(j * (n + 1) + i), b = a + 1;
			unsigned c = a + (unsigned)(n + 1), d = c + 1;
			unsigned q[6] = { a, c, b, b, c, d };
			for (int m = 0; m < 6; m++)
				t.idx[k++] = q[m];
		}
	return t;
}

struct rays {
	float (*org)[3], (*dir)[3];
	float tnear;
	size_t n;
};

static struct rays alloc_rays(size_t n)
{
	struct rays r = { cs_malloc(sizeof *r.org * n), cs_malloc(sizeof *r.dir * n),
			  0, n };
	return r;
}

static void free_rays(struct rays *r)
{
	cs_free(r->org);
	cs_free(r->dir);
}

/* A 1000 x 1000 camera looking down at the terrain from the side. */
static struct rays primary_rays(void)
{
	struct rays r = alloc_rays(NRAYS);
	struct vec3 eye = v3(0, 1.8, -2.9), look = v3(0, -0.2, 0);
	struct vec3 w = v3_normalize(v3_sub(look, eye));
	struct vec3 u = v3_normalize(v3_cross(v3(0, 1, 0), w));
	struct vec3 up = v3_cross(w, u);
	for (size_t i = 0; i < NRAYS; i++) {
		double sx = ((double)(i % 1000) + 0.5) / 1000 - 0.5;
		double sy = ((double)(i / 1000) + 0.5) / 1000 - 0.5;
		struct vec3 d = v3_normalize(v3_add(w, v3_add(v3_scale(u, sx * 1.1),
							      v3_scale(up, sy * 1.1))));
		r.org[i][0] = (float)eye.x, r.org[i][1] = (float)eye.y;
		r.org[i][2] = (float)eye.z;
		r.dir[i][0] = (float)d.x, r.dir[i][1] = (float)d.y;
		r.dir[i][2] = (float)d.z;
	}
	return r;
}

/* ---------------------------------------------------------- cscene */

static struct bvh *cscene_build(const struct terrain *t);
static RTCScene embree_build(RTCDevice dev, const struct terrain *t);

static struct bvh *cscene_build(const struct terrain *t)
{
	struct bvh_tri *tris = cs_malloc(sizeof *tris * t->ntris);
	for (size_t i = 0; i < t->ntris; i++) {
		float *dst[3] = { tris[i].v0, tris[i].v1, tris[i].v2 };
		for (int k = 0; k < 3; k++)
			for (int a = 0; a < 3; a++)
				dst[k][a] = t->v[3 * t->idx[3 * i + k] + a];
		tris[i].id = (uint32_t)i;
	}
	struct bvh *b = bvh_build(tris, t->ntris, NULL, NULL, 0);
	cs_free(tris);
	return b;
}

static struct vec3 fvec(const float *f)
{
	return v3((cs_real)f[0], (cs_real)f[1], (cs_real)f[2]);
}

/* Closest hits; t[i] = INFINITY for a miss, prim[i] the triangle. */
static void cscene_trace(const struct bvh *b, const struct rays *r, size_t lo,
			 size_t hi, double *t, uint32_t *prim)
{
	for (size_t i = lo; i < hi; i++) {
		struct bvh_ray br;
		struct bvh_hit h;
		bvh_ray_init(&br, fvec(r->org[i]), fvec(r->dir[i]), r->tnear,
			     INFINITY);
		if (bvh_intersect(b, &br, &h, NULL, NULL)) {
			t[i] = h.t;
			prim[i] = h.id;
		} else {
			t[i] = INFINITY;
			prim[i] = UINT32_MAX;
		}
	}
}

static void cscene_occluded(const struct bvh *b, const struct rays *r,
			    size_t lo, size_t hi, double *t, uint32_t *prim)
{
	for (size_t i = lo; i < hi; i++) {
		struct bvh_ray br;
		bvh_ray_init(&br, fvec(r->org[i]), fvec(r->dir[i]), r->tnear,
			     INFINITY);
		t[i] = bvh_occluded(b, &br, NULL, NULL) ? 1 : (double)INFINITY;
		prim[i] = 0;
	}
}

/* ----------------------------------------------------------- embree */

/* Embree's live bytes, as its memory monitor reports them (main takes
 * away the scene's vertex and index buffers, which cscene's BVH has no
 * need of: its triangles are stored in its leaves). */
static bool embree_memory(void *ptr, ssize_t bytes, bool post)
{
	(void)post;
	*(ssize_t *)ptr += bytes;
	return true;
}

static RTCScene embree_build(RTCDevice dev, const struct terrain *t)
{
	RTCScene scene = rtcNewScene(dev);
	rtcSetSceneFlags(scene, RTC_SCENE_FLAG_NONE);
	rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
	RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
	float *vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
					    RTC_FORMAT_FLOAT3, 3 * sizeof(float),
					    t->nverts);
	unsigned *ib = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0,
					       RTC_FORMAT_UINT3,
					       3 * sizeof(unsigned), t->ntris);
	for (size_t i = 0; i < 3 * t->nverts; i++)
		vb[i] = t->v[i];
	for (size_t i = 0; i < 3 * t->ntris; i++)
		ib[i] = t->idx[i];
	rtcCommitGeometry(g);
	rtcAttachGeometry(scene, g);
	rtcReleaseGeometry(g);
	rtcCommitScene(scene);
	return scene;
}

static void embree_trace(RTCScene scene, const struct rays *r, size_t lo,
			 size_t hi, double *t, uint32_t *prim)
{
	struct RTCIntersectContext ctx;
	rtcInitIntersectContext(&ctx);
	for (size_t i = lo; i < hi; i++) {
		struct RTCRayHit rh;
		rh.ray.org_x = r->org[i][0], rh.ray.org_y = r->org[i][1];
		rh.ray.org_z = r->org[i][2];
		rh.ray.dir_x = r->dir[i][0], rh.ray.dir_y = r->dir[i][1];
		rh.ray.dir_z = r->dir[i][2];
		rh.ray.tnear = r->tnear, rh.ray.tfar = INFINITY;
		rh.ray.time = 0, rh.ray.mask = UINT32_MAX;
		rh.ray.id = 0, rh.ray.flags = 0;
		rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
		rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
		rtcIntersect1(scene, &ctx, &rh);
		bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
		t[i] = hit ? (double)rh.ray.tfar : (double)INFINITY;
		prim[i] = hit ? rh.hit.primID : UINT32_MAX;
	}
}

static void embree_occluded(RTCScene scene, const struct rays *r, size_t lo,
			    size_t hi, double *t, uint32_t *prim)
{
	struct RTCIntersectContext ctx;
	rtcInitIntersectContext(&ctx);
	for (size_t i = lo; i < hi; i++) {
		struct RTCRay ray;
		ray.org_x = r->org[i][0], ray.org_y = r->org[i][1];
		ray.org_z = r->org[i][2];
		ray.dir_x = r->dir[i][0], ray.dir_y = r->dir[i][1];
		ray.dir_z = r->dir[i][2];
		ray.tnear = r->tnear, ray.tfar = INFINITY;
		ray.time = 0, ray.mask = UINT32_MAX, ray.id = 0, ray.flags = 0;
		rtcOccluded1(scene, &ctx, &ray);
		t[i] = ray.tfar < 0 ? 1 : (double)INFINITY;
		prim[i] = 0;
	}
}

/* ---------------------------------------------------------- timing */

struct engines {
	const struct bvh *b;
	RTCScene scene;
	bool any_hit;
};

#define CHUNK 10000

static void run_chunk(const struct engines *e, bool embree,
		      const struct rays *r, size_t lo, size_t hi, double *t,
		      uint32_t *p)
{
	if (embree && e->any_hit)
		embree_occluded(e->scene, r, lo, hi, t, p);
	else if (embree)
		embree_trace(e->scene, r, lo, hi, t, p);
	else if (e->any_hit)
		cscene_occluded(e->b, r, lo, hi, t, p);
	else
		cscene_trace(e->b, r, lo, hi, t, p);
}

/* Seconds each engine takes for all the rays.  Chunks of rays alternate
 * between the engines, and each chunk counts its best time over REPEATS
 * passes over all the rays (so the caches are as cold on every pass), so
 * that load from elsewhere on the machine falls on both alike. */
static void time_both(const struct engines *e, const struct rays *r,
		      double *ta, uint32_t *pa, double *tb, uint32_t *pb,
		      double *sa, double *sb)
{
	size_t nchunks = (r->n + CHUNK - 1) / CHUNK;
	double *best = cs_malloc(sizeof *best * 2 * nchunks);
	const char *env = getenv("BENCH_REPEATS");
	int repeats = env && atoi(env) > 0 ? atoi(env) : REPEATS;
	for (size_t c = 0; c < 2 * nchunks; c++)
		best[c] = INFINITY;
	for (int k = 0; k < repeats; k++) {
		for (size_t c = 0; c < nchunks; c++) {
			size_t lo = c * CHUNK, hi = lo + CHUNK < r->n ? lo + CHUNK : r->n;
			double t0 = now();
			run_chunk(e, false, r, lo, hi, ta, pa);
			double t1 = now();
			run_chunk(e, true, r, lo, hi, tb, pb);
			double t2 = now();
			best[2 * c] = fmin(best[2 * c], t1 - t0);
			best[2 * c + 1] = fmin(best[2 * c + 1], t2 - t1);
		}
	}
	*sa = *sb = 0;
	for (size_t c = 0; c < nchunks; c++) {
		*sa += best[2 * c];
		*sb += best[2 * c + 1];
	}
	cs_free(best);
}

/* ---------------------------------------------------------- bounces */

/* Cosine-weighted directions about the normal at each primary hit (rays
 * that missed are re-used from hits, round robin). */
static struct rays bounce_rays(const struct terrain *tr, const struct rays *p,
			       const double *t, const uint32_t *prim)
{
	struct rays r = alloc_rays(NRAYS);
	size_t k = 0, src = 0;
	while (k < NRAYS) {
		size_t i = src++ % p->n;
		if (!isfinite(t[i]))
			continue;
		const unsigned *ix = &tr->idx[3 * prim[i]];
		struct vec3 a = fvec(&tr->v[3 * ix[0]]), b = fvec(&tr->v[3 * ix[1]]);
		struct vec3 c = fvec(&tr->v[3 * ix[2]]);
		struct vec3 n = v3_normalize(v3_cross(v3_sub(b, a), v3_sub(c, a)));
		struct vec3 d0 = fvec(p->dir[i]);
		if (v3_dot(n, d0) > 0)
			n = v3_neg(n);
		struct vec3 hp = v3_madd(fvec(p->org[i]), d0, t[i]);
		struct vec3 e1 = v3_normalize(v3_cross(fabs(n.x) > 0.5 ? v3(0, 1, 0) :
						       v3(1, 0, 0), n));
		struct vec3 e2 = v3_cross(n, e1);
		double u1 = rnd(), u2 = rnd(), rr = sqrt(u1), phi = 2 * M_PI * u2;
		struct vec3 d = v3_add(v3_add(v3_scale(e1, rr * cos(phi)),
					      v3_scale(e2, rr * sin(phi))),
				       v3_scale(n, sqrt(1 - u1)));
		struct vec3 o = world_offset_origin(hp, n, d);
		/* float rays for both: step off by float-sized margin too */
		o = v3_madd(o, n, 1e-5);
		r.org[k][0] = (float)o.x, r.org[k][1] = (float)o.y;
		r.org[k][2] = (float)o.z;
		r.dir[k][0] = (float)d.x, r.dir[k][1] = (float)d.y;
		r.dir[k][2] = (float)d.z;
		k++;
	}
	return r;
}

/* ---------------------------------------------------------- report */

struct agreement {
	size_t both, only_a, only_b, same_prim;
	double max_rel_dt;
};

static struct agreement compare(const double *ta, const uint32_t *pa,
				const double *tb, const uint32_t *pb, size_t n)
{
	struct agreement g = { 0, 0, 0, 0, 0 };
	for (size_t i = 0; i < n; i++) {
		bool ha = isfinite(ta[i]), hb = isfinite(tb[i]);
		if (ha && hb) {
			g.both++;
			g.same_prim += pa[i] == pb[i];
			g.max_rel_dt = fmax(g.max_rel_dt, fabs(ta[i] - tb[i]) / tb[i]);
		} else if (ha) {
			g.only_a++;
		} else if (hb) {
			g.only_b++;
		}
	}
	return g;
}

static void report_trace(const char *what, double sec_a, double sec_b,
			 struct agreement g)
{
	double ma = NRAYS / sec_a * 1e-6, mb = NRAYS / sec_b * 1e-6;
	printf("%-18s cscene %7.2f Mrays/s  embree %7.2f Mrays/s  ratio %.2f\n",
	       what, ma, mb, ma / mb);
	printf("%-18s hits both %zu, cscene only %zu, embree only %zu, same "
	       "triangle %.4f%%, max |dt|/t %.1e\n", "", g.both, g.only_a,
	       g.only_b, 100.0 * (double)g.same_prim / (double)(g.both ? g.both : 1),
	       g.max_rel_dt);
}

/* Both builds again on two threads, in wall time (the one line not on
 * one thread: on a loaded machine it says little).  cscene's tree is the
 * one-thread tree whatever the threads. */
static void build_on_two(const struct terrain *tr)
{
	bvh_build_threads(2);
	double t0 = wall();
	struct bvh *b = cscene_build(tr);
	double build_a = wall() - t0;
	bvh_build_threads(1);
	RTCDevice dev = rtcNewDevice("threads=2");
	t0 = wall();
	RTCScene scene = embree_build(dev, tr);
	double build_b = wall() - t0;
	double mta = (double)tr->ntris / build_a * 1e-6;
	double mtb = (double)tr->ntris / build_b * 1e-6;
	printf("%-18s cscene %7.2f Mtris/s   embree %7.2f Mtris/s   ratio %.2f"
	       "  (wall time)\n", "build, 2 threads", mta, mtb, mta / mtb);
	rtcReleaseScene(scene);
	rtcReleaseDevice(dev);
	bvh_free(b);
}

int main(int argc, char **argv)
{
	/* atoi("--help") was a grid of 0: a mesh of no triangles, and the
	 * ray loops never ended */
	char *end = NULL;
	long g = argc > 1 ? strtol(argv[1], &end, 10) : 708;
	if (argc > 2 || (end && (end == argv[1] || *end)) || g < 2 || g > 20000) {
		fprintf(stderr, "usage: bvh_bench [grid]  (grid 2 to 20000; "
			"grid^2 * 2 triangles; default 708)\n");
		return argc == 2 && (strcmp(argv[1], "--help") == 0 ||
				     strcmp(argv[1], "-h") == 0) ? 0 : 2;
	}
	int grid = (int)g;
	struct terrain tr = make_terrain(grid);
	printf("bvh_bench: %zu triangles, %d rays per kind, one thread, "
	       "embree %s, cscene AVX2 path %s\n", tr.ntris, NRAYS,
	       RTC_VERSION_STRING, bvh_use_avx2(true) ? "yes" : "no");

	double t0 = now();
	struct bvh *b = cscene_build(&tr);
	double build_a = now() - t0;
	RTCDevice dev = rtcNewDevice("threads=1");
	ssize_t embree_bytes = 0;
	rtcSetDeviceMemoryMonitorFunction(dev, embree_memory, &embree_bytes);
	t0 = now();
	RTCScene scene = embree_build(dev, &tr);
	double build_b = now() - t0;
	embree_bytes -= (ssize_t)(sizeof(float[3]) * tr.nverts +
				  sizeof(unsigned[3]) * tr.ntris);
	double mta = (double)tr.ntris / build_a * 1e-6;
	double mtb = (double)tr.ntris / build_b * 1e-6;
	printf("%-18s cscene %7.2f Mtris/s   embree %7.2f Mtris/s   ratio %.2f"
	       "  (cscene %zu nodes, depth %d, %.1f MB; embree %.1f MB)\n",
	       "build", mta, mtb, mta / mtb, b->nnodes, b->depth,
	       (double)bvh_bytes(b) / 1e6, (double)embree_bytes / 1e6);
	build_on_two(&tr);

	double *ta = cs_malloc(sizeof *ta * NRAYS), *tb = cs_malloc(sizeof *tb * NRAYS);
	uint32_t *pa = cs_malloc(sizeof *pa * NRAYS), *pb = cs_malloc(sizeof *pb * NRAYS);
	struct rays prim = primary_rays();
	struct engines e = { b, scene, false };
	double sa, sb;
	time_both(&e, &prim, ta, pa, tb, pb, &sa, &sb);
	report_trace("primary", sa, sb, compare(ta, pa, tb, pb, NRAYS));

	struct rays bounce = bounce_rays(&tr, &prim, tb, pb);
	time_both(&e, &bounce, ta, pa, tb, pb, &sa, &sb);
	report_trace("diffuse bounce", sa, sb, compare(ta, pa, tb, pb, NRAYS));

	e.any_hit = true;
	time_both(&e, &bounce, ta, pa, tb, pb, &sa, &sb);
	report_trace("bounce any-hit", sa, sb, compare(ta, pa, tb, pb, NRAYS));

	free_rays(&prim);
	free_rays(&bounce);
	cs_free(ta);
	cs_free(tb);
	cs_free(pa);
	cs_free(pb);
	rtcReleaseScene(scene);
	rtcReleaseDevice(dev);
	bvh_free(b);
	cs_free(tr.v);
	cs_free(tr.idx);
	return 0;
}
