/* test-separator.c — the vibratory_separator machine (thesis ch. 6): the
 * deck follows the commanded motion, chaff smaller than the opening passes
 * the screen, long fibres lying flat stay on it, and passed + retained mass
 * equals the feed, and what had passed when the deck started is reported; balls
 * larger than the opening never pass; the pile feed is made inside its region at the
 * screen's centre and lets nothing through before the deck moves; Mixture 1 builds
 * with the fractions of Table 6.5. */
#include <stdio.h>
#include <string.h>

#include "testutil.h"

#define SEP_RHO 1480.0

/* A small separator: 0.2 m across, 0.12 m high (screen at 80 mm), 20 mm
 * opening, no local damping (it would brake the fall), contact damping. */
static char *
sep_yaml(const char *params, const char *duration)
{
  return g_strdup_printf(
      "hempdem: 1\n"
      "seed: 3\n"
      "materials:\n"
      "  fibre: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}\n"
      "  core: {density: 1480 kg/m^3, kn: 8e4 N/m, ks: 8e4 N/m, friction: 1.0}\n"
      "  steel: {friction: 0.5}\n"
      "contacts:\n"
      "  - {between: [fibre, fibre], model: linear, params: {damping_normal: 0.2}}\n"
      "  - {between: [fibre, core], model: linear, params: {damping_normal: 0.2}}\n"
      "  - {between: [core, core], model: linear, params: {damping_normal: 0.2}}\n"
      "  - {between: [fibre, steel], model: linear, params: {damping_normal: 0.2}}\n"
      "  - {between: [core, steel], model: linear, params: {damping_normal: 0.2}}\n"
      "bonds: {core: {model: parallel_bond, params: {kn: 2.5e9 Pa/m, ks: 2.5e9 Pa/m,\n"
      "        tensile_strength: 2.2 MPa, shear_strength: 2.2 MPa}}}\n"
      "solver: {timestep: auto, safety: 0.3, gravity: [0, 0, -9.81 m/s^2], duration: %s}\n"
      "machine:\n"
      "  plugin: vibratory_separator\n"
      "  params: {diameter: 0.2 m, height: 0.12 m, wall_material: steel,\n"
      "           fibre_material: fibre, core_material: core, fibre_diameter: 2 mm,\n"
      "           %s}\n",
      duration, params);
}

/* A scalar result of the machine, NAN when it was not reported. */
static double
sep_result(const HdemSim *sim, const char *name)
{
  for (guint k = 0; k < sim->measures.results->len; k++) {
    const HdemResult *r = &g_array_index(sim->measures.results, HdemResult, k);
    if (strcmp(r->name, name) == 0) return r->value;
  }
  return NAN;
}

static void
sep_summarize(HdemSim *sim)
{
  g_assert_cmpint(sim->machine_cls->summarize(sim->machine, sim), ==, HDEM_OK);
}

/* Gyratory motion: x = A sin wt, y = A (1 - cos wt), z = Av (sin(wt + phi) -
 * sin(phi - pi/2))... i.e. after a quarter period x = y = A and
 * z = Av (sin phi + cos phi); the thesis reading moves A / w (A read in m/s). */
