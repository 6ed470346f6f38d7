/* test-hammermill.c — a small hammermill (thesis ch. 5 machine, scaled
 * down): it breaks the bonded stem segments, passes mass through the
 * screen with passed + inside = feed, its rotor work equals the integral
 * of drive torque times speed and rises with speed, thick hammers are
 * built of rods, and with unbreakable bonds the energy books balance. */
#include <string.h>

#include "sampler.h"
#include "testutil.h"

/* Runs the machine as `hempdem run` does, without files: steps until it
 * finishes at spin_time (s), evaluating strain energy and sampling the
 * histories every `every` steps and in the last steps, then lets it
 * summarize. */
static void
mill_run(HdemSim *sim, double spin_time, gint64 max_steps, gint64 every)
{
  GError *e = NULL;
  const HdemMachineClass *mc = sim->machine_cls;
  g_assert_true(hdem_histories_sample(sim, &e));
  g_assert_no_error(e);
  while (!sim->stop_requested && !mc->finished(sim->machine, sim)) {
    g_assert_cmpint(sim->step, <, max_steps);
    /* strain energy on the sampled steps and always near the end, as `hempdem run` */
    sim->want_energy = (sim->step + 1) % every == 0 || sim->time + 2 * sim->dt >= spin_time;
    test_step(sim, 1);
    if (sim->step % every == 0) {
      g_assert_true(hdem_histories_sample(sim, &e));
      g_assert_no_error(e);
    }
  }
  g_assert_cmpint(mc->summarize(sim->machine, sim), ==, HDEM_OK);
}

static double
mill_result(const HdemSim *sim, const char *name)
{
  for (guint k = 0; k < sim->results->len; k++) {
    const HdemResult *r = &g_array_index(sim->results, HdemResult, k);
    if (strcmp(r->name, name) == 0) return r->value;
  }
  g_test_message("no result %s", name);
  g_assert_not_reached();
  return NAN;
}

/* A mill of drum 100 mm, hammers 50 mm beyond it, 24 mm wide, with four
 * 20 mm segments of the thesis stem (10 mm / 4 mm), no damping; bonds of
 * the given strength (Pa), `extra` machine parameters. */
static HdemSim *
mill_sim_with(double rpm, double spin_time, double strength, const char *extra)
{
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "seed: 7\n"
      "materials:\n"
      "  core: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}\n"
      "  steel: {friction: 0.5}\n"
      "contacts:\n"
      "  - {between: [core, core], model: linear}\n"
      "  - {between: [core, steel], model: linear}\n"
      "bonds:\n"
      "  stem: {model: parallel_bond, params: {kn: 2.5e9 Pa/m, ks: 2.5e9 Pa/m,\n"
      "         tensile_strength: %g Pa, shear_strength: %g Pa}}\n"
      "solver: {timestep: auto, gravity: [0, 0, -9.81 m/s^2], duration: 1 s}\n"
      "machine:\n"
      "  plugin: hammermill\n"
      "  params: {material: core, bond: stem, wall_material: steel, drum_diameter: 100 mm,\n"
      "           hammer_reach: 50 mm, hammer_width: 24 mm, screen_clearance: 5 mm,\n"
      "           segments: 4, segment_length: 20 mm, speed: %g rpm, ramp: 0 s,\n"
      "           spin_time: %g s, feed_velocity: [0, 0, -2 m/s]%s}\n",
      strength, strength, rpm, spin_time, extra);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  return sim;
}

static HdemSim *
mill_sim(double rpm, double spin_time)
{
  return mill_sim_with(rpm, spin_time, 2.2e6, "");
}

