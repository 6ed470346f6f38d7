/* test-linear.c — the linear contact model against analytic results. */
#include <string.h>

#include "testutil.h"

#define RHO 1480.0
#define R   1e-3
#define KN  5e4

static double
ball_mass(double r)
{
  return RHO * 4.0 / 3.0 * G_PI * r * r * r;
}

/* Two equal balls meet head-on: contact lasts pi sqrt(m_r / K) and they leave
 * with the speed they came with. */
static void
test_normal_impact(void)
{
  double m = ball_mass(R), K = KN / 2, mstar = m / 2;
  double tc = G_PI * sqrt(mstar / K);
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {a: {density: %g, kn: %g, ks: %g, friction: 0.5}}\n"
      "contacts: [{between: [a, a], model: linear}]\n"
      "solver: {timestep: %.17g s, duration: 1 s}\n"
      "machine: {plugin: scene, params: {balls: [\n"
      "  {position: [-1.05 mm, 0, 0], radius: 1 mm, material: a, velocity: [0.5, 0, 0]},\n"
      "  {position: [1.05 mm, 0, 0], radius: 1 mm, material: a, velocity: [-0.5, 0, 0]}]}}\n",
      RHO, KN, KN, tc / 2000);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  /* overlap crossings found by linear interpolation between steps */
  double prev = 2 * R - (sim->balls.x[1][0] - sim->balls.x[0][0]), t_in = NAN, t_out = NAN;
  for (int s = 0; s < 20000 && isnan(t_out); s++) {
    double t0 = sim->run.time;
    test_step(sim, 1);
    double ov = 2 * R - (sim->balls.x[1][0] - sim->balls.x[0][0]);
    if (prev <= 0 && ov > 0) t_in = t0 + (sim->run.time - t0) * (-prev) / (ov - prev);
    if (prev > 0 && ov <= 0) t_out = t0 + (sim->run.time - t0) * prev / (prev - ov);
    prev = ov;
  }
  g_assert_false(isnan(t_in));
  g_assert_false(isnan(t_out));
  g_test_message("contact duration %.6g s, analytic %.6g s (%.2e); exit speeds %.7g, %.7g m/s",
                 t_out - t_in, tc, rel(t_out - t_in, tc), -sim->balls.v[0][0], sim->balls.v[1][0]);
  g_assert_cmpfloat(rel(t_out - t_in, tc), <, 0.01);
  g_assert_cmpfloat(rel(-sim->balls.v[0][0], 0.5), <, 1e-3);
  g_assert_cmpfloat(rel(sim->balls.v[1][0], 0.5), <, 1e-3);
  hdem_sim_free(sim);
}

/* A ball resting on a plane sinks by m g / K (K = ball and wall kn in
 * series); with a wall material without kn the wall is rigid. */
static void
test_rest_on_plane(void)
{
  const char *walls[] = {"{kn: 1e5 N/m, ks: 1e5 N/m, friction: 0.5}", "{friction: 0.5}"};
  const double K[] = {KN * 1e5 / (KN + 1e5), KN};
  for (int c = 0; c < 2; c++) {
    char *yaml = g_strdup_printf(
        "hempdem: 1\n"
        "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}, w: %s}\n"
        "contacts: [{between: [a, w], model: linear}]\n"
        "solver: {damping: {local: 0.7}, gravity: [0, 0, -9.81], duration: 1 s}\n"
        "machine: {plugin: scene, params: {\n"
        "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w}],\n"
        "  balls: [{position: [0, 0, 1.2 mm], radius: 1 mm, material: a}]}}\n",
        walls[c]);
    HdemSim *sim = test_sim(yaml);
    g_free(yaml);
    test_step(sim, 200000);
    double sink = R - sim->balls.x[0][2];
    double expect = ball_mass(R) * 9.81 / K[c];
    g_test_message("case %d: sink %.6g m, m g / K = %.6g m (%.2e)", c, sink, expect,
                   rel(sink, expect));
    g_assert_cmpfloat(rel(sink, expect), <, 1e-4);
    g_assert_cmpfloat(fabs(sim->balls.v[0][2]), <, 1e-6);
    hdem_sim_free(sim);
  }
}

