/* test-hertz.c — the Hertz–Mindlin contact model against analytic results. */
#include <string.h>

#include "testutil.h"

#define RHO 1480.0
#define R   1e-3
#define E   5e6
#define NU  0.3

/* the material of most cases: E = 5 MPa, nu = 0.3 */
#define MAT_A "{density: 1480 kg/m^3, youngs_modulus: 5e6 Pa, poisson_ratio: 0.3, friction: %g}"

static double
ball_mass(double r)
{
  return RHO * 4.0 / 3.0 * G_PI * r * r * r;
}

/* Hertz theory of a normal impact at relative speed v. */
typedef struct {
  double dmax, fmax, tc;
} Hertz;

static Hertz
hertz_theory(double mstar, double rstar, double estar, double v)
{
  Hertz h;
  h.dmax = pow(15.0 * mstar * v * v / (16.0 * estar * sqrt(rstar)), 0.4);
  h.fmax = 4.0 / 3.0 * estar * sqrt(rstar) * pow(h.dmax, 1.5);
  h.tc = 2.868 * pow(mstar * mstar / (rstar * estar * estar * v), 0.2);
  return h;
}

/* What one impact did. */
typedef struct {
  double fmax;        /* peak |F| on ball 0 (N) */
  double dmax;        /* peak overlap (m) */
  double t_in, t_out; /* contact begins / ends, interpolated (s) */
  double v[3], w[3];  /* ball 0 after the contact */
} Impact;

/* Steps until the contact of ball 0 with the plane z = 0 (wall) or with
 * ball 1 (along x) has ended. */
static Impact
run_impact(HdemSim *sim, int wall)
{
  Impact im = {0, 0, NAN, NAN, {0}, {0}};
#define OVERLAP()                                                                                  \
  (wall ? R - sim->balls.x[0][2] : 2 * R - (sim->balls.x[1][0] - sim->balls.x[0][0]))
  double prev = OVERLAP();
  for (int s = 0; s < 400000 && isnan(im.t_out); s++) {
    double t0 = sim->run.time;
    test_step(sim, 1);
    double ov = OVERLAP();
    const double *f = sim->balls.f[0];
    im.fmax = MAX(im.fmax, sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
    im.dmax = MAX(im.dmax, ov);
    if (prev <= 0 && ov > 0) im.t_in = t0 + (sim->run.time - t0) * (-prev) / (ov - prev);
    if (prev > 0 && ov <= 0) im.t_out = t0 + (sim->run.time - t0) * prev / (prev - ov);
    prev = ov;
  }
#undef OVERLAP
  g_assert_false(isnan(im.t_in));
  g_assert_false(isnan(im.t_out));
  memcpy(im.v, sim->balls.v[0], sizeof im.v);
  memcpy(im.w, sim->balls.w[0], sizeof im.w);
  return im;
}

/* A ball falling on the rigid plane z = 0 from just above it. */
static HdemSim *
plane_sim(const char *params, double mu, double vt, double vn, double dt)
{
  double gap = 0.05 * R;
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {a: " MAT_A ", w: {friction: 1.0}}\n"
      "contacts: [{between: [a, w], model: hertz_mindlin, params: {%s}}]\n"
      "solver: {timestep: %.17g s, duration: 1 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w}],\n"
      "  balls: [{position: [0, 0, %.17g], radius: 1 mm, material: a,\n"
      "           velocity: [%.17g, 0, %.17g]}]}}\n",
      mu, params, dt, R + gap, vt, -vn);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  return sim;
}

/* 1. Undamped normal impacts: peak overlap, peak force and contact duration
 * as Hertz theory. Two equal balls meet at a relative speed of 0.5 m/s
 * (+-0.25 m/s); one ball hits a rigid plane at 0.5 m/s. */
