/* test-hammermill.c — a small hammermill (thesis ch. 5 machine, scaled
 * down): it breaks the bonded stem segments, passes mass through the
 * screen with passed + inside = feed, its rotor work equals the integral
 * of drive torque times speed and rises with speed, thick hammers are
 * built of rods, and with unbreakable bonds the energy books balance. The
 * moving averages of the hammer power, checked on known power signals; the
 * feed spread around the rotor; the bond strain-energy bound against its
 * analytic value; the run length in revolutions. */
#include <string.h>

#include "io/sampler.h"
#include "run/host.h"
#include "testutil.h"

/* The machine's own source, for its power windows (static functions) on
 * synthetic signals. Its plugin entry symbol is not exported from this
 * executable (no -rdynamic), and the plugins are opened RTLD_LOCAL, so the
 * copy in hammermill.so is the one the runs below load. */
#include "../machines/hammermill/hammermill.c"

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
  while (!sim->run.stop_requested && !mc->finished(sim->machine, sim)) {
    g_assert_cmpint(sim->run.step, <, max_steps);
    /* strain energy on the sampled steps and always near the end, as `hempdem run` */
    sim->measures.want_energy =
        (sim->run.step + 1) % every == 0 || sim->run.time + 2 * sim->run.dt >= spin_time;
    test_step(sim, 1);
    if (sim->run.step % every == 0) {
      g_assert_true(hdem_histories_sample(sim, &e));
      g_assert_no_error(e);
    }
  }
  g_assert_cmpint(mc->summarize(sim->machine, sim), ==, HDEM_OK);
}

static double
mill_result(const HdemSim *sim, const char *name)
{
  for (guint k = 0; k < sim->measures.results->len; k++) {
    const HdemResult *r = &g_array_index(sim->measures.results, HdemResult, k);
    if (strcmp(r->name, name) == 0) return r->value;
  }
  g_test_message("no result %s", name);
  g_assert_not_reached();
  return NAN;
}

/* A mill of drum 100 mm, hammers 50 mm beyond it, 24 mm wide, with
 * `segments` 20 mm segments of the thesis stem (10 mm / 4 mm), no damping;
 * the stem's parallel bond has the params text `bond`; `extra` machine
 * parameters. */
static HdemSim *
mill_sim_bond(double rpm, double spin_time, const char *bond, int segments, const char *extra)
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
      "  stem: {model: parallel_bond, params: {%s}}\n"
      "solver: {timestep: auto, gravity: [0, 0, -9.81 m/s^2], duration: 1 s}\n"
      "machine:\n"
      "  plugin: hammermill\n"
      "  params: {material: core, bond: stem, wall_material: steel, drum_diameter: 100 mm,\n"
      "           hammer_reach: 50 mm, hammer_width: 24 mm, screen_clearance: 5 mm,\n"
      "           segments: %d, segment_length: 20 mm, speed: %g rpm,\n"
      "           spin_time: %g s, feed_velocity: [0, 0, -2 m/s]%s}\n",
      bond, segments, rpm, spin_time, extra);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  return sim;
}

/* The same with the thesis's bond stiffness and bonds of `strength` (Pa). */
static HdemSim *
mill_sim_with(double rpm, double spin_time, double strength, int segments, const char *extra)
{
  char *bond = g_strdup_printf("kn: 2.5e9 Pa/m, ks: 2.5e9 Pa/m, tensile_strength: %g Pa, "
                               "shear_strength: %g Pa",
                               strength, strength);
  HdemSim *sim = mill_sim_bond(rpm, spin_time, bond, segments, extra);
  g_free(bond);
  return sim;
}

static HdemSim *
mill_sim(double rpm, double spin_time)
{
  return mill_sim_with(rpm, spin_time, 2.2e6, 4, ", ramp: 0 s, feed_region: above");
}

