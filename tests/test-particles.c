/* test-particles.c — clumps, bonded clusters and template placement. */
#include <string.h>

#include "engine/geometry.h"
#include "testutil.h"

#define RHO 1480.0

static const char *header =
    "hempdem: 1\n"
    "seed: %d\n"
    "materials: {f: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}}\n"
    "contacts: [{between: [f, f], model: linear}]\n"
    "bonds: {fb: {model: parallel_bond, params: {kn: 1e12, ks: 1e12, tensile_strength: 1e9,\n"
    "        shear_strength: 1e9}}}\n"
    "solver: {duration: 1 s}\n";

static HdemSim *
scene(int seed, const char *particles)
{
  char *head = g_strdup_printf(header, seed);
  char *yaml =
      g_strdup_printf("%smachine: {plugin: scene, params: {particles: [%s]}}\n", head, particles);
  HdemSim *sim = test_sim(yaml);
  g_free(head);
  g_free(yaml);
  return sim;
}

/* A clump's mass and principal moments equal the analytic values for a
 * row of three touching spheres. */
static void
test_clump_mass(void)
{
  HdemSim *sim = scene(1, "{template: fibre, length: 4 mm, diameter: 2 mm, as: clump, "
                          "material: f, position: [0, 0, 0], axis: [0, 0, 1], angle: 30 deg}");
  g_assert_cmpint(sim->clumps.n, ==, 1);
  double r = 1e-3, m = RHO * 4.0 / 3.0 * G_PI * r * r * r;
  double Iaxis = 3 * 0.4 * m * r * r, Iacross = Iaxis + 2 * m * (2 * r) * (2 * r);
  const double *I = sim->clumps.I[0];
  g_assert_cmpfloat(rel(sim->clumps.mass[0], 3 * m), <, 1e-12);
  g_assert_cmpfloat(rel(I[0], Iaxis), <, 1e-9);
  g_assert_cmpfloat(rel(I[1], Iacross), <, 1e-9);
  g_assert_cmpfloat(rel(I[2], Iacross), <, 1e-9);
  /* the long (smallest-moment) axis points 30 deg from x about z */
  double ex[3] = {1, 0, 0}, a[3];
  hdem_quat_rotate(sim->clumps.q[0], ex, a);
  g_assert_cmpfloat(fabs(fabs(a[0]) - cos(G_PI / 6)), <, 1e-9);
  g_assert_cmpfloat(fabs(fabs(a[1]) - sin(G_PI / 6)), <, 1e-9);
  hdem_sim_free(sim);
}

/* A free, asymmetric clump spinning without torque keeps its angular
 * momentum exactly while its angular velocity wanders (it tumbles), and its
 * kinetic energy within 1e-3. */
static void
test_clump_spin(void)
{
  HdemSim *sim = scene(1, "{template: spheres, as: clump, material: f, position: [0, 0, 0],"
                          " spheres: [{position: [0, 0, 0], radius: 1 mm},"
                          " {position: [2 mm, 0, 0], radius: 1 mm},"
                          " {position: [0, 3 mm, 0], radius: 1.5 mm}]}");
  HdemClumps *C = &sim->clumps;
  double L0[3] = {2e-9, -1e-9, 3e-9};
  memcpy(C->L[0], L0, sizeof L0);
  hdem_clumps_update_spin(C, 0);
  double w0[3];
  memcpy(w0, C->w[0], sizeof w0);
  double e0 = hdem_sim_kinetic_energy(sim), wander = 0, edev = 0;
  for (int s = 0; s < 20000; s++) {
    test_step(sim, 1);
    double dw = 0;
    for (int k = 0; k < 3; k++) dw += (C->w[0][k] - w0[k]) * (C->w[0][k] - w0[k]);
    wander = MAX(wander, sqrt(dw));
    edev = MAX(edev, fabs(hdem_sim_kinetic_energy(sim) - e0));
  }
  g_assert_cmpmem(C->L[0], sizeof L0, L0, sizeof L0);
  double wn = sqrt(w0[0] * w0[0] + w0[1] * w0[1] + w0[2] * w0[2]);
  g_test_message("spin: |w| wandered by %.3g of itself over %g rad of rotation; energy %.3g",
                 wander / wn, wn * sim->run.time, edev / e0);
  g_assert_cmpfloat(wander / wn, >, 0.05); /* really tumbling, not a trivial spin */
  g_assert_cmpfloat(edev / e0, <, 1e-3);
  hdem_sim_free(sim);
}

