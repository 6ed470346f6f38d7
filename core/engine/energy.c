/* energy.c — the kinetic and potential energies of the balls and clumps
 * (energy.h). */
#include "engine/energy.h"

#include "engine/sim.h"
#include "parallel/ranks.h"
#include "parallel/threads.h"

static double
kinetic_block(void *data, long lo, long hi)
{
  const HdemBalls *B = data;
  double e = 0.0;
  for (gint64 i = lo; i < hi; i++) {
    if (B->clump[i] >= 0) continue; /* counted with its clump */
    const double *v = B->v[i], *w = B->w[i];
    e += B->mass[i] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
         B->inertia[i] * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  }
  return e;
}

double
hdem_sim_kinetic_energy(const HdemSim *sim)
{
  const HdemClumps *C = &sim->clumps;
  double e = hdem_block_sum(sim->balls.n, HDEM_BALL_BLOCK, sim->run.threads, kinetic_block,
                            (void *)&sim->balls);
  for (gint64 c = 0; c < C->n; c++) {
    if (C->released[c]) continue;
    const double *v = C->v[c], *w = C->w[c], *L = C->L[c];
    e += C->mass[c] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + w[0] * L[0] + w[1] * L[1] +
         w[2] * L[2];
  }
  if (sim->domain) hdem_mpi_reduce(&e, 1, HDEM_MPI_SUM);
  return 0.5 * e;
}

typedef struct {
  const HdemBalls *B;
  const double *g; /* gravity (m/s^2) */
} PotentialCtx;

static double
potential_block(void *data, long lo, long hi)
{
  const PotentialCtx *c = data;
  const HdemBalls *B = c->B;
  const double *g = c->g;
  double e = 0.0;
  for (gint64 i = lo; i < hi; i++)
    if (B->clump[i] < 0)
      e -= B->mass[i] * (g[0] * B->x[i][0] + g[1] * B->x[i][1] + g[2] * B->x[i][2]);
  return e;
}

double
hdem_sim_potential_energy(const HdemSim *sim)
{
  const HdemClumps *C = &sim->clumps;
  const double *g = sim->solver.gravity;
  PotentialCtx ctx = {&sim->balls, g};
  double e = hdem_block_sum(sim->balls.n, HDEM_BALL_BLOCK, sim->run.threads, potential_block, &ctx);
  for (gint64 c = 0; c < C->n; c++)
    if (!C->released[c])
      e -= C->mass[c] * (g[0] * C->x[c][0] + g[1] * C->x[c][1] + g[2] * C->x[c][2]);
  if (sim->domain) hdem_mpi_reduce(&e, 1, HDEM_MPI_SUM);
  return e;
}