/* Breaks bonds, passes mass, conserves mass; work = integral of torque omega. */
static void
test_mill(void)
{
  /* light (sanitizer) mode: 12 ms instead of 30 ms of milling */
  double spin = test_light() ? 0.012 : 0.03;
  HdemSim *sim = mill_sim_with(2000, spin, 2.2e6, 4, ", ramp: 0 s, feed_region: above");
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
      sim->run.step);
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
  /* a bond breaks holding no more than the bound (unless compressed while bent) */
  double per_break = mill_result(sim, "bond_energy_released_per_break");
  double bound = mill_result(sim, "bond_energy_bound_per_bond");
  g_test_message("energy per broken bond %g J, bound per bond %g J (tension alone %g J); largest "
                 "bond strain energy %g J of the %g J all bonds could hold",
                 per_break, bound, mill_result(sim, "bond_energy_bound_tension_per_bond"),
                 mill_result(sim, "bond_strain_energy_max"), mill_result(sim, "bond_energy_bound"));
  g_assert_cmpfloat(rel(per_break, released / broken), <, 1e-12);
  g_assert_cmpfloat(per_break, <, bound);
  g_assert_cmpfloat(mill_result(sim, "bond_strain_energy_max"), <,
                    mill_result(sim, "bond_energy_bound"));
  /* the 1 ms average never exceeds the instantaneous maximum */
  double inst = mill_result(sim, "hammer_power_max");
  g_assert_cmpfloat(mill_result(sim, "hammer_power_max_window"), >, 0);
  g_assert_cmpfloat(mill_result(sim, "hammer_power_max_window"), <=, inst);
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
  HdemSim *sim = mill_sim_with(2000, spin, 2.2e6, 4,
                               ", ramp: 0 s, hammer_thickness: 5 mm, feed_region: above");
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
  HdemSim *sim = mill_sim_with(2000, spin, 1e12, 4, ", ramp: 0 s, feed_region: above");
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

/* ---- the power's maximum and moving averages, on known signals ---- */

/* A machine state with only the power windows set up (1 ms and `rev` s). */
static Hammermill *
windows_new(double rev)
{
  host = hdem_host();
  Hammermill *self = host->alloc(sizeof *self);
  self->p_total_max = -HUGE_VAL;
  hammermill_windows_init(self, 1e-3, rev);
  return self;
}

static void
windows_free(Hammermill *self)
{
  hammermill_destroy(self);
}

/* Steps of dt1 for the first `t_switch` s, then of dt2, up to t_end: the
 * six hammers' total power of each step is signal(t at the step's middle). */
static double
windows_feed(Hammermill *self, double dt1, double dt2, double t_switch, double t_end,
             double (*signal)(double t, const void *arg), const void *arg)
{
  double t = 0;
  int64_t steps = 0, ring_max = 0;
  while (t < t_end - 1e-12) {
    double dt = t < t_switch ? dt1 : dt2;
    hammermill_power_record(self, t + dt, dt, signal(t + 0.5 * dt, arg));
    t += dt;
    steps++;
    ring_max = self->ring_n > ring_max ? self->ring_n : ring_max;
  }
  /* entries the windows no longer need are dropped: the ring holds about one
   * revolution of steps, not the whole run */
  g_assert_cmpint(ring_max, <=, (int64_t)(self->win[1].width / fmin(dt1, dt2)) + 3);
  if (t_end > 1.5 * self->win[1].width) g_assert_cmpint(ring_max, <, steps);
  return t;
}

static double
signal_constant(double t, const void *arg)
{
  (void)t;
  return *(const double *)arg;
}

/* A constant power: the maximum of every moving average equals the
 * instantaneous one, the six hammers' total / 6, through a change of the
 * time step (and the ring's growth it causes). */
static void
test_windows_constant(void)
{
  double p = 6 * 7000.0, rev = 0.02;
  Hammermill *self = windows_new(rev);
  windows_feed(self, 1.3e-6, 4.1e-7, 0.011, 0.05, signal_constant, &p);
  double inst = self->p_total_max / HM_HAMMERS;
  g_test_message("constant 7 kW: instantaneous %.12g W, 1 ms %.12g W, revolution %.12g W", inst,
                 self->win[0].max, self->win[1].max);
  g_assert_cmpfloat(rel(inst, 7000), <, 1e-12);
  g_assert_cmpfloat(rel(self->win[0].max, 7000), <, 1e-9);
  g_assert_cmpfloat(rel(self->win[1].max, 7000), <, 1e-9);
  windows_free(self);
}

