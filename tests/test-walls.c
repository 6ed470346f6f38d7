/* test-walls.c — prescribed wall motion, screens and the wall index. */
#include <string.h>

#include <glib/gstdio.h>

#include "build/screen.h"
#include "build/stl.h"
#include "engine/geometry.h"
#include "testutil.h"

#define RHO 1480.0

static double
ball_mass(double r)
{
  return RHO * 4.0 / 3.0 * G_PI * r * r * r;
}

/* A deck vibrating along x (two cosine terms) and z follows the commanded
 * displacement D(t) = sum A (sin(w t + p) - sin p) and velocity
 * V(t) = sum A w cos(w t + p) over 10 periods, to rounding. */
static void
test_vibration(void)
{
  HdemSim *sim = test_sim(
      "hempdem: 1\n"
      "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}, w: {}}\n"
      "contacts: [{between: [a, w], model: linear}]\n"
      "solver: {timestep: 1e-5 s, duration: 1 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  walls: [{type: rectangle, name: deck, center: [0, 0, 0], normal: [0, 0, 1],\n"
      "           u: [1, 0, 0], size: [0.1, 0.1], material: w, motion: {translate: {\n"
      "    x: [{amplitude: 2 mm, frequency: 20 Hz, phase: 35 deg},\n"
      "        {amplitude: 0.5 mm, angular_frequency: 7200 rpm, phase: 0}],\n"
      "    z: [{velocity_amplitude: 0.1 m/s, frequency: 20 Hz, phase: 90 deg}]}}}],\n"
      "  balls: [{position: [0, 0, 0.05], radius: 1 mm, material: a}]}}\n");
  const double A[3] = {2e-3, 0.5e-3, 0.1 / (2 * G_PI * 20)};
  const double w[3] = {2 * G_PI * 20, 7200 * 2 * G_PI / 60, 2 * G_PI * 20};
  const double p[3] = {35 * G_PI / 180, 0, G_PI / 2};
  gint32 deck = hdem_walls_find(&sim->walls, "deck");
  g_assert_cmpint(deck, >=, 0);
  double worst_d = 0, worst_v = 0, worst_prim = 0;
  for (int s = 0; s < 50; s++) {
    test_step(sim, 1000);
    double t = sim->run.time, D[3] = {0}, V[3] = {0};
    for (int k = 0; k < 2; k++) {
      D[0] += A[k] * (sin(w[k] * t + p[k]) - sin(p[k]));
      V[0] += A[k] * w[k] * cos(w[k] * t + p[k]);
    }
    D[2] = A[2] * (sin(w[2] * t + p[2]) - sin(p[2]));
    V[2] = A[2] * w[2] * cos(w[2] * t + p[2]);
    const HdemWall *b = hdem_walls_body(&sim->walls, deck);
    const HdemPrimitive *prim = &g_array_index(sim->walls.prims, HdemPrimitive, b->first_prim);
    for (int k = 0; k < 3; k++) {
      worst_d = MAX(worst_d, fabs(b->d[k] - D[k]));
      worst_v = MAX(worst_v, fabs(b->v[k] - V[k]));
      worst_prim = MAX(worst_prim, fabs(prim->p[k] - D[k]));
    }
  }
  g_test_message("0.5 s of vibration: displacement error %.2e m, velocity error %.2e m/s, "
                 "rectangle centre error %.2e m",
                 worst_d, worst_v, worst_prim);
  g_assert_cmpfloat(worst_d, <, 1e-12);
  g_assert_cmpfloat(worst_v, <, 1e-9);
  g_assert_cmpfloat(worst_prim, <, 1e-12);
  hdem_sim_free(sim);
}

/* A rod spun up about z with a linear ramp is at the angle
 * Omega (t - ramp / 2) once the ramp is over, and spins at Omega t / ramp
 * during it. */
static void
test_rotation_ramp(void)
{
  HdemSim *sim = test_sim(
      "hempdem: 1\n"
      "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}, w: {}}\n"
      "contacts: [{between: [a, w], model: linear}]\n"
      "solver: {timestep: 1e-5 s, duration: 1 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  walls: [{type: segment, name: rod, a: [0.01, 0, 0], b: [0.05, 0, 0], radius: 1 mm,\n"
      "           material: w, motion: {rotate: {axis: [0, 0, 1], point: [0, 0, 0],\n"
      "                                          speed: 1000 rpm, ramp: 10 ms}}}],\n"
      "  balls: [{position: [0, 0, 0.05], radius: 1 mm, material: a}]}}\n");
  const double Omega = 1000 * 2 * G_PI / 60, ramp = 0.01;
  gint32 rod = hdem_walls_find(&sim->walls, "rod");
  test_step(sim, 500);
  const HdemWall *b = hdem_walls_body(&sim->walls, rod);
  g_assert_cmpfloat(fabs(b->w[2] - Omega * sim->run.time / ramp), <, 1e-9 * Omega);
  test_step(sim, 2500);
  double t = sim->run.time, theta = Omega * (t - ramp / 2);
  const HdemPrimitive *prim = &g_array_index(sim->walls.prims, HdemPrimitive, b->first_prim);
  double err = hypot(prim->p[0] - 0.01 * cos(theta), prim->p[1] - 0.01 * sin(theta));
  err = MAX(err, hypot(prim->u[0] - 0.05 * cos(theta), prim->u[1] - 0.05 * sin(theta)));
  g_test_message("after %.0f ms: angle %.4f rad, end error %.2e m, spin %.6g rad/s", 1e3 * t, theta,
                 err, b->w[2]);
  g_assert_cmpfloat(err, <, 1e-12);
  g_assert_cmpfloat(fabs(b->w[2] - Omega), <, 1e-12 * Omega);
  hdem_sim_free(sim);
}

/* A plate spinning about z strikes a resting ball (elastic, frictionless).
 * The plate is far heavier and barely turns during the contact, so the
 * ball leaves with twice the plate's speed at the contact point, and the
 * rotor's work (the time integral of torque times spin) equals the ball's
 * kinetic energy. */
