/* test-outflow.c — outlets: what leaves the domain, when, as which piece,
 * with which mass; mass conservation; located config errors. */
#include <hdf5.h>
#include <string.h>
#include <glib/gstdio.h>

#include "io/results.h"
#include "io/sampler.h"
#include "testutil.h"

#define RHO 1000.0 /* kg/m^3 */
#define G   9.81   /* m/s^2 */

static const char *header =
    "hempdem: 1\n"
    "materials: {m: {density: 1000 kg/m^3, kn: 10 N/m, ks: 10 N/m, friction: 0.5},\n"
    "            n: {density: 1000 kg/m^3, kn: 10 N/m, ks: 10 N/m, friction: 0.5}}\n"
    "contacts: [{between: ['*', '*'], model: linear}]\n"
    "bonds: {b: {model: parallel_bond, params: {kn: 1e6 Pa/m, ks: 1e6 Pa/m,\n"
    "        tensile_strength: 1e9, shear_strength: 1e9}}}\n"
    "solver: {gravity: [0, 0, -9.81 m/s^2], duration: 10 s}\n";

/* Everything below z = 0 has left: the plane's normal points down. */
static const char *bottom =
    "outlets: [{name: bottom, type: plane, point: [0, 0, 0], normal: [0, 0, -1]}]\n";

static HdemSim *
scene(const char *outlets, const char *params)
{
  char *yaml =
      g_strdup_printf("%s%smachine: {plugin: scene, params: {%s}}\n", header, outlets, params);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  return sim;
}

static double
ball_mass(double r)
{
  return RHO * 4.0 / 3.0 * G_PI * r * r * r;
}

static HdemOutflowRecord
record(HdemSim *sim, gint64 k)
{
  HdemOutflowRecord r = {sizeof r};
  g_assert_cmpint(sim->host->outflow_record(sim, k, &r), ==, HDEM_OK);
  return r;
}

static double
quantity(HdemSim *sim, const char *name)
{
  const HdemQuantity *q = hdem_quantity_find(&sim->measures, name);
  if (!q) g_error("no quantity %s", name);
  double v[3];
  g_assert_cmpint(q->fn(q->data, sim, -1, v), ==, HDEM_OK);
  return v[0];
}

static gboolean
recorded(HdemSim *sim, const char *name)
{
  for (guint k = 0; k < sim->measures.histories->len; k++)
    if (strcmp(((HdemHistory *)g_ptr_array_index(sim->measures.histories, k))->name, name) == 0)
      return TRUE;
  return FALSE;
}

/* Steps until a piece has left (or `max_time`); returns the records now. */
static gint64
step_until_left(HdemSim *sim, gint64 count, double max_time)
{
  while (sim->host->outflow_count(sim) < count && sim->run.time < max_time) test_step(sim, 1);
  return sim->host->outflow_count(sim);
}

/* (a) A ball falling from rest from height h leaves through the plane
 * z = 0 at the first step ending after t = sqrt(2 h / g) (velocity Verlet
 * is exact under a constant force), with its mass, class and size; the
 * energy it carries out keeps the energy balance. */