static void
test_motion(void)
{
  const double A = 3.9e-3, Av = 2e-3, w = 1200 * 2 * G_PI / 60, phi = 35 * G_PI / 180;
  const double settle = 0.01, quarter = 0.25 * 2 * G_PI / w;
  for (int reading = 0; reading < 2; reading++) {
    char *yaml = sep_yaml(reading ? "motion: thesis, amplitude_vertical: 2 mm, settle_time: 10 ms, "
                                    "fractions: {fibre_chaff: 1}, chaff_ball_fraction: 1, "
                                    "chaff_ball_min: 3 mm, chaff_ball_max: 4 mm, total_mass: 0.5 g"
                                  : "motion: gyratory, amplitude_vertical: 2 mm, settle_time: 10 "
                                    "ms, fractions: {fibre_chaff: 1}, chaff_ball_fraction: 1, "
                                    "chaff_ball_min: 3 mm, chaff_ball_max: 4 mm, total_mass: 0.5 g",
                          "1 s");
    HdemSim *sim = test_sim(yaml);
    g_free(yaml);
    gint32 deck = hdem_walls_find(&sim->walls, "separator");
    g_assert_cmpint(deck, >=, 0);
    /* still before settle_time */
    while (sim->run.time < settle - 0.5 * sim->run.dt) test_step(sim, 1);
    const HdemWall *b = hdem_walls_body(&sim->walls, deck);
    for (int k = 0; k < 3; k++) g_assert_cmpfloat(fabs(b->d[k]), <, 1e-15);
    while (sim->run.time < settle + quarter - 0.5 * sim->run.dt) test_step(sim, 1);
    double tau = sim->run.time - settle, D[3];
    if (reading) { /* thesis: velocity amplitude A (m/s) */
      D[0] = A / w * sin(w * tau);
      D[1] = D[0];
      D[2] = Av / w * (sin(w * tau + phi - G_PI / 2) - sin(phi - G_PI / 2));
    } else {
      D[0] = A * sin(w * tau);
      D[1] = A * (sin(w * tau - G_PI / 2) + 1);
      D[2] = Av * (sin(w * tau + phi - G_PI / 2) - sin(phi - G_PI / 2));
    }
    b = hdem_walls_body(&sim->walls, deck);
    double err = 0;
    for (int k = 0; k < 3; k++) err = MAX(err, fabs(b->d[k] - D[k]));
    g_test_message("%s motion after a quarter period (tau = %.6g s): deck at (%.6g, %.6g, %.6g) "
                   "mm, commanded (%.6g, %.6g, %.6g) mm, error %.2e m",
                   reading ? "thesis" : "gyratory", tau, 1e3 * b->d[0], 1e3 * b->d[1],
                   1e3 * b->d[2], 1e3 * D[0], 1e3 * D[1], 1e3 * D[2], err);
    g_assert_cmpfloat(err, <, 1e-9);
    if (!reading) {
      /* at tau = T / 4 exactly: x = y = A and z = Av (sin phi + cos phi) */
      double dt_off = fabs(tau - quarter) * A * w;
      g_assert_cmpfloat(fabs(b->d[0] - A), <, 1e-9 + dt_off);
      g_assert_cmpfloat(fabs(b->d[1] - A), <, 1e-9 + dt_off);
      g_assert_cmpfloat(fabs(b->d[2] - Av * (sin(phi) + cos(phi))), <, 1e-9 + 2 * dt_off);
    }
    hdem_sim_free(sim);
  }
}

static double
sep_quantity(HdemSim *sim, const char *name)
{
  const HdemQuantity *q = hdem_quantity_find(&sim->measures, name);
  g_assert_nonnull(q);
  double v[3];
  g_assert_cmpint(q->fn(q->data, sim, -1, v), ==, HDEM_OK);
  return v[0];
}

/* Chaff balls (3-4 mm) and 60 mm fibres lying flat, dropped on the screen:
 * while it is still (0.12 s) no fibre passes and chaff does; after 0.15 s
 * of gyratory vibration most chaff has passed, passed + retained = feed. */