static void
test_rotor_impact(void)
{
  const double Omega = 100.0, R = 1e-3, xb = 0.05;
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {a: {density: %g kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0}, w: {}}\n"
      "contacts: [{between: [a, w], model: linear}]\n"
      "solver: {timestep: 2e-7 s, duration: 1 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  walls: [{type: rectangle, name: rotor, center: [0.05, 0, 0], normal: [0, 1, 0],\n"
      "           u: [1, 0, 0], size: [0.08, 0.02], material: w, pivot: [0, 0, 0],\n"
      "           motion: {rotate: {axis: [0, 0, 1], point: [0, 0, 0], speed: %g rad/s}}}],\n"
      "  balls: [{position: [%g, 0.0035, 0], radius: 1 mm, material: a}]}}\n",
      RHO, Omega, xb);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  gint32 rotor = hdem_walls_find(&sim->walls, "rotor");
  const HdemWall *b = hdem_walls_body(&sim->walls, rotor);
  double torque_work = 0, prev = 0, t_in = NAN, t_out = NAN;
  for (gint64 s = 0; s < 2000000 && isnan(t_out); s++) {
    test_step(sim, 1);
    double P = -b->torque[2] * b->w[2];
    torque_work += 0.5 * (prev + P) * sim->run.dt;
    prev = P;
    if (b->contacts && isnan(t_in)) t_in = sim->run.time;
    if (!b->contacts && !isnan(t_in)) t_out = sim->run.time;
  }
  g_assert_false(isnan(t_out));
  test_step(sim, 10);
  const double *v = sim->balls.v[0];
  double m = ball_mass(R), ke = 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  /* the plate's surface (y = 0 in its frame) meets the ball's surface at x = xb */
  double v_expect = 2 * Omega * xb;
  g_test_message("contact %.3g us; ball speed %.6g m/s (2 w r = %.6g); rotor work %.6g J "
                 "(torque integral %.6g J), ball kinetic energy %.6g J",
                 1e6 * (t_out - t_in), hypot(v[0], v[1]), v_expect, b->work, torque_work, ke);
  g_assert_cmpfloat(rel(hypot(v[0], v[1]), v_expect), <, 0.02);
  g_assert_cmpfloat(rel(b->work, ke), <, 0.01);
  g_assert_cmpfloat(rel(torque_work, ke), <, 0.01);
  /* the sweeping plate renews the ball-wall list, not the pair list */
  g_test_message("neighbour rebuilds: %" G_GINT64_FORMAT " full, %" G_GINT64_FORMAT
                 " of the ball-wall list alone",
                 sim->nb.builds, sim->nb.wall_builds);
  g_assert_cmpint(sim->nb.wall_builds, >, 4 * sim->nb.builds);
  hdem_sim_free(sim);
}

/* The index over a body's primitives returns what testing every primitive
 * returns, entry for entry, for a cylindrical screen of ~2000 wires with a
 * plane in the same body, before and after the body has moved and turned. */
static void
test_index_matches_brute(void)
{
  HdemWalls w;
  hdem_walls_init(&w);
  double pivot[3] = {0, 0, 0};
  gint32 body = hdem_walls_create(&w, "screen", 0, pivot);
  HdemScreen s = {sizeof s, HDEM_SCREEN_CYLINDER, {0, 0, 0}, {0, 0, 1}};
  s.radius = 0.1;
  s.height = 0.1;
  s.opening = 5e-3;
  s.wire_diameter = 1e-3;
  GError *e = NULL;
  g_assert_true(hdem_walls_add_screen(&w, body, &s, &e));
  g_assert_no_error(e);
  HdemPrimitive plane = {sizeof plane, HDEM_PRIM_PLANE, {0, 0, -0.01}, {0, 0, 1}};
  g_assert_true(hdem_walls_add_primitive(&w, body, &plane, &e));
  g_test_message("cylindrical screen: %" G_GINT64_FORMAT " wires, openings %.3g mm (rings), "
                 "%.3g mm (axial)",
                 (gint64)s.n_wires, 1e3 * s.made_opening[0], 1e3 * s.made_opening[1]);
  g_assert_cmpint(s.n_wires, >, 1000);
  g_assert_cmpfloat(s.made_opening[0], <=, s.opening * (1 + 1e-12));
  g_assert_cmpfloat(s.made_opening[1], <=, s.opening * (1 + 1e-12));
  GRand *rng = g_rand_new_with_seed(7);
  GArray *a = g_array_new(FALSE, FALSE, sizeof(int32_t));
  GArray *ref = g_array_new(FALSE, FALSE, sizeof(int32_t));
  GArray *scratch = g_array_new(FALSE, FALSE, sizeof(int32_t));
  for (int pass = 0; pass < 2; pass++) {
    if (pass == 1) { /* a vibrating, spinning pose */
      HdemWallMotion m = {sizeof m};
      HdemMotionTerm term = {sizeof term, {1, 0.3, 0}, 0.2, 50.0, 0.4};
      m.n_terms = 1;
      m.terms = &term;
      m.axis[2] = 1;
      m.point[0] = m.point[1] = m.point[2] = NAN;
      m.angular_speed = 30;
      hdem_walls_set_motion(&w, body, hdem_motion_new(&m, &e), 0.0);
      g_assert_no_error(e);
      hdem_walls_move(&w, 0.0123, 0.0123);
    }
    hdem_walls_index_update(&w);
    gint64 hits = 0;
    for (int k = 0; k < 4000; k++) {
      double c[3] = {g_rand_double_range(rng, -0.12, 0.12), g_rand_double_range(rng, -0.12, 0.12),
                     g_rand_double_range(rng, -0.02, 0.12)};
      double r = g_rand_double_range(rng, 0.5e-3, 4e-3);
      g_array_set_size(a, 0);
      g_array_set_size(ref, 0);
      hdem_walls_candidates(&w, c, r, 0.5e-3, a, scratch);
      hdem_walls_candidates_brute(&w, c, r, 0.5e-3, ref);
      g_assert_cmpuint(a->len, ==, ref->len);
      g_assert_cmpmem(a->data, a->len * sizeof(int32_t), ref->data, ref->len * sizeof(int32_t));
      hits += a->len;
    }
    g_test_message("pass %d: %" G_GINT64_FORMAT " wall candidates for 4000 balls, all equal", pass,
                   hits);
    g_assert_cmpint(hits, >, 400); /* near the wires and the plane: ~10 % of the balls */
  }
  g_array_free(a, TRUE);
  g_array_free(ref, TRUE);
  g_array_free(scratch, TRUE);
  g_rand_free(rng);
  hdem_walls_clear(&w);
}

/* A flat screen (opening 5 mm, wire 1 mm): a 4 mm ball over an opening falls
 * through, a 6 mm ball stays on it, a 30 mm bonded fibre of 2 mm balls lying
 * flat stays on it although each of its balls would fit through. */