static void
test_free_fall(void)
{
  double h = 0.02, r = 1e-3;
  HdemSim *sim = scene(bottom, "balls: [{position: [0, 0, 20 mm], radius: 1 mm, material: m, "
                               "particle_class: chaff}]");
  double m = ball_mass(r);
  g_assert_cmpfloat(rel(sim->host->domain_mass(sim), m), <, 1e-14);
  g_assert_cmpint(sim->host->particle_class_count(sim), ==, 1);
  gint32 chaff = sim->host->particle_class_find(sim, "chaff");
  g_assert_cmpint(chaff, ==, 0);
  g_assert_cmpstr(sim->host->particle_class_name(sim, chaff), ==, "chaff");
  HdemBallView view = {sizeof view};
  sim->host->ball_view(sim, &view);
  g_assert_cmpint(view.particle_class[0], ==, chaff);
  /* the histories exist from the start */
  g_assert_true(recorded(sim, "outflow.bottom.mass"));
  g_assert_true(recorded(sim, "outflow.bottom.count"));
  g_assert_true(recorded(sim, "outflow.bottom.class.chaff.mass"));
  g_assert_true(recorded(sim, "domain.mass"));
  double balance0 = quantity(sim, "energy.balance");

  double t_exact = sqrt(2 * h / G), dt = sim->run.dt;
  g_assert_cmpint(step_until_left(sim, 1, 2 * t_exact), ==, 1);
  HdemOutflowRecord rec = record(sim, 0);
  g_test_message("left at t = %.9g s, analytic %.9g s, dt = %.3g s", rec.time, t_exact, dt);
  g_assert_cmpfloat(rec.time, >=, t_exact - 1e-12);
  g_assert_cmpfloat(rec.time, <, t_exact + dt);
  g_assert_cmpfloat(rel(rec.mass, m), <, 1e-14);
  g_assert_cmpint(rec.balls, ==, 1);
  g_assert_cmpint(rec.kind, ==, HDEM_PIECE_BALL);
  g_assert_cmpfloat(rel(rec.length, 2 * r), <, 1e-14);
  g_assert_cmpint(rec.particle_class, ==, chaff);
  g_assert_cmpint(rec.material, ==, sim->host->material_find(sim, "m"));
  g_assert_cmpint(rec.outlet, ==, 0);
  g_assert_cmpint(rec.id, ==, 0);
  g_assert_cmpint(rec.cluster, ==, -1);
  g_assert_cmpfloat(rec.position[2], <, 0.0);
  g_assert_cmpfloat(fabs(rec.position[2] - (h - 0.5 * G * rec.time * rec.time)), <, 1e-12);
  g_assert_cmpfloat(rel(rec.velocity[2], -G * rec.time), <, 1e-9);
  /* it is gone, and counted */
  g_assert_cmpint(sim->balls.n, ==, 0);
  g_assert_cmpfloat(sim->host->domain_mass(sim), ==, 0.0);
  g_assert_cmpfloat(rel(sim->host->outflow_mass(sim, 0, -1), m), <, 1e-14);
  g_assert_cmpfloat(rel(sim->host->outflow_mass(sim, -1, chaff), m), <, 1e-14);
  g_assert_cmpfloat(rel(quantity(sim, "outflow.bottom.mass"), m), <, 1e-14);
  g_assert_cmpfloat(quantity(sim, "outflow.bottom.count"), ==, 1.0);
  g_assert_cmpfloat(rel(quantity(sim, "outflow.bottom.class.chaff.mass"), m), <, 1e-14);
  /* kinetic + potential energy went out with it: the books still balance */
  double balance1 = quantity(sim, "energy.balance");
  g_assert_cmpfloat(fabs(balance1 - balance0), <, 1e-9 * m * G * h);
  g_assert_cmpfloat(rel(quantity(sim, "energy.outflow"), balance0), <, 1e-9);
  hdem_sim_free(sim);
}

/* (b) A vertical chain of three touching balls of radius r: bonded, it
 * leaves as one piece when its middle (the centre of mass) crosses, with
 * three times a ball's mass and length 6 r; with its bonds broken, the
 * bottom ball leaves alone when its own centre crosses. Two bonded
 * touching balls measure 4 r. */
static const char *chain_of_3 =
    "particles: [{template: spheres, as: cluster, bond: b, material: m, particle_class: fibre,"
    " position: [0, 0, 50 mm], spheres: [{position: [0, 0, -4 mm], radius: 2 mm},"
    " {position: [0, 0, 0], radius: 2 mm}, {position: [0, 0, 4 mm], radius: 2 mm}]}]";