static void
test_screening(void)
{
  const double settle = 0.12, run = 0.27;
  char *yaml = sep_yaml("motion: gyratory, amplitude_vertical: 2 mm, settle_time: 0.12 s, "
                        "fractions: {fibre_A: 0.5, fibre_chaff: 0.5}, chaff_ball_fraction: 1, "
                        "chaff_ball_min: 3 mm, chaff_ball_max: 4 mm, total_mass: 3 g, "
                        "feed_orientation: flat, feed_radius: 70 mm, feed_height: 30 mm, "
                        "feed_gap: 2 mm, report_times: [0.1 s, 0.15 s]",
                        "0.27 s");
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  /* the feed */
  double feed = 0;
  for (gint64 i = 0; i < sim->balls.n; i++) feed += sim->balls.mass[i];
  gint64 n0 = sim->balls.n;
  while (sim->run.time < settle - 0.5 * sim->run.dt) test_step(sim, 1);
  double still_fibre = sep_quantity(sim, "mass_passed.fibre_A");
  double still_chaff = sep_quantity(sim, "mass_passed.fibre_chaff");
  double still_screen = sep_quantity(sim, "mass_on_screen");
  while (sim->run.time < run - 0.5 * sim->run.dt) test_step(sim, 1);
  sep_summarize(sim);
  double F = sep_result(sim, "feed_mass"), passed = sep_result(sim, "mass_passed");
  double retained = sep_result(sim, "mass_retained");
  double chaff = sep_result(sim, "passed_fraction.fibre_chaff");
  double fib = sep_result(sim, "passed_fraction.fibre_A");
  double removed = sep_result(sim, "mass_removed"), at1 = sep_result(sim, "passed_fraction.1");
  g_test_message("screening: %" G_GINT64_FORMAT " balls at the start, %" G_GINT64_FORMAT
                 " now; feed %.6g g (balls %.6g g): %.0f fibres, %.0f chaff balls; still screen "
                 "at %.2f s: fibre A passed %.3g g, chaff passed %.3g g, on the screen %.4g g; "
                 "after vibrating: passed %.6g g (removed by the outlet %.6g g), retained %.6g "
                 "g, balance %.2e; chaff passed %.3f, fibre A passed %.3f; all passed %.3f at "
                 "0.1 s of vibration; eta = %.3f",
                 n0, sim->balls.n, 1e3 * F, 1e3 * feed, sep_result(sim, "pieces.fibre_A"),
                 sep_result(sim, "pieces.fibre_chaff_ball"), settle, 1e3 * still_fibre,
                 1e3 * still_chaff, 1e3 * still_screen, 1e3 * passed, 1e3 * removed, 1e3 * retained,
                 sep_result(sim, "mass_balance_error"), chaff, fib, at1,
                 sep_result(sim, "efficiency"));
  g_assert_cmpfloat(rel(F, feed), <, 1e-12);
  g_assert_cmpfloat(sep_result(sim, "pieces.fibre_A"), >=, 5);
  g_assert_cmpfloat(sep_result(sim, "pieces.fibre_chaff_ball"), >=, 20);
  /* still screen: flat fibres stay, chaff falls through */
  g_assert_cmpfloat(still_fibre, ==, 0);
  g_assert_cmpfloat(still_chaff, >, 0);
  /* vibrating: chaff passes, the balance closes */
  g_assert_cmpfloat(passed, >, 0);
  g_assert_cmpfloat(fabs(passed + retained - F), <, 1e-9 * F);
  g_assert_cmpfloat(chaff, >, 0.8);
  g_assert_cmpfloat(fib, <, 0.15); /* at most one of the 8 fibres */
  g_assert_cmpfloat(at1, >, 0);
  g_assert_cmpfloat(at1, <=, passed / F + 1e-12);
  /* a report time at the end of the run is taken there (the last step reaches it to
   * within half a step) */
  g_assert_cmpfloat(rel(sep_result(sim, "passed_fraction.2"), passed / F), <, 1e-12);
  /* what had passed when the deck started: the machine's own reading at settle_time
   * is the one taken here (same step, or one step apart: at most one chaff ball) */
  double start = sep_result(sim, "start_passed_fraction");
  double start_chaff = sep_result(sim, "start_passed_fraction.fibre_chaff");
  double feed_chaff = sep_result(sim, "feed_mass.fibre_chaff");
  double ball_max = SEP_RHO * 4.0 / 3.0 * G_PI * pow(2e-3, 3);
  g_test_message("start of vibration: passed %.4f of the feed (chaff %.4f of its feed, fibre A "
                 "%.4f), read here %.4g g of chaff",
                 start, start_chaff, sep_result(sim, "start_passed_fraction.fibre_A"),
                 1e3 * still_chaff);
  g_assert_cmpfloat(sep_result(sim, "start_passed_fraction.fibre_A"), ==, 0);
  g_assert_cmpfloat(start_chaff, >, 0);
  g_assert_cmpfloat(fabs(start_chaff * feed_chaff - still_chaff), <=, ball_max);
  g_assert_cmpfloat(rel(start * F, start_chaff * feed_chaff), <, 1e-12);
  g_assert_cmpfloat(start, <=, at1 + 1e-12);
  /* the per-class shares at the report time add up to the total then */
  double sum1 = 0;
  static const char *const cls[] = {"fibre_A", "fibre_chaff"};
  for (int c = 0; c < 2; c++) {
    char share[64], fed[64];
    snprintf(share, sizeof share, "passed_fraction.1.%s", cls[c]);
    snprintf(fed, sizeof fed, "feed_mass.%s", cls[c]);
    sum1 += sep_result(sim, share) * sep_result(sim, fed);
  }
  g_assert_cmpfloat(rel(sum1, at1 * F), <, 1e-12);
  /* eta = passed / chaff */
  g_assert_cmpfloat(rel(sep_result(sim, "efficiency"), passed / sep_result(sim, "chaff_mass")), <,
                    1e-12);
  g_assert_cmpfloat(rel(sep_result(sim, "chaff_mass"), 0.5 * F), <, 0.15);
  if (sim->host->outlet_add) {
    /* the outlet removed what fell past it */
    g_assert_cmpfloat(removed, >, 0.5 * passed);
    g_assert_cmpint(sim->balls.n, <, n0);
  }
  hdem_sim_free(sim);
}

/* Balls larger than the opening (22-26 mm on a 20 mm opening) stay on the
 * vibrating screen: nothing passes, everything is retained. */