static void
test_normal_impact(void)
{
  double m = ball_mass(R), v = 0.5;
  for (int wall = 0; wall < 2; wall++) {
    Hertz th = wall ? hertz_theory(m, R, E / (1 - NU * NU), v)
                    : hertz_theory(m / 2, R / 2, E / (2 * (1 - NU * NU)), v);
    double dt = th.tc / 2000;
    HdemSim *sim;
    if (wall) {
      sim = plane_sim("", 0.5, 0, v, dt);
    } else {
      char *yaml = g_strdup_printf(
          "hempdem: 1\n"
          "materials: {a: " MAT_A "}\n"
          "contacts: [{between: [a, a], model: hertz_mindlin}]\n"
          "solver: {timestep: %.17g s, duration: 1 s}\n"
          "machine: {plugin: scene, params: {balls: [\n"
          "  {position: [-1.02 mm, 0, 0], radius: 1 mm, material: a, velocity: [0.25, 0, 0]},\n"
          "  {position: [1.02 mm, 0, 0], radius: 1 mm, material: a, velocity: [-0.25, 0, 0]}]}}\n",
          0.5, dt);
      sim = test_sim(yaml);
      g_free(yaml);
    }
    Impact im = run_impact(sim, wall);
    double tc = im.t_out - im.t_in, vout = wall ? im.v[2] : -2 * im.v[0];
    g_test_message("%s: delta_max %.6g m (Hertz %.6g, %.2e), F_max %.6g N (%.6g, %.2e), "
                   "t_c %.6g s (%.6g, %.2e), rebound %.7g m/s",
                   wall ? "ball on rigid plane" : "two equal balls", im.dmax, th.dmax,
                   rel(im.dmax, th.dmax), im.fmax, th.fmax, rel(im.fmax, th.fmax), tc, th.tc,
                   rel(tc, th.tc), vout);
    g_assert_cmpfloat(rel(im.dmax, th.dmax), <, 0.01);
    g_assert_cmpfloat(rel(im.fmax, th.fmax), <, 0.01);
    g_assert_cmpfloat(rel(tc, th.tc), <, 0.01);
    g_assert_cmpfloat(rel(vout, v), <, 1e-4); /* elastic */
    hdem_sim_free(sim);
  }
}

/* The restitution of the dimensionless impact x'' = -x^1.5 - gamma x^(1/4) x'
 * (see hertz_mindlin.c), integrated here independently of the plugin: RK4
 * with a fixed step of 1e-5, the exit found by linear interpolation. */
static double
ode_restitution(double gamma)
{
  double x = 0, u = 1, h = 1e-5;
  for (long n = 0; n < 100000000; n++) {
    double k[4][2], y[2] = {x, u};
    for (int st = 0; st < 4; st++) {
      double a = st == 0 ? 0 : st == 3 ? h : 0.5 * h;
      double xs = st ? x + a * k[st - 1][0] : x, us = st ? u + a * k[st - 1][1] : u;
      double xp = xs > 0 ? xs : 0;
      k[st][0] = us;
      k[st][1] = -xp * sqrt(xp) - gamma * sqrt(sqrt(xp)) * us;
    }
    x += h / 6 * (k[0][0] + 2 * k[1][0] + 2 * k[2][0] + k[3][0]);
    u += h / 6 * (k[0][1] + 2 * k[1][1] + 2 * k[2][1] + k[3][1]);
    if (x <= 0 && n > 0) return -(y[1] + (u - y[1]) * y[0] / (y[0] - x));
  }
  return 0;
}

/* 2. Rebound ratio of a ball on a rigid plane for five restitutions and
 * three impact speeds, in both damping modes: within 0.5 % of e. For the
 * LIGGGHTS coefficient that is what theory says (Antypov & Elliott 2011:
 * with the normal force left unclamped it is exact); the ODE above confirms
 * it to 1e-6 independently of the plugin. */
static void
test_restitution(void)
{
  const double es[] = {0.1, 0.3, 0.5, 0.7, 0.9}, vs[] = {0.05, 0.5, 5.0};
  const char *modes[] = {"exact", "liggghts"};
  double m = ball_mass(R);
  for (int ie = 0; ie < 5; ie++) {
    double e = es[ie], l = log(e), beta = l / sqrt(l * l + G_PI * G_PI);
    double e_ode = ode_restitution(-sqrt(5.0) * beta);
    g_test_message("e = %.1f: the LIGGGHTS coefficient's restitution by the ODE %.9f (%.2e)", e,
                   e_ode, rel(e_ode, e));
    g_assert_cmpfloat(rel(e_ode, e), <, 1e-6);
  }
  for (int mode = 0; mode < 2; mode++)
    for (int ie = 0; ie < 5; ie++)
      for (int iv = 0; iv < 3; iv++) {
        double e = es[ie], v = vs[iv];
        Hertz th = hertz_theory(m, R, E / (1 - NU * NU), v);
        char *params = g_strdup_printf("restitution: %g, damping: %s", e, modes[mode]);
        HdemSim *sim = plane_sim(params, 0.5, 0, v, th.tc / 2000);
        g_free(params);
        Impact im = run_impact(sim, 1);
        double ratio = im.v[2] / v;
        g_test_message("%-8s e = %.1f v = %4.2f m/s: rebound %.6f (%.2e)", modes[mode], e, v, ratio,
                       rel(ratio, e));
        g_assert_cmpfloat(rel(ratio, e), <, 0.005);
        hdem_sim_free(sim);
      }
}