static void
test_cluster(void)
{
  double r = 2e-3, h = 0.05;
  HdemSim *sim = scene(bottom, chain_of_3);
  g_assert_cmpint(sim->bonds.n, ==, 2);
  double t_com = sqrt(2 * h / G), t_low = sqrt(2 * (h - 2 * r) / G), dt = sim->run.dt;
  g_assert_cmpint(step_until_left(sim, 1, 2 * t_com), ==, 1);
  HdemOutflowRecord rec = record(sim, 0);
  g_test_message("bonded chain left at %.6g s (centre of mass crosses at %.6g s)", rec.time, t_com);
  g_assert_cmpfloat(rec.time, >=, t_com - 1e-12);
  g_assert_cmpfloat(rec.time, <, t_com + dt);
  g_assert_cmpint(rec.kind, ==, HDEM_PIECE_CLUSTER);
  g_assert_cmpint(rec.balls, ==, 3);
  g_assert_cmpfloat(rel(rec.mass, 3 * ball_mass(r)), <, 1e-14);
  g_assert_cmpfloat(rel(rec.length, 6 * r), <, 1e-12);
  g_assert_cmpint(rec.cluster, >=, 0);
  g_assert_cmpint(rec.id, ==, 0);
  g_assert_cmpint(rec.particle_class, ==, sim->host->particle_class_find(sim, "fibre"));
  g_assert_cmpint(sim->balls.n, ==, 0);
  g_assert_cmpint(sim->bonds.n, ==, 0);
  hdem_sim_free(sim);

  /* broken: piece by piece, bottom ball first */
  sim = scene(bottom, chain_of_3);
  for (gint64 k = 0; k < sim->bonds.n; k++) sim->bonds.status[k] = 1;
  hdem_bonds_remove_broken(&sim->bonds, sim->run.time, sim->balls.id);
  g_assert_cmpint(sim->bonds.n, ==, 0);
  g_assert_cmpint(step_until_left(sim, 1, 2 * t_com), ==, 1);
  rec = record(sim, 0);
  g_test_message("unbonded bottom ball left at %.6g s (its centre crosses at %.6g s)", rec.time,
                 t_low);
  g_assert_cmpfloat(rec.time, >=, t_low - 1e-12);
  g_assert_cmpfloat(rec.time, <, t_low + dt);
  g_assert_cmpint(rec.kind, ==, HDEM_PIECE_BALL);
  g_assert_cmpint(rec.balls, ==, 1);
  g_assert_cmpfloat(rel(rec.mass, ball_mass(r)), <, 1e-14);
  g_assert_cmpfloat(rel(rec.length, 2 * r), <, 1e-12);
  g_assert_cmpint(sim->balls.n, ==, 2);
  g_assert_cmpint(step_until_left(sim, 3, 2 * t_com), ==, 3);
  for (gint64 k = 0; k < 3; k++) {
    rec = record(sim, k);
    g_assert_cmpint(rec.balls, ==, 1);
    g_assert_cmpint(rec.id, ==, k); /* bottom, middle, top */
    g_assert_cmpint(rec.cluster, >=, 0);
  }
  g_assert_cmpfloat(rel(sim->host->outflow_mass(sim, -1, -1), 3 * ball_mass(r)), <, 1e-14);
  hdem_sim_free(sim);

  /* two touching bonded balls side by side: length 4 r */
  sim = scene(bottom, "particles: [{template: spheres, as: cluster, bond: b, material: m,"
                      " position: [0, 0, 10 mm], spheres: [{position: [-2 mm, 0, 0], radius: 2 mm},"
                      " {position: [2 mm, 0, 0], radius: 2 mm}]}]");
  g_assert_cmpint(sim->bonds.n, ==, 1);
  g_assert_cmpint(step_until_left(sim, 1, 1.0), ==, 1);
  rec = record(sim, 0);
  g_assert_cmpint(rec.balls, ==, 2);
  g_assert_cmpfloat(rel(rec.length, 4 * r), <, 1e-12);
  g_assert_cmpfloat(rel(rec.mass, 2 * ball_mass(r)), <, 1e-14);
  hdem_sim_free(sim);
}