static void
test_screen_passage(void)
{
  HdemSim *sim = test_sim(
      "hempdem: 1\n"
      "materials: {a: {density: 1480 kg/m^3, kn: 1e4 N/m, ks: 1e4 N/m, friction: 0.3}, w: {}}\n"
      "contacts: [{between: [a, a], model: linear, params: {damping_normal: 0.3}},\n"
      "           {between: [a, w], model: linear, params: {damping_normal: 0.3}}]\n"
      "bonds: {glue: {model: parallel_bond, params: {kn: 1e10 Pa/m, ks: 1e10 Pa/m,\n"
      "        tensile_strength: 1e12 Pa, shear_strength: 1e12 Pa}}}\n"
      "solver: {timestep: 5e-6 s, gravity: [0, 0, -9.81], duration: 1 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  walls: [{type: screen, shape: flat, name: screen, center: [0, 0, 0], normal: [0, 0, 1],\n"
      "           u: [1, 0, 0], size: [0.048, 0.048], opening: 5 mm, wire_diameter: 1 mm,\n"
      "           material: w}],\n"
      "  balls: [{position: [3 mm, 3 mm, 5 mm], radius: 2 mm, material: a},\n"
      "          {position: [-9 mm, -9 mm, 6 mm], radius: 3 mm, material: a}],\n"
      "  particles: [{template: fibre, length: 30 mm, diameter: 2 mm, as: cluster, bond: glue,\n"
      "               material: a, position: [0, 15 mm, 3 mm]}]}}\n");
  g_assert_cmpint(sim->balls.n, ==, 2 + 16);
  test_step(sim, 60000); /* 0.3 s */
  const HdemBalls *B = &sim->balls;
  double z_small = NAN, z_large = NAN, z_fibre = HUGE_VAL;
  for (gint64 i = 0; i < B->n; i++) {
    if (B->id[i] == 0)
      z_small = B->x[i][2];
    else if (B->id[i] == 1)
      z_large = B->x[i][2];
    else
      z_fibre = MIN(z_fibre, B->x[i][2]);
  }
  g_test_message("after 0.3 s: small ball z = %.2f mm, large ball z = %.2f mm, lowest fibre "
                 "ball z = %.2f mm",
                 1e3 * z_small, 1e3 * z_large, 1e3 * z_fibre);
  g_assert_cmpfloat(z_small, <, -0.2); /* fell freely ~0.44 m: well below the screen */
  g_assert_cmpfloat(z_large, >, 0.5e-3);
  g_assert_cmpfloat(z_fibre, >, 0.0);
  hdem_sim_free(sim);
}

/* Bad motion input names the key. */
static void
test_motion_errors(void)
{
  const char *bad[][2] = {
      {"motion: {translate: {x: [{amplitude: 1 mm, velocity_amplitude: 1 m/s, frequency: 1 Hz}]}}",
       "either amplitude"},
      {"motion: {translate: {x: [{amplitude: 1 mm}]}}", "angular_frequency"},
      {"motion: {rotate: {axis: [0, 0, 0], speed: 10 rad/s}}", "axis must not be zero"},
      {"motion: {}", "rotate: or translate:"},
      {"velocity: [1, 0, 0], motion: {rotate: {axis: [0, 0, 1], speed: 1 rad/s}}", "either motion"},
  };
  for (guint k = 0; k < G_N_ELEMENTS(bad); k++) {
    char *yaml = g_strdup_printf(
        "hempdem: 1\n"
        "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}, w: {}}\n"
        "contacts: [{between: [a, w], model: linear}]\n"
        "solver: {timestep: 1e-5 s, duration: 1 s}\n"
        "machine: {plugin: scene, params: {\n"
        "  walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w, %s}],\n"
        "  balls: [{position: [0, 0, 0.05], radius: 1 mm, material: a}]}}\n",
        bad[k][0]);
    GError *e = NULL;
    HdemNode *root = hdem_config_load_string(yaml, "test.yaml", &e);
    g_assert_no_error(e);
    HdemSim *sim = hdem_experiment_setup(root, "test.yaml", test_registry(), TRUE, &e);
    g_assert_null(sim);
    g_assert_nonnull(e);
    g_test_message("%s", e->message);
    g_assert_true(g_str_has_prefix(e->message, "test.yaml:6:"));
    g_assert_nonnull(strstr(e->message, bad[k][1]));
    g_error_free(e);
    g_free(yaml);
  }
}

/* ---------------- mesh walls (STL) ---------------- */

/* The square [-h, h]^2 at height z, split along its diagonal from (-h, -h)
 * to (h, h): facets (A, B, C) and (A, C, D), coordinates in mm. */
static const double SQ[2][3][3] = {{{-50, -50, 0}, {50, -50, 0}, {50, 50, 0}},
                                   {{-50, -50, 0}, {50, 50, 0}, {-50, 50, 0}}};

static char *
tmp_path(const char *dir, const char *name)
{
  return g_build_filename(dir, name, NULL);
}

/* A fresh temporary directory for one test and the path of sq.stl in it. */
typedef struct {
  char *dir, *stl;
} StlTmp;

static StlTmp
stl_tmp(void)
{
  GError *e = NULL;
  StlTmp t = {g_dir_make_tmp("hempdem-stl-XXXXXX", &e), NULL};
  g_assert_no_error(e);
  t.stl = tmp_path(t.dir, "sq.stl");
  return t;
}

/* Removes sq.stl and the directory, which must then be empty. */
static void
stl_tmp_free(StlTmp *t)
{
  g_remove(t->stl);
  g_assert_cmpint(g_rmdir(t->dir), ==, 0);
  g_free(t->stl);
  g_free(t->dir);
}

static void
write_ascii_stl(const char *path, const double (*f)[3][3], int n)
{
  GString *s = g_string_new("solid square\n");
  for (int k = 0; k < n; k++) {
    g_string_append(s, "  facet normal 0 0 1\n    outer loop\n");
    for (int c = 0; c < 3; c++)
      g_string_append_printf(s, "      vertex %.17g %.17g %.17g\n", f[k][c][0], f[k][c][1],
                             f[k][c][2]);
    g_string_append(s, "    endloop\n  endfacet\n");
  }
  g_string_append(s, "endsolid square\n");
  g_assert_true(g_file_set_contents(path, s->str, (gssize)s->len, NULL));
  g_string_free(s, TRUE);
}

static void
write_binary_stl(const char *path, const double (*f)[3][3], int n)
{
  gsize size = 84 + 50 * (gsize)n;
  guint8 *b = g_malloc0(size);
  memcpy(b, "solid but binary", 16); /* a header that starts like ASCII */
  guint32 count = GUINT32_TO_LE((guint32)n);
  memcpy(b + 80, &count, 4);
  for (int k = 0; k < n; k++) {
    float v[12] = {0, 0, 1};
    for (int c = 0; c < 3; c++)
      for (int a = 0; a < 3; a++) v[3 + 3 * c + a] = (float)f[k][c][a];
    memcpy(b + 84 + 50 * k, v, sizeof v); /* little-endian hosts (x86, arm) */
  }
  g_assert_true(g_file_set_contents(path, (const char *)b, (gssize)size, NULL));
  g_free(b);
}

/* ASCII and binary STL of the same square give the same mesh: 4 vertices
 * (corners shared by coordinate), 2 triangles, scaled to metres. */