/* A ball thrown along a plane without spin slides with deceleration mu g
 * until it rolls, then rolls on at 5/7 of its initial speed. */
static void
test_sliding(void)
{
  double mu = 0.4, v0 = 0.2;
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: %g},\n"
      "            w: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}}\n"
      "contacts: [{between: [a, w], model: linear, params: {damping_normal: 0.3}}]\n"
      "solver: {gravity: [0, 0, -9.81], duration: 1 s, timestep: 2e-7 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w}],\n"
      "  balls: [{position: [0, 0, 0.99961 mm], radius: 1 mm, material: a}]}}\n",
      mu);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  test_step(sim, 50000); /* settle on the plane (normal dashpot) */
  sim->balls.v[0][0] = v0;
  double t0 = sim->run.time;
  double t_slip = 2 * v0 / (7 * mu * 9.81); /* slip ends: rolling begins */
  while (sim->run.time - t0 < 0.5 * t_slip) test_step(sim, 1);
  double decel = (v0 - sim->balls.v[0][0]) / (sim->run.time - t0);
  g_test_message("slip deceleration %.6g m/s^2, mu g = %.6g (%.2e)", decel, mu * 9.81,
                 rel(decel, mu * 9.81));
  g_assert_cmpfloat(rel(decel, mu * 9.81), <, 0.01);
  while (sim->run.time - t0 < 3 * t_slip) test_step(sim, 1);
  g_test_message("rolling speed %.6g m/s, 5/7 v0 = %.6g (%.2e)", sim->balls.v[0][0], 5.0 / 7.0 * v0,
                 rel(sim->balls.v[0][0], 5.0 / 7.0 * v0));
  g_assert_cmpfloat(rel(sim->balls.v[0][0], 5.0 / 7.0 * v0), <, 0.01);
  /* rolling without slip: v = w R */
  g_assert_cmpfloat(rel(sim->balls.w[0][1] * R, sim->balls.v[0][0]), <, 0.01);
  hdem_sim_free(sim);
}

/* Without shear springs (ks = 0 on both sides) a contact carries no shear
 * force whatever the friction: a ball set sliding on a plane keeps its
 * speed and does not spin, and the contact's energies stay finite. */
static void
test_no_shear_spring(void)
{
  HdemSim *sim =
      test_sim("hempdem: 1\n"
               "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 0 N/m, friction: 0.4},\n"
               "            w: {kn: 5e4 N/m, ks: 0 N/m, friction: 1.0}}\n"
               "contacts: [{between: [a, w], model: linear, params: {damping_normal: 0.3}}]\n"
               "solver: {gravity: [0, 0, -9.81], duration: 1 s, timestep: 2e-7 s}\n"
               "machine: {plugin: scene, params: {\n"
               "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w}],\n"
               "  balls: [{position: [0, 0, 0.99961 mm], radius: 1 mm, material: a}]}}\n");
  sim->measures.want_energy = TRUE;
  test_step(sim, 20000); /* settle on the plane */
  sim->balls.v[0][0] = 0.2;
  test_step(sim, 20000); /* 4 ms: with a shear spring, mu g slows it by 0.016 m/s */
  g_assert_cmpint(sim->stats.contacts, ==, 1);
  g_assert_cmpfloat(fabs(sim->balls.v[0][0] - 0.2), <, 1e-9);
  g_assert_cmpfloat(fabs(sim->balls.w[0][1]), <, 1e-9);
  g_assert_true(isfinite(sim->energy.strain) && sim->energy.strain > 0.0); /* the normal spring */
  g_assert_true(isfinite(sim->energy.contact_dissipation));
  hdem_sim_free(sim);
}

/* Frictionless, undamped balls bouncing in a box under gravity: kinetic +
 * strain + potential energy is conserved within 0.1 % over 10^4 steps. With
 * friction, the books still balance once slip dissipation is counted, and
 * with rolling resistance (cdt, epsd: mu_r 0.3) once its dissipation and the
 * rolling springs' energy are. */
