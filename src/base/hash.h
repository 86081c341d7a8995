/*
 * hash: the integer and string hashes of cscene, each written once.  They
 * are all fixed functions: a map's layout, an image's noise and every
 * random number of the eye pass follow from them, so none may change
 * without changing those.  Each user picks the one whose properties it
 * needs; nothing here is seeded.
 */
#ifndef CSCENE_HASH_H
#define CSCENE_HASH_H

#include "cscene.h"

/* 2^64 / golden ratio, splitmix64's increment: added to an input it keeps
 * zero and small inputs apart. */
#define HASH_GOLDEN64 0x9e3779b97f4a7c15ULL

/* splitmix64's finaliser (Stafford's Mix13): a bijection of 64-bit words
 * with full avalanche, so neighbouring keys land far apart and distinct
 * keys never collide. */
static inline uint64_t hash_mix64(uint64_t k)
{
	k ^= k >> 30;
	k *= 0xbf58476d1ce4e5b9ULL;
	k ^= k >> 27;
	k *= 0x94d049bb133111ebULL;
	k ^= k >> 31;
	return k;
}

/* MurmurHash3's 64-bit finaliser (fmix64): another such bijection, the
 * eye pass's random numbers (render/sampler.h). */
static inline uint64_t hash_fmix64(uint64_t x)
{
	x ^= x >> 33;
	x *= 0xff51afd7ed558ccdULL;
	x ^= x >> 33;
	x *= 0xc4ceb9fe1a85ec53ULL;
	x ^= x >> 33;
	return x;
}

/* lowbias32 (C. Wellons): a 32-bit bijection in which every input bit
 * reaches every output bit, for hashes that end in 32 bits (noise). */
static inline uint32_t hash_lowbias32(uint32_t h)
{
	h ^= h >> 16;
	h *= 0x7feb352du;
	h ^= h >> 15;
	h *= 0x846ca68bu;
	h ^= h >> 16;
	return h;
}

/* 32-bit FNV-1a of a NUL-terminated string (names of the language). */
static inline uint32_t hash_fnv1a(const char *s)
{
	uint32_t h = 2166136261u;
	for (; *s; s++)
		h = (h ^ (unsigned char)*s) * 16777619u;
	return h;
}

#endif
