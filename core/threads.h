/* threads.h — OpenMP without making it a requirement. */
#pragma once

#ifdef _OPENMP
#include <omp.h>
static inline int
hdem_thread_id(void)
{
  return omp_get_thread_num();
}
static inline int
hdem_threads_available(void)
{
  return omp_get_num_procs();
}
#else
static inline int
hdem_thread_id(void)
{
  return 0;
}
static inline int
hdem_threads_available(void)
{
  return 1;
}
#endif

/* Sums f(ctx, lo, hi) over fixed blocks of `block` items of 0..n-1, in block
 * order: the same result for any number of threads. */
double hdem_block_sum(long n, long block, int threads, double (*f)(void *ctx, long lo, long hi),
                      void *ctx);

/* Threads used when an experiment does not say (HEMPDEM_THREADS, else all cores). */
int hdem_default_threads(void);
void hdem_set_default_threads(int threads);
