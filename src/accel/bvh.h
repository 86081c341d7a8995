/*
 * bvh: the in-house bounding volume hierarchy.  Built by binned SAH over
 * triangles (kept in a compact float form, tested exactly and watertight)
 * and over opaque items that the caller intersects itself through a
 * callback (analytic shapes, CSG, meshes with their own BVH).  The build
 * makes a binary tree of 32-byte nodes (float box rounded outward, child
 * or first item, count); for traversal the tree is flattened eight-wide:
 * each node holds the 32-byte entries (box, child, count) of up to eight
 * children side by side, coordinates first (SoA), so that SIMD tests
 * handle four or eight boxes at once.  The traversal is conservative in
 * float (Ize, Robust BVH Ray Traversal, JCGT 2013), so a hit the exact
 * test would find is never culled by a box.
 */
#ifndef CSCENE_BVH_H
#define CSCENE_BVH_H

#include "cscene.h"

#include "base/vec.h"

/* Flags in an item id; the rest (BVH_ID_MASK) is the caller's number,
 * which must be below BVH_ID_MASK. */
#define BVH_ITEM_OTHER 0x80000000u	/* not a triangle: ask the callback */
#define BVH_NO_SHADOW 0x40000000u	/* bvh_occluded skips it */
#define BVH_ID_MASK 0x3fffffffu
#define BVH_EMPTY 0xffffffffu		/* an unused lane of a leaf block */

/* A flattened node: eight children of 32 bytes each, 256 bytes aligned to
 * a cache line.  Child k has the box lo[.][k]..hi[.][k]; count[k] > 0: a
 * leaf of count[k] & BVH_COUNT_MASK items packed into blocks child[k],
 * child[k] + 1, ..., with BVH_LEAF_MIXED set when some item is not a
 * plain shadow-casting triangle; count[k] == 0: the node nodes[child[k]],
 * or no child at all when the box is empty (lo = +inf, hi = -inf), which
 * no ray can hit. */
#define BVH_COUNT_MASK 0xffu
#define BVH_LEAF_MIXED 0x100u
#define BVH_WIDTH 8
struct bvh_node {
	float lo[3][BVH_WIDTH];
	float hi[3][BVH_WIDTH];
	uint32_t child[BVH_WIDTH];
	uint32_t count[BVH_WIDTH];
};

/* An item as the caller gives it: a triangle's corners, or
 * (BVH_ITEM_OTHER) only an id. */
struct bvh_tri {
	float v0[3], v1[3], v2[3];
	uint32_t id;
};

/* A leaf: up to BVH_BLOCK items side by side (SoA), so that one SIMD test
 * handles them all; 160 bytes.  Triangles are stored once, in their leaf,
 * with no indirection; a BVH_ITEM_OTHER lane holds its box (rounded
 * outward) as corners 0 (lo) and 1 (hi), which rays test before they ask
 * the callback.  Item number i of the BVH is lane i % BVH_BLOCK of
 * block i / BVH_BLOCK. */
#define BVH_BLOCK 4
#define BVH_LEAF_MAX (2 * BVH_BLOCK)	/* items in a leaf at most */
struct bvh_block {
	uint32_t id[BVH_BLOCK];		/* BVH_EMPTY for an unused lane */
	float v[3][3][BVH_BLOCK];	/* [corner][axis][lane] */
};

/* A sphere the BVH intersects itself (bvh_build_spheres): an item given
 * as a box whose lane the leaf tests in double, four at a time, by the
 * same operations as geom/sphere.c, so with the same results to the bit;
 * the callback is never asked about it.  radius 0: an ordinary item. */
struct bvh_sphere {
	struct vec3 centre;
	cs_real radius;
};

/* The spheres of a leaf block, by lane (SoA); radius 0 where the lane
 * holds no sphere. */
struct bvh_sphere_block {
	double c[3][BVH_BLOCK];
	double radius[BVH_BLOCK];
};

/* The fields are read-only outside bvh.c (tests check the invariants). */
struct bvh {
	struct bvh_node *nodes;	/* the root is nodes[0] */
	size_t nnodes;
	struct bvh_block *blocks;	/* the leaves */
	size_t nblocks;
	struct bvh_sphere_block *spheres;	/* by block; NULL: none */
	size_t nitems;		/* items given (lanes in use) */
	int depth;		/* deepest leaf of the binary tree */
	size_t nbinary;		/* nodes of the binary tree it came from */
	void *nodes_alloc, *blocks_alloc, *spheres_alloc;	/* what the
						 * arrays are aligned in */
};

/* A ray prepared once for traversal: a float copy with rounded-outward
 * origin for the boxes, and Woop's shear for the triangles (in double). */