/* P(t) = P0 (1 + sin(2 pi t / T)) for the six hammers together: the
 * instantaneous maximum is 2 P0 / 6, a window of w centred on a crest
 * averages P0 (1 + sinc) with sinc = sin(pi w / T) / (pi w / T), and one
 * whole period averages P0, wherever it starts. */
typedef struct {
  double p0, period;
} Sine;

static double
signal_sine(double t, const void *arg)
{
  const Sine *s = arg;
  return s->p0 * (1 + sin(2 * G_PI * t / s->period));
}

static void
test_windows_sine(void)
{
  Sine s = {6 * 5000.0, 0.02};
  Hammermill *self = windows_new(s.period);
  windows_feed(self, 7e-7, 5e-7, 0.03, 0.07, signal_sine, &s);
  double x = G_PI * 1e-3 / s.period, inst = self->p_total_max / HM_HAMMERS;
  double want_1ms = 5000 * (1 + sin(x) / x);
  g_test_message("sine: instantaneous %.9g W (want %.9g), 1 ms %.9g W (want %.9g), "
                 "revolution %.9g W (want 5000)",
                 inst, 10000.0, self->win[0].max, want_1ms, self->win[1].max);
  g_assert_cmpfloat(rel(inst, 10000), <, 1e-6);
  g_assert_cmpfloat(rel(self->win[0].max, want_1ms), <, 1e-6);
  g_assert_cmpfloat(rel(self->win[1].max, 5000), <, 1e-6);
  g_assert_cmpfloat(self->win[1].max, <, self->win[0].max);
  g_assert_cmpfloat(self->win[0].max, <, inst);
  windows_free(self);
}

/* A rectangular pulse of P for d = 0.4 ms (n whole steps): the 1 ms
 * average peaks at P d / 1 ms and the one-revolution average at P d / T,
 * exactly, once the windows are complete; before a window is complete it
 * reports nothing. */
typedef struct {
  double p, t1, t2;
} Pulse;

static double
signal_pulse(double t, const void *arg)
{
  const Pulse *s = arg;
  return t > s->t1 && t < s->t2 ? s->p : 0.0;
}

static void
test_windows_pulse(void)
{
  double dt = 1e-6, rev = 0.01;
  Pulse s = {6 * 9000.0, 0.0123, 0.0123 + 400 * dt};
  Hammermill *self = windows_new(rev);
  windows_feed(self, dt, dt, 0, 0.0095, signal_pulse, &s);
  g_assert_cmpfloat(self->win[1].max, ==, -HUGE_VAL); /* 9.5 ms: no whole revolution yet */
  g_assert_cmpfloat(self->win[0].max, ==, 0);
  Hammermill *full = windows_new(rev);
  windows_feed(full, dt, dt, 0, 0.03, signal_pulse, &s);
  g_test_message("pulse: instantaneous %g W, 1 ms %.12g W, revolution %.12g W",
                 full->p_total_max / HM_HAMMERS, full->win[0].max, full->win[1].max);
  g_assert_cmpfloat(rel(full->p_total_max / HM_HAMMERS, 9000), <, 1e-12);
  g_assert_cmpfloat(rel(full->win[0].max, 9000 * 0.4), <, 1e-9);
  g_assert_cmpfloat(rel(full->win[1].max, 9000 * 0.04), <, 1e-9);
  windows_free(self);
  windows_free(full);
}

/* ---- the feed around the rotor ---- */