/* (c) Balls, bonded clusters and clumps of two classes fall through the
 * outlet: at every step the mass in the domain plus the mass passed is the
 * initial mass, and the records add up to the passed mass. */
static void
test_conservation(void)
{
  HdemSim *sim = scene(
      bottom, "generate: [{region: {type: box, lo: [-6 mm, -6 mm, 1 mm], hi: [6 mm, 6 mm, 9 mm]},"
              " count: 60, radius: 0.5 mm, radius_max: 0.8 mm, material: m,"
              " velocity: [0, 0, -0.5 m/s], particle_class: chaff}],"
              " particles: [{template: fibre, length: 4 mm, diameter: 1 mm, as: cluster,"
              " bond: b, material: n, count: 4, particle_class: fibre, velocity: [0, 0, -0.5],"
              " region: {type: box, lo: [-6 mm, -6 mm, 10 mm], hi: [6 mm, 6 mm, 16 mm]}},"
              " {template: spheres, as: clump, material: n, count: 4, mass_rule: union,"
              " spheres: [{position: [-0.5 mm, 0, 0], radius: 0.7 mm},"
              " {position: [0.5 mm, 0, 0], radius: 0.7 mm}], velocity: [0, 0, -0.5],"
              " region: {type: box, lo: [-6 mm, -6 mm, 17 mm], hi: [6 mm, 6 mm, 22 mm]}}]");
  double m0 = sim->host->domain_mass(sim);
  double sum_balls = 0.0; /* clump members counted by ball, for contrast */
  for (gint64 i = 0; i < sim->balls.n; i++) sum_balls += sim->balls.mass[i];
  g_assert_cmpfloat(sum_balls, >, m0); /* union-mass clumps weigh less than their balls */
  gint64 steps = 0, n0 = sim->balls.n;
  double worst = 0.0;
  while (sim->balls.n > 0 && sim->run.time < 0.2) {
    test_step(sim, 1);
    steps++;
    double passed = sim->host->outflow_mass(sim, -1, -1);
    worst = MAX(worst, fabs(sim->host->domain_mass(sim) + passed - m0) / m0);
  }
  gint64 n_rec = sim->host->outflow_count(sim);
  g_test_message("%" G_GINT64_FORMAT " balls left as %" G_GINT64_FORMAT
                 " pieces in %" G_GINT64_FORMAT
                 " steps; worst |domain + passed - initial| / initial = %.3g",
                 n0, n_rec, steps, worst);
  g_assert_cmpint(sim->balls.n, ==, 0);
  g_assert_cmpfloat(worst, <, 1e-12);
  double sum = 0.0, by_class = 0.0;
  gint64 balls = 0, clumps = 0, clusters = 0;
  for (gint64 k = 0; k < n_rec; k++) {
    HdemOutflowRecord rec = record(sim, k);
    sum += rec.mass;
    balls += rec.balls;
    clumps += rec.kind == HDEM_PIECE_CLUMP;
    clusters += rec.kind == HDEM_PIECE_CLUSTER;
  }
  for (gint32 c = 0; c < sim->host->particle_class_count(sim); c++)
    by_class += sim->host->outflow_mass(sim, -1, c);
  g_assert_cmpint(balls, ==, n0);
  g_assert_cmpint(clumps, ==, 4);
  g_assert_cmpint(clusters, <=, 4); /* bonds may break in collisions: then more pieces */
  g_assert_cmpint(n_rec, >=, 60 + 4 + 4);
  g_assert_cmpfloat(rel(sum, m0), <, 1e-12);
  /* the clumps have no class: the classes hold the rest */
  double clump_mass = 0.0;
  for (gint64 k = 0; k < n_rec; k++) {
    HdemOutflowRecord rec = record(sim, k);
    if (rec.kind == HDEM_PIECE_CLUMP) {
      g_assert_cmpint(rec.particle_class, ==, -1);
      clump_mass += rec.mass;
    }
  }
  g_assert_cmpfloat(rel(by_class + clump_mass, m0), <, 1e-12);
  hdem_sim_free(sim);
}