static void
test_energy(void)
{
  const char *frictions[] = {"0.0", "0.5", "0.5", "0.5"};
  const char *rollings[] = {"none", "none", "cdt", "epsd"};
  double lost[4] = {0};
  for (int c = 0; c < 4; c++) {
    char *yaml = g_strdup_printf(
        "hempdem: 1\n"
        "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: %s%s},\n"
        "            w: {kn: 5e4 N/m, ks: 5e4 N/m, friction: %s}}\n"
        "contacts: [{between: [a, a], model: linear, params: {rolling: %s}},\n"
        "           {between: [a, w], model: linear, params: {rolling: %s}}]\n"
        "solver: {gravity: [0, 0, -9.81], duration: 1 s, safety: 0.05}\n"
        "machine: {plugin: scene, params: {\n"
        "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w},\n"
        "          {type: plane, point: [-5 mm, 0, 0], normal: [1, 0, 0], material: w},\n"
        "          {type: plane, point: [5 mm, 0, 0], normal: [-1, 0, 0], material: w},\n"
        "          {type: plane, point: [0, -5 mm, 0], normal: [0, 1, 0], material: w},\n"
        "          {type: plane, point: [0, 5 mm, 0], normal: [0, -1, 0], material: w}],\n"
        "  generate: [{region: {type: box, lo: [-5 mm, -5 mm, 0], hi: [5 mm, 5 mm, 10 mm]},\n"
        "              count: 60, radius: 0.8 mm, material: a, velocity: [0.3, -0.2, -0.1]}]}}\n",
        frictions[c], c >= 2 ? ", rolling_friction: 0.3" : "", frictions[c], rollings[c],
        rollings[c]);
    HdemSim *sim = test_sim(yaml);
    g_free(yaml);
    sim->measures.want_energy = TRUE;
    GError *e = NULL;
    g_assert_true(hdem_sim_forces(sim, &e)); /* strain energy of the start */
    double e0 = hdem_sim_kinetic_energy(sim) + hdem_sim_potential_energy(sim) + sim->energy.strain;
    double ek0 = hdem_sim_kinetic_energy(sim);
    double e_max_dev = 0, min_contacts = 0;
    for (int s = 0; s < 10000; s++) {
      test_step(sim, 1);
      double e1 = hdem_sim_kinetic_energy(sim) + hdem_sim_potential_energy(sim) +
                  sim->energy.strain + sim->energy.contact_dissipation;
      e_max_dev = MAX(e_max_dev, fabs(e1 - e0));
      min_contacts += sim->stats.contacts;
    }
    g_assert_cmpfloat(min_contacts, >, 1000); /* collisions did happen */
    /* relative to the kinetic energy the balls started with */
    lost[c] = sim->energy.contact_dissipation / ek0;
    g_test_message("friction %s, rolling %s: dissipated %.4g, max energy deviation %.3g of the "
                   "initial kinetic energy",
                   frictions[c], rollings[c], lost[c], e_max_dev / ek0);
    g_assert_cmpfloat(e_max_dev / ek0, <, 1e-3);
    if (c >= 1) g_assert_cmpfloat(lost[c], >, 1e-3); /* friction worked */
    hdem_sim_free(sim);
  }
}

/* Shear force in a stuck contact equals ks times the tangential
 * displacement, and forcing neighbour rebuilds every few steps changes
 * nothing (bitwise) compared with a run that never rebuilds. */