static void
test_stl_ascii_binary(void)
{
  StlTmp tmp = stl_tmp();
  const char *a = tmp.stl;
  char *b = tmp_path(tmp.dir, "b.stl");
  write_ascii_stl(a, SQ, 2);
  write_binary_stl(b, SQ, 2);
  HdemStlMesh ma, mb;
  GError *e = NULL;
  g_assert_true(hdem_stl_read(a, 0.001, &ma, &e));
  g_assert_no_error(e);
  g_assert_true(hdem_stl_read(b, 0.001, &mb, &e));
  g_assert_no_error(e);
  g_assert_false(ma.binary);
  g_assert_true(mb.binary);
  g_assert_cmpuint(ma.verts->len, ==, 4);
  g_assert_cmpuint(ma.tris->len, ==, 2);
  g_assert_cmpuint(mb.verts->len, ==, ma.verts->len);
  g_assert_cmpuint(mb.tris->len, ==, ma.tris->len);
  g_assert_cmpmem(ma.verts->data, 4 * sizeof(double[3]), mb.verts->data, 4 * sizeof(double[3]));
  g_assert_cmpmem(ma.tris->data, 2 * sizeof(int32_t[3]), mb.tris->data, 2 * sizeof(int32_t[3]));
  const double *v = ((const double(*)[3])ma.verts->data)[2];
  g_assert_cmpfloat(v[0], ==, 0.05); /* the third corner, 50 mm */
  g_assert_cmpfloat(v[1], ==, 0.05);
  hdem_stl_mesh_clear(&ma);
  hdem_stl_mesh_clear(&mb);
  g_remove(b);
  g_free(b);
  stl_tmp_free(&tmp);
}

/* A ball on the floor `floor` (a YAML wall entry) under gravity, at x, y. */
static HdemSim *
ball_on(const char *dir, const char *floor, double x, double y, double z, double vx, double wy,
        const char *extra)
{
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}, "
      "w: {friction: 0.5}}\n"
      "contacts: [{between: [a, w], model: linear}]\n"
      "solver: {timestep: 1e-6 s, gravity: [0, 0, -9.81], damping: {local: %s}, duration: 1 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  walls: [%s],\n"
      "  balls: [{position: [%.17g, %.17g, %.17g], velocity: [%.17g, 0, 0],\n"
      "           angular_velocity: [0, %.17g, 0], radius: 1 mm, material: a}]}}\n",
      extra, floor, x, y, z, vx, wy);
  char *cfg = tmp_path(dir, "test.yaml");
  GError *e = NULL;
  HdemNode *root = hdem_config_load_string(yaml, cfg, &e);
  g_assert_no_error(e);
  HdemSim *sim = hdem_experiment_setup(root, cfg, test_registry(), TRUE, &e);
  g_assert_no_error(e);
  g_assert_nonnull(sim);
  g_free(cfg);
  g_free(yaml);
  return sim;
}

#define MESH_FLOOR  "{name: floor, type: mesh, file: sq.stl, scale: 0.001, material: w}"
#define PLANE_FLOOR "{name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: w}"

/* A ball dropped on an STL floor settles at the height and with the wall
 * force it has on a plane, in the middle of a triangle and on the shared
 * diagonal (one contact there, not two). */
static void
test_stl_rest(void)
{
  StlTmp tmp = stl_tmp();
  const char *dir = tmp.dir, *a = tmp.stl;
  write_ascii_stl(a, SQ, 2);
  const double R = 1e-3, mg = ball_mass(R) * 9.81;
  const double at[2][2] = {{0.01, -0.02}, {0.013, 0.013}}; /* a face, the diagonal */
  for (int k = 0; k < 2; k++) {
    HdemSim *sm = ball_on(dir, MESH_FLOOR, at[k][0], at[k][1], 1.05 * R, 0, 0, "0.7");
    HdemSim *sp = ball_on(dir, PLANE_FLOOR, at[k][0], at[k][1], 1.05 * R, 0, 0, "0.7");
    test_step(sm, 40000);
    test_step(sp, 40000);
    const HdemWall *fm = hdem_walls_body(&sm->walls, hdem_walls_find(&sm->walls, "floor"));
    const HdemWall *fp = hdem_walls_body(&sp->walls, hdem_walls_find(&sp->walls, "floor"));
    double zm = sm->balls.x[0][2], zp = sp->balls.x[0][2];
    g_test_message("%s: ball z %.12g mm on the mesh, %.12g mm on the plane (overlap %.4g nm); "
                   "floor force %.9g N (%" G_GINT64_FORMAT " contacts) vs %.9g N, m g = %.9g N",
                   k ? "on the diagonal" : "on a face", 1e3 * zm, 1e3 * zp, 1e9 * (R - zp),
                   fm->force[2], fm->contacts, fp->force[2], mg);
    g_assert_cmpint(fm->contacts, ==, 1);
    g_assert_cmpfloat(fabs(zm - zp), <, 1e-15);
    g_assert_cmpfloat(rel(fm->force[2], fp->force[2]), <, 1e-9);
    g_assert_cmpfloat(rel(fm->force[2], -mg), <, 1e-6);
    hdem_sim_free(sm);
    hdem_sim_free(sp);
  }
  stl_tmp_free(&tmp);
}

/* A ball rolling without slip at 0.1 m/s across the diagonal edge of the
 * two-triangle floor feels no bump: the floor's normal force stays m g and
 * the ball keeps its height and speed. */
static void
test_stl_roll_edge(void)
{
  StlTmp tmp = stl_tmp();
  const char *dir = tmp.dir, *a = tmp.stl;
  write_ascii_stl(a, SQ, 2);
  const double R = 1e-3, m = ball_mass(R), mg = m * 9.81, v0 = 0.1;
  const double z0 = R - mg / 5e4; /* at rest on the linear spring */
  HdemSim *sim = ball_on(dir, MESH_FLOOR, -0.003, 0.0, z0, v0, v0 / R, "0");
  const HdemWall *f = hdem_walls_body(&sim->walls, hdem_walls_find(&sim->walls, "floor"));
  double fmin = HUGE_VAL, fmax = -HUGE_VAL, zmin = HUGE_VAL, zmax = -HUGE_VAL;
  gint64 most = 0;
  for (int s = 0; s < 60000; s++) { /* 60 ms: 6 mm, across x = y = 0 */
    test_step(sim, 1);
    fmin = MIN(fmin, -f->force[2]);
    fmax = MAX(fmax, -f->force[2]);
    zmin = MIN(zmin, sim->balls.x[0][2]);
    zmax = MAX(zmax, sim->balls.x[0][2]);
    most = MAX(most, f->contacts);
  }
  const double *v = sim->balls.v[0];
  double speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  g_test_message("rolled to x = %.3f mm: normal force %.9g .. %.9g N (m g = %.9g N), z %.9g .. "
                 "%.9g mm, speed %.9g m/s (start %.3g), at most %" G_GINT64_FORMAT " contacts",
                 1e3 * sim->balls.x[0][0], fmin, fmax, mg, 1e3 * zmin, 1e3 * zmax, speed, v0, most);
  g_assert_cmpfloat(sim->balls.x[0][0], >, 0.002); /* it crossed the diagonal */
  g_assert_cmpint(most, ==, 1);
  g_assert_cmpfloat(rel(fmin, mg), <, 1e-6);
  g_assert_cmpfloat(rel(fmax, mg), <, 1e-6);
  g_assert_cmpfloat(zmax - zmin, <, 1e-12);
  g_assert_cmpfloat(rel(speed, v0), <, 1e-6);
  hdem_sim_free(sim);
  stl_tmp_free(&tmp);
}