static void
test_oversize(void)
{
  char *yaml = sep_yaml("motion: gyratory, amplitude_vertical: 2 mm, settle_time: 50 ms, "
                        "fractions: {core_chaff: 1}, chaff_ball_fraction: 1, "
                        "chaff_ball_min: 22 mm, chaff_ball_max: 26 mm, total_mass: 50 g, "
                        "feed_radius: 85 mm, feed_height: 30 mm, feed_gap: 2 mm",
                        "0.2 s");
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  gint64 n0 = sim->balls.n;
  test_step(sim, (gint64)ceil(0.2 / sim->run.dt));
  sep_summarize(sim);
  double F = sep_result(sim, "feed_mass"), passed = sep_result(sim, "mass_passed");
  double retained = sep_result(sim, "mass_retained");
  g_test_message("oversize: %" G_GINT64_FORMAT " balls of 22-26 mm, feed %.4g g, after %.3g s "
                 "passed %.3g g, retained %.4g g, on the screen %" G_GINT64_FORMAT " balls",
                 n0, 1e3 * F, sim->run.time, 1e3 * passed, 1e3 * retained, sim->balls.n);
  g_assert_cmpint(n0, >=, 3);
  g_assert_cmpfloat(passed, ==, 0);
  g_assert_cmpfloat(rel(retained, F), <, 1e-12);
  g_assert_cmpint(sim->balls.n, ==, n0);
  /* they bounce on the wires (screen at 80 mm), inside the body (rim at 120 mm) */
  for (gint64 i = 0; i < sim->balls.n; i++) {
    g_assert_cmpfloat(sim->balls.x[i][2], >, 0.08);
    g_assert_cmpfloat(sim->balls.x[i][2], <, 0.12);
  }
  hdem_sim_free(sim);
}

/* feed: pile: the pieces are made inside a cylinder of feed_radius about the
 * axis, starting feed_gap above the wires, as tall as makes the feed's solid
 * volume pile_solid_fraction of it; long pieces in a pile lower than the
 * opening allows them to stand in cannot fall through the still screen while
 * the pile settles, so nothing has passed when the deck starts, and the pile
 * is still on the screen then. */
static void
test_pile(void)
{
  const double R = 35e-3, phi = 0.03, gap = 1e-3, settle = 0.1;
  char *yaml =
      sep_yaml("motion: gyratory, amplitude_vertical: 2 mm, settle_time: 0.1 s, "
               "fractions: {fibre_A: 0.7, core_B: 0.3}, total_mass: 6 g, feed: pile, "
               "feed_radius: 35 mm, pile_solid_fraction: 0.03, feed_gap: 1 mm, core_as: clump, "
               "report_times: [0.02 s]",
               "0.125 s");
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  const double z_screen = 0.08, base = z_screen + 0.5e-3 + gap;
  double feed = 0, solid = 0, rmax = 0, zmax = 0, zmin = INFINITY, lowest = INFINITY;
  for (gint64 i = 0; i < sim->balls.n; i++) {
    const double *x = sim->balls.x[i], r = sim->balls.radius[i];
    feed += sim->balls.mass[i];
    solid += sim->balls.mass[i] / SEP_RHO;
    rmax = MAX(rmax, hypot(x[0], x[1]) + r);
    zmin = MIN(zmin, x[2] - r);
    zmax = MAX(zmax, x[2] + r);
  }
  gint64 n0 = sim->balls.n;
  test_step(sim, 1);
  sep_summarize(sim);
  double h = sep_result(sim, "feed_region_height");
  g_test_message("pile: %" G_GINT64_FORMAT " balls, %.0f fibres A and %.0f cores B, feed %.4g g, "
                 "solid %.4g cm^3; region radius %.4g mm, height %.4g mm (expected %.4g); the "
                 "balls reach %.4g mm from the axis, %.4g to %.4g mm above the wires' top",
                 n0, sep_result(sim, "pieces.fibre_A"), sep_result(sim, "pieces.core_B"),
                 1e3 * feed, 1e6 * solid, 1e3 * sep_result(sim, "feed_region_radius"), 1e3 * h,
                 1e3 * solid / (phi * G_PI * R * R), 1e3 * rmax, 1e3 * (zmin - base + gap),
                 1e3 * (zmax - base + gap));
  g_assert_cmpfloat(sep_result(sim, "pieces.fibre_A"), >=, 10);
  g_assert_cmpfloat(sep_result(sim, "pieces.core_B"), >=, 1);
  g_assert_cmpfloat(rel(sep_result(sim, "feed_region_radius"), R), <, 1e-12);
  g_assert_cmpfloat(rel(h, solid / (phi * G_PI * R * R)), <, 1e-9);
  /* every ball inside the pile region above the screen's centre */
  g_assert_cmpfloat(rmax, <=, R * (1 + 1e-12));
  g_assert_cmpfloat(zmin, >=, base - 1e-12);
  g_assert_cmpfloat(zmax, <=, base + h + 1e-12);
  /* lower than the 60 mm fibres' reach through a 20 mm opening: none can stand up */
  g_assert_cmpfloat(h, <, 0.06 * sin(G_PI / 3));
  while (sim->run.time < settle - 0.5 * sim->run.dt) test_step(sim, 1);
  double top = 0;
  for (gint64 i = 0; i < sim->balls.n; i++) {
    lowest = MIN(lowest, sim->balls.x[i][2] - z_screen);
    top = MAX(top, sim->balls.x[i][2] + sim->balls.radius[i] - base);
  }
  while (sim->run.time < settle + 0.02 - 0.5 * sim->run.dt) test_step(sim, 1);
  sep_summarize(sim);
  double F = sep_result(sim, "feed_mass");
  g_test_message("pile settled on the still screen: passed %.4g when the deck started, %.4g "
                 "after 20 ms of vibration, on the screen %.4g g of %.4g g; when the deck "
                 "started the pile was %.4g mm tall and its lowest ball centre %.4g mm from the "
                 "screen plane (pieces hang into the openings)",
                 sep_result(sim, "start_passed_fraction"), sep_result(sim, "passed_fraction.1"),
                 1e3 * sep_result(sim, "mass_retained"), 1e3 * F, 1e3 * top, 1e3 * lowest);
  g_assert_cmpfloat(rel(F, feed), <, 1e-12);
  g_assert_cmpfloat(sep_result(sim, "start_passed_fraction"), ==, 0);
  g_assert_cmpfloat(sep_result(sim, "start_passed_fraction.fibre_A"), ==, 0);
  g_assert_cmpfloat(sep_result(sim, "start_passed_fraction.core_B"), ==, 0);
  g_assert_cmpfloat(rel(sep_result(sim, "mass_retained"), F), <, 1e-12);
  g_assert_cmpint(sim->balls.n, ==, n0);
  /* it settled: lower than it was made */
  g_assert_cmpfloat(top, <, zmax - base);
  hdem_sim_free(sim);
}

