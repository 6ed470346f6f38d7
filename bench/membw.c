/* membw.c — the memory bandwidth this machine gives one and two threads
 * (a STREAM-style triad a = b + s c over arrays far larger than the caches),
 * so that the thread speed-up of a memory-bound step can be judged against
 * what the memory allows. Built and run by bench/run:
 *
 *   cc -O2 -fopenmp bench/membw.c -o membw && ./membw [MiB per array] [reps]
 *
 * Prints, per thread count, the median of the repetitions in GB/s (counting
 * 24 bytes per element: two reads and one write). */
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

static int
cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int
main(int argc, char **argv)
{
  size_t mib = argc > 1 ? (size_t)atol(argv[1]) : 256;
  int reps = argc > 2 ? atoi(argv[2]) : 9;
  size_t n = mib * 1024 * 1024 / sizeof(double);
  double *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b), *c = malloc(n * sizeof *c);
  double *gbs = malloc((size_t)reps * sizeof *gbs);
  if (!a || !b || !c || !gbs || reps < 1) return 1;
  int maxt = omp_get_max_threads();
  for (int t = 1; t <= maxt; t++) {
#pragma omp parallel for num_threads(t) schedule(static)
    for (size_t i = 0; i < n; i++) a[i] = 0.0, b[i] = 1.0, c[i] = 2.0; /* first touch */
    for (int r = 0; r < reps; r++) {
      double t0 = omp_get_wtime();
#pragma omp parallel for num_threads(t) schedule(static)
      for (size_t i = 0; i < n; i++) a[i] = b[i] + 3.0 * c[i];
      gbs[r] = 24.0 * (double)n / (omp_get_wtime() - t0) / 1e9;
    }
    qsort(gbs, (size_t)reps, sizeof *gbs, cmp);
    printf("threads %d: triad %.2f GB/s (median of %d, %zu MiB per array)\n", t, gbs[reps / 2],
           reps, mib);
  }
  printf("check %g\n", a[n / 2]);
  free(a), free(b), free(c), free(gbs);
  return 0;
}
