/* test-lab.c — the laboratory machines of thesis chapters 4 and 5: the
 * single-fibre tensile tester against the elastic-string solution, and the
 * stem compression platen's first peak against the bond strength and its stem
 * rolled about its axis. */
#include <string.h>

#include "io/sampler.h"
#include "testutil.h"

/* Runs a simulation as `hempdem run` does, without writing files: steps
 * until the machine says it is done, sampling the histories every `every`
 * steps, then lets the machine summarize. Fails after max_steps. */
static void
lab_run(HdemSim *sim, gint64 max_steps, gint64 every)
{
  GError *e = NULL;
  const HdemMachineClass *mc = sim->machine_cls;
  g_assert_true(hdem_histories_sample(sim, &e));
  g_assert_no_error(e);
  while (!sim->run.stop_requested && !mc->finished(sim->machine, sim)) {
    g_assert_cmpint(sim->run.step, <, max_steps);
    test_step(sim, 1);
    if (sim->run.step % every == 0) {
      g_assert_true(hdem_histories_sample(sim, &e));
      g_assert_no_error(e);
    }
  }
  g_assert_cmpint(mc->summarize(sim->machine, sim), ==, HDEM_OK);
}

/* A scalar result of the machine, NAN when it was not reported. */
static double
lab_result(const HdemSim *sim, const char *name)
{
  for (guint k = 0; k < sim->measures.results->len; k++) {
    const HdemResult *r = &g_array_index(sim->measures.results, HdemResult, k);
    if (strcmp(r->name, name) == 0) return r->value;
  }
  return NAN;
}

static const HdemHistory *
lab_history(const HdemSim *sim, const char *name)
{
  for (guint k = 0; k < sim->measures.histories->len; k++) {
    const HdemHistory *h = g_ptr_array_index(sim->measures.histories, k);
    if (strcmp(h->name, name) == 0) return h;
  }
  g_assert_not_reached();
  return NULL;
}

/* ---------------- tensile tester ---------------- */

#define T_KN     1e13   /* bond kn_bar = ks_bar (Pa/m) */
#define T_SIGMA  100e6  /* bond sigma_c = tau_c (Pa) */
#define T_TARGET 50e6   /* target_stress: half the strength (Pa) */
#define T_L      6e-3   /* fibre length (m): not a thesis length */
#define T_D      0.5e-3 /* fibre diameter (m): not a thesis diameter */

/* A slowly pulled fibre is an elastic string of n - 1 bonds of stiffness
 * kn_bar A: it stretches by (n - 1) sigma_c / kn_bar when the force reaches
 * sigma_c A, and its stress rises linearly with slope kn_bar / (n - 1). */