static void
test_shear_history_rebuild(void)
{
  double trace[2][400];
  const char *skins[] = {"1 mm", "1e-9 m"};
  for (int run = 0; run < 2; run++) {
    char *yaml = g_strdup_printf(
        "hempdem: 1\n"
        "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 4e4 N/m, friction: 1.0}}\n"
        "contacts: [{between: [a, a], model: linear}]\n"
        "solver: {timestep: 1e-7 s, duration: 1 s, skin: %s}\n"
        "machine: {plugin: scene, params: {balls: [\n"
        "  {position: [0, 0, 0], radius: 1 mm, material: a, fixed: true},\n"
        "  {position: [1.99 mm, 0, 0], radius: 1 mm, material: a, velocity: [0, 0.01, 0],\n"
        "   fixed: true}]}}\n",
        skins[run]);
    HdemSim *sim = test_sim(yaml);
    g_free(yaml);
    for (int s = 0; s < 400; s++) {
      test_step(sim, 1);
      trace[run][s] = sim->balls.f[1][1];
    }
    /* ball 1 moved 0.01 m/s * t sideways; stuck contact, ks in series: 2e4 N/m */
    double slide = 0.01 * sim->run.time;
    const double *x0 = sim->balls.x[0], *x1 = sim->balls.x[1], *f = sim->balls.f[1];
    double n[3], d = 0, fn = 0, ft2 = 0;
    for (int k = 0; k < 3; k++) d += (x1[k] - x0[k]) * (x1[k] - x0[k]);
    for (int k = 0; k < 3; k++) n[k] = (x1[k] - x0[k]) / sqrt(d), fn += f[k] * n[k];
    for (int k = 0; k < 3; k++) ft2 += (f[k] - fn * n[k]) * (f[k] - fn * n[k]);
    g_test_message("run %d: tangential force %.7g N, ks u = %.7g N, rebuilds %" G_GINT64_FORMAT,
                   run, sqrt(ft2), 2e4 * slide, sim->nb.builds);
    g_assert_cmpfloat(rel(sqrt(ft2), 2e4 * slide), <, 1e-3);
    if (run == 1)
      g_assert_cmpint(sim->nb.builds, >, 100);
    else
      g_assert_cmpint(sim->nb.builds, ==, 1);
    hdem_sim_free(sim);
  }
  g_assert_cmpmem(trace[0], sizeof trace[0], trace[1], sizeof trace[1]);
}

/* A ball rolling on a plane: settled, then set rolling without slip (v0 along
 * x, w = v0 / li about y) and followed for t_end. `mats` are the materials a
 * (the ball) and w (the plane), `params` the rest of the contact's params.
 * Gives the mean deceleration over the first t_half, the distance rolled by
 * t_end and the speed then. */
typedef struct {
  double decel; /* m/s^2, (v0 - v) / t over the first t_half */
  double dist;  /* m rolled by t_end */
  double v_end; /* m/s at t_end */
  double w_end; /* rad/s about y at t_end */
} Roll;

static Roll
roll_on_plane(const char *mats, const char *params, double v0, double t_half, double t_end,
              gboolean want_energy, double *balance)
{
  double K = KN / 2; /* ball and plane in series: the ball starts at rest on it */
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {%s}\n"
      "contacts: [{between: [a, w], model: linear, params: {damping_normal: 0.3%s}}]\n"
      "solver: {gravity: [0, 0, -9.81], duration: 10 s, timestep: 1e-6 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w}],\n"
      "  balls: [{position: [0, 0, %.17g], radius: 1 mm, material: a}]}}\n",
      mats, params, R - ball_mass(R) * 9.81 / K);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  sim->measures.want_energy = want_energy;
  test_step(sim, 2000); /* settle */
  /* rolling without slip about the contact point, at li = R - overlap / 2 below the centre */
  double li = 0.5 * (R + sim->balls.x[0][2]);
  sim->balls.v[0][0] = v0;
  sim->balls.w[0][1] = v0 / li;
  GError *e = NULL;
  g_assert_true(hdem_sim_forces(sim, &e));
  double e0 = hdem_sim_kinetic_energy(sim) + hdem_sim_potential_energy(sim) + sim->energy.strain +
              sim->energy.contact_dissipation;
  double x0 = sim->balls.x[0][0], t0 = sim->run.time, dev = 0;
  Roll r;
  while (sim->run.time - t0 < t_half) test_step(sim, 1);
  r.decel = (v0 - sim->balls.v[0][0]) / (sim->run.time - t0);
  while (sim->run.time - t0 < t_end) {
    test_step(sim, 1);
    if (want_energy) {
      double e1 = hdem_sim_kinetic_energy(sim) + hdem_sim_potential_energy(sim) +
                  sim->energy.strain + sim->energy.contact_dissipation;
      dev = MAX(dev, fabs(e1 - e0));
    }
  }
  r.dist = sim->balls.x[0][0] - x0;
  r.v_end = sim->balls.v[0][0];
  r.w_end = sim->balls.w[0][1];
  g_assert_cmpint(sim->stats.contacts, ==, 1);
  if (balance) *balance = dev / (0.5 * ball_mass(R) * v0 * v0 * 1.4); /* of the kinetic energy */
  hdem_sim_free(sim);
  return r;
}