/* 2b. The exact mode's damping (bisection on the integrated impact) equals
 * the closed form of LIGGGHTS mode: forces over a damped oblique impact of
 * two balls agree to 1e-9. */
static void
test_exact_equals_closed_form(void)
{
  const char *modes[] = {"exact", "liggghts"};
  GArray *trace[2];
  for (int k = 0; k < 2; k++) {
    char *yaml = g_strdup_printf(
        "hempdem: 1\n"
        "materials: {a: " MAT_A "}\n"
        "contacts: [{between: [a, a], model: hertz_mindlin,\n"
        "            params: {damping: %s, restitution: 0.2}}]\n"
        "solver: {timestep: 1e-7 s, duration: 1 s}\n"
        "machine: {plugin: scene, params: {balls: [\n"
        "  {position: [-0.875 mm, -0.5 mm, 0], radius: 1 mm, material: a,\n"
        "   velocity: [0.25, 0.1, 0]},\n"
        "  {position: [0.875 mm, 0.5 mm, 0], radius: 1 mm, material: a, velocity: [-0.25, 0, 0],\n"
        "   angular_velocity: [50, 0, 0]}]}}\n",
        0.3, modes[k]);
    HdemSim *sim = test_sim(yaml);
    g_free(yaml);
    trace[k] = g_array_new(FALSE, FALSE, sizeof(double));
    for (int s = 0; s < 8000; s++) {
      test_step(sim, 1);
      g_array_append_vals(trace[k], sim->balls.f[0], 3);
    }
    hdem_sim_free(sim);
  }
  double dmax = 0, fmax = 0;
  for (guint s = 0; s < trace[0]->len; s++) {
    double a = g_array_index(trace[0], double, s), b = g_array_index(trace[1], double, s);
    dmax = MAX(dmax, fabs(a - b));
    fmax = MAX(fmax, fabs(a));
  }
  g_test_message("max |F_exact - F_liggghts| = %.3g of the peak force %.6g N", dmax / fmax, fmax);
  g_assert_cmpfloat(fmax, >, 1e-3);
  g_assert_cmpfloat(dmax / fmax, <, 1e-9);
  g_array_free(trace[0], TRUE);
  g_array_free(trace[1], TRUE);
}

/* 2c. Energy books of impacts between 40 balls in a box: kinetic + strain
 * (0.4 Fn delta + |Fs|^2 / 2 kt) + dissipated stays at the initial kinetic
 * energy. Elastic and frictionless: within 1e-3. Damped: the dashpot's loss
 * c vn^2 dt sees the velocity of the half step before, so the books drift
 * at first order in dt (a few 1e-3 here); with friction the incremental
 * Mindlin spring is not conservative either (kt changes under a stuck
 * contact). */