static void
test_tensile(void)
{
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {fibre: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}}\n"
      "contacts: [{between: [fibre, fibre], model: linear}]\n"
      "bonds: {b: {model: parallel_bond, params: {kn: %g, ks: %g, tensile_strength: %g,\n"
      "        shear_strength: %g}}}\n"
      "solver: {damping: {local: 0.7}, duration: 1 s, sort_every: 1}\n"
      "machine: {plugin: tensile_tester, params: {length: %g, diameter: %g, material: fibre,\n"
      "          bond: b, pull_velocity: 0.05 m/s, target_stress: %g}}\n",
      T_KN, T_KN, T_SIGMA, T_SIGMA, T_L, T_D, T_TARGET);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  gint64 n = (gint64)floor(T_L / T_D + 1e-9) + 1;
  g_assert_cmpint(sim->balls.n, ==, n);
  g_assert_cmpint(sim->bonds.n, ==, n - 1);
  lab_run(sim, 2000000, 10);

  double A = G_PI * T_D * T_D / 4;
  double ext = lab_result(sim, "extension_at_max"), ext_theory = (n - 1) * T_SIGMA / T_KN;
  double smax = lab_result(sim, "max_stress");
  double target = lab_result(sim, "elongation_at_target"),
         target_theory = (n - 1) * T_TARGET / T_KN;
  double k_bond = lab_result(sim, "bond_stiffness"), qs = lab_result(sim, "quasi_static_ratio");
  double t_fail = lab_result(sim, "failure_time"), bond = lab_result(sim, "failure_bond");
  g_test_message("tensile: %" G_GINT64_FORMAT " balls; extension at failure %.6g m, (n-1) "
                 "sigma_c/kn_bar = %.6g (%.2e); max stress %.6g Pa (%.2e); elongation at "
                 "target %.6g m, theory %.6g (%.2e); bond stiffness %.6g N/m, kn_bar A = %.6g "
                 "(%.2e); quasi-static ratio %.3g; first break at bond %g, t = %.4g s",
                 n, ext, ext_theory, rel(ext, ext_theory), smax, rel(smax, T_SIGMA), target,
                 target_theory, rel(target, target_theory), k_bond, T_KN * A, rel(k_bond, T_KN * A),
                 qs, bond, t_fail);
  g_assert_cmpfloat(rel(ext, ext_theory), <, 0.02);
  g_assert_cmpfloat(rel(smax, T_SIGMA), <, 0.01);
  g_assert_cmpfloat(lab_result(sim, "target_reached"), ==, 1.0);
  g_assert_cmpfloat(rel(target, target_theory), <, 0.02);
  g_assert_cmpfloat(rel(k_bond, T_KN * A), <, 0.01);
  g_assert_cmpfloat(qs, <, 1e-3);
  g_assert_cmpfloat(lab_result(sim, "broken_bonds"), >=, 1);
  g_assert_cmpfloat(bond, >=, 0);
  g_assert_cmpfloat(bond, <=, n - 2);
  g_assert_true(sim->run.stop_requested);

  /* the recorded stress history against the recorded extension, before the break */
  const HdemHistory *hs = lab_history(sim, "stress"), *he = lab_history(sim, "extension");
  g_assert_cmpuint(hs->v->len, ==, he->v->len);
  double s = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (guint k = 0; k < hs->v->len; k++) {
    double t = g_array_index(hs->t, double, k), y = g_array_index(hs->v, double, k);
    double x = g_array_index(he->v, double, k);
    if (t >= t_fail || y < 0.05 * smax || y > 0.95 * smax) continue;
    s += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  double slope = (s * sxy - sx * sy) / (s * sxx - sx * sx), icept = (sy - slope * sx) / s;
  double worst = 0, slope_theory = T_KN / (n - 1);
  for (guint k = 0; k < hs->v->len; k++) {
    double t = g_array_index(hs->t, double, k), y = g_array_index(hs->v, double, k);
    double x = g_array_index(he->v, double, k);
    if (t >= t_fail || y < 0.05 * smax || y > 0.95 * smax) continue;
    worst = MAX(worst, fabs(y - (icept + slope * x)));
  }
  g_test_message("stress history: %g samples, slope %.6g Pa/m, kn_bar/(n-1) = %.6g (%.2e); "
                 "largest departure from the line %.2e of the max stress",
                 s, slope, slope_theory, rel(slope, slope_theory), worst / smax);
  g_assert_cmpfloat(s, >, 100);
  g_assert_cmpfloat(rel(slope, slope_theory), <, 0.01);
  g_assert_cmpfloat(worst / smax, <, 0.005);
  hdem_sim_free(sim);
}

/* ---------------- compression platen ---------------- */

/* One rod-on-stem compression (a 10 mm x 4 mm stem, 10 mm long: shorter than
 * the thesis's 25 mm to keep the test quick) at bond strength `sigma_c`,
 * continued to 4 mm of travel. Fills the first peak and the fragments. */
static void
compress(double sigma_c, double *peak, double *fragments)
{
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {core: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0},\n"
      "            steel: {friction: 1.0}}\n"
      "contacts: [{between: [core, core], model: linear}, {between: [core, steel], model: "
      "linear}]\n"
      "bonds: {stem: {model: parallel_bond, params: {kn: 2.5e9, ks: 2.5e9, tensile_strength: "
      "%g,\n"
      "        shear_strength: %g}}}\n"
      "solver: {damping: {local: 0.7}, gravity: [0, 0, -9.81], duration: 1 s}\n"
      "machine: {plugin: compression_platen, params: {outer_diameter: 10 mm, wall_thickness: "
      "4 mm,\n"
      "          length: 10 mm, material: core, bond: stem, base_material: steel,\n"
      "          velocity: 0.1 m/s, max_displacement: 4 mm, stop_after_peak: false}}\n",
      sigma_c, sigma_c);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  g_assert_cmpint(sim->balls.n, ==, 6 * 18); /* 6 rings of 12 + 6 */
  lab_run(sim, 200000, 20);
  *peak = lab_result(sim, "first_peak_force");
  *fragments = lab_result(sim, "fragments");
  double at = lab_result(sim, "displacement_at_peak"), fmax = lab_result(sim, "max_force");
  double broken = lab_result(sim, "broken_bonds");
  g_test_message("compression at sigma_c = %.3g Pa: first peak %.5g N at %.4g mm, max force "
                 "%.5g N, %g bonds broken, %g fragments at 4 mm",
                 sigma_c, *peak, 1e3 * at, fmax, broken, *fragments);
  g_assert_false(isnan(*peak));
  g_assert_cmpfloat(*peak, >, 0);
  g_assert_cmpfloat(*peak, <=, fmax);
  g_assert_cmpfloat(at, <, 4e-3);
  g_assert_cmpfloat(broken, >, 0);
  g_assert_cmpfloat(lab_result(sim, "displacement_at_max"), <=, 4e-3 + 1e-6);
  hdem_sim_free(sim);
}

