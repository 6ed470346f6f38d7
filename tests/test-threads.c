/* test-threads.c — results do not depend on the number of threads: the same
 * experiment on 1 and 2 threads gives bit-identical state and energies. */
#include <string.h>

#include "testutil.h"
#include "parallel/threads.h"

/* Enough balls that every parallel path runs (chunks of pairs, neighbour
 * rows, drift, gather, block sums), with walls, bonds and clumps. */
static const char *yaml =
    "hempdem: 1\n"
    "seed: 4\n"
    "materials:\n"
    "  g: {density: 1480 kg/m^3, youngs_modulus: 5 MPa, poisson_ratio: 0.3, restitution: 0.5,"
    " friction: 0.5}\n"
    "contacts: [{between: [g, g], model: hertz_mindlin}]\n"
    "bonds: {b: {model: parallel_bond, params: {kn: 1e10, ks: 1e10, tensile_strength: 2e4,"
    " shear_strength: 2e4}}}\n"
    "solver: {timestep: 2e-6 s, gravity: [0, 0, -9.81], damping: {local: 0.1}, duration: 1 s,"
    " sort_every: 3}\n"
    "machine:\n"
    "  plugin: scene\n"
    "  params:\n"
    "    walls:\n"
    "      - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: g}\n"
    "      - {type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 50 mm, height: 0.2,"
    " material: g}\n"
    "    generate:\n"
    "      - {region: {type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 50 mm,"
    " height: 30 mm}, porosity: 0.6, radius: 0.8 mm, radius_max: 1.2 mm, material: g,"
    " velocity: [0, 0, -0.5], expand_time: 1 ms}\n"
    "    particles:\n"
    "      - {template: fibre, length: 10 mm, diameter: 1 mm, as: cluster, bond: b, material: g,"
    " count: 30, region: {type: box, lo: [-30 mm, -30 mm, 65 mm], hi: [30 mm, 30 mm, 90 mm]},"
    " velocity: [0, 0, -1]}\n"
    "      - {template: core_block, length: 6 mm, width: 4 mm, thickness: 2 mm, as: clump,"
    " material: g, count: 10, region: {type: box, lo: [-30 mm, -30 mm, 95 mm],"
    " hi: [30 mm, 30 mm, 120 mm]}, velocity: [0, 0, -1]}\n";

typedef struct {
  gint64 n, bonds, broken, contacts;
  double (*x)[3], (*v)[3], (*w)[3];
  int64_t *id;
  double ek, es, eb, ed, ec;
} State;

static State
run(int threads)
{
  hdem_set_default_threads(threads);
  HdemSim *sim = test_sim(yaml);
  g_assert_cmpint(sim->run.threads, ==, threads);
  sim->measures.want_energy = TRUE;
  test_step(sim, test_light() ? 300 : 600); /* light (sanitizer) mode: fewer steps */
  State s = {sim->balls.n, sim->bonds.n, sim->bonds.breaks->len, sim->stats.contacts};
  s.x = g_memdup2(sim->balls.x, sizeof(double[3]) * (gsize)s.n);
  s.v = g_memdup2(sim->balls.v, sizeof(double[3]) * (gsize)s.n);
  s.w = g_memdup2(sim->balls.w, sizeof(double[3]) * (gsize)s.n);
  s.id = g_memdup2(sim->balls.id, sizeof(int64_t) * (gsize)s.n);
  s.ek = hdem_sim_kinetic_energy(sim);
  s.es = sim->energy.strain;
  s.eb = sim->energy.bond;
  s.ed = sim->energy.damping;
  s.ec = sim->energy.contact_dissipation;
  g_assert_cmpint(sim->nb.builds, >, 3); /* rebuilds and reorders happened */
  hdem_sim_free(sim);
  hdem_set_default_threads(0);
  return s;
}

static void
test_identical(void)
{
  if (hdem_threads_available() < 2) g_test_message("one core: the 2 threads share it");
  State a = run(1), b = run(2);
  g_assert_cmpint(a.n, ==, b.n);
  g_assert_cmpint(a.contacts, ==, b.contacts);
  g_assert_cmpint(a.bonds, ==, b.bonds);
  g_assert_cmpint(a.broken, ==, b.broken);
  g_assert_cmpint(a.contacts, >, 5000);
  g_assert_cmpmem(a.id, sizeof(int64_t) * a.n, b.id, sizeof(int64_t) * b.n);
  g_assert_cmpmem(a.x, sizeof(double[3]) * a.n, b.x, sizeof(double[3]) * b.n);
  g_assert_cmpmem(a.v, sizeof(double[3]) * a.n, b.v, sizeof(double[3]) * b.n);
  g_assert_cmpmem(a.w, sizeof(double[3]) * a.n, b.w, sizeof(double[3]) * b.n);
  double ea[5] = {a.ek, a.es, a.eb, a.ed, a.ec}, eb[5] = {b.ek, b.es, b.eb, b.ed, b.ec};
  g_assert_cmpmem(ea, sizeof ea, eb, sizeof eb);
  g_test_message("%" G_GINT64_FORMAT " balls, %" G_GINT64_FORMAT " contacts, %" G_GINT64_FORMAT
                 " bonds: identical on 1 and 2 threads",
                 a.n, a.contacts, a.bonds);
  g_free(a.x), g_free(a.v), g_free(a.w), g_free(a.id);
  g_free(b.x), g_free(b.v), g_free(b.w), g_free(b.id);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/threads/identical", test_identical);
  return g_test_run();
}