static void
test_energy(void)
{
  const char *frictions[] = {"0.0", "0.0", "0.5", "0.5", "0.5"},
             *restitutions[] = {"1.0", "0.6", "0.6", "0.6", "0.6"},
             *rollings[] = {"none", "none", "none", "cdt", "epsd"};
  const double tol[] = {1e-3, 1e-2, 2e-2, 2e-2, 2e-2};
  for (int c = 0; c < 5; c++) {
    char *yaml = g_strdup_printf(
        "hempdem: 1\n"
        "materials: {a: {density: 1480 kg/m^3, youngs_modulus: 5e6 Pa, poisson_ratio: 0.3,\n"
        "                friction: %s, restitution: %s, rolling_friction: 0.3},\n"
        "            w: {friction: %s}}\n"
        "contacts: [{between: [a, a], model: hertz_mindlin, params: {rolling: %s}},\n"
        "           {between: [a, w], model: hertz_mindlin, params: {rolling: %s}}]\n"
        "solver: {duration: 1 s, safety: 0.05}\n"
        "machine: {plugin: scene, params: {\n"
        "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w},\n"
        "          {type: plane, point: [0, 0, 6 mm], normal: [0, 0, -1], material: w},\n"
        "          {type: plane, point: [-3 mm, 0, 0], normal: [1, 0, 0], material: w},\n"
        "          {type: plane, point: [3 mm, 0, 0], normal: [-1, 0, 0], material: w},\n"
        "          {type: plane, point: [0, -3 mm, 0], normal: [0, 1, 0], material: w},\n"
        "          {type: plane, point: [0, 3 mm, 0], normal: [0, -1, 0], material: w}],\n"
        "  generate: [{region: {type: box, lo: [-3 mm, -3 mm, 0], hi: [3 mm, 3 mm, 6 mm]},\n"
        "              count: 40, radius: 0.6 mm, material: a, velocity: [0.3, -0.2, -0.1]}]}}\n",
        frictions[c], restitutions[c], frictions[c], rollings[c], rollings[c]);
    HdemSim *sim = test_sim(yaml);
    g_free(yaml);
    sim->measures.want_energy = TRUE;
    GError *e = NULL;
    g_assert_true(hdem_sim_forces(sim, &e));
    double e0 = hdem_sim_kinetic_energy(sim) + sim->energy.strain + sim->energy.contact_dissipation;
    double ek0 = hdem_sim_kinetic_energy(sim), dev = 0, contacts = 0;
    for (int s = 0; s < 20000; s++) {
      test_step(sim, 1);
      double e1 =
          hdem_sim_kinetic_energy(sim) + sim->energy.strain + sim->energy.contact_dissipation;
      dev = MAX(dev, fabs(e1 - e0));
      contacts += sim->stats.contacts;
    }
    g_test_message("friction %s, restitution %s, rolling %s: dissipated %.4g of the initial "
                   "kinetic energy, books off by at most %.3g",
                   frictions[c], restitutions[c], rollings[c],
                   sim->energy.contact_dissipation / ek0, dev / ek0);
    g_assert_cmpfloat(contacts, >, 1000);
    if (c > 0) g_assert_cmpfloat(sim->energy.contact_dissipation, >, 0.1 * ek0);
    g_assert_cmpfloat(dev / ek0, <, tol[c]);
    hdem_sim_free(sim);
  }
}

/* 3. Oblique impact on a rigid plane in gross sliding (mu = 0.1, no spin,
 * v_t = 4 v_n): the tangential velocity drops by mu (1 + e) v_n and the spin
 * becomes 2.5 mu (1 + e) v_n / R, e being the normal rebound ratio. */