/* A ball rolling from rest down a 15 degree incline made of two triangles
 * crosses their shared diagonal while static friction (the shear spring)
 * holds 2/7 m g sin(theta): the spring passes to the next triangle, so the
 * ball goes on as on a plane primitive of the same incline, instead of
 * slipping while a new spring builds up from zero. */
static void
test_stl_roll_down_across_edge(void)
{
  StlTmp tmp = stl_tmp();
  const char *dir = tmp.dir, *a = tmp.stl;
  const double th = 15 * G_PI / 180, t = tan(th), R = 1e-3;
  double tilted[2][3][3];
  for (int k = 0; k < 2; k++)
    for (int c = 0; c < 3; c++) {
      tilted[k][c][0] = SQ[k][c][0], tilted[k][c][1] = SQ[k][c][1];
      tilted[k][c][2] = -t * SQ[k][c][0]; /* z = -x tan(theta): down along +x */
    }
  write_ascii_stl(a, (const double(*)[3][3])tilted, 2);
  const double mg = ball_mass(R) * 9.81, n[3] = {sin(th), 0, cos(th)};
  const double d = R - mg * cos(th) / 5e4; /* centre from the surface, at rest */
  const double x0 = -0.003 + d * n[0], z0 = t * 0.003 + d * n[2];
  char plane[256];
  g_snprintf(plane, sizeof plane,
             "{name: floor, type: plane, point: [0, 0, 0], normal: [%.17g, 0, %.17g], "
             "material: w}",
             n[0], n[2]);
  HdemSim *sm = ball_on(dir, MESH_FLOOR, x0, 0.0, z0, 0, 0, "0");
  HdemSim *sp = ball_on(dir, plane, x0, 0.0, z0, 0, 0, "0");
  for (int s = 0; s < 90000; s++) test_step(sm, 1), test_step(sp, 1); /* 90 ms */
  const double *vm = sm->balls.v[0], *vp = sp->balls.v[0];
  const double *wm = sm->balls.w[0], *wp = sp->balls.w[0];
  double dv = 0, dw = 0, v = 0;
  for (int k = 0; k < 3; k++) {
    dv = MAX(dv, fabs(vm[k] - vp[k])), dw = MAX(dw, fabs(wm[k] - wp[k]));
    v += vp[k] * vp[k];
  }
  v = sqrt(v);
  g_test_message("rolled to x = %.3f mm at %.6g m/s (5/7 g sin t: %.6g); mesh - plane: "
                 "velocity %.3g m/s, spin %.3g rad/s",
                 1e3 * sm->balls.x[0][0], v, 5.0 / 7.0 * 9.81 * sin(th) * 0.09, dv, dw);
  g_assert_cmpfloat(sm->balls.x[0][0], >, 0.002);                        /* across the diagonal */
  g_assert_cmpfloat(rel(v, 5.0 / 7.0 * 9.81 * sin(th) * 0.09), <, 2e-3); /* rolling */
  g_assert_cmpfloat(dv, <, 1e-9 * v); /* measured 2e-12 m/s; 2.6e-6 with a new spring */
  g_assert_cmpfloat(dw, <, 1e-9 * v / R);
  hdem_sim_free(sm);
  hdem_sim_free(sp);
  stl_tmp_free(&tmp);
}

/* Degenerate facets are dropped with a warning that names the file; a
 * moving mesh carries its triangles (every corner moves with the body). */
static void
test_stl_degenerate_and_motion(void)
{
  StlTmp tmp = stl_tmp();
  const char *dir = tmp.dir, *a = tmp.stl;
  double f[3][3][3];
  memcpy(f, SQ, sizeof SQ);
  const double flat[3][3] = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}}; /* collinear */
  memcpy(f[2], flat, sizeof flat);
  write_binary_stl(a, (const double(*)[3][3])f, 3);
  HdemSim *sim = ball_on(dir,
                         "{name: floor, type: mesh, file: sq.stl, scale: 0.001, material: w, "
                         "motion: {rotate: {axis: [0, 0, 1], point: [0, 0, 0], speed: 10 rad/s}, "
                         "translate: {velocity: [0, 0, -0.01]}}}",
                         0, 0, 0.01, 0, 0, "0");
  const HdemWall *b = hdem_walls_body(&sim->walls, hdem_walls_find(&sim->walls, "floor"));
  g_assert_cmpuint(b->n_prims, ==, 2);
  gboolean warned = FALSE;
  for (guint k = 0; k < sim->measures.warnings->len; k++) {
    const char *w = g_ptr_array_index(sim->measures.warnings, k);
    g_test_message("warning: %s", w);
    warned |= strstr(w, "sq.stl") && strstr(w, "dropped 1 of its 3 triangles: zero area") &&
              strstr(w, "test.yaml:6:");
  }
  g_assert_true(warned);
  test_step(sim, 1000);
  double t = sim->run.time, th = 10 * t;
  const HdemPrimitive *p = &g_array_index(sim->walls.prims, HdemPrimitive, b->first_prim);
  /* corner p of the first triangle: (-50, -50, 0) mm turned by th, lowered by 0.01 t */
  double ex = -0.05 * cos(th) + 0.05 * sin(th), ey = -0.05 * sin(th) - 0.05 * cos(th);
  double err = fmax(fabs(p->p[0] - ex), fmax(fabs(p->p[1] - ey), fabs(p->p[2] + 0.01 * t)));
  g_test_message("after %.3g s the first corner is %.3g m from its prescribed place", t, err);
  g_assert_cmpfloat(err, <, 1e-12);
  hdem_sim_free(sim);
  stl_tmp_free(&tmp);
}

/* The contacts a sphere (c, r) has with the walls after the mesh rule:
 * count, and the smallest distance. */
static int
owned_contacts(HdemWalls *w, const double c[3], double r, double *dmin, GArray *cand,
               GArray *scratch)
{
  g_array_set_size(cand, 0);
  hdem_walls_candidates(w, c, r, 0.0, cand, scratch);
  const int32_t *row = (const int32_t *)cand->data;
  int n = 0;
  *dmin = HUGE_VAL;
  for (guint k = 0; k < cand->len; k++) {
    double d, normal[3];
    const HdemPrimitive *p = &g_array_index(w->prims, HdemPrimitive, row[k]);
    if (!hdem_primitive_query(p, c, r, 0.0, &d, normal) || !(d < r)) continue;
    if (!hdem_walls_contact_owned(w, row[k], c, r, d, row, cand->len)) continue;
    n++;
    *dmin = MIN(*dmin, d);
  }
  return n;
}

/* A mesh of nx x ny squares (side h, two triangles each) at z = f(x): a
 * flat floor, a valley or a ridge along y. */
