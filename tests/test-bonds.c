/* test-bonds.c — the parallel bond model against beam and spring theory. */
#include <string.h>

#include "testutil.h"

#define KN 1e12    /* bond normal stiffness per area (Pa/m) */
#define D  1e-3    /* ball diameter (m) */
#define R  (D / 2) /* ball and bond radius (lambda = 1) (m) */

static const double A = G_PI * R * R, I = G_PI * R * R * R * R / 4, J = G_PI * R * R * R * R / 2;

/* A straight fibre of n balls along x starting at the origin, bonded with
 * `fibre` (kn = ks = KN unless `ks` is given), no gravity, no contacts
 * between its own balls. */
static HdemSim *
chain(int n, double ks, double sigma_c, double tau_c, double damping, const char *extra)
{
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {f: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}}\n"
      "bonds: {fibre: {model: parallel_bond, params: {kn: %g, ks: %g, tensile_strength: %g,\n"
      "        shear_strength: %g}}}\n"
      "solver: {duration: 10 s, damping: {local: %g}, safety: 0.2}\n"
      "machine: {plugin: scene, params: {particles: [\n"
      "  {template: fibre, length: %.17g, diameter: %.17g, as: cluster, bond: fibre,\n"
      "   material: f, position: [%.17g, 0, 0]%s}]}}\n",
      KN, ks, sigma_c, tau_c, damping, (n - 1) * D, D, 0.5 * (n - 1) * D, extra ? extra : "");
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  g_assert_cmpint(sim->balls.n, ==, n);
  g_assert_cmpint(sim->bonds.n, ==, n - 1);
  return sim;
}

static void
fix(HdemSim *sim, gint64 i, const double v[3], const double w[3])
{
  sim->balls.flags[i] = HDEM_BALL_FIX_VELOCITY | (w ? HDEM_BALL_FIX_SPIN : 0);
  memcpy(sim->balls.v[i], v, sizeof(double[3]));
  if (w) memcpy(sim->balls.w[i], w, sizeof(double[3]));
}

/* Pulled slowly, an elastic chain of n balls has stiffness kn A / (n - 1)
 * and breaks in tension when the force reaches sigma_c A. */
static void
test_axial(void)
{
  int n = 11;
  double sigma_c = 5e6, v = 1e-3; /* m/s */
  HdemSim *sim = chain(n, KN, sigma_c, 1e12, 0.7, NULL);
  static const double zero[3] = {0, 0, 0};
  double pull[3] = {v, 0, 0};
  fix(sim, 0, zero, zero);
  fix(sim, n - 1, pull, NULL);
  double k_theory = KN * A / (n - 1), f_max = 0, slope = NAN;
  gint64 steps = 0;
  while (sim->bonds.breaks->len == 0 && steps < 5000000) {
    test_step(sim, 1);
    steps++;
    double u = sim->balls.x[n - 1][0] - (n - 1) * D, F = -sim->balls.f[n - 1][0];
    f_max = MAX(f_max, F);
    if (isnan(slope) && F > 0.5 * sigma_c * A) slope = F / u;
  }
  g_test_message("axial stiffness %.6g N/m, kn A/(n-1) = %.6g (%.2e); peak force %.6g N, sigma_c A "
                 "= %.6g (%.2e), %" G_GINT64_FORMAT " steps",
                 slope, k_theory, rel(slope, k_theory), f_max, sigma_c * A, rel(f_max, sigma_c * A),
                 steps);
  g_assert_cmpfloat(rel(slope, k_theory), <, 0.01);
  g_assert_cmpfloat(rel(f_max, sigma_c * A), <, 0.01);
  /* every bond carries the same force: one or more break in the same step */
  guint broken = sim->bonds.breaks->len;
  g_assert_cmpint(broken, >=, 1);
  for (guint k = 0; k < broken; k++)
    g_assert_cmpint(g_array_index(sim->bonds.breaks, HdemBondBreak, k).mode, ==, 1); /* tension */
  g_assert_cmpint(sim->bonds.n, ==, n - 1 - (gint64)broken);
  /* each bond that broke held (sigma_c A)^2 / (2 kn A), released as energy.bond_broken */
  double held = 0.5 * sigma_c * sigma_c * A / KN;
  g_test_message("released %.6g J by %u bonds, (sigma_c A)^2 / (2 kn A) each = %.6g J (%.2e)",
                 sim->energy.bond_broken, broken, held,
                 rel(sim->energy.bond_broken, broken * held));
  g_assert_cmpfloat(rel(sim->energy.bond_broken, broken * held), <, 0.02);
  hdem_sim_free(sim);
}