/* The first peak rises with the bond strength; the crushed stem is in pieces. */
static void
test_compression(void)
{
  const double strength[3] = {0.5e6, 1.0e6, 1.5e6};
  double peak[3], fragments[3];
  for (int k = 0; k < 3; k++) compress(strength[k], &peak[k], &fragments[k]);
  for (int k = 0; k < 3; k++) g_assert_cmpfloat(fragments[k], >, 1);
  g_assert_cmpfloat(peak[0], <, peak[1]);
  g_assert_cmpfloat(peak[1], <, peak[2]);
}

/* A compression test stem rolled by `roll_deg` about its axis (a 10 mm x 4 mm stem,
 * 10 mm long: 6 rings at x = +-1, +-3, +-5 mm; bond strength 1 MPa). */
static HdemSim *
roll_sim(double roll_deg)
{
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {core: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0},\n"
      "            steel: {friction: 1.0}}\n"
      "contacts: [{between: [core, core], model: linear}, {between: [core, steel], model: "
      "linear}]\n"
      "bonds: {stem: {model: parallel_bond, params: {kn: 2.5e9, ks: 2.5e9, tensile_strength: "
      "1e6,\n"
      "        shear_strength: 1e6}}}\n"
      "solver: {damping: {local: 0.7}, gravity: [0, 0, -9.81], duration: 1 s}\n"
      "machine: {plugin: compression_platen, params: {outer_diameter: 10 mm, wall_thickness: "
      "4 mm,\n"
      "          length: 10 mm, material: core, bond: stem, base_material: steel,\n"
      "          velocity: 0.1 m/s, max_displacement: 4 mm, roll: %g deg}}\n",
      roll_deg);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  return sim;
}

static const HdemPrimitive *
roll_prim(HdemSim *sim, const char *wall)
{
  gint32 b = hdem_walls_find(&sim->walls, wall);
  g_assert_cmpint(b, >=, 0);
  return &g_array_index(sim->walls.prims, HdemPrimitive,
                        hdem_walls_body(&sim->walls, b)->first_prim);
}

/* Balls overlapping the base plane and the rod (a cylinder along y) now. */
static void
roll_touching(HdemSim *sim, gint64 *base, gint64 *rod)
{
  const HdemPrimitive *pl = roll_prim(sim, "base"), *cy = roll_prim(sim, "indenter");
  const HdemBalls *B = &sim->balls;
  *base = *rod = 0;
  for (gint64 i = 0; i < B->n; i++) {
    if (B->x[i][2] - B->radius[i] < pl->p[2]) ++*base;
    if (hypot(B->x[i][0] - cy->p[0], B->x[i][2] - cy->p[2]) < cy->a + B->radius[i]) ++*rod;
  }
}

/* The roll turns the stem about its axis: at 0 one column of the 12-ball outer ring lies
 * on the base and one meets the rod; at 15 deg (half the 30 deg pitch) two of each. The
 * base passes through the bottom of the lowest balls and the rod starts `gap` (0.05 mm)
 * above the highest, whatever the roll. Rolled 15 deg and pressed to its first bond break,
 * the stem reports the indenter force and the balls touching the base and the rod of
 * exactly the step in which the first bond broke. */