static void
test_oblique(void)
{
  double mu = 0.1, vn = 0.05, vt = 0.2, m = ball_mass(R);
  Hertz th = hertz_theory(m, R, E / (1 - NU * NU), vn);
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {a: {density: 1480 kg/m^3, youngs_modulus: 5e6 Pa, poisson_ratio: 0.3,\n"
      "                friction: %g, restitution: 0.5}, w: {friction: 1.0, restitution: 0.5}}\n"
      "contacts: [{between: [a, w], model: hertz_mindlin}]\n"
      "solver: {timestep: %.17g s, duration: 1 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w}],\n"
      "  balls: [{position: [0, 0, 1.01 mm], radius: 1 mm, material: a,\n"
      "           velocity: [%.17g, 0, %.17g]}]}}\n",
      mu, th.tc / 2000, vt, -vn);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  Impact im = run_impact(sim, 1);
  double e = im.v[2] / vn;
  double dv = vt - im.v[0], dv_th = mu * (1 + e) * vn;
  double w_th = 2.5 * mu * (1 + e) * vn / R;
  g_test_message("rebound ratio %.6f; dv_t %.6g m/s (mu (1+e) v_n = %.6g, %.2e); "
                 "spin %.6g rad/s (2.5 mu (1+e) v_n / R = %.6g, %.2e)",
                 e, dv, dv_th, rel(dv, dv_th), im.w[1], w_th, rel(im.w[1], w_th));
  g_assert_cmpfloat(rel(e, 0.5), <, 0.005);
  g_assert_cmpfloat(rel(dv, dv_th), <, 0.01);
  g_assert_cmpfloat(rel(im.w[1], w_th), <, 0.01);
  g_assert_cmpfloat(fabs(im.w[0]) + fabs(im.w[2]) + fabs(im.v[1]), <, 1e-12);
  hdem_sim_free(sim);
}

/* 4. form: pfc equals the standard form for two identical balls (forces equal
 * to 1e-12 over a damped oblique impact with stick and slip); against a
 * rigid plane PFC's form is softer by 2 sqrt(2) in both Fn and kt. */
static void
test_pfc(void)
{
  const char *forms[] = {"standard", "pfc"};
  GArray *trace[2];
  double G = E / (2 * (1 + NU));
  for (int k = 0; k < 2; k++) {
    char *yaml = g_strdup_printf(
        "hempdem: 1\n"
        "materials: {a: {density: 1480 kg/m^3, shear_modulus: %.17g Pa, poisson_ratio: 0.3,\n"
        "                friction: 0.3, restitution: 0.5}}\n"
        "contacts: [{between: [a, a], model: hertz_mindlin, params: {form: %s}}]\n"
        "solver: {timestep: 1e-7 s, duration: 1 s}\n"
        "machine: {plugin: scene, params: {balls: [\n"
        "  {position: [-0.875 mm, -0.5 mm, 0], radius: 1 mm, material: a,\n"
        "   velocity: [0.25, 0.1, 0]},\n"
        "  {position: [0.875 mm, 0.5 mm, 0], radius: 1 mm, material: a, velocity: [-0.25, 0, 0],\n"
        "   angular_velocity: [50, 0, 0]}]}}\n",
        G, forms[k]);
    HdemSim *sim = test_sim(yaml);
    g_free(yaml);
    trace[k] = g_array_new(FALSE, FALSE, sizeof(double));
    for (int s = 0; s < 8000; s++) {
      test_step(sim, 1);
      g_array_append_vals(trace[k], sim->balls.f[0], 3);
    }
    hdem_sim_free(sim);
  }
  double dmax = 0, fmax = 0, ftmax = 0;
  for (guint s = 0; s < trace[0]->len / 3; s++) {
    const double *a = &g_array_index(trace[0], double, 3 * s),
                 *b = &g_array_index(trace[1], double, 3 * s);
    double d2 = 0, f2 = 0;
    for (int c = 0; c < 3; c++) d2 += (a[c] - b[c]) * (a[c] - b[c]), f2 += a[c] * a[c];
    dmax = MAX(dmax, sqrt(d2));
    fmax = MAX(fmax, sqrt(f2));
    ftmax = MAX(ftmax, fabs(a[2])); /* out of the plane of centres: shear only */
  }
  g_test_message("two identical balls: max |F_pfc - F_standard| = %.3g of the peak force %.6g N "
                 "(peak out-of-plane shear force %.3g N)",
                 dmax / fmax, fmax, ftmax);
  g_assert_cmpfloat(fmax, >, 1e-3);
  g_assert_cmpfloat(ftmax, >, 1e-2 * fmax);
  g_assert_cmpfloat(dmax / fmax, <, 1e-12);
  g_array_free(trace[0], TRUE);
  g_array_free(trace[1], TRUE);

  /* a ball held at overlap d0 on a rigid plane and moved sideways: stuck */
  double d0 = 1e-5, v = 0.01, dt = 1e-7, fn[2], fs[2];
  int steps = 100;
  for (int k = 0; k < 2; k++) {
    char *yaml = g_strdup_printf(
        "hempdem: 1\n"
        "materials: {a: " MAT_A ", w: {friction: 1.0}}\n"
        "contacts: [{between: [a, w], model: hertz_mindlin, params: {form: %s}}]\n"
        "solver: {timestep: %.17g s, duration: 1 s}\n"
        "machine: {plugin: scene, params: {\n"
        "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w}],\n"
        "  balls: [{position: [0, 0, %.17g], radius: 1 mm, material: a, velocity: [%.17g, 0, 0],\n"
        "           fixed: true}]}}\n",
        1.0, forms[k], dt, R - d0, v);
    HdemSim *sim = test_sim(yaml);
    g_free(yaml);
    test_step(sim, steps);
    fn[k] = sim->balls.f[0][2];
    fs[k] = -sim->balls.f[0][0];
    hdem_sim_free(sim);
  }
  double fn_th = 4.0 / 3.0 * E / (1 - NU * NU) * sqrt(R) * pow(d0, 1.5);
  double fs_th = 8 * G / (2 - NU) * sqrt(R * d0) * v * dt * steps;
  g_test_message("ball on rigid plane: Fn %.9g N (Hertz %.9g, %.2e), Fs %.9g N (Mindlin %.9g, "
                 "%.2e); standard / pfc: Fn %.15g, Fs %.15g (2 sqrt 2 = %.15g)",
                 fn[0], fn_th, rel(fn[0], fn_th), fs[0], fs_th, rel(fs[0], fs_th), fn[0] / fn[1],
                 fs[0] / fs[1], 2 * G_SQRT2);
  g_assert_cmpfloat(rel(fn[0], fn_th), <, 1e-6); /* R - d0 is not exact in binary */
  g_assert_cmpfloat(rel(fs[0], fs_th), <, 1e-6);
  g_assert_cmpfloat(rel(fn[0] / fn[1], 2 * G_SQRT2), <, 1e-12);
  g_assert_cmpfloat(rel(fs[0] / fs[1], 2 * G_SQRT2), <, 1e-12);
}

/* 5. timestep: auto for a lone ball = safety x its Rayleigh time
 * pi r sqrt(rho / G) / (0.1631 nu + 0.8766); a rigid wall does not change it. */
static void
test_rayleigh(void)
{
  const char *walls[] = {"", "walls: [{type: plane, point: [0, 0, -5 mm], normal: [0, 0, 1], "
                             "material: w}],"};
  double G = E / (2 * (1 + NU));
  double tr = G_PI * R * sqrt(RHO / G) / (0.1631 * NU + 0.8766);
  for (int c = 0; c < 2; c++) {
    char *yaml = g_strdup_printf("hempdem: 1\n"
                                 "materials: {a: " MAT_A ", w: {friction: 0.5}}\n"
                                 "contacts: [{between: [a, a], model: hertz_mindlin},\n"
                                 "           {between: [a, w], model: hertz_mindlin}]\n"
                                 "solver: {timestep: auto, safety: 0.3, duration: 1 s}\n"
                                 "machine: {plugin: scene, params: {%s\n"
                                 "  balls: [{position: [0, 0, 0], radius: 1 mm, material: a}]}}\n",
                                 0.5, walls[c]);
    HdemSim *sim = test_sim(yaml);
    g_free(yaml);
    test_step(sim, 1);
    g_test_message("case %d: dt %.15g s, 0.3 x Rayleigh time %.15g s (%.2e)", c, sim->run.dt,
                   0.3 * tr, rel(sim->run.dt, 0.3 * tr));
    g_assert_cmpfloat(rel(sim->run.dt, 0.3 * tr), <, 1e-12);
    hdem_sim_free(sim);
  }
}

/* 6. A ball material without elastic constants is an error that names the
 * material and the key. */
static void
test_missing_modulus(void)
{
  const char *cases[][2] = {{"{density: 1480 kg/m^3, poisson_ratio: 0.3}", "youngs_modulus"},
                            {"{density: 1480 kg/m^3, youngs_modulus: 5e6 Pa}", "poisson_ratio"}};
  for (int c = 0; c < 2; c++) {
    char *yaml = g_strdup_printf("hempdem: 1\n"
                                 "materials: {grain: %s}\n"
                                 "contacts: [{between: [grain, grain], model: hertz_mindlin}]\n"
                                 "solver: {timestep: 1e-6 s, duration: 1 s}\n"
                                 "machine: {plugin: scene, params: {balls: [\n"
                                 "  {position: [0, 0, 0], radius: 1 mm, material: grain}]}}\n",
                                 cases[c][0]);
    GError *e = NULL;
    HdemNode *root = hdem_config_load_string(yaml, "test.yaml", &e);
    g_assert_no_error(e);
    g_free(yaml);
    HdemSim *sim = hdem_experiment_setup(root, "test.yaml", test_registry(), TRUE, &e);
    g_assert_null(sim);
    g_assert_nonnull(e);
    g_test_message("case %d: %s", c, e->message);
    char *key = g_strdup_printf("materials.grain.%s", cases[c][1]);
    g_assert_nonnull(strstr(e->message, key));
    g_assert_nonnull(strstr(e->message, "'grain'"));
    g_free(key);
    g_error_free(e);
  }
}

/* 7. Rolling resistance, cdt and epsd: a ball rolling without slip on the
 * rigid plane (v0 along x, w = v0 / li about y, li = R - overlap / 2)
 * decelerates at 5/7 mu_r g and stops after s = 7 v0^2 / (10 mu_r g) (Ai et
 * al. 2011), mu_r the mean of the materials' rolling_friction (cdt) or the
 * params' override (epsd), and the books balance; with rolling: none it
 * rolls on. */
static void
test_rolling(void)
{
  const double v0 = 0.05, mu_r = 0.2, g = 9.81, m = ball_mass(R);
  const double a = 5.0 / 7.0 * mu_r * g, t_stop = v0 / a, s = 7.0 * v0 * v0 / (10.0 * mu_r * g);
  /* resting overlap: m g = 4/3 E* sqrt(R) delta^1.5 against the rigid plane */
  double delta = pow(m * g / (4.0 / 3.0 * E / (1 - NU * NU) * sqrt(R)), 2.0 / 3.0);
  const char *mats[] = {"rolling_friction: 0.1", "rolling_friction: 0.1", ""};
  const char *wmats[] = {", rolling_friction: 0.3", ", rolling_friction: 0.3", ""};
  const char *laws[] = {"rolling: cdt", "rolling: epsd, rolling_friction: 0.2", "rolling: none"};
  for (int c = 0; c < 3; c++) {
    char *yaml = g_strdup_printf(
        "hempdem: 1\n"
        "materials: {a: {density: 1480 kg/m^3, youngs_modulus: 5e6 Pa, poisson_ratio: 0.3,\n"
        "                friction: 0.5, restitution: 0.5%s%s}, w: {friction: 1.0%s}}\n"
        "contacts: [{between: [a, w], model: hertz_mindlin, params: {%s}}]\n"
        "solver: {gravity: [0, 0, -9.81], duration: 10 s, timestep: 1e-6 s}\n"
        "machine: {plugin: scene, params: {\n"
        "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w}],\n"
        "  balls: [{position: [0, 0, %.17g], radius: 1 mm, material: a}]}}\n",
        *mats[c] ? ", " : "", mats[c], wmats[c], laws[c], R - delta);
    HdemSim *sim = test_sim(yaml);
    g_free(yaml);
    sim->measures.want_energy = TRUE;
    test_step(sim, 5000); /* settle */
    sim->balls.v[0][0] = v0;
    sim->balls.w[0][1] = v0 / (0.5 * (R + sim->balls.x[0][2]));
    GError *e = NULL;
    g_assert_true(hdem_sim_forces(sim, &e));
    double e0 = hdem_sim_kinetic_energy(sim) + hdem_sim_potential_energy(sim) + sim->energy.strain +
                sim->energy.contact_dissipation;
    double x0 = sim->balls.x[0][0], t0 = sim->run.time, dev = 0, decel;
    while (sim->run.time - t0 < 0.5 * t_stop) test_step(sim, 1);
    decel = (v0 - sim->balls.v[0][0]) / (sim->run.time - t0);
    while (sim->run.time - t0 < 1.5 * t_stop) {
      test_step(sim, 1);
      double e1 = hdem_sim_kinetic_energy(sim) + hdem_sim_potential_energy(sim) +
                  sim->energy.strain + sim->energy.contact_dissipation;
      dev = MAX(dev, fabs(e1 - e0));
    }
    double dist = sim->balls.x[0][0] - x0, v = sim->balls.v[0][0], w = sim->balls.w[0][1];
    double ek = 0.7 * m * v0 * v0; /* of the rolling ball */
    g_assert_cmpint(sim->stats.contacts, ==, 1);
    hdem_sim_free(sim);
    if (c < 2) {
      g_test_message("%s: deceleration %.6g m/s^2, 5/7 mu_r g = %.6g (%.2e); distance %.6g m, "
                     "7 v0^2 / (10 mu_r g) = %.6g (%.2e); at 1.5 t_stop v = %.3g m/s, w = %.3g "
                     "rad/s; books off by %.2e of the kinetic energy",
                     laws[c], decel, a, rel(decel, a), dist, s, rel(dist, s), v, w, dev / ek);
      g_assert_cmpfloat(rel(decel, a), <, 2e-3);
      g_assert_cmpfloat(rel(dist, s), <, 2e-3);
      g_assert_cmpfloat(fabs(v), <, 1e-3 * v0);
      g_assert_cmpfloat(fabs(w * R), <, 1e-3 * v0);
    } else {
      g_test_message("%s: deceleration %.3g m/s^2, v %.12g m/s; books off by %.2e", laws[c], decel,
                     v, dev / ek);
      g_assert_cmpfloat(fabs(v - v0), <, 1e-9 * v0);
      g_assert_cmpfloat(fabs(decel), <, 1e-9 * a);
    }
    g_assert_cmpfloat(dev / ek, <, 1e-3);
  }
}

/* 8. params.rolling_friction without a rolling law is refused. */
static void
test_rolling_friction_without_law(void)
{
  GError *e = NULL;
  HdemNode *root = hdem_config_load_string(
      "hempdem: 1\n"
      "materials: {a: {density: 1480 kg/m^3, youngs_modulus: 5e6 Pa, poisson_ratio: 0.3}}\n"
      "contacts: [{between: [a, a], model: hertz_mindlin, params: {rolling_friction: 0.2}}]\n"
      "solver: {timestep: 1e-6 s, duration: 1 s}\n"
      "machine: {plugin: scene, params: {balls: [\n"
      "  {position: [0, 0, 0], radius: 1 mm, material: a}]}}\n",
      "test.yaml", &e);
  g_assert_no_error(e);
  HdemSim *sim = hdem_experiment_setup(root, "test.yaml", test_registry(), TRUE, &e);
  g_assert_null(sim);
  g_assert_nonnull(e);
  g_test_message("%s", e->message);
  g_assert_nonnull(strstr(e->message, "rolling"));
  g_error_free(e);
}

/* 9. Two ball-ball models whose histories differ in length: the shear
 * spring alone (a-a) and the shear spring with the rolling law's fields
 * (b-b). The pair list keeps as many values as the longer; each model must
 * read and write only its own. An oblique impact of each pair (spinning
 * balls, so the rolling fields are loaded) must then go exactly, bit for
 * bit, as the same pair alone. */
static HdemSim *
mixed_history_sim(gboolean with_a, gboolean with_b)
{
  const char *pair_a = "{position: [0, 0, 0], radius: 1 mm, material: a, velocity: [0.25, 0.05, 0],"
                       " angular_velocity: [0, 0, 20]},"
                       " {position: [0.0021, 0, 0], radius: 1 mm, material: a,"
                       " velocity: [-0.25, -0.05, 0]}";
  const char *pair_b =
      "{position: [0, 0.01, 0], radius: 1 mm, material: b, velocity: [0.25, 0, 0.04],"
      " angular_velocity: [0, 30, 0]},"
      " {position: [0.0021, 0.01, 0], radius: 1 mm, material: b,"
      " velocity: [-0.25, 0, -0.04]}";
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {a: " MAT_A ", b: " MAT_A "}\n"
      "contacts: [{between: [a, a], model: hertz_mindlin},\n"
      "           {between: [b, b], model: hertz_mindlin, params: {rolling: epsd,"
      " rolling_friction: 0.2}}]\n"
      "solver: {timestep: 1e-6 s, duration: 1 s}\n"
      "machine: {plugin: scene, params: {balls: [%s%s%s]}}\n",
      0.5, 0.5, with_a ? pair_a : "", with_a && with_b ? ", " : "", with_b ? pair_b : "");
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  return sim;
}