static void
add_sheet(HdemWalls *w, int nx, int ny, double h, double slope)
{
  gint32 body = hdem_walls_create(w, "sheet", 0, NULL);
  GArray *v = g_array_new(FALSE, FALSE, sizeof(double[3]));
  GArray *t = g_array_new(FALSE, FALSE, sizeof(int32_t[3]));
  for (int j = 0; j <= ny; j++)
    for (int i = 0; i <= nx; i++) {
      double x = (i - nx / 2) * h, p[3] = {x, (j - ny / 2) * h, slope * fabs(x)};
      g_array_append_val(v, p);
    }
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      int32_t a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      int32_t t1[3] = {a, b, c}, t2[3] = {a, c, d};
      g_array_append_val(t, t1);
      g_array_append_val(t, t2);
    }
  GError *e = NULL;
  g_assert_true(hdem_walls_add_mesh(w, body, (const double(*)[3])v->data, v->len,
                                    (const int32_t(*)[3])t->data, t->len, &e));
  g_assert_no_error(e);
  g_array_free(v, TRUE);
  g_array_free(t, TRUE);
  hdem_walls_index_update(w);
}

/* Where triangles meet. A ball over a flat mesh of triangles much smaller
 * than itself (each ball overlaps up to ~20 of them) has exactly one
 * contact, at its height, wherever it is (faces, edges, corners shared by
 * six triangles). In a valley it keeps one contact per face; over a ridge
 * one. */
static void
test_mesh_contact_rule(void)
{
  GArray *cand = g_array_new(FALSE, FALSE, sizeof(int32_t));
  GArray *scratch = g_array_new(FALSE, FALSE, sizeof(int32_t));
  GRand *rng = g_rand_new_with_seed(11);
  const double r = 2e-3, h = 0.5e-3;
  HdemWalls w;
  hdem_walls_init(&w);
  add_sheet(&w, 16, 16, h, 0.0);
  int worst_n = 1, hits = 0;
  double worst_d = 0;
  for (int k = 0; k < 20000; k++) {
    /* on grid lines and corners too: a third of the samples snapped to them */
    double c[3] = {g_rand_double_range(rng, -1.5e-3, 1.5e-3),
                   g_rand_double_range(rng, -1.5e-3, 1.5e-3), g_rand_double_range(rng, 0.2, 1) * r};
    if (k % 3 == 1) c[0] = h * round(c[0] / h);
    if (k % 3 == 2) c[0] = h * round(c[0] / h), c[1] = h * round(c[1] / h);
    if (k % 5 == 4) c[1] = c[0]; /* on a diagonal */
    double d;
    int n = owned_contacts(&w, c, r, &d, cand, scratch);
    hits += (int)cand->len;
    if (n != 1) worst_n = n;
    if (n == 1) worst_d = MAX(worst_d, fabs(d - c[2]));
  }
  g_test_message("flat mesh of 512 triangles, 20000 balls: %d candidates, always %s contact, "
                 "distance error %.2g m",
                 hits, worst_n == 1 ? "one" : "NOT one", worst_d);
  g_assert_cmpint(worst_n, ==, 1);
  g_assert_cmpfloat(worst_d, <, 1e-18);
  g_assert_cmpint(hits, >, 5 * 20000); /* many triangles near each ball */
  hdem_walls_clear(&w);

  /* valley z = |x|: a ball on its axis touches both faces */
  hdem_walls_init(&w);
  add_sheet(&w, 8, 8, h, 1.0);
  double d, c[3] = {0, 0.1e-3, 0.99 * r * sqrt(2.0)};
  g_assert_cmpint(owned_contacts(&w, c, r, &d, cand, scratch), ==, 2);
  g_assert_cmpfloat(fabs(d - c[2] / sqrt(2.0)), <, 1e-15);
  hdem_walls_clear(&w);

  /* ridge z = -|x|: over it, and beside it on one face */
  hdem_walls_init(&w);
  add_sheet(&w, 8, 8, h, -1.0);
  double top[3] = {0, 0.1e-3, 0.9 * r}, side[3] = {1.5e-3, 0.1e-3, 0.5e-3}; /* ridge at 1.58 mm */
  g_assert_cmpint(owned_contacts(&w, top, r, &d, cand, scratch), ==, 1);
  g_assert_cmpfloat(fabs(d - 0.9 * r), <, 1e-15);
  g_assert_cmpint(owned_contacts(&w, side, r, &d, cand, scratch), ==, 1);
  g_assert_cmpfloat(fabs(d - 2e-3 / sqrt(2.0)), <, 1e-15);
  hdem_walls_clear(&w);
  g_rand_free(rng);
  g_array_free(cand, TRUE);
  g_array_free(scratch, TRUE);
}

/* ---------------- cones ---------------- */

/* A hopper (a cone, inner side) of half-angle theta from its vertical axis, radius
 * 5 mm at the bottom (z = 0), 40 mm tall; a ball of radius R at height zc, touching
 * the wall from inside at distance `dist` from it. */
static HdemSim *
ball_in_hopper(double theta, double friction, double damping, double zc, double dist)
{
  const double rb = 5e-3, H = 0.04, rt = rb + H * tan(theta);
  /* in the half-plane through the axis the wall is the line rho = rb + z tan(theta);
   * the centre lies dist inside it along its normal (-cos, sin) */
  double rho = rb + zc * tan(theta) - dist / cos(theta);
  char *yaml = g_strdup_printf(
      "hempdem: 1\n"
      "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: %.17g}, "
      "w: {friction: %.17g}}\n"
      "contacts: [{between: [a, w], model: linear}]\n"
      "solver: {timestep: 1e-6 s, gravity: [0, 0, -9.81], damping: {local: %.17g}, "
      "duration: 1 s}\n"
      "machine: {plugin: scene, params: {\n"
      "  walls: [{name: hopper, type: cone, point: [0, 0, 0], axis: [0, 0, 2], "
      "radius_bottom: %.17g, radius_top: %.17g, height: %.17g, side: inner, material: w}],\n"
      "  balls: [{position: [%.17g, %.17g, %.17g], radius: 1 mm, material: a}]}}\n",
      friction, friction, damping, rb, rt, H, rho * cos(0.3), rho * sin(0.3), zc);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  return sim;
}

/* The wall's distance and normal at the ball (the query the engine makes). */
static void
hopper_contact(HdemSim *sim, double *dist, double normal[3])
{
  const HdemWall *w = hdem_walls_body(&sim->walls, hdem_walls_find(&sim->walls, "hopper"));
  const HdemPrimitive *p = &g_array_index(sim->walls.prims, HdemPrimitive, w->first_prim);
  g_assert_true(hdem_primitive_query(p, sim->balls.x[0], sim->balls.radius[0], 0, dist, normal));
}

/* A ball at rest on the inside of a hopper wall inclined theta = 60 degrees from the
 * vertical axis, held by friction (mu = 0.9 > cot theta = 0.577; its spin fixed, so
 * that it cannot roll down). In the half-plane through the axis the wall pushes along
 * its normal (-cos theta, sin theta) (towards the axis and up) and, by friction,
 * along itself; at rest the two balance the weight: the wall force is m g, its normal part
 * N = m g sin theta, the friction part m g cos theta, and the spring's overlap
 * N / kn. (A frictionless ball cannot rest on one side of a cone. The sum of the
 * normal forces m g / sin theta holds for a ball touching the cone all round, a
 * ring contact, which one closest-point contact per cone does not model.) */
