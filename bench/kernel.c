/* kernel.c — the contact model's compute() alone, on full batches of
 * touching pairs that stay in the L1 cache (issue 20): the compute limit of
 * the kernel, which a whole step of the benchmark's beds is then set beside.
 *
 *   build/bench/hempdem-bench-kernel [hertz|hooke] [seconds]
 *
 * It sets up the benchmark's material and contact law (bench/run) on two
 * touching balls, so that the model is created and prepared by the host as
 * in a run, then calls the instance's compute() on 256-contact batches whose
 * geometry mimics a settled bed of the benchmark (2 mm balls, overlaps up to
 * 1 % of the radius, relative speeds of mm/s, random normals), each batch
 * a different slice of 64 Ki prepared contacts so that the data are not one
 * batch's. The history columns are the batches' own and evolve as in a run.
 * Printed: contacts/s, and the particle-steps/s a bed of `coordination`
 * contacts per ball would reach if the kernel were all of the step (each
 * pair contact serves two balls: coordination / 2 kernel calls per ball). */
#include <glib.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "engine/sim.h"
#include "run/experiment.h"
#include "run/run.h"

#define POOL (64 * 1024) /* prepared contacts */

/* two touching balls, so that the model is created and prepared */
#define TWO_BALLS                                                                                  \
  "machine:\n"                                                                                     \
  "  plugin: scene\n"                                                                              \
  "  params:\n"                                                                                    \
  "    balls:\n"                                                                                   \
  "      - {position: [0, 0, 0], radius: 1 mm, material: grain}\n"                                 \
  "      - {position: [0, 0, 1.99 mm], radius: 1 mm, material: grain}\n"

static const char *const configs[] = {
    /* hertz */
    "hempdem: 1\n"
    "materials:\n"
    "  grain: {density: 1480 kg/m^3, youngs_modulus: 5 MPa, poisson_ratio: 0.3,\n"
    "          restitution: 0.5, friction: 0.5}\n"
    "contacts:\n"
    "  - {between: [grain, grain], model: hertz_mindlin}\n"
    "solver: {timestep: 1e-5 s, max_steps: 1}\n" TWO_BALLS,
    /* hooke */
    "hempdem: 1\n"
    "materials:\n"
    "  grain: {density: 1480 kg/m^3, friction: 1.0}\n"
    "contacts:\n"
    "  - {between: [grain, grain], model: linear,\n"
    "     params: {kn: 5e4 N/m, ks: 5e4 N/m, damping_normal: 0.2155}}\n"
    "solver: {timestep: 2e-6 s, max_steps: 1}\n" TWO_BALLS,
};

int
main(int argc, char **argv)
{
  const char *which = argc > 1 ? argv[1] : "hertz";
  double seconds = argc > 2 ? g_ascii_strtod(argv[2], NULL) : 2.0;
  int model = g_str_equal(which, "hooke") ? 1 : 0;
  if (!model && !g_str_equal(which, "hertz")) {
    g_printerr("usage: %s [hertz|hooke] [seconds]\n", argv[0]);
    return 2;
  }
  GError *e = NULL;
  HdemNode *root = hdem_config_load_string(configs[model], "kernel.yaml", &e);
  HdemRegistry *reg = root ? hdem_registry_for(root, "kernel.yaml", NULL, &e) : NULL;
  HdemSim *sim = reg ? hdem_experiment_setup(root, "kernel.yaml", reg, TRUE, &e) : NULL;
  if (!sim) {
    g_printerr("hempdem-bench-kernel: %s\n", e ? e->message : "setup failed");
    return 1;
  }
  const HdemModel *m = g_ptr_array_index(sim->models, 0);
  HdemBatchBuf *bb = hdem_batch_new(m);
  HdemContactBatch *b = &bb->b;

  /* the pool: geometry of touching pairs in a settled bed */
  GRand *rng = g_rand_new_with_seed(1);
  enum { NX, NY, NZ, OV, VX, VY, VZ, WX, WY, WZ, NCOL };
  double *pool = g_new(double, (gsize)NCOL *POOL);
  for (gsize k = 0; k < POOL; k++) {
    double z = g_rand_double_range(rng, -1, 1), phi = g_rand_double_range(rng, 0, 2 * G_PI);
    double s = sqrt(1 - z * z);
    double *p = pool + NCOL * k;
    p[NX] = s * cos(phi), p[NY] = s * sin(phi), p[NZ] = z;
    p[OV] = g_rand_double_range(rng, 1e-7, 1e-5);
    for (int c = VX; c <= VZ; c++) p[c] = g_rand_double_range(rng, -1e-3, 1e-3);
    for (int c = WX; c <= WZ; c++) p[c] = g_rand_double_range(rng, -1, 1);
  }
  for (guint f = 0; f < bb->n_hist; f++)
    for (gsize c = 0; c < HDEM_BATCH; c++) bb->hist_cols[f][c] = 0.0;
  if (!(m->flags & HDEM_MODEL_MOMENTS)) b->mix = b->miy = b->miz = b->mjx = b->mjy = b->mjz = NULL;
  b->energy = NULL; /* a step that samples no energy, as in the benchmark */
  b->dt = sim->run.dt;
  b->n = HDEM_BATCH;

  gint64 calls = 0;
  double t0 = hdem_clock(), t = t0, kernel = 0.0;
  while (t - t0 < seconds) {
    for (int rep = 0; rep < 64; rep++, calls++) {
      const double *p = pool + NCOL * ((calls * HDEM_BATCH) % POOL);
      for (gsize c = 0; c < HDEM_BATCH; c++, p += NCOL) { /* the pair loop's copy-in */
        bb->nx[c] = p[NX], bb->ny[c] = p[NY], bb->nz[c] = p[NZ], bb->overlap[c] = p[OV];
        bb->vx[c] = p[VX], bb->vy[c] = p[VY], bb->vz[c] = p[VZ];
        bb->wx[c] = p[WX], bb->wy[c] = p[WY], bb->wz[c] = p[WZ];
        bb->ri[c] = 1e-3, bb->rj[c] = 1e-3;
        bb->mass_i[c] = 6.2e-6, bb->mass_j[c] = 6.2e-6;
        bb->pair[c] = 0;
      }
      double k0 = hdem_clock();
      m->cls->compute(m->self, b);
      kernel += hdem_clock() - k0;
    }
    t = hdem_clock();
  }
  double per = (double)calls * HDEM_BATCH;
  double sum = 0; /* keep the results alive */
  for (gsize c = 0; c < HDEM_BATCH; c++) sum += b->fx[c] + b->fy[c] + b->fz[c];
  printf("%s kernel: %.3g contacts/s in compute() alone (%.1f ns/contact), %.3g with the "
         "copy into the batch (%.1f ns); checksum %.3g\n",
         which, per / kernel, 1e9 * kernel / per, per / (t - t0), 1e9 * (t - t0) / per, sum);
  for (double cn = 3.5; cn <= 5.0; cn += 0.5)
    printf("  limit at %.1f contacts/ball: %.3g particle-steps/s (kernel alone)\n", cn,
           per / kernel / (cn / 2));
  hdem_batch_free(bb);
  g_free(pool);
  g_rand_free(rng);
  hdem_sim_free(sim);
  hdem_registry_free(reg);
  return 0;
}