static void
feed_check(const char *region, int spread)
{
  char *extra = g_strdup_printf(", ramp: 0 s, feed_region: %s", region);
  HdemSim *sim = mill_sim_with(2000, 0.001, 2.2e6, 6, extra);
  g_free(extra);
  const Hammermill *self = sim->machine;
  /* the segments per gap from the balls themselves: each segment's (cluster's) centre */
  int64_t per_gap[HM_HAMMERS] = {0}, bps = self->balls_per_segment, c0 = G_MAXINT64;
  double r_drum = 0.05, r_tip = 0.1, r_wire = 0.105 - 0.001, W = 0.024, sx[6] = {0}, sz[6] = {0};
  g_assert_cmpint(sim->balls.n, ==, 6 * bps);
  for (int64_t i = 0; i < sim->balls.n; i++) c0 = MIN(c0, sim->balls.cluster[i]);
  for (int64_t i = 0; i < sim->balls.n; i++) {
    int64_t c = sim->balls.cluster[i] - c0;
    g_assert_cmpint(c, >=, 0);
    g_assert_cmpint(c, <, 6);
    sx[c] += sim->balls.x[i][0], sz[c] += sim->balls.x[i][2];
  }
  for (int c = 0; c < 6; c++) {
    double th = atan2(sz[c], sx[c]);
    if (th < 0) th += 2 * G_PI;
    per_gap[(int)(th / (G_PI / 3))]++;
  }
  /* no ball touches the drum, a hammer, the screen or an end plate */
  for (int64_t i = 0; i < sim->balls.n; i++) {
    double x = sim->balls.x[i][0], y = sim->balls.x[i][1], z = sim->balls.x[i][2];
    double r = sim->balls.radius[i], rho = hypot(x, z);
    g_assert_cmpfloat(rho - r, >, r_drum);
    g_assert_cmpfloat(rho + r, <, r_wire);
    g_assert_cmpfloat(y - r, >, 0);
    g_assert_cmpfloat(y + r, <, W);
    for (int k = 0; k < HM_HAMMERS; k++) {
      double e[3], n[3];
      hammermill_hammer_radial(k, e);
      hammermill_hammer_normal(k, n);
      double sk = x * e[0] + z * e[2], tk = x * n[0] + z * n[2];
      if (sk > r_drum - r && sk < r_tip + r) g_assert_cmpfloat(fabs(tk), >, r);
    }
  }
  int occupied = 0, lo = 6, hi = 0;
  for (int k = 0; k < HM_HAMMERS; k++) {
    occupied += per_gap[k] > 0;
    lo = MIN(lo, (int)per_gap[k]), hi = MAX(hi, (int)per_gap[k]);
    g_assert_cmpint(per_gap[k], ==, self->gap_segments[k]);
  }
  g_test_message("%s: segments per gap %d %d %d %d %d %d", region, (int)per_gap[0], (int)per_gap[1],
                 (int)per_gap[2], (int)per_gap[3], (int)per_gap[4], (int)per_gap[5]);
  if (spread) {
    g_assert_cmpint(occupied, ==, 6);
    g_assert_cmpint(hi - lo, ==, 0); /* the gaps take turns: one segment each */
  } else {
    g_assert_cmpint(per_gap[1], ==, 6); /* all in the gap above the rotor */
  }
  hdem_sim_free(sim);
}

/* `around` (the default) puts segments in every gap between the hammers,
 * clear of every wall; `above` all in the gap above the rotor. */
static void
test_feed_around(void)
{
  feed_check("around", 1);
  feed_check("above", 0);
}

/* ---- the bond strain-energy bound ---- */

/* The bound for known bond parameters (unequal strengths and stiffnesses,
 * so a swap shows) against (sigma_c A)^2 / (2 kn A) + (tau_c A)^2 / (2 ks A)
 * for moment_contribution 1, and the bending and twist corners for 0.3;
 * bonds_made is the number of bonds after the release, the specific bound
 * that times the per-bond bound over the feed mass. */
