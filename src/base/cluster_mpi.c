/*
 * cluster_mpi.c: the cluster of a build with MPI (cluster.h), Open MPI as
 * Debian packages it.  MPI is joined only when mpirun started the process
 * (its environment says so), so a plain run pays nothing and needs no MPI
 * daemon.  Calls from several threads (the job counter's) are serialized
 * by one mutex, so MPI_THREAD_SERIALIZED is all that is asked of MPI.
 */
#include "cscene.h"

#include <mpi.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "base/alloc.h"
#include "base/cluster.h"

/* Point-to-point messages of the gather carry at most this much: MPI
 * counts are ints. */
#define GATHER_CHUNK ((size_t)1 << 30)

static bool joined;	/* MPI_Init ran, and no cluster_go_solo since */
static bool initialised;	/* MPI_Init ran */
static int rank, size = 1;
static pthread_mutex_t serial = PTHREAD_MUTEX_INITIALIZER;

struct cluster_counter {
	MPI_Win win;
	uint64_t *base;		/* the counter, in rank 0's window */
	uint64_t alone;		/* the counter of a cluster of one */
};

/* Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE; PMI and PMIx launchers
 * (srun, hydra) set theirs. */
static bool started_by_mpirun(void)
{
	return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") ||
	       getenv("PMIX_RANK");
}

void cluster_begin(int *argc, char ***argv)
{
	if (!started_by_mpirun())
		return;
	int provided;
	MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided);
	joined = initialised = true;
	MPI_Comm_rank(MPI_COMM_WORLD, &rank);
	MPI_Comm_size(MPI_COMM_WORLD, &size);
}

void cluster_end(void)
{
	if (initialised)
		MPI_Finalize();
	joined = initialised = false;
}

int cluster_rank(void)
{
	return rank;
}

int cluster_size(void)
{
	return size;
}

int cluster_go_solo(void)
{
	int was = rank;
	if (joined)
		MPI_Barrier(MPI_COMM_WORLD);
	joined = false;
	rank = 0;
	size = 1;
	return was;
}

struct cluster_counter *cluster_counter_open(void)
{
	struct cluster_counter *c = cs_calloc(1, sizeof *c);
	if (!joined)
		return c;
	MPI_Aint bytes = rank == 0 ? (MPI_Aint)sizeof(uint64_t) : 0;
	MPI_Win_allocate(bytes, sizeof(uint64_t), MPI_INFO_NULL, MPI_COMM_WORLD,
			 &c->base, &c->win);
	if (rank == 0)
		*c->base = 0;
	MPI_Barrier(MPI_COMM_WORLD);	/* zero before anyone draws */
	MPI_Win_lock_all(0, c->win);
	return c;
}

uint64_t cluster_counter_next(struct cluster_counter *c)
{
	if (!joined)
		return __atomic_fetch_add(&c->alone, 1, __ATOMIC_RELAXED);
	const uint64_t one = 1;
	uint64_t got;
	pthread_mutex_lock(&serial);
	MPI_Fetch_and_op(&one, &got, MPI_UINT64_T, 0, 0, MPI_SUM, c->win);
	MPI_Win_flush(0, c->win);
	pthread_mutex_unlock(&serial);
	return got;
}

void cluster_counter_close(struct cluster_counter *c)
{
	if (joined) {
		MPI_Win_unlock_all(c->win);
		MPI_Win_free(&c->win);
	}
	cs_free(c);
}

static void send_bytes(const char *p, size_t n)
{
	for (size_t done = 0; done < n; done += GATHER_CHUNK) {
		size_t k = n - done < GATHER_CHUNK ? n - done : GATHER_CHUNK;
		MPI_Send(p + done, (int)k, MPI_BYTE, 0, 0, MPI_COMM_WORLD);
	}
}

static void receive_bytes(char *p, size_t n, int from)
{
	for (size_t done = 0; done < n; done += GATHER_CHUNK) {
		size_t k = n - done < GATHER_CHUNK ? n - done : GATHER_CHUNK;
		MPI_Recv(p + done, (int)k, MPI_BYTE, from, 0, MPI_COMM_WORLD,
			 MPI_STATUS_IGNORE);
	}
}