/* Random placement: no two balls overlap, the same seed gives the same
 * placement, another seed another one; clusters get their bonds. */
static void
test_placement(void)
{
  const char *fibres = "{template: fibre, length: 10 mm, diameter: 0.5 mm, as: cluster, bond: fb,"
                       " material: f, count: 40,"
                       " region: {type: box, lo: [0, 0, 0], hi: [20 mm, 20 mm, 20 mm]}}";
  HdemSim *a = scene(7, fibres), *b = scene(7, fibres), *c = scene(8, fibres);
  g_assert_cmpint(a->balls.n, ==, 40 * 21);
  g_assert_cmpint(a->bonds.n, ==, 40 * 20);
  g_assert_cmpmem(a->balls.x, sizeof(double[3]) * a->balls.n, b->balls.x,
                  sizeof(double[3]) * b->balls.n);
  g_assert_false(memcmp(a->balls.x, c->balls.x, sizeof(double[3]) * a->balls.n) == 0);
  const HdemBalls *B = &a->balls;
  for (gint64 i = 0; i < B->n; i++) {
    for (int k = 0; k < 3; k++) {
      g_assert_cmpfloat(B->x[i][k] - B->radius[i], >=, -1e-15);
      g_assert_cmpfloat(B->x[i][k] + B->radius[i], <=, 20e-3 + 1e-15);
    }
    for (gint64 j = i + 1; j < B->n; j++) {
      double d2 = 0;
      for (int k = 0; k < 3; k++) d2 += (B->x[j][k] - B->x[i][k]) * (B->x[j][k] - B->x[i][k]);
      double s = B->radius[i] + B->radius[j];
      g_assert_cmpfloat(sqrt(d2), >=, s * (1 - 1e-12));
    }
  }
  gint64 *frag = g_new(gint64, B->n);
  g_assert_cmpint(hdem_bonds_fragments(&a->bonds, B->n, B->cluster, frag), ==, 40);
  g_free(frag);
  hdem_sim_free(a);
  hdem_sim_free(b);
  hdem_sim_free(c);
}

/* A mass target places whole copies until the mass is reached. */
static void
test_mass_target(void)
{
  HdemSim *sim = scene(3, "{template: core_block, length: 10 mm, width: 6 mm, thickness: 2 mm,"
                          " as: cluster, bond: fb, material: f, mass: 2 g,"
                          " region: {type: cylinder, base: [0, 0, 0], axis: [0, 0, 1],"
                          " radius: 30 mm, height: 40 mm}}");
  double m = 0;
  for (gint64 i = 0; i < sim->balls.n; i++) m += sim->balls.mass[i];
  /* one copy, eq. 6.3: (6 * 10 + 5 * 10) mm^2 / (1 mm)^2 = 110 balls of 1 mm */
  double copy = 110 * RHO * 4.0 / 3.0 * G_PI * 1e-9 * 0.125;
  g_assert_cmpint(sim->balls.n % 110, ==, 0);
  g_assert_cmpfloat(m, >=, 2e-3);
  g_assert_cmpfloat(m, <, 2e-3 + copy * (1 + 1e-9));
  hdem_sim_free(sim);
}

/* PFC's workflow: clumps fall as rigid bodies, then are released into
 * bonded clusters whose balls keep the clumps' velocities. */