static void
test_bond_bound(void)
{
  static const double betas[2] = {1.0, 0.3};
  for (int k = 0; k < 2; k++) {
    char *bond = g_strdup_printf("kn: 2e9 Pa/m, ks: 3e9 Pa/m, tensile_strength: 2 MPa, "
                                 "shear_strength: 3 MPa, radius_multiplier: 0.8, "
                                 "moment_contribution: %g",
                                 betas[k]);
    HdemSim *sim = mill_sim_bond(2000, 2e-5, bond, 4, ", ramp: 0 s");
    g_free(bond);
    mill_run(sim, 2e-5, 1000, 10);
    double rb = 0.8 * 1e-3, A = G_PI * rb * rb, I = G_PI * pow(rb, 4) / 4, J = 2 * I;
    double tension = pow(2e6 * A, 2) / (2 * 2e9 * A), shear = pow(3e6 * A, 2) / (2 * 3e9 * A);
    double want = tension + shear;
    if (k == 1) {
      /* pure bending |Ms| = sigma_c I / (beta rb), pure twist |Mn| = tau_c J / (beta rb) */
      double ms = 2e6 * I / (0.3 * rb), mn = 3e6 * J / (0.3 * rb);
      want = ms * ms / (2 * 2e9 * I) + mn * mn / (2 * 3e9 * J);
    }
    double per = mill_result(sim, "bond_energy_bound_per_bond");
    double made = mill_result(sim, "bonds_made"), feed = mill_result(sim, "feed_mass");
    g_test_message("beta %g: bound per bond %.9g J (want %.9g J), tension alone %.9g J, "
                   "%g bonds, %g kWh/t",
                   betas[k], per, want, mill_result(sim, "bond_energy_bound_tension_per_bond"),
                   made, mill_result(sim, "specific_bond_energy_bound"));
    g_assert_cmpfloat(rel(per, want), <, 1e-12);
    g_assert_cmpfloat(rel(mill_result(sim, "bond_energy_bound_tension_per_bond"), tension), <,
                      1e-12);
    g_assert_cmpfloat(made, >, 0);
    g_assert_cmpfloat(made, ==, (double)sim->bonds.n + mill_result(sim, "broken_bonds"));
    g_assert_cmpfloat(rel(mill_result(sim, "bond_energy_bound"), made * per), <, 1e-12);
    g_assert_cmpfloat(rel(mill_result(sim, "specific_bond_energy_bound"), made * per / feed / 3600),
                      <, 1e-12);
    hdem_sim_free(sim);
  }
}

/* ---- the run length in revolutions, and windows in a run ---- */

/* spin_revolutions: the run ends after the ramp and that many revolutions;
 * the 1 ms average of the hammer power is at most its instantaneous maximum,
 * and a run shorter than a revolution has no one-revolution average. */
static void
test_revolutions(void)
{
  HdemSim *sim = mill_sim_with(2000, 1, 2.2e6, 4, ", ramp: 0.5 ms, spin_revolutions: 0.06");
  mill_run(sim, 1, 20000, 50);
  double want = 0.5e-3 + 0.06 * 60.0 / 2000;
  double inst = mill_result(sim, "hammer_power_max"),
         win = mill_result(sim, "hammer_power_max_window");
  g_test_message("ran %g s (want %g s), hammer power max %g W, 1 ms average max %g W",
                 sim->run.time, want, inst, win);
  g_assert_cmpfloat(fabs(sim->run.time - want), <=, 0.5 * sim->run.dt + 1e-12);
  g_assert_cmpfloat(rel(mill_result(sim, "revolution_time"), 0.03), <, 1e-12);
  g_assert_cmpfloat(inst, >, 0);
  g_assert_cmpfloat(win, >, 0);
  g_assert_cmpfloat(win, <=, inst);
  g_assert_true(isnan(mill_result(sim, "hammer_power_max_revolution")));
  g_assert_cmpfloat(rel(mill_result(sim, "power_sample_interval"), sim->run.dt), <, 1e-9);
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
  g_test_add_func("/hammermill/windows/constant", test_windows_constant);
  g_test_add_func("/hammermill/windows/sine", test_windows_sine);
  g_test_add_func("/hammermill/windows/pulse", test_windows_pulse);
  g_test_add_func("/hammermill/feed_around", test_feed_around);
  g_test_add_func("/hammermill/bond_bound", test_bond_bound);
  g_test_add_func("/hammermill/revolutions", test_revolutions);
  return g_test_run();
}