static void
test_compression_roll(void)
{
  const double rolls[2] = {0.0, 15.0};
  const gint64 base_expect[2] = {6, 12}, rod_expect[2] = {2, 4};
  for (int k = 0; k < 2; k++) {
    HdemSim *sim = roll_sim(rolls[k]);
    const HdemBalls *B = &sim->balls;
    g_assert_cmpint(B->n, ==, 6 * 18);
    /* the rotation: the stem's axis stays at y = 0, every outer ball sits at roll + 30 j deg */
    double zc = 0, lo = HUGE_VAL, hi = -HUGE_VAL;
    for (gint64 i = 0; i < B->n; i++) zc += B->x[i][2] / (double)B->n;
    gint64 outer = 0;
    for (gint64 i = 0; i < B->n; i++) {
      double y = B->x[i][1], z = B->x[i][2] - zc;
      lo = MIN(lo, B->x[i][2] - B->radius[i]);
      hi = MAX(hi, B->x[i][2] + B->radius[i]);
      if (hypot(y, z) < 3.5e-3) continue;
      double a = atan2(z, y) * 180 / G_PI - rolls[k];
      g_assert_cmpfloat(fabs(a / 30 - round(a / 30)), <, 1e-9);
      outer++;
    }
    g_assert_cmpint(outer, ==, 6 * 12);
    gint64 base_geo = 0, rod_geo = 0;
    const HdemPrimitive *pl = roll_prim(sim, "base"), *cy = roll_prim(sim, "indenter");
    g_assert_cmpfloat(fabs(pl->p[2] - lo), <, 1e-12);
    g_assert_cmpfloat(fabs(cy->p[2] - cy->a - (hi + 0.05e-3)), <, 1e-12);
    double c_min = HUGE_VAL;
    for (gint64 i = 0; i < B->n; i++)
      c_min = MIN(c_min, hypot(B->x[i][0], cy->p[2] - B->x[i][2]) - cy->a - B->radius[i]);
    for (gint64 i = 0; i < B->n; i++) {
      if (B->x[i][2] - B->radius[i] - lo < 1e-9) base_geo++;
      if (hypot(B->x[i][0], cy->p[2] - B->x[i][2]) - cy->a - B->radius[i] - c_min < 1e-9) rod_geo++;
    }
    g_assert_cmpint(base_geo, ==, base_expect[k]);
    g_assert_cmpint(rod_geo, ==, rod_expect[k]);
    if (k == 0) {
      g_assert_cmpint(sim->machine_cls->summarize(sim->machine, sim), ==, HDEM_OK);
      g_assert_cmpfloat(lab_result(sim, "base_balls_start"), ==, (double)base_expect[k]);
      g_assert_cmpfloat(lab_result(sim, "indenter_balls_start"), ==, (double)rod_expect[k]);
      g_assert_cmpfloat(lab_result(sim, "roll"), ==, 0.0);
      hdem_sim_free(sim);
      continue;
    }

    /* press to the first bond break, step by step */
    const HdemWall *ind = hdem_walls_body(&sim->walls, hdem_walls_find(&sim->walls, "indenter"));
    const HdemWall *base = hdem_walls_body(&sim->walls, hdem_walls_find(&sim->walls, "base"));
    double f_break = NAN;
    gint64 base_break = -1, rod_break = -1;
    while (!sim->run.stop_requested && !sim->machine_cls->finished(sim->machine, sim)) {
      g_assert_cmpint(sim->run.step, <, 100000);
      test_step(sim, 1);
      if (isnan(f_break) && sim->bonds.breaks->len > 0) {
        f_break = ind->force[2];
        roll_touching(sim, &base_break, &rod_break);
        g_assert_cmpint(base_break, ==, base->contacts);
        g_assert_cmpint(rod_break, ==, ind->contacts);
      }
    }
    g_assert_cmpint(sim->machine_cls->summarize(sim->machine, sim), ==, HDEM_OK);
    double fb = lab_result(sim, "first_break_force");
    g_test_message(
        "roll %g deg: %" G_GINT64_FORMAT " balls on the base and %" G_GINT64_FORMAT
        " nearest the rod at the start; first break at %.5g N (%.4g mm) with %" G_GINT64_FORMAT
        " balls on the base and %" G_GINT64_FORMAT " on the rod; "
        "first peak %.5g N",
        rolls[k], base_geo, rod_geo, fb, 1e3 * lab_result(sim, "first_break_displacement"),
        base_break, rod_break, lab_result(sim, "first_peak_force"));
    g_assert_cmpfloat(lab_result(sim, "base_balls_start"), ==, (double)base_expect[k]);
    g_assert_cmpfloat(lab_result(sim, "indenter_balls_start"), ==, (double)rod_expect[k]);
    g_assert_cmpfloat(rel(lab_result(sim, "roll"), 15 * G_PI / 180), <, 1e-12);
    g_assert_false(isnan(f_break));
    g_assert_cmpfloat(f_break, >, 0);
    g_assert_cmpfloat(fb, ==, f_break);
    g_assert_cmpfloat(lab_result(sim, "base_contacts_at_break"), ==, (double)base_break);
    g_assert_cmpfloat(lab_result(sim, "indenter_contacts_at_break"), ==, (double)rod_break);
    g_assert_cmpint(rod_break, >=, rod_expect[k]);
    g_assert_cmpfloat(fb, <=, lab_result(sim, "first_peak_force"));
    hdem_sim_free(sim);
  }
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/lab/tensile", test_tensile);
  g_test_add_func("/lab/compression", test_compression);
  g_test_add_func("/lab/compression_roll", test_compression_roll);
  return g_test_run();
}
