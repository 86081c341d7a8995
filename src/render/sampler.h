/*
 * sampler: counter-based random numbers for the eye pass.  Every camera
 * sample owns a key hashed from (seed, pixel or sub-pixel position, sample
 * index); the numbers it draws are the hash of that key and a counter
 * that advances in the sample's own (sequential) trace order.  Nothing is
 * shared between threads, so an image is the same bytes for any thread
 * count or tile order (pbrt's StartPixelSample idea, with a stateless
 * hash in place of a seeded generator).
 */
#ifndef CSCENE_SAMPLER_H
#define CSCENE_SAMPLER_H

#include "cscene.h"

#include "base/hash.h"

struct sampler {
	uint64_t key;
	uint64_t counter;
};

/* Hash of three words, order-sensitive (MurmurHash3's fmix64, which
 * decorrelates neighbouring counters). */
static inline uint64_t sampler_hash3(uint64_t a, uint64_t b, uint64_t c)
{
	uint64_t h = hash_fmix64(a + HASH_GOLDEN64);
	h = hash_fmix64(h ^ (b + HASH_GOLDEN64));
	return hash_fmix64(h ^ (c + HASH_GOLDEN64));
}

static inline struct sampler sampler_start(uint64_t seed, uint64_t where,
					   uint64_t index)
{
	return (struct sampler){ sampler_hash3(seed, where, index), 0 };
}

/* A uniform double in [0, 1) with 53 random bits. */
static inline double sampler_next(struct sampler *s)
{
	uint64_t x = hash_fmix64(s->key ^ hash_fmix64(++s->counter));
	return (double)(x >> 11) * 0x1.0p-53;
}

#endif