static void
test_cone_rest(void)
{
  const double theta = G_PI / 3, R = 1e-3, m = ball_mass(R), mg = m * 9.81, kn = 5e4;
  HdemSim *sim = ball_in_hopper(theta, 0.9, 0.7, 0.02, R);
  sim->balls.flags[0] |= HDEM_BALL_FIX_SPIN;
  test_step(sim, 40000); /* 40 ms: hundreds of contact periods */
  const HdemWall *w = hdem_walls_body(&sim->walls, hdem_walls_find(&sim->walls, "hopper"));
  double dist, nrm[3];
  hopper_contact(sim, &dist, nrm);
  const double *F = w->force; /* the ball's load on the wall */
  double N = F[0] * nrm[0] + F[1] * nrm[1] + F[2] * nrm[2];
  double T[3] = {F[0] - N * nrm[0], F[1] - N * nrm[1], F[2] - N * nrm[2]};
  double Ft = sqrt(T[0] * T[0] + T[1] * T[1] + T[2] * T[2]);
  const double *v = sim->balls.v[0];
  g_test_message("at rest on a 60-degree hopper wall: force [%.3g, %.3g, %.10g] N (m g = %.10g N), "
                 "normal %.10g N (m g sin = %.10g), friction %.10g N (m g cos = %.10g), overlap "
                 "%.6g nm (N / kn = %.6g), speed %.2g m/s, %" G_GINT64_FORMAT " contacts",
                 F[0], F[1], F[2], mg, N, mg * sin(theta), Ft, mg * cos(theta), 1e9 * (R - dist),
                 1e9 * mg * sin(theta) / kn, sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]),
                 w->contacts);
  g_assert_cmpint(w->contacts, ==, 1);
  g_assert_cmpfloat(rel(F[2], -mg), <, 1e-6);
  g_assert_cmpfloat(hypot(F[0], F[1]), <, 1e-6 * mg);
  g_assert_cmpfloat(rel(N, mg * sin(theta)), <, 1e-6);
  g_assert_cmpfloat(rel(Ft, mg * cos(theta)), <, 1e-6);
  g_assert_cmpfloat(rel(R - dist, mg * sin(theta) / kn), <, 1e-6);
  /* the normal lies in the half-plane of the ball, pointing out and down */
  double rho = hypot(sim->balls.x[0][0], sim->balls.x[0][1]);
  g_assert_cmpfloat(
      fabs(nrm[0] * sim->balls.x[0][0] / rho + nrm[1] * sim->balls.x[0][1] / rho - cos(theta)), <,
      1e-12);
  g_assert_cmpfloat(fabs(nrm[2] + sin(theta)), <, 1e-12);
  hdem_sim_free(sim);
}

/* Frictionless and undamped, a ball on the inside of a 30-degree hopper (the half
 * angle from the vertical axis) slides down the wall in its half-plane: along the
 * wall the weight's part m g cos theta accelerates it, across it the wall carries
 * m g sin theta. Started at rest at that overlap, after 25 ms it has slid
 * g cos theta t^2 / 2 = 2.65 mm, to 1e-6. */
static void
test_cone_slide(void)
{
  const double theta = G_PI / 6, R = 1e-3, m = ball_mass(R), mg = m * 9.81, kn = 5e4;
  const double z0 = 0.03, d0 = R - mg * sin(theta) / kn;
  HdemSim *sim = ball_in_hopper(theta, 0.0, 0.0, z0, d0);
  const HdemWall *w = hdem_walls_body(&sim->walls, hdem_walls_find(&sim->walls, "hopper"));
  double x0[3];
  memcpy(x0, sim->balls.x[0], sizeof x0);
  double worst_n = 0, worst_d = 0;
  for (int s = 0; s < 25; s++) {
    test_step(sim, 1000);
    double dist, nrm[3];
    hopper_contact(sim, &dist, nrm);
    const double *F = w->force;
    double N = F[0] * nrm[0] + F[1] * nrm[1] + F[2] * nrm[2];
    worst_n = MAX(worst_n, rel(N, mg * sin(theta)));
    worst_d = MAX(worst_d, fabs(dist - d0));
  }
  double t = sim->run.time, want = 0.5 * 9.81 * cos(theta) * t * t;
  double dx[3] = {sim->balls.x[0][0] - x0[0], sim->balls.x[0][1] - x0[1],
                  sim->balls.x[0][2] - x0[2]};
  /* down the generatrix: (-sin theta, -cos theta) in the half-plane at azimuth 0.3 */
  double along[3] = {-sin(theta) * cos(0.3), -sin(theta) * sin(0.3), -cos(theta)};
  double slid = dx[0] * along[0] + dx[1] * along[1] + dx[2] * along[2];
  double off = sqrt(fmax(0, dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2] - slid * slid));
  g_test_message("slid %.9g mm in %.3g ms (g cos theta t^2 / 2 = %.9g mm), %.2g mm off the "
                 "generatrix; normal force off m g sin theta by at most %.2g, distance off by "
                 "%.2g nm",
                 1e3 * slid, 1e3 * t, 1e3 * want, 1e3 * off, worst_n, 1e9 * worst_d);
  g_assert_cmpfloat(rel(slid, want), <, 1e-6);
  g_assert_cmpfloat(off, <, 1e-6 * want);
  g_assert_cmpfloat(worst_n, <, 1e-6);
  hdem_sim_free(sim);
}

/* Balls in and around a moving cylinder and in and around the same cylinder given as
 * a cone with radius_bottom = radius_top (a wall spinning about a tilted axis, and
 * one with constant velocities about its default pivot): the same forces on the
 * wall and the same ball paths, to rounding, on the tube and near both rims. */