/* A clamped cantilever with a slow tip displacement: tip force against
 * deflection as Euler-Bernoulli with E = kn (RA + RB), I = pi R^4 / 4, plus
 * the discrete corrections (joints at the contact points, bond shear). */
static void
test_cantilever(void)
{
  int n = 11, m = n - 1;
  HdemSim *sim = chain(n, KN, 1e12, 1e12, 0.7, NULL);
  static const double zero[3] = {0, 0, 0};
  double v = 1e-4, down[3] = {0, 0, -v};
  fix(sim, 0, zero, zero);
  fix(sim, n - 1, down, NULL);
  double delta = 2e-6; /* m: small deflection */
  while (-sim->balls.x[n - 1][2] < delta) test_step(sim, 1);
  fix(sim, n - 1, zero, NULL);
  test_step(sim, 400000); /* settle (damped) */
  double d = -sim->balls.x[n - 1][2], F = sim->balls.f[n - 1][2];
  double E = KN * D, L = m * D;
  double k_eb = 3 * E * I / (L * L * L);
  double k_discrete =
      1.0 / (D * D * m * m * m / (3 * KN * I) * (1 - 1.0 / (4.0 * m * m)) + m / (KN * A));
  g_test_message("cantilever stiffness %.6g N/m; Euler-Bernoulli %.6g (%.2e); discrete beam %.6g "
                 "(%.2e)",
                 F / d, k_eb, rel(F / d, k_eb), k_discrete, rel(F / d, k_discrete));
  g_assert_cmpfloat(rel(F / d, k_discrete), <, 0.005);
  g_assert_cmpfloat(rel(F / d, k_eb), <, 0.02);
  hdem_sim_free(sim);
}

/* Twisting the last ball of a chain about its axis: torque ks J theta / (n - 1). */
static void
test_twist(void)
{
  int n = 6;
  double ks = 0.5 * KN;
  HdemSim *sim = chain(n, ks, 1e12, 1e12, 0.7, NULL);
  static const double zero[3] = {0, 0, 0};
  double spin[3] = {1e-2, 0, 0}; /* rad/s */
  fix(sim, 0, zero, zero);
  fix(sim, n - 1, zero, spin);
  while (sim->run.time < 0.02) test_step(sim, 1);
  fix(sim, n - 1, zero, zero); /* hold the twist */
  test_step(sim, 200000);
  double theta = 1e-2 * 0.02, T = -sim->balls.t[n - 1][0];
  double k_theory = ks * J / (n - 1);
  g_test_message("twist stiffness %.6g N m/rad, ks J/(n-1) = %.6g (%.2e)", T / theta, k_theory,
                 rel(T / theta, k_theory));
  g_assert_cmpfloat(rel(T / theta, k_theory), <, 0.01);
  hdem_sim_free(sim);
}

/* Two balls 1 % of a radius apart, bonded by hand: the bond acts across
 * the gap (kn A per metre of stretch); sheared sideways they break in shear
 * when ks u = tau_c. */
