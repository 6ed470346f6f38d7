/* test-shear.c — the shear_box machine: the servo lid and the Mohr-Coulomb
 * analysis across a sweep. */
#include <string.h>

#include "run/host.h"
#include "run/sweep.h"
#include "testutil.h"

static double
quantity(HdemSim *sim, const char *name)
{
  const HdemQuantity *q = hdem_quantity_find(&sim->measures, name);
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

/* Porosity of the bulk of a shear-box specimen: the void share of a lattice of
 * points (0.4 mm apart) in the cylinder two diameters in from the ring and
 * from the bottom and the lid, where the walls no longer order the balls. */
static double
bulk_porosity(HdemSim *sim, double radius, double top)
{
  const HdemBalls *B = &sim->balls;
  const double h = 2e-3, margin = 4e-3, step = 0.4e-3; /* cells of one diameter (m) */
  int n = (int)ceil(2 * radius / h) + 1, nz = (int)ceil(top / h) + 1;
  GArray **cell = g_new0(GArray *, (gsize)n * n * nz);
  for (gint64 i = 0; i < B->n; i++) {
    int cx = (int)((B->x[i][0] + radius) / h), cy = (int)((B->x[i][1] + radius) / h),
        cz = (int)(B->x[i][2] / h);
    if (cx < 0 || cy < 0 || cz < 0 || cx >= n || cy >= n || cz >= nz) continue;
    GArray **c = &cell[((gsize)cz * n + cy) * n + cx];
    if (!*c) *c = g_array_new(FALSE, FALSE, sizeof(gint64));
    g_array_append_val(*c, i);
  }
  gint64 points = 0, solid = 0;
  for (double z = margin; z <= top - margin; z += step)
    for (double y = -radius + margin; y <= radius - margin; y += step)
      for (double x = -radius + margin; x <= radius - margin; x += step) {
        if (hypot(x, y) > radius - margin) continue;
        points++;
        int cx = (int)((x + radius) / h), cy = (int)((y + radius) / h), cz = (int)(z / h), in = 0;
        for (int dz = -1; dz <= 1 && !in; dz++)
          for (int dy = -1; dy <= 1 && !in; dy++)
            for (int dx = -1; dx <= 1 && !in; dx++) {
              int qx = cx + dx, qy = cy + dy, qz = cz + dz;
              if (qx < 0 || qy < 0 || qz < 0 || qx >= n || qy >= n || qz >= nz) continue;
              GArray *c = cell[((gsize)qz * n + qy) * n + qx];
              for (guint k = 0; c && k < c->len && !in; k++) {
                const double *b = B->x[g_array_index(c, gint64, k)];
                double r = B->radius[g_array_index(c, gint64, k)];
                in = (b[0] - x) * (b[0] - x) + (b[1] - y) * (b[1] - y) + (b[2] - z) * (b[2] - z) <
                     r * r;
              }
            }
        solid += in;
      }
  for (gsize c = 0; c < (gsize)n * n * nz; c++)
    if (cell[c]) g_array_free(cell[c], TRUE);
  g_free(cell);
  return 1.0 - (double)solid / (double)points;
}

/* The specimen genesis (thesis ch. 3, in a box of 32 mm x 2 x 10 mm instead of
 * 52 mm x 2 x 23 mm): balls of mu = 1 grown to 30 % porosity in the fixed
 * box, then unloaded by the servo to 44.3 kPa. Grown and consolidated
 * frictionless (PFC's genesis), the specimen starts shearing near random
 * close packing, porosity <= 0.38; grown with mu = 1 active it jams into a
 * loose network that swells past 0.38 when unloaded. The porosity asserted
 * is the bulk's (the machine's, over the whole box, is higher by the walls'
 * share: 0.3775 in a 40 mm x 2 x 12 mm box, 0.367 in the thesis's, against a
 * bulk of 0.351, for the first case). The
 * material's own mu = 1 must be back for the shear. */
static void
genesis(const char *how, double *porosity, double *bulk, double *friction_at_shear)
{
  gboolean light = test_light();
  double radius = light ? 10e-3 : 16e-3;
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "seed: 2\n"
      "materials:\n"
      "  g: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}\n"
      "  ring: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0}\n"
      "  cap: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 1}\n"
      "contacts: [{between: [g, g], model: linear}, {between: [g, ring], model: linear},\n"
      "           {between: [g, cap], model: linear}]\n"
      "solver: {safety: 0.5, damping: {local: 0.7}, gravity: [0, 0, -9.81]}\n"
      "machine: {plugin: shear_box, params: {diameter: %g, ring_height: %s, material: g,\n"
      "  ring_material: ring, cap_material: cap, radius: 1 mm, porosity: 0.3,\n"
      "  expand_time: 5 ms, settle_time: 1 ms, normal_stress: 44.3 kPa, hold_time: 2 ms,\n"
      "  servo_max_velocity: 0.5 m/s, shear_velocity: 0.1 m/s, shear_displacement: 0.1 mm,\n"
      "  %s}}\n",
      2 * radius, light ? "6 mm" : "10 mm", how);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  gint64 steps = 0;
  while (quantity(sim, "stage") < 3 && steps < 200000) test_step(sim, 1), steps++;
  g_assert_cmpfloat(quantity(sim, "stage"), ==, 3); /* shearing began */
  *porosity = quantity(sim, "porosity");
  *bulk = bulk_porosity(sim, radius, quantity(sim, "lid_height"));
  test_step(sim, 1); /* a force evaluation with the friction of the shear stage */
  g_assert_true(hdem_materials_get(&sim->materials, 0, "friction", friction_at_shear));
  g_test_message("%s: %" G_GINT64_FORMAT " balls, porosity %.4f (bulk %.4f) at shear start after "
                 "%" G_GINT64_FORMAT " steps",
                 how, sim->balls.n, *porosity, *bulk, steps);
  hdem_sim_free(sim);
}

static void
test_genesis(void)
{
  double free_[3], grown[3], rough[3]; /* porosity, bulk porosity, friction in the shear */
  genesis("genesis_friction: 0, genesis_until: consolidated", &free_[0], &free_[1], &free_[2]);
  genesis("genesis_friction: 0, genesis_until: grown", &grown[0], &grown[1], &grown[2]);
  genesis("genesis_friction: 1.0", &rough[0], &rough[1], &rough[2]);
  g_assert_cmpfloat(free_[2], ==, 1.0); /* the material's own friction is back for the shear */
  g_assert_cmpfloat(grown[2], ==, 1.0);
  g_assert_cmpfloat(rough[2], ==, 1.0);
  /* each friction during the unloading leaves a looser specimen */
  g_assert_cmpfloat(free_[0], <, grown[0] - 0.01);
  g_assert_cmpfloat(grown[0], <, rough[0] - 0.01);
  if (!test_light()) { /* the small sanitizer box has next to no bulk */
    g_assert_cmpfloat(free_[1], <=, 0.38);
    g_assert_cmpfloat(rough[1], >, 0.38);
  }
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
  g_test_add_func("/shear_box/genesis", test_genesis);
  return g_test_run();
}