/* (d) A clump of three overlapping spheres leaves whole, with its
 * rigid-body (union) mass, when its centre of mass crosses. */
static void
test_clump(void)
{
  double h = 0.03, r = 1e-3;
  HdemSim *sim = scene(bottom, "particles: [{template: spheres, as: clump, material: m,"
                               " position: [0, 0, 30 mm], mass_rule: union,"
                               " spheres: [{position: [-0.5 mm, 0, 0], radius: 1 mm},"
                               " {position: [0, 0, 0], radius: 1 mm},"
                               " {position: [0.5 mm, 0, 0], radius: 1 mm}]}]");
  g_assert_cmpint(sim->clumps.n, ==, 1);
  double M = sim->clumps.mass[0];
  g_assert_cmpfloat(M, <, 3 * ball_mass(r)); /* the union, not the sum */
  g_assert_cmpfloat(rel(sim->host->domain_mass(sim), M), <, 1e-14);
  double t_exact = sqrt(2 * h / G), dt = sim->run.dt;
  g_assert_cmpint(step_until_left(sim, 1, 2 * t_exact), ==, 1);
  HdemOutflowRecord rec = record(sim, 0);
  g_assert_cmpint(rec.kind, ==, HDEM_PIECE_CLUMP);
  g_assert_cmpint(rec.balls, ==, 3);
  g_assert_cmpfloat(rel(rec.mass, M), <, 1e-14);
  g_assert_cmpfloat(rel(rec.length, 3 * r), <, 1e-9);
  g_assert_cmpfloat(rec.time, >=, t_exact - 1e-12);
  g_assert_cmpfloat(rec.time, <, t_exact + dt);
  g_assert_cmpint(sim->balls.n, ==, 0);
  g_assert_cmpint(sim->host->clump_count(sim), ==, 0);
  g_assert_cmpfloat(sim->host->domain_mass(sim), ==, 0.0);
  test_step(sim, 10); /* the removed clump stays inert */
  hdem_sim_free(sim);
}

/* A region outlet: a ball moving along x leaves the box when its centre
 * passes hi.x; one inside a cylinder region stays. A machine's outlet_add
 * counts after the config's. */
static void
test_region(void)
{
  HdemSim *sim = scene("outlets: [{name: box, type: region, region: {type: box,"
                       " lo: [-10 mm, -10 mm, -10 mm], hi: [10 mm, 10 mm, 10 mm]}}]\n",
                       "balls: [{position: [0, 0, 0], radius: 1 mm, material: m,"
                       " velocity: [1 m/s, 0, 0]}, {position: [0, 5 mm, 0], radius: 1 mm,"
                       " material: m}]");
  HdemOutlet cyl = {sizeof cyl};
  cyl.name = "tube";
  cyl.type = HDEM_OUTLET_REGION;
  cyl.region.type = HDEM_REGION_CYLINDER;
  cyl.region.base[2] = -10e-3;
  cyl.region.axis[2] = 2.0; /* normalised by the host */
  cyl.region.radius = 8e-3;
  cyl.region.height = 20e-3;
  g_assert_cmpint(sim->host->outlet_add(sim, &cyl), ==, 1);
  g_assert_cmpint(sim->host->outlet_add(sim, &cyl), ==, -1); /* the name is taken */
  g_clear_error(&sim->run.error);
  /* the cylinder (radius 8 mm) is inside the box: the moving ball leaves
   * through it at x > 8 mm, ~8 ms; the resting one stays */
  double dt = sim->run.dt;
  g_assert_cmpint(step_until_left(sim, 1, 0.05), ==, 1);
  HdemOutflowRecord rec = record(sim, 0);
  g_assert_cmpint(rec.outlet, ==, 1);
  g_assert_cmpfloat(rec.position[0], >, 8e-3);
  g_assert_cmpfloat(rec.position[0], <, 8e-3 + 1.0 * dt + 1e-9);
  g_assert_cmpint(sim->balls.n, ==, 1);
  test_step(sim, 100);
  g_assert_cmpint(sim->host->outflow_count(sim), ==, 1);
  hdem_sim_free(sim);
}