static void
test_release(void)
{
  char *head = g_strdup_printf(header, 5);
  char *yaml = g_strdup_printf(
      "%s"
      "machine: {plugin: scene, params: {particles: [{template: stem, outer_diameter: 10 mm,"
      " wall_thickness: 4 mm, length: 10 mm, as: clump, bond: fb, release: 0.001 s,"
      " material: f, count: 3, velocity: [0, 0, -1],"
      " region: {type: box, lo: [0, 0, 0], hi: [0.1, 0.1, 0.1]}}]}}\n",
      head);
  g_free(head);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  g_assert_cmpint(sim->clumps.n, ==, 3);
  g_assert_cmpint(sim->bonds.n, ==, 0);
  gint64 per = sim->balls.n / 3;
  while (sim->run.time < 0.0012) test_step(sim, 1);
  g_assert_cmpint(sim->bonds.n, >, 3 * per); /* rings, layers and along the axis */
  g_assert_true(sim->clumps.released[0] && sim->clumps.released[2]);
  for (gint64 i = 0; i < sim->balls.n; i++) {
    g_assert_cmpint(sim->balls.clump[i], ==, -1);
    g_assert_cmpfloat(rel(sim->balls.v[i][2], -1.0), <, 1e-9);
  }
  gint64 *frag = g_new(gint64, sim->balls.n);
  g_assert_cmpint(hdem_bonds_fragments(&sim->bonds, sim->balls.n, sim->balls.cluster, frag), ==, 3);
  g_free(frag);
  hdem_sim_free(sim);
}

/* Porosity fills grow with their growth_friction (0 by default, PFC's
 * genesis) and give the material its own friction back when the last growth
 * of it ends: two fills of one material, growing over 2 ms and 4 ms. */
static void
test_growth_friction(void)
{
  HdemSim *sim = test_sim(
      "hempdem: 1\n"
      "materials: {f: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}}\n"
      "contacts: [{between: [f, f], model: linear}]\n"
      "solver: {timestep: 1e-5 s, duration: 1 s}\n"
      "machine: {plugin: scene, params: {generate: [\n"
      "  {region: {type: box, lo: [0, 0, 0], hi: [10 mm, 10 mm, 10 mm]}, porosity: 0.5,\n"
      "   radius: 1 mm, material: f, expand_time: 2 ms},\n"
      "  {region: {type: box, lo: [20 mm, 0, 0], hi: [30 mm, 10 mm, 10 mm]}, porosity: 0.5,\n"
      "   radius: 1 mm, material: f, expand_time: 4 ms}]}}\n");
  double mu = NAN;
  g_assert_true(hdem_materials_get(&sim->materials, 0, "friction", &mu));
  g_assert_cmpfloat(mu, ==, 0.0); /* both grow frictionless */
  test_step(sim, 250);            /* 2.5 ms: the first has grown, the second has not */
  g_assert_true(hdem_materials_get(&sim->materials, 0, "friction", &mu));
  g_assert_cmpfloat(mu, ==, 0.0);
  test_step(sim, 200); /* 4.5 ms: both have grown */
  g_assert_true(hdem_materials_get(&sim->materials, 0, "friction", &mu));
  g_assert_cmpfloat(mu, ==, 0.5);
  g_assert_cmpint(sim->build.growths->len, ==, 0);
  hdem_sim_free(sim);
  /* a growth that keeps the material's friction */
  sim =
      test_sim("hempdem: 1\n"
               "materials: {f: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}}\n"
               "contacts: [{between: [f, f], model: linear}]\n"
               "solver: {timestep: 1e-5 s, duration: 1 s}\n"
               "machine: {plugin: scene, params: {generate: [\n"
               "  {region: {type: box, lo: [0, 0, 0], hi: [10 mm, 10 mm, 10 mm]}, porosity: 0.5,\n"
               "   radius: 1 mm, material: f, expand_time: 2 ms, growth_friction: 0.5}]}}\n");
  g_assert_true(hdem_materials_get(&sim->materials, 0, "friction", &mu));
  g_assert_cmpfloat(mu, ==, 0.5);
  hdem_sim_free(sim);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/particles/clump-mass", test_clump_mass);
  g_test_add_func("/particles/clump-spin", test_clump_spin);
  g_test_add_func("/particles/placement", test_placement);
  g_test_add_func("/particles/mass-target", test_mass_target);
  g_test_add_func("/particles/release", test_release);
  g_test_add_func("/particles/growth-friction", test_growth_friction);
  return g_test_run();
}
