/*
 * cluster: the processes of one run started by mpirun (MPI, issue 17).
 * Without MPI in the build, or run without mpirun, the cluster is this
 * process alone: rank 0 of 1, and every operation is a copy or a no-op.
 * Ranks run the same program on the same scene; the operations below are
 * collective (every rank calls them, in the same order) unless they say
 * otherwise.
 */
#ifndef CSCENE_CLUSTER_H
#define CSCENE_CLUSTER_H

#include "cscene.h"

/* Joins the cluster if mpirun started this process (not collective for a
 * cluster of one); cluster_end leaves it.  Both from the main thread. */
void cluster_begin(int *argc, char ***argv);
void cluster_end(void);

int cluster_rank(void);
int cluster_size(void);

/* Collective, once: from now on every rank is a cluster of one (rank 0 of
 * 1), to render frames of its own.  Returns its rank among those it
 * leaves. */
int cluster_go_solo(void);

/* A job counter that all ranks draw from, so that a rank that is slow
 * (loaded, or on a slower node) takes fewer jobs: numbers 0, 1, 2, ...
 * in the order they are asked for.  cluster_counter_next is not
 * collective and may be called from any thread. */
struct cluster_counter;
struct cluster_counter *cluster_counter_open(void);
uint64_t cluster_counter_next(struct cluster_counter *c);
void cluster_counter_close(struct cluster_counter *c);

/* Rank 0 receives every rank's bytes[rank] bytes, in rank order, into
 * *all (cs_malloc'd, to cs_free), with their sizes in sizes[rank] (an
 * array of cluster_size()); the other ranks get *all = NULL. */
void cluster_gather(const void *mine, size_t bytes, void **all, size_t *sizes);

/* The same, every rank receiving all ranks' bytes (sizes on every rank). */
void cluster_allgather(const void *mine, size_t bytes, void **all,
		       size_t *sizes);

/* Every rank sends out[r] (out_sizes[r] bytes; NULL when 0) to rank r,
 * itself included, and receives what each rank sent it into *in
 * (cs_malloc'd, to cs_free), in rank order, with their sizes in
 * in_sizes[rank]: a cluster of one gets its own bytes back. */
void cluster_alltoall(void *const *out, const size_t *out_sizes, void **in,
		      size_t *in_sizes);

/* v[i] summed over the ranks, on every rank. */
void cluster_sum(uint64_t *v, size_t n);

/* Whether every rank says true. */
bool cluster_all(bool mine);

#endif