/* (e) Config errors are located, with the key path. */
static char *
setup_error(const char *outlets, gboolean build)
{
  char *yaml = g_strdup_printf(
      "%s%smachine: {plugin: scene, params: {balls: [{position: [0, 0, 0], radius: 1 mm,"
      " material: m}]}}\n",
      header, outlets);
  GError *e = NULL;
  HdemNode *root = hdem_config_load_string(yaml, "test.yaml", &e);
  g_assert_no_error(e);
  HdemSim *sim = hdem_experiment_setup(root, "test.yaml", test_registry(), build, &e);
  g_assert_null(sim);
  g_assert_nonnull(e);
  char *msg = g_strdup(e->message);
  g_error_free(e);
  g_free(yaml);
  return msg;
}

static void
assert_contains(const char *haystack, const char *needle)
{
  if (!strstr(haystack, needle)) g_error("'%s' does not contain '%s'", haystack, needle);
}

static void
test_config_errors(void)
{
  /* header lines 1-7; outlets on line 8, the entry at column 12 */
  char *msg = setup_error("outlets:\n  - {name: bottom, type: plane, point: [0, 0, 0],"
                          " nromal: [0, 0, -1]}\n",
                          FALSE);
  g_test_message("%s", msg);
  assert_contains(msg, "test.yaml:9:");
  assert_contains(msg, ": error: outlets[0]");
  assert_contains(msg, "nromal");
  assert_contains(msg, "did you mean 'normal'");
  g_free(msg);
  msg = setup_error("outlets: [{type: plane, point: [0, 0, 0], normal: [0, 0, 0]}]\n", TRUE);
  g_test_message("%s", msg);
  assert_contains(msg, "test.yaml:8:11: error: outlets[0]");
  assert_contains(msg, "non-zero normal");
  g_free(msg);
  msg = setup_error("outlets: [{type: region, region: {type: sphere, radius: 1}}]\n", FALSE);
  g_test_message("%s", msg);
  assert_contains(msg, "test.yaml:8:");
  assert_contains(msg, "outlets[0].region.type");
  assert_contains(msg, "box, cylinder");
  g_free(msg);
  msg = setup_error("outlets: [{name: a.b, type: plane, point: [0, 0, 0], normal: [0, 0, 1]}]\n",
                    FALSE);
  g_test_message("%s", msg);
  assert_contains(msg, "test.yaml:8:11: error:");
  assert_contains(msg, "letters, digits");
  g_free(msg);
  msg = setup_error("outlets: [{name: x, type: plane, point: [0, 0, 0], normal: [0, 0, 1]},\n"
                    "          {name: x, type: plane, point: [0, 0, 1], normal: [0, 0, 1]}]\n",
                    FALSE);
  g_test_message("%s", msg);
  assert_contains(msg, "test.yaml:9:11: error: outlets[1]");
  assert_contains(msg, "exists already");
  g_free(msg);
  msg = setup_error("outlest: []\n", FALSE);
  g_test_message("%s", msg);
  assert_contains(msg, "did you mean 'outlets'");
  g_free(msg);
}

