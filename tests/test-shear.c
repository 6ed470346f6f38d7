/* test-shear.c — the shear_box machine: the servo lid and the Mohr-Coulomb
 * analysis across a sweep. */
#include <string.h>

#include "host.h"
#include "sweep.h"
#include "testutil.h"

static double
quantity(HdemSim *sim, const char *name)
{
  const HdemQuantity *q = hdem_quantity_find(sim, name);
  g_assert_nonnull(q);
  double v = NAN;
  g_assert_cmpint(q->fn(q->data, sim, -1, &v), ==, HDEM_OK);
  return v;
}

/* A small box (about 600 balls) consolidated to 20 kPa: once the machine
 * declares the specimen consolidated, every step of the first millimetre of
 * shear (at the configs' 50 mm/s) keeps the lid stress within 1 % (the PI
 * servo; PFC's proportional one lags to 1.15 % here). */
static void
test_servo(void)
{
  const double target = 20e3;
  /* light (sanitizer) mode: a quarter of the shear displacement */
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "seed: 4\n"
      "materials:\n"
      "  g: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}\n"
      "  ring: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0}\n"
      "  cap: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 1}\n"
      "contacts: [{between: [g, g], model: linear}, {between: [g, ring], model: linear},\n"
      "           {between: [g, cap], model: linear}]\n"
      "solver: {damping: {local: 0.7}, gravity: [0, 0, -9.81]}\n"
      "machine: {plugin: shear_box, params: {diameter: 20 mm, ring_height: 6 mm, material: g,\n"
      "  ring_material: ring, cap_material: cap, radius: 1 mm, porosity: 0.35,\n"
      "  expand_time: 5 ms, settle_time: 5 ms, normal_stress: 20 kPa, hold_time: 2 ms,\n"
      "  shear_velocity: 50 mm/s, shear_displacement: %s}}\n",
      test_light() ? "0.25 mm" : "1 mm");
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  g_assert_cmpint(sim->balls.n, >, 100);
  gint64 steps = 0;
  while (quantity(sim, "stage") < 3 && steps < 400000) test_step(sim, 1), steps++;
  g_assert_cmpfloat(quantity(sim, "stage"), ==, 3); /* shearing */
  double worst = 0;
  gint64 shear_steps = 0;
  while (quantity(sim, "stage") == 3 && shear_steps < 400000) {
    test_step(sim, 1);
    shear_steps++;
    worst = fmax(worst, rel(quantity(sim, "normal_stress"), target));
  }
  g_test_message("consolidated after %" G_GINT64_FORMAT " steps; %" G_GINT64_FORMAT
                 " shear steps, worst stress error %.3g %%",
                 steps, shear_steps, 100 * worst);
  g_assert_cmpfloat(quantity(sim, "stage"), ==, 4); /* done */
  g_assert_cmpfloat(quantity(sim, "shear_displacement"), >=, test_light() ? 0.25e-3 : 1e-3);
  g_assert_cmpfloat(worst, <, 0.01);
  hdem_sim_free(sim);
}

/* The analysis of a sweep whose members report the lab's yield stresses
 * (thesis ch. 3): the fit must be the exact least-squares line. */
static void
check_fit(const double *sigma, const double *tau, int n, double c, double slope, double origin)
{
  const HdemClass *cls = hdem_registry_find(test_registry(), HDEM_CLASS_MACHINE, "shear_box", NULL);
  g_assert_nonnull(cls);
  HdemSweep *sweep = hdem_sweep_new();
  HdemSweepMember mem = {0};
  for (int k = 0; k < n; k++) {
    GArray *r = g_array_new(FALSE, FALSE, sizeof(HdemResult));
    HdemResult a = {"normal_stress_target", "Pa", sigma[k]},
               b = {"yield_shear_stress", "Pa", tau[k]};
    g_array_append_val(r, a);
    g_array_append_val(r, b);
    hdem_sweep_add_results(sweep, &mem, "000", "completed", NULL, r);
    g_array_free(r, TRUE);
  }
  HdemSim *ctx = hdem_sim_new(NULL, "test.yaml", test_registry(), hdem_host());
  g_assert_cmpint(cls->machine->analyze(ctx, sweep), ==, HDEM_OK);
  hdem_sim_free(ctx);
  double got[4] = {NAN, NAN, NAN, NAN};
  static const char *const keys[] = {"mc_yield_cohesion", "mc_yield_friction_coefficient",
                                     "mc_yield_origin_friction_coefficient", "mc_yield_points"};
  for (guint k = 0; k < sweep->analysis->len; k++) {
    const HdemResult *r = &g_array_index(sweep->analysis, HdemResult, k);
    for (int q = 0; q < 4; q++)
      if (strcmp(r->name, keys[q]) == 0) got[q] = r->value;
  }
  g_test_message("c = %g Pa, tan phi = %g, through the origin %g", got[0], got[1], got[2]);
  g_assert_cmpfloat(fabs(got[0] - c), <, 1e-3 * fabs(c));
  g_assert_cmpfloat(rel(got[1], slope), <, 1e-4);
  g_assert_cmpfloat(rel(got[2], origin), <, 1e-4);
  g_assert_cmpfloat(got[3], ==, n);
  hdem_sweep_free(sweep);
}

static void
test_mohr_coulomb(void)
{
  const double sigma[3] = {44.3e3, 67.8e3, 91.3e3};
  const double fibre[3] = {43.08e3, 59.79e3, 85.51e3}, core[3] = {46.42e3, 67.47e3, 97.54e3};
  /* thesis: fibre c = 1.59 kPa, tan phi = 0.90; core 1.04 through the origin
   * (free: 1.088 and -3.3 kPa); the exact least-squares values: */
  check_fit(sigma, fibre, 3, 1585.80, 0.902766, 0.924421);
  check_fit(sigma, core, 3, -3266.65, 1.087660, 1.043052);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/shear_box/mohr_coulomb", test_mohr_coulomb);
  g_test_add_func("/shear_box/servo", test_servo);
  return g_test_run();
}