static void
test_cone_as_cylinder(void)
{
  const char *motions[] = {
      "motion: {rotate: {axis: [1, 0, 2], point: [0, 0, 5 mm], speed: 20 rad/s}, "
      "translate: {velocity: [0, 0, 0.01]}}",
      "velocity: [0.01, 0, 0], angular_velocity: [0, 3, 10]",
  };
  /* inside on the tube, just through it, beyond the bottom and top rims, outside */
  const char *balls = "[{position: [9.2 mm, 0, 5 mm], radius: 1 mm, material: a},"
                      " {position: [0, -9.5 mm, 2 mm], radius: 1 mm, material: a},"
                      " {position: [0, 10.2 mm, 7 mm], radius: 1 mm, material: a},"
                      " {position: [-9.7 mm, 0, -0.6 mm], radius: 1 mm, material: a},"
                      " {position: [6.6 mm, 6.6 mm, 10.5 mm], radius: 1 mm, material: a}]";
  for (guint k = 0; k < G_N_ELEMENTS(motions); k++) {
    HdemSim *sims[2];
    for (int c = 0; c < 2; c++) {
      const char *shape = c == 0 ? "type: cylinder, base: [0, 0, 0], radius: 10 mm"
                                 : "type: cone, point: [0, 0, 0], radius_bottom: 10 mm, "
                                   "radius_top: 10 mm";
      char *yaml = g_strdup_printf(
          "hempdem: 1\n"
          "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}, "
          "w: {friction: 0.5}}\n"
          "contacts: [{between: [a, w], model: linear, params: {damping_normal: 0.2}}]\n"
          "solver: {timestep: 1e-6 s, gravity: [0, 0, -9.81], duration: 1 s}\n"
          "machine: {plugin: scene, params: {\n"
          "  walls: [{name: tube, %s, axis: [0, 0, 1], height: 10 mm, side: inner,\n"
          "           material: w, %s}],\n"
          "  balls: %s}}\n",
          shape, motions[k], balls);
      sims[c] = test_sim(yaml);
      g_free(yaml);
    }
    double worst_f = 0, worst_x = 0, fmax = 0;
    gint64 contacts = 0;
    for (int s = 0; s <= 20; s++) {
      if (s) {
        test_step(sims[0], 100);
        test_step(sims[1], 100);
      }
      const HdemWall *w0 = hdem_walls_body(&sims[0]->walls, 0);
      const HdemWall *w1 = hdem_walls_body(&sims[1]->walls, 0);
      double f0 = sqrt(w0->force[0] * w0->force[0] + w0->force[1] * w0->force[1] +
                       w0->force[2] * w0->force[2]);
      fmax = MAX(fmax, f0);
      contacts = MAX(contacts, w0->contacts);
      g_assert_cmpint(w0->contacts, ==, w1->contacts);
      for (int a = 0; a < 3; a++) {
        worst_f = MAX(worst_f, fabs(w0->force[a] - w1->force[a]) / MAX(f0, 1e-30));
        worst_f = MAX(worst_f, fabs(w0->torque[a] - w1->torque[a]) / MAX(f0 * 0.01, 1e-30));
        for (gint64 i = 0; i < sims[0]->balls.n; i++)
          worst_x = MAX(worst_x, fabs(sims[0]->balls.x[i][a] - sims[1]->balls.x[i][a]));
      }
    }
    g_test_message("%s: over 2 ms up to %" G_GINT64_FORMAT " contacts, wall force up to %.4g N; "
                   "cone - cylinder: force and torque %.2g (relative), ball positions %.2g m",
                   motions[k], contacts, fmax, worst_f, worst_x);
    g_assert_cmpint(contacts, >=, 4);
    g_assert_cmpfloat(fmax, >, 1e-3);
    g_assert_cmpfloat(worst_f, <, 1e-12);
    g_assert_cmpfloat(worst_x, <, 1e-15);
    /* the moved cone is where the moved cylinder is */
    const HdemPrimitive *pc = &g_array_index(sims[0]->walls.prims, HdemPrimitive, 0);
    const HdemPrimitive *pk = &g_array_index(sims[1]->walls.prims, HdemPrimitive, 0);
    for (int a = 0; a < 3; a++) {
      g_assert_cmpfloat(fabs(pc->p[a] - pk->p[a]), <, 1e-15);
      g_assert_cmpfloat(fabs(pc->p[a] + pc->b * pc->n[a] - pk->u[a]), <, 1e-15);
      g_assert_cmpfloat(fabs(pc->n[a] - pk->n[a]), <, 1e-14);
    }
    hdem_sim_free(sims[0]);
    hdem_sim_free(sims[1]);
  }
}

/* Bad cone entries name the file, line, key and the fix. */
static void
test_cone_errors(void)
{
  const char *bad[][3] = {
      {"height: 0", "height", "must be > 0"},
      {"height: -5 mm", "height", "must be > 0"},
      {"radius_bottom: -1 mm, radius_top: 2 mm", "radius_bottom", "must be >= 0"},
      {"radius_bottom: 0, radius_top: 0", "radius_top", "give one end a radius > 0"},
      {"axis: [0, 0, 0]", "axis", "non-zero direction"},
  };
  for (guint k = 0; k < G_N_ELEMENTS(bad); k++) {
    /* the defaults first, the bad keys after them override */
    char *yaml = g_strdup_printf(
        "hempdem: 1\n"
        "materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}, w: {}}\n"
        "contacts: [{between: [a, w], model: linear}]\n"
        "solver: {timestep: 1e-5 s, duration: 1 s}\n"
        "machine: {plugin: scene, params: {\n"
        "  walls: [{type: cone, point: [0, 0, 0], material: w, %s%s%s%s}],\n"
        "  balls: [{position: [0, 0, 0.05], radius: 1 mm, material: a}]}}\n",
        bad[k][0], strstr(bad[k][0], "axis") ? "" : ", axis: [0, 0, 1]",
        strstr(bad[k][0], "radius") ? "" : ", radius_bottom: 1 mm, radius_top: 5 mm",
        strstr(bad[k][0], "height") ? "" : ", height: 1 cm");
    GError *e = NULL;
    HdemNode *root = hdem_config_load_string(yaml, "test.yaml", &e);
    g_assert_no_error(e);
    HdemSim *sim = hdem_experiment_setup(root, "test.yaml", test_registry(), TRUE, &e);
    g_assert_null(sim);
    g_assert_nonnull(e);
    g_test_message("%s", e->message);
    char *key = g_strdup_printf("walls[0].%s", bad[k][1]);
    g_assert_true(g_str_has_prefix(e->message, "test.yaml:6:"));
    g_assert_nonnull(strstr(e->message, key));
    g_assert_nonnull(strstr(e->message, bad[k][2]));
    g_free(key);
    g_error_free(e);
    g_free(yaml);
  }
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/walls/vibration", test_vibration);
  g_test_add_func("/walls/rotation-ramp", test_rotation_ramp);
  g_test_add_func("/walls/rotor-impact", test_rotor_impact);
  g_test_add_func("/walls/index-matches-brute", test_index_matches_brute);
  g_test_add_func("/walls/screen-passage", test_screen_passage);
  g_test_add_func("/walls/motion-errors", test_motion_errors);
  g_test_add_func("/walls/stl-ascii-binary", test_stl_ascii_binary);
  g_test_add_func("/walls/stl-rest", test_stl_rest);
  g_test_add_func("/walls/stl-roll-edge", test_stl_roll_edge);
  g_test_add_func("/walls/stl-roll-down-edge", test_stl_roll_down_across_edge);
  g_test_add_func("/walls/stl-degenerate-motion", test_stl_degenerate_and_motion);
  g_test_add_func("/walls/mesh-contact-rule", test_mesh_contact_rule);
  g_test_add_func("/walls/cone-rest", test_cone_rest);
  g_test_add_func("/walls/cone-slide", test_cone_slide);
  g_test_add_func("/walls/cone-as-cylinder", test_cone_as_cylinder);
  g_test_add_func("/walls/cone-errors", test_cone_errors);
  return g_test_run();
}
