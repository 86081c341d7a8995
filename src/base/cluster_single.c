/*
 * cluster_single.c: the cluster of a build without MPI (cluster.h): this
 * process alone.
 */
#include "cscene.h"

#include <string.h>

#include "base/alloc.h"
#include "base/cluster.h"

struct cluster_counter {
	uint64_t next;
};

void cluster_begin(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
}

void cluster_end(void)
{
}

int cluster_rank(void)
{
	return 0;
}

int cluster_size(void)
{
	return 1;
}

int cluster_go_solo(void)
{
	return 0;
}

struct cluster_counter *cluster_counter_open(void)
{
	return cs_calloc(1, sizeof(struct cluster_counter));
}

/* atomic: the eye pass's threads all draw from it */
uint64_t cluster_counter_next(struct cluster_counter *c)
{
	return __atomic_fetch_add(&c->next, 1, __ATOMIC_RELAXED);
}

void cluster_counter_close(struct cluster_counter *c)
{
	cs_free(c);
}

void cluster_gather(const void *mine, size_t bytes, void **all, size_t *sizes)
{
	*all = cs_malloc(bytes ? bytes : 1);
	if (bytes)	/* mine may be NULL then */
		memcpy(*all, mine, bytes);
	sizes[0] = bytes;
}

void cluster_allgather(const void *mine, size_t bytes, void **all,
		       size_t *sizes)
{
	cluster_gather(mine, bytes, all, sizes);
}

void cluster_alltoall(void *const *out, const size_t *out_sizes, void **in,
		      size_t *in_sizes)
{
	cluster_gather(out[0], out_sizes[0], in, in_sizes);
}

void cluster_sum(uint64_t *v, size_t n)
{
	(void)v;
	(void)n;
}

bool cluster_all(bool mine)
{
	return mine;
}