static void
test_mixed_history(void)
{
  HdemSim *both = mixed_history_sim(TRUE, TRUE), *a = mixed_history_sim(TRUE, FALSE),
          *b = mixed_history_sim(FALSE, TRUE);
  g_assert_cmpuint(both->nb.pairs.n_hist, >, 3); /* the rolling law's fields are kept */
  gint64 touching = 0;
  for (int s = 0; s < 600; s++) {
    test_step(both, 1), test_step(a, 1), test_step(b, 1);
    touching += both->stats.pair_contacts == 2;
  }
  g_test_message("both pairs in contact for %" G_GINT64_FORMAT " of 600 steps", touching);
  g_assert_cmpint(touching, >, 100);
  for (int k = 0; k < 4; k++) { /* ball ids: a's 0, 1 then b's 2, 3 in `both` */
    HdemSim *alone = k < 2 ? a : b;
    gint64 i = hdem_sim_ball_index(both, k), j = hdem_sim_ball_index(alone, k % 2);
    g_assert_cmpmem(both->balls.x[i], sizeof(double[3]), alone->balls.x[j], sizeof(double[3]));
    g_assert_cmpmem(both->balls.v[i], sizeof(double[3]), alone->balls.v[j], sizeof(double[3]));
    g_assert_cmpmem(both->balls.w[i], sizeof(double[3]), alone->balls.w[j], sizeof(double[3]));
  }
  /* the impacts did something: the spins changed through the contacts */
  g_assert_cmpfloat(fabs(b->balls.w[hdem_sim_ball_index(b, 1)][1]), >, 1.0);
  hdem_sim_free(both);
  hdem_sim_free(a);
  hdem_sim_free(b);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/hertz/normal-impact", test_normal_impact);
  g_test_add_func("/hertz/restitution", test_restitution);
  g_test_add_func("/hertz/exact-equals-closed-form", test_exact_equals_closed_form);
  g_test_add_func("/hertz/energy", test_energy);
  g_test_add_func("/hertz/oblique-sliding", test_oblique);
  g_test_add_func("/hertz/pfc-form", test_pfc);
  g_test_add_func("/hertz/rayleigh-timestep", test_rayleigh);
  g_test_add_func("/hertz/missing-modulus", test_missing_modulus);
  g_test_add_func("/hertz/rolling", test_rolling);
  g_test_add_func("/hertz/rolling-friction-without-law", test_rolling_friction_without_law);
  g_test_add_func("/hertz/mixed-history", test_mixed_history);
  return g_test_run();
}