/* Breaks bonds, passes mass, conserves mass; work = integral of torque omega. */
static void
test_mill(void)
{
  /* light (sanitizer) mode: 12 ms instead of 30 ms of milling */
  double spin = test_light() ? 0.012 : 0.03;
  HdemSim *sim = mill_sim(2000, spin);
  mill_run(sim, spin, 200000, 50);
  double feed = mill_result(sim, "feed_mass"), passed = mill_result(sim, "mass_passed");
  double inside = mill_result(sim, "mass_inside");
  double broken = mill_result(sim, "broken_bonds");
  double work = mill_result(sim, "rotor_work"), tq = mill_result(sim, "rotor_torque_work");
  g_test_message(
      "feed %g kg, passed %g kg, inside %g kg, broken %g, rotor work %g J, "
      "torque work %g J, power max %g W, KE max %g J, hammer overlap %g, steps %" G_GINT64_FORMAT,
      feed, passed, inside, broken, work, tq, mill_result(sim, "power_max"),
      mill_result(sim, "kinetic_energy_max"), mill_result(sim, "hammer_overlap_ratio_max"),
      sim->step);
  g_assert_cmpfloat(mill_result(sim, "segments"), ==, 4);
  g_assert_cmpfloat(broken, >, 0);
  if (!test_light()) g_assert_cmpfloat(passed, >, 0); /* the first pieces pass after ~15 ms */
  g_assert_cmpfloat(passed, <, feed);
  /* what left through the ends (balls pushed through an end plate) is lost, not passed */
  double lost = mill_result(sim, "mass_lost");
  g_assert_cmpfloat(lost, <, 0.05 * feed);
  g_assert_cmpfloat(rel(passed + inside + lost, feed), <, 1e-9);
  g_assert_cmpfloat(work, >, 0);
  g_assert_cmpfloat(rel(tq, work), <, 0.02);
  g_assert_cmpfloat(mill_result(sim, "power_max"), >, 0);
  g_assert_cmpfloat(mill_result(sim, "kinetic_energy_max"), >, 0);
  /* with the energy the broken bonds held booked, the balance closes while bonds break */
  double released = mill_result(sim, "balance_bond_broken");
  double resid = mill_result(sim, "balance_residual_fraction");
  g_test_message("energy released by %g broken bonds %g J of %g J rotor work; residual %.2f %%",
                 broken, released, work, 100 * resid);
  g_assert_cmpfloat(released, >, 0);
  g_assert_cmpfloat(fabs(resid), <, 0.02);
  hdem_sim_free(sim);
}

/* The rotor puts in more work at 2000 rpm than at 1000 rpm. */
static void
test_speed(void)
{
  double work[2];
  for (int k = 0; k < 2; k++) {
    double spin = test_light() ? 0.004 : 0.01;
    HdemSim *sim = mill_sim(k ? 2000 : 1000, spin);
    mill_run(sim, spin, 100000, 100);
    work[k] = mill_result(sim, "rotor_work");
    g_test_message("%d rpm: rotor work %g J, power max %g W", k ? 2000 : 1000, work[k],
                   mill_result(sim, "power_max"));
    hdem_sim_free(sim);
  }
  g_assert_cmpfloat(work[0], >, 0);
  g_assert_cmpfloat(work[1], >, 1.5 * work[0]);
}

/* Thick hammers: rows of rods of the given diameter, hitting the feed. */
static void
test_rods(void)
{
  double spin = test_light() ? 0.004 : 0.008;
  HdemSim *sim = mill_sim_with(2000, spin, 2.2e6, ", hammer_thickness: 5 mm");
  mill_run(sim, spin, 100000, 100);
  /* 50 mm reach of 5 mm rods at most one diameter apart: ceil(45 / 5) + 1 */
  g_assert_cmpfloat(mill_result(sim, "rods_per_hammer"), ==, 10);
  g_assert_cmpint(sim->walls.bodies->len, ==, 9);
  g_assert_cmpfloat(mill_result(sim, "power_max"), >, 0);
  g_assert_cmpfloat(mill_result(sim, "broken_bonds"), >, 0);
  g_assert_cmpfloat(mill_result(sim, "hammer_overlap_ratio_max"), >, 0);
  hdem_sim_free(sim);
}

/* With bonds too strong to break no energy leaves the books unrecorded: the
 * rotor's work equals the change of kinetic, strain and potential energy plus
 * the contact dissipation (no damping) to within 2 %. */
static void
test_balance(void)
{
  double spin = test_light() ? 0.004 : 0.01;
  HdemSim *sim = mill_sim_with(2000, spin, 1e12, "");
  mill_run(sim, spin, 100000, 100);
  double work = mill_result(sim, "rotor_work"), resid = mill_result(sim, "balance_residual");
  g_test_message("rotor work %g J, contact dissipation %g J, kinetic %+g J, strain %+g J, "
                 "residual %g J",
                 work, mill_result(sim, "balance_contact_dissipation"),
                 mill_result(sim, "balance_kinetic_change"),
                 mill_result(sim, "balance_strain_change"), resid);
  g_assert_cmpfloat(mill_result(sim, "broken_bonds"), ==, 0);
  g_assert_cmpfloat(work, >, 1);
  g_assert_cmpfloat(mill_result(sim, "balance_strain_change"), >, 0);
  g_assert_cmpfloat(fabs(resid), <, 0.02 * work);
  hdem_sim_free(sim);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/hammermill/mill", test_mill);
  g_test_add_func("/hammermill/speed", test_speed);
  g_test_add_func("/hammermill/rods", test_rods);
  g_test_add_func("/hammermill/balance", test_balance);
  return g_test_run();
}