void cluster_gather(const void *mine, size_t bytes, void **all, size_t *sizes)
{
	uint64_t n = bytes;
	uint64_t *counts = cs_malloc((size_t)size * sizeof *counts);
	if (joined)
		MPI_Gather(&n, 1, MPI_UINT64_T, counts, 1, MPI_UINT64_T, 0,
			   MPI_COMM_WORLD);
	else
		counts[0] = n;
	*all = NULL;
	if (rank != 0) {
		send_bytes(mine, bytes);
		cs_free(counts);
		return;
	}
	size_t total = 0;
	for (int r = 0; r < size; r++)
		total += sizes[r] = (size_t)counts[r];
	char *out = cs_malloc(total ? total : 1);
	if (bytes)	/* mine may be NULL when it holds nothing */
		memcpy(out, mine, bytes);
	size_t at = bytes;
	for (int r = 1; r < size; r++) {
		receive_bytes(out + at, sizes[r], r);
		at += sizes[r];
	}
	*all = out;
	cs_free(counts);
}

/* Rank 0 gathers, then sends everything on (MPI_Bcast's count is an int:
 * in chunks as the gather's messages are). */
void cluster_allgather(const void *mine, size_t bytes, void **all,
		       size_t *sizes)
{
	cluster_gather(mine, bytes, all, sizes);
	if (!joined)
		return;
	uint64_t *counts = cs_malloc((size_t)size * sizeof *counts);
	for (int r = 0; r < size; r++)
		counts[r] = rank == 0 ? sizes[r] : 0;
	MPI_Bcast(counts, size, MPI_UINT64_T, 0, MPI_COMM_WORLD);
	size_t total = 0;
	for (int r = 0; r < size; r++)
		total += sizes[r] = (size_t)counts[r];
	cs_free(counts);
	if (rank != 0)
		*all = cs_malloc(total ? total : 1);
	char *p = *all;
	for (size_t done = 0; done < total; done += GATHER_CHUNK) {
		size_t k = total - done < GATHER_CHUNK ? total - done : GATHER_CHUNK;
		MPI_Bcast(p + done, (int)k, MPI_BYTE, 0, MPI_COMM_WORLD);
	}
}

/* Posts the messages of n bytes at p to or from rank peer: at most
 * GATHER_CHUNK each, so that no count overflows an int; none when n is 0
 * (the peer counts the same messages from the same n). */
static int post(char *p, size_t n, int peer, bool send, MPI_Request *req)
{
	int k = 0;
	for (size_t done = 0; done < n; done += GATHER_CHUNK, k++) {
		int c = (int)(n - done < GATHER_CHUNK ? n - done : GATHER_CHUNK);
		if (send)
			MPI_Isend(p + done, c, MPI_BYTE, peer, 1, MPI_COMM_WORLD,
				  &req[k]);
		else
			MPI_Irecv(p + done, c, MPI_BYTE, peer, 1, MPI_COMM_WORLD,
				  &req[k]);
	}
	return k;
}

static size_t messages(size_t n)
{
	return (n + GATHER_CHUNK - 1) / GATHER_CHUNK;
}

/* Rank by rank around the ring (to rank + s, from rank - s), so that no
 * rank waits on more than two partners at a time. */
void cluster_alltoall(void *const *out, const size_t *out_sizes, void **in,
		      size_t *in_sizes)
{
	uint64_t *counts = cs_malloc(2 * (size_t)size * sizeof *counts);
	uint64_t *got = counts + size;
	for (int r = 0; r < size; r++)
		counts[r] = out_sizes[r];
	if (joined)
		MPI_Alltoall(counts, 1, MPI_UINT64_T, got, 1, MPI_UINT64_T,
			     MPI_COMM_WORLD);
	else
		got[0] = counts[0];
	size_t total = 0;
	size_t *at = cs_malloc((size_t)size * sizeof *at);
	for (int r = 0; r < size; r++) {
		at[r] = total;
		total += in_sizes[r] = (size_t)got[r];
	}
	char *p = cs_malloc(total ? total : 1);
	if (out_sizes[rank])
		memcpy(p + at[rank], out[rank], out_sizes[rank]);
	for (int s = 1; s < size; s++) {
		int to = (rank + s) % size, from = (rank - s + size) % size;
		size_t nreq = messages(out_sizes[to]) + messages(in_sizes[from]);
		MPI_Request *req = cs_malloc((nreq ? nreq : 1) * sizeof *req);
		int k = post(p + at[from], in_sizes[from], from, false, req);
		k += post(out[to], out_sizes[to], to, true, req + k);
		MPI_Waitall(k, req, MPI_STATUSES_IGNORE);
		cs_free(req);
	}
	*in = p;
	cs_free(at);
	cs_free(counts);
}

void cluster_sum(uint64_t *v, size_t n)
{
	if (joined)
		MPI_Allreduce(MPI_IN_PLACE, v, (int)n, MPI_UINT64_T, MPI_SUM,
			      MPI_COMM_WORLD);
}

bool cluster_all(bool mine)
{
	int v = mine;
	if (joined)
		MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
	return v != 0;
}