static void
test_gap_and_shear(void)
{
  double gap = 0.01 * R, tau_c = 2e6, ks = KN;
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {f: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m}}\n"
      "bonds: {b: {model: parallel_bond, params: {kn: %g, ks: %g, tensile_strength: 1e12,\n"
      "        shear_strength: %g}}}\n"
      "solver: {duration: 10 s, timestep: 1e-8 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  balls: [{position: [0, 0, 0], radius: %g, material: f, fixed: true},\n"
      "          {position: [%.17g, 0, 0], radius: %g, material: f, fixed: true,\n"
      "           velocity: [1e-3, 0, 0]}],\n"
      "  bonds: [{type: b, ids: [0, 1]}]}}\n",
      KN, ks, tau_c, R, 2 * R + gap, R);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  g_assert_cmpint(sim->bonds.n, ==, 1);
  test_step(sim, 1000);
  double stretch = sim->balls.x[1][0] - (2 * R + gap);
  double F = -sim->balls.f[1][0];
  g_test_message("across a gap: force %.6g N, kn A u = %.6g N", F, KN * A * stretch);
  g_assert_cmpfloat(rel(F, KN * A * stretch), <, 1e-6);
  /* now shear: ball 1 sideways */
  sim->balls.v[1][0] = 0;
  sim->balls.v[1][1] = 1e-2;
  double t0 = sim->run.time, y0 = sim->balls.x[1][1];
  while (sim->bonds.breaks->len == 0 && sim->run.time - t0 < 1.0) test_step(sim, 1);
  g_assert_cmpint(sim->bonds.breaks->len, ==, 1);
  HdemBondBreak *br = &g_array_index(sim->bonds.breaks, HdemBondBreak, 0);
  g_assert_cmpint(br->mode, ==, 2); /* shear */
  double u = sim->balls.x[1][1] - y0;
  g_test_message("shear break at u = %.6g m; tau_c / ks = %.6g m", u, tau_c / ks);
  g_assert_cmpfloat(rel(u, tau_c / ks), <, 0.01);
  g_assert_cmpint(sim->bonds.n, ==, 0);
  /* broken bonds never come back: bring the balls back to where they were bonded */
  sim->balls.v[1][1] = -1e-2;
  while (sim->balls.x[1][1] > y0) {
    test_step(sim, 1);
    g_assert_cmpint(sim->bonds.n, ==, 0);
  }
  g_assert_cmpint(sim->bonds.breaks->len, ==, 1);
  hdem_sim_free(sim);
}

/* An undamped bonded fibre set vibrating: kinetic + bond strain energy is
 * conserved within 0.5 %. */
static void
test_energy(void)
{
  HdemSim *sim = chain(20, KN, 1e12, 1e12, 0.0, ", velocity: [0, 0, 0]");
  HdemRng rng;
  hdem_rng_seed(&rng, 3, 0);
  for (gint64 i = 0; i < sim->balls.n; i++)
    for (int k = 0; k < 3; k++) {
      sim->balls.v[i][k] = 1e-3 * (2 * hdem_rng_uniform(&rng) - 1);
      sim->balls.w[i][k] = 1.0 * (2 * hdem_rng_uniform(&rng) - 1);
    }
  sim->measures.want_energy = TRUE;
  GError *e = NULL;
  g_assert_true(hdem_sim_forces(sim, &e));
  double e0 = hdem_sim_kinetic_energy(sim) + sim->energy.bond + sim->energy.strain, dev = 0,
         strain_max = 0;
  for (int s = 0; s < 20000; s++) {
    test_step(sim, 1);
    double e1 = hdem_sim_kinetic_energy(sim) + sim->energy.bond + sim->energy.strain;
    dev = MAX(dev, fabs(e1 - e0));
    strain_max = MAX(strain_max, sim->energy.bond);
  }
  g_test_message("energy: max deviation %.3g of the initial energy; peak bond energy %.3g of it",
                 dev / e0, strain_max / e0);
  g_assert_cmpfloat(strain_max / e0, >, 0.1); /* energy did move into the bonds */
  g_assert_cmpfloat(dev / e0, <, 0.005);
  hdem_sim_free(sim);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/bonds/axial", test_axial);
  g_test_add_func("/bonds/cantilever", test_cantilever);
  g_test_add_func("/bonds/twist", test_twist);
  g_test_add_func("/bonds/gap-and-shear", test_gap_and_shear);
  g_test_add_func("/bonds/energy", test_energy);
  return g_test_run();
}