/* /outflow/records in results.h5: one row per piece, columns as documented. */
static void
test_table(void)
{
  HdemSim *sim = scene(bottom, "balls: [{position: [0, 0, 1 mm], radius: 1 mm, material: m,"
                               " velocity: [0, 0, -1 m/s], particle_class: chaff},"
                               " {position: [0, 5 mm, 3 mm], radius: 2 mm, material: n,"
                               " velocity: [0, 0, -1 m/s]}]");
  g_assert_cmpint(step_until_left(sim, 2, 0.1), ==, 2);
  char *dir = g_dir_make_tmp("hempdem-outflow-XXXXXX", NULL);
  char *path = g_build_filename(dir, "results.h5", NULL);
  GError *e = NULL;
  HdemResults *res = hdem_results_create(path, &e);
  g_assert_no_error(e);
  g_assert_true(hdem_outflow_write(sim, res, &e));
  g_assert_no_error(e);
  hdem_results_close(res);

  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  g_assert_cmpint(f, >=, 0);
  static const char *const cols[] = {
      "time", "mass",   "balls",    "length",         "x",    "y",  "z",      "vx", "vy",
      "vz",   "outlet", "material", "particle_class", "kind", "id", "cluster"};
  double v[G_N_ELEMENTS(cols)][2];
  for (gsize c = 0; c < G_N_ELEMENTS(cols); c++) {
    char *name = g_strdup_printf("/outflow/records/%s", cols[c]);
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    g_assert_cmpint(d, >=, 0);
    hid_t space = H5Dget_space(d);
    g_assert_cmpint(H5Sget_simple_extent_npoints(space), ==, 2);
    H5Sclose(space);
    g_assert_cmpint(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v[c]), >=, 0);
    H5Dclose(d);
    g_free(name);
  }
  /* ball 0 (1 mm above, radius 1 mm) leaves first */
  g_assert_cmpfloat(rel(v[1][0], ball_mass(1e-3)), <, 1e-14);
  g_assert_cmpfloat(rel(v[1][1], ball_mass(2e-3)), <, 1e-14);
  g_assert_cmpfloat(v[2][0], ==, 1);
  g_assert_cmpfloat(rel(v[3][1], 4e-3), <, 1e-14);
  g_assert_cmpfloat(v[5][1], ==, 5e-3);
  g_assert_cmpfloat(v[11][1], ==, 1); /* material n */
  g_assert_cmpfloat(v[12][0], ==, 0); /* chaff */
  g_assert_cmpfloat(v[12][1], ==, -1);
  g_assert_cmpfloat(v[14][1], ==, 1);
  g_assert_cmpfloat(v[0][0], <, v[0][1]);
  /* the names of the indices */
  hid_t d = H5Dopen2(f, "/outflow/classes", H5P_DEFAULT);
  g_assert_cmpint(d, >=, 0);
  hid_t str = H5Tcopy(H5T_C_S1);
  H5Tset_size(str, H5T_VARIABLE);
  H5Tset_cset(str, H5T_CSET_UTF8);
  char *label[1] = {NULL};
  g_assert_cmpint(H5Dread(d, str, H5S_ALL, H5S_ALL, H5P_DEFAULT, label), >=, 0);
  g_assert_cmpstr(label[0], ==, "chaff");
  H5free_memory(label[0]);
  H5Dclose(d);
  d = H5Dopen2(f, "/outflow/outlets", H5P_DEFAULT);
  g_assert_cmpint(H5Dread(d, str, H5S_ALL, H5S_ALL, H5P_DEFAULT, label), >=, 0);
  g_assert_cmpstr(label[0], ==, "bottom");
  H5free_memory(label[0]);
  H5Dclose(d);
  H5Tclose(str);
  H5Fclose(f);
  g_remove(path);
  g_rmdir(dir);
  g_free(path);
  g_free(dir);
  hdem_sim_free(sim);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/outflow/free-fall", test_free_fall);
  g_test_add_func("/outflow/cluster", test_cluster);
  g_test_add_func("/outflow/conservation", test_conservation);
  g_test_add_func("/outflow/clump", test_clump);
  g_test_add_func("/outflow/region", test_region);
  g_test_add_func("/outflow/config-errors", test_config_errors);
  g_test_add_func("/outflow/table", test_table);
  return g_test_run();
}