struct bvh_ray {
	struct vec3 org, dir;
	cs_real tmin, tmax;	/* tmax drops as closer hits are found */
	/* boxes: per axis the reciprocal (for the far planes scaled up, see
	 * bvh_trace.c), the byte offsets in a node of the near and the far
	 * plane's row, and the float origin rounded so that the distance to
	 * each is never overestimated (near) or underestimated (far); a
	 * fourth lane each, unused, for bvh_ray_init's SIMD stores */
	float rcp[4], rcp_far[4], near_org[4], far_org[4], ftmin, ftmax;
	uint32_t near_off[3], far_off[3];
	/* triangles: Woop's axis permutation, shear and permuted origin */
	int kx, ky, kz;
	cs_real sx, sy, sz, ox, oy, oz;
};

/* A hit on a sphere item is found without the callback (u = v = 0): the
 * caller makes what else it needs of it. */
struct bvh_hit {
	cs_real t;
	cs_real u, v;		/* barycentrics of corners v1 and v2 */
	uint32_t id;		/* item id as given, flags included */
	uint32_t item;		/* its item number (bvh_item gives corners) */
};

/* For BVH_ITEM_OTHER items: intersect item id with t in (r->tmin,
 * r->tmax); on a hit lower r->tmax with bvh_ray_set_tmax and return
 * true (the caller keeps the details in ctx). */
typedef bool (*bvh_other_fn)(void *ctx, uint32_t id, struct bvh_ray *r);

/* Builds over tris[0..ntris) and boxes[0..nboxes) (ids box_ids, which
 * should carry BVH_ITEM_OTHER).  Returns a heap BVH (bvh_free). */
struct bvh *bvh_build(const struct bvh_tri *tris, size_t ntris,
		      const struct aabb *boxes, const uint32_t *box_ids,
		      size_t nboxes);
/* The same, box i being the sphere spheres[i] where its radius is not 0
 * (spheres may be NULL). */
struct bvh *bvh_build_spheres(const struct bvh_tri *tris, size_t ntris,
			      const struct aabb *boxes, const uint32_t *box_ids,
			      const struct bvh_sphere *spheres, size_t nboxes);
/* How many threads bvh_build may use (default 1); the tree is the same
 * for any number.  Not to be changed while a build runs. */
void bvh_build_threads(int threads);
void bvh_free(struct bvh *b);
size_t bvh_bytes(const struct bvh *b);

void bvh_ray_init(struct bvh_ray *r, struct vec3 org, struct vec3 dir,
		  cs_real tmin, cs_real tmax);
void bvh_ray_set_tmax(struct bvh_ray *r, cs_real tmax);

/* Closest hit in (tmin, tmax); other may be NULL when there are no
 * BVH_ITEM_OTHER items. */
bool bvh_intersect(const struct bvh *b, struct bvh_ray *r, struct bvh_hit *h,
		   bvh_other_fn other, void *ctx);
/* Any hit in (tmin, tmax), skipping BVH_NO_SHADOW items. */
bool bvh_occluded(const struct bvh *b, struct bvh_ray *r, bvh_other_fn other,
		  void *ctx);
/* The same, trying first the leaf block *cache (BVH_EMPTY: none), the one
 * that occluded an earlier ray toward the same light (POV-Ray's shadow
 * cache: neighbouring shadow rays meet the same occluder), and leaving
 * this ray's occluding block in *cache.  The answer is bvh_occluded's. */
bool bvh_occluded_cached(const struct bvh *b, struct bvh_ray *r,
			 bvh_other_fn other, void *ctx, uint32_t *cache);

/* Whether traversal may use AVX2 where the processor has it (default
 * yes; tests and benchmarks also run the SSE2 path).  Returns whether it
 * is used now.  Not to be changed while rays are being traced. */
bool bvh_use_avx2(bool allow);

/* A stored triangle's corners in double (exactly the floats). */
void bvh_tri_corners(const struct bvh_tri *t, struct vec3 v[3]);
/* Item number item as stored (its id is BVH_EMPTY for an unused lane). */
void bvh_item(const struct bvh *b, uint32_t item, struct bvh_tri *out);

/* The exact watertight test of one stored triangle (Woop, Benthin and
 * Wald 2013, in double): the scalar reference.  Traversal uses it for the
 * lanes the SIMD tests leave undecided; exposed for brute-force checks. */
bool bvh_tri_intersect(const struct bvh_ray *r, const struct bvh_tri *t,
		       struct bvh_hit *h);
/* The triangle lanes of leaf block `block` that r hits in (tmin, tmax),
 * each lane tested on its own by the block test traversal uses now (AVX2
 * or SSE2, see bvh_use_avx2), the hits in hits[lane]; *edge gets the
 * lanes that test left to bvh_tri_intersect.  For checking the SIMD
 * tests against the scalar one lane by lane. */
unsigned bvh_block_hits(const struct bvh *b, uint32_t block,
			const struct bvh_ray *r, struct bvh_hit hits[BVH_BLOCK],
			unsigned *edge);

#endif