/* Thesis Mixture 1 at 20 g builds: six classes plus chaff balls, mass
 * fractions near Table 6.5, bonded cores and rigid fibres. */
static void
test_mixture(void)
{
  char *yaml = sep_yaml("mixture: 1, total_mass: 100 g, mass_scale: 0.2, chaff_ball_min: 2 mm, "
                        "chaff_ball_max: 3 mm, feed_radius: 90 mm, feed_height: 40 mm, "
                        "core_as: cluster, core_bond: core",
                        "0.01 s");
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  test_step(sim, 10);
  sep_summarize(sim);
  static const char *const names[] = {"fibre_A", "fibre_B", "fibre_chaff",
                                      "core_A",  "core_B",  "core_chaff"};
  static const double m1[] = {0.48, 0.11, 0.13, 0.04, 0.11, 0.13};
  double F = sep_result(sim, "feed_mass");
  GString *s = g_string_new(NULL);
  for (int g = 0; g < 6; g++) {
    char name[64];
    snprintf(name, sizeof name, "feed_mass.%s", names[g]);
    double f = sep_result(sim, name) / F;
    g_string_append_printf(s, " %s %.3f (%.2f)", names[g], f, m1[g]);
  }
  g_test_message("mixture 1 at 20 g: feed %.4g g, %" G_GINT64_FORMAT " balls; fractions "
                 "(thesis):%s",
                 1e3 * F, sim->balls.n, s->str);
  g_string_free(s, TRUE);
  for (int g = 0; g < 6; g++) {
    char name[64];
    snprintf(name, sizeof name, "feed_mass.%s", names[g]);
    double f = sep_result(sim, name) / F;
    g_assert_cmpfloat(f, >, 0);
    /* whole pieces: one Core A (1.4 g) is 7 % of 20 g, so a loose bound */
    g_assert_cmpfloat(fabs(f - m1[g]), <, 0.04);
  }
  g_assert_cmpfloat(rel(F, 20e-3), <, 0.1);
  /* cores are bonded clusters, fibres clumps */
  g_assert_cmpint(sim->bonds.n, >, 0);
  g_assert_cmpint(sim->clumps.n, >, 0);
  hdem_sim_free(sim);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/separator/motion", test_motion);
  g_test_add_func("/separator/screening", test_screening);
  g_test_add_func("/separator/oversize", test_oversize);
  g_test_add_func("/separator/pile", test_pile);
  g_test_add_func("/separator/mixture", test_mixture);
  return g_test_run();
}