/* Rolling resistance, cdt and epsd: a ball rolling on a plane decelerates at
 * 5/7 mu_r g and stops after s = 7 v0^2 / (10 mu_r g) (Ai et al. 2011), with
 * mu_r the mean of the materials' rolling_friction (cdt) or the params'
 * override (epsd); the books balance while it stops. With rolling: none it
 * rolls on. */
static int
compare_doubles(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The angle of a pile of 200 balls (1 mm) poured from a column onto a rough
 * floor after 0.35 s, atan((z_max - r) / r_95) with r_95 the radius holding
 * 95 % of the balls' centres. */
static double
pile_angle(double mu_r)
{
  g_autofree char *yaml = g_strdup_printf(
      "hempdem: 1\nseed: 5\n"
      "materials: {g: {density: 2500 kg/m^3, kn: 1e4 N/m, ks: 1e4 N/m, friction: 0.5, "
      "rolling_friction: %g},\n"
      "  floor: {kn: 1e4 N/m, ks: 1e4 N/m, friction: 0.8, rolling_friction: %g}}\n"
      "contacts: [{between: [g, g], model: linear, params: {rolling: epsd}},\n"
      "  {between: [g, floor], model: linear, params: {rolling: epsd}}]\n"
      "solver: {gravity: [0, 0, -9.81], damping: {local: 0.3}, duration: 0.35 s}\n"
      "machine: {plugin: scene, params: {walls: [{name: floor, type: plane, point: [0, 0, 0],\n"
      "  normal: [0, 0, 1], material: floor}], generate: [{region: {type: cylinder, base: [0, "
      "0, 2 mm], axis: [0, 0, 1], radius: 5 mm, height: 40 mm}, count: 200, radius: 1 mm, "
      "material: g}]}}\n",
      mu_r, mu_r);
  HdemSim *sim = test_sim(yaml);
  while (sim->run.time < 0.35) test_step(sim, 1);
  const HdemBalls *B = &sim->balls;
  double *r = g_new(double, B->n), zmax = 0;
  for (gint64 i = 0; i < B->n; i++) {
    r[i] = hypot(B->x[i][0], B->x[i][1]);
    zmax = MAX(zmax, B->x[i][2]);
  }
  qsort(r, (size_t)B->n, sizeof *r, compare_doubles);
  double r95 = r[(gsize)(0.95 * (double)(B->n - 1))];
  g_free(r);
  hdem_sim_free(sim);
  return atan2(zmax - 1e-3, r95) * 180 / G_PI;
}

/* Rolling resistance holds a pile up (Ai et al. 2011): its angle rises with
 * mu_r (measured 12.5 deg without, 24.8 deg at mu_r = 0.3). */
static void
test_pile_angle(void)
{
  double a0 = pile_angle(0.0), a3 = pile_angle(0.3);
  g_test_message("pile angle %.1f deg at mu_r = 0, %.1f deg at mu_r = 0.3", a0, a3);
  g_assert_cmpfloat(a3, >, a0 + 8);
  g_assert_cmpfloat(a3, >, 18);
  g_assert_cmpfloat(a3, <, 35);
}

/* Without a rolling law a linear contact carries the shear spring alone and
 * no moments (instance_needs); with one, the rolling moment too. */
static void
test_instance_needs(void)
{
  const char *laws[] = {"none", "cdt", "epsd"};
  for (int c = 0; c < 3; c++) {
    g_autofree char *yaml = g_strdup_printf(
        "hempdem: 1\nmaterials: {a: {density: 1000 kg/m^3, kn: 1e4 N/m, ks: 1e4 N/m, "
        "friction: 0.5}}\ncontacts: [{between: [a, a], model: linear, params: {rolling: %s}}]\n"
        "solver: {duration: 1 ms}\n"
        "machine: {plugin: scene, params: {generate: [{region: {type: box, lo: [0, 0, 0], "
        "hi: [10 mm, 10 mm, 10 mm]}, count: 10, radius: 1 mm, material: a}]}}\n",
        laws[c]);
    HdemSim *sim = test_sim(yaml);
    const HdemModel *m = g_ptr_array_index(sim->models, 0);
    g_assert_cmpuint(m->n_history, ==, c == 0 ? 3 : 6);
    g_assert_cmpint((m->flags & HDEM_MODEL_MOMENTS) != 0, ==, c != 0);
    test_step(sim, 10);
    hdem_sim_free(sim);
  }
}

static void
test_rolling_resistance(void)
{
  const double v0 = 0.05, mu_r = 0.2, g = 9.81;
  const double a = 5.0 / 7.0 * mu_r * g, t_stop = v0 / a, s = 7.0 * v0 * v0 / (10.0 * mu_r * g);
  const char *mats = "a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5, "
                     "rolling_friction: 0.1}, w: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0, "
                     "rolling_friction: 0.3}";
  const char *laws[] = {", rolling: cdt", ", rolling: epsd, rolling_friction: 0.2"};
  for (int c = 0; c < 2; c++) {
    double balance;
    Roll r = roll_on_plane(mats, laws[c], v0, 0.5 * t_stop, 1.5 * t_stop, TRUE, &balance);
    g_test_message("%s: deceleration %.6g m/s^2, 5/7 mu_r g = %.6g (%.2e); distance %.6g m, "
                   "7 v0^2 / (10 mu_r g) = %.6g (%.2e); at 1.5 t_stop v = %.3g m/s, w = %.3g "
                   "rad/s; books off by %.2e of the kinetic energy",
                   laws[c] + 2, r.decel, a, rel(r.decel, a), r.dist, s, rel(r.dist, s), r.v_end,
                   r.w_end, balance);
    g_assert_cmpfloat(rel(r.decel, a), <, 2e-3);
    g_assert_cmpfloat(rel(r.dist, s), <, 2e-3);
    g_assert_cmpfloat(fabs(r.v_end), <, 1e-3 * v0); /* stopped */
    g_assert_cmpfloat(fabs(r.w_end * R), <, 1e-3 * v0);
    g_assert_cmpfloat(balance, <, 1e-3);
  }
  /* rolling: none (the default): no moment, it rolls on at v0 */
  const char *plain = "a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}, "
                      "w: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}";
  Roll r = roll_on_plane(plain, "", v0, 0.5 * t_stop, 1.5 * t_stop, FALSE, NULL);
  g_test_message("none: deceleration %.3g m/s^2, distance %.9g m (v0 t = %.9g), v %.12g m/s",
                 r.decel, r.dist, v0 * 1.5 * t_stop, r.v_end);
  g_assert_cmpfloat(fabs(r.v_end - v0), <, 1e-9 * v0);
  g_assert_cmpfloat(fabs(r.decel), <, 1e-9 * a);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/linear/instance_needs", test_instance_needs);
  g_test_add_func("/linear/pile-angle", test_pile_angle);
  g_test_add_func("/linear/normal-impact", test_normal_impact);
  g_test_add_func("/linear/rest-on-plane", test_rest_on_plane);
  g_test_add_func("/linear/sliding", test_sliding);
  g_test_add_func("/linear/no-shear-spring", test_no_shear_spring);
  g_test_add_func("/linear/energy", test_energy);
  g_test_add_func("/linear/shear-history-rebuild", test_shear_history_rebuild);
  g_test_add_func("/linear/rolling-resistance", test_rolling_resistance);
  return g_test_run();
}
