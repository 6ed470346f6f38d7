/* test-factory.c — particle factories (issue 18): exact accounting of count
 * and mass rates, no overlap at insertion, reproducibility and independence
 * of the factories' streams, a region that fills up, located config errors. */
#include <string.h>

#include "engine/geometry.h"
#include "engine/wallindex.h"
#include "testutil.h"

#define RHO 2500.0 /* kg/m^3 */

static const char *header =
    "hempdem: 1\n"
    "seed: 7\n"
    "materials: {grain: {density: 2500 kg/m^3, kn: 1e4 N/m, ks: 1e4 N/m, friction: 0.5},\n"
    "            steel: {kn: 1e4 N/m, ks: 1e4 N/m, friction: 0.3}}\n"
    "contacts: [{between: ['*', '*'], model: linear}]\n"
    "solver: {gravity: [0, 0, -9.81 m/s^2], duration: 1 s, timestep: 2e-5 s}\n"
    "machine: {plugin: scene, params: {walls: [{name: floor, type: plane, point: [0, 0, 0],\n"
    "          normal: [0, 0, 1], material: steel}]}}\n";

static HdemSim *
factory_sim(const char *factories)
{
  char *yaml = g_strdup_printf("%sfactories:\n%s", header, factories);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  return sim;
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

static const char *feed = "  - {name: feed, region: {type: box, lo: [-10 mm, -10 mm, 5 mm], hi: "
                          "[10 mm, 10 mm, 40 mm]},\n"
                          "     material: grain, radius: 1 mm, count_rate: 2000, velocity: [0, 0, "
                          "-0.5 m/s], particle_class: a}\n";

/* The balls made since index `from` overlap no other ball and no wall. */
static void
assert_no_overlap(HdemSim *sim, gint64 from)
{
  HdemBalls *B = &sim->balls;
  GArray *c = g_array_new(FALSE, FALSE, sizeof(int32_t));
  for (gint64 i = from; i < B->n; i++) {
    for (gint64 j = 0; j < B->n; j++) {
      if (j == i) continue;
      double d[3] = {B->x[i][0] - B->x[j][0], B->x[i][1] - B->x[j][1], B->x[i][2] - B->x[j][2]};
      double gap = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - B->radius[i] - B->radius[j];
      if (gap < 0)
        g_error("new ball %" G_GINT64_FORMAT " overlaps ball %" G_GINT64_FORMAT " by %g m", i, j,
                -gap);
    }
    g_array_set_size(c, 0);
    hdem_walls_candidates_brute(&sim->walls, B->x[i], B->radius[i], 0.0, c);
    g_assert_cmpuint(c->len, ==, 0);
  }
  g_array_free(c, TRUE);
}

/* (1), (2) A count rate into an empty box: floor(rate t) balls at every step,
 * each free of overlap when made; the history quantities follow. A mass rate
 * beside it: within half the largest ball's mass of rate (t - start). */
static void
test_accounting(void)
{
  char *f = g_strdup_printf(
      "%s  - {name: m, region: {type: cylinder, base: [50 mm, 0, 2 mm], axis: [0, 0, 1], "
      "radius: 8 mm, height: 30 mm},\n"
      "     material: grain, size: {distribution: lognormal, median_radius: 0.8 mm, sigma: 0.3,"
      " radius_min: 0.5 mm, radius_max: 1.2 mm}, mass_rate: 0.01 kg/s, start: 0.02 s,"
      " end: 0.08 s}\n",
      feed);
  HdemSim *sim = factory_sim(f);
  g_free(f);
  g_assert_cmpint(sim->balls.n, ==, 0);
  double mmax = RHO * 4.0 / 3.0 * G_PI * pow(1.2e-3, 3);
  gint64 steps = 0, checked = 0;
  while (sim->run.time < 0.1 - 1e-12) {
    gint64 before = sim->balls.n;
    test_step(sim, 1);
    steps++;
    if (sim->balls.n > before && checked < 200) { /* the first inserting steps, brute force */
      assert_no_overlap(sim, before);
      checked++;
    }
    double n = quantity(sim, "factory.feed.count");
    g_assert_cmpfloat(n, ==, floor(2000 * sim->run.time * (1 + 1e-12)));
    double m = quantity(sim, "factory.m.mass");
    double due = 0.01 * (CLAMP(sim->run.time, 0.02, 0.08) - 0.02);
    g_assert_cmpfloat(fabs(m - due), <=, 0.5 * mmax);
  }
  g_assert_cmpfloat(fabs(quantity(sim, "factory.feed.count") - 200), <=, 1);
  g_assert_cmpfloat(fabs(quantity(sim, "factory.m.mass") - 6e-4), <=, 0.5 * mmax);
  /* the mass history is what the balls weigh */
  double sum = 0;
  for (gint64 i = 0; i < sim->balls.n; i++)
    if (sim->balls.pclass[i] < 0) sum += sim->balls.mass[i];
  g_assert_cmpfloat(rel(sum, quantity(sim, "factory.m.mass")), <, 1e-12);
  g_assert_cmpint(checked, >, 100);
  hdem_sim_free(sim);
}

/* The positions of the balls of particle class 0, in creation order, after
 * `steps` steps. */
static GArray *
class_positions(const char *factories, gint64 steps)
{
  HdemSim *sim = factory_sim(factories);
  GArray *out = g_array_new(FALSE, FALSE, sizeof(double[3]));
  test_step(sim, steps);
  gint32 a = hdem_particle_class_find(sim, "a");
  for (gint64 id = 0; id < sim->balls.next_id; id++) {
    gint64 i = hdem_sim_ball_index(sim, id);
    if (i >= 0 && sim->balls.pclass[i] == a) g_array_append_vals(out, sim->balls.x[i], 1);
  }
  hdem_sim_free(sim);
  return out;
}

/* (3) The same seed gives the same balls; a second factory (far away) does not
 * change the first's. */
static void
test_reproducible(void)
{
  GArray *a = class_positions(feed, 2500);
  GArray *b = class_positions(feed, 2500);
  char *two = g_strdup_printf(
      "  - {name: other, region: {type: box, lo: [200 mm, 0, 5 mm], hi: [220 mm, 20 mm, 25 mm]},"
      " material: grain, radius: 1 mm, count_rate: 3000}\n%s",
      feed);
  GArray *c = class_positions(two, 2500);
  g_free(two);
  g_assert_cmpuint(a->len, ==, 100);
  g_assert_cmpuint(b->len, ==, a->len);
  g_assert_cmpuint(c->len, ==, a->len);
  g_assert_cmpmem(a->data, a->len * sizeof(double[3]), b->data, b->len * sizeof(double[3]));
  g_assert_cmpmem(a->data, a->len * sizeof(double[3]), c->data, c->len * sizeof(double[3]));
  g_array_free(a, TRUE);
  g_array_free(b, TRUE);
  g_array_free(c, TRUE);
}

/* (4) A region that fills up: no gravity, so the balls stay; what is due
 * beyond the room is owed, reported, and warned about once. */
static void
test_region_full(void)
{
  char *yaml = g_strdup_printf(
      "%sfactories:\n"
      "  - {name: full, region: {type: box, lo: [0, 0, 10 mm], hi: [6 mm, 6 mm, 16 mm]},"
      " material: grain, radius: 1 mm, count_rate: 1e5, max_attempts: 50}\n",
      header);
  char *p = strstr(yaml, "gravity: [0, 0, -9.81 m/s^2]");
  memcpy(p, "gravity: [0, 0, -0.00 m/s^2]", strlen("gravity: [0, 0, -0.00 m/s^2]"));
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  test_step(sim, 1000); /* 0.02 s: 2000 balls due; a 6 mm cube holds ~25 */
  double n = quantity(sim, "factory.full.count");
  g_assert_cmpfloat(n, >, 5);
  g_assert_cmpfloat(n, <, 60);
  assert_no_overlap(sim, 0);
  gboolean warned = FALSE;
  for (guint k = 0; k < sim->measures.warnings->len; k++)
    warned |=
        strstr(g_ptr_array_index(sim->measures.warnings, k), "factory 'full' falls behind") != NULL;
  g_assert_true(warned);
  const HdemFactoryState *s = g_ptr_array_index(sim->build.factories, 0);
  g_assert_cmpfloat(s->owed, ==, 2000 - n);
  g_assert_cmpint(s->failures, >, 100);
  hdem_sim_free(sim);
}

/* (6) Bad input: located errors naming the key and the fix. */
static void
assert_setup_error(const char *factory, const char *where, const char *what)
{
  char *yaml = g_strdup_printf("%sfactories:\n  - %s\n", header, factory);
  GError *e = NULL;
  HdemNode *root = hdem_config_load_string(yaml, "test.yaml", &e);
  g_assert_no_error(e);
  HdemSim *sim = hdem_experiment_setup(root, "test.yaml", test_registry(), TRUE, &e);
  g_assert_null(sim);
  g_assert_nonnull(e);
  if (!strstr(e->message, where) || !strstr(e->message, what))
    g_error("'%s' lacks '%s' or '%s'", e->message, where, what);
  g_error_free(e);
  g_free(yaml);
}

static void
test_bad_input(void)
{
  /* the entry is on line 10, from column 5 */
#define BOX "region: {type: box, lo: [0, 0, 0], hi: [1, 1, 1]}, material: grain, radius: 1 mm"
  assert_setup_error("{" BOX ", mass_rate: 1, count_rate: 10}",
                     "test.yaml:10:", "both mass_rate and count_rate");
  assert_setup_error("{" BOX "}", "test.yaml:10:5", "no rate: give one of mass_rate");
  assert_setup_error("{" BOX ", count_rate: -5}", "test.yaml:10:", "count_rate");
  assert_setup_error("{" BOX ", count_rate: 5, start: 1 s, end: 0.5 s}",
                     "test.yaml:10:", "end (0.5 s) must be after start");
  assert_setup_error("{region: {type: box, lo: [0, 0, 0], hi: [1, 1, 1]}, material: grian,"
                     " radius: 1 mm, count_rate: 5}",
                     "test.yaml:10:", "grain");
  assert_setup_error("{region: {type: box, lo: [0, 0, 0], hi: [1, 0, 1]}, material: grain,"
                     " radius: 1 mm, count_rate: 5}",
                     "test.yaml:10:", "hi > lo");
  assert_setup_error("{region: {type: box, lo: [0, 0, 0], hi: [1 mm, 1, 1]}, material: grain,"
                     " radius: 1 mm, count_rate: 5}",
                     "test.yaml:10:", "too small for the largest ball");
  assert_setup_error("{" BOX ", mass_rate: 1, count: 5}", "test.yaml:10:", "count limits");
  assert_setup_error("{" BOX ", count_rate: 1, size: {distribution: uniform, radius_min: 1 mm,"
                     " radius_max: 2 mm}}",
                     "test.yaml:10:", "not both");
  /* a face instead of a region: one of the two; the balls must move through it */
#define FACE "face: {center: [0, 0, 50 mm], normal: [0, 0, -1], radius: 10 mm}"
  assert_setup_error("{" FACE ", material: grain, radius: 1 mm, count_rate: 5}",
                     "test.yaml:10:", "would not come through the face");
  assert_setup_error("{" FACE ", region: {type: box, lo: [0, 0, 0], hi: [1, 1, 1]}, material: "
                     "grain, radius: 1 mm, count_rate: 5, velocity: [0, 0, -1]}",
                     "test.yaml:10:", "give one of them");
  assert_setup_error("{material: grain, radius: 1 mm, count_rate: 5}",
                     "test.yaml:10:", "give one of them");
  assert_setup_error("{face: {center: [0, 0, 50 mm], normal: [0, 0, 0], radius: 10 mm}, "
                     "material: grain, radius: 1 mm, count_rate: 5, velocity: [0, 0, -1]}",
                     "test.yaml:10:", "the normal must not be zero");
#undef FACE
#undef BOX
}

/* A factory at a face (a disc at z = 50 mm, normal -z): every ball appears
 * behind the disc (z in [50 mm, 50 mm + 2 r]) within its rim, free of
 * overlap, and goes through it at the given velocity; the count follows the
 * rate as for a region. */
static void
test_face(void)
{
  HdemSim *sim = factory_sim(
      "  - {name: pipe, face: {center: [0, 0, 50 mm], normal: [0, 0, -2], radius: 8 mm},\n"
      "     material: grain, radius: 0.8 mm, radius_max: 1 mm, count_rate: 400,\n"
      "     velocity: [0, 0, -1 m/s]}\n");
  const double rate = 400, dt = sim->run.dt;
  gint64 seen = 0;
  for (int s = 1; s <= 2500; s++) { /* 50 ms */
    test_step(sim, 1);
    HdemBalls *B = &sim->balls;
    for (gint64 i = seen; i < B->n; i++) {
      double r = B->radius[i], rho = hypot(B->x[i][0], B->x[i][1]);
      g_assert_cmpfloat(rho + r, <=, 8e-3 * (1 + 1e-12));
      /* made at the end of this step: behind the disc, not yet through it */
      g_assert_cmpfloat(B->x[i][2] - r, >=, 50e-3 * (1 - 1e-12));
      g_assert_cmpfloat(B->x[i][2] + r, <=, 50e-3 + 2e-3 * (1 + 1e-9));
      g_assert_cmpfloat(B->v[i][2], ==, -1.0);
    }
    if (B->n > seen) assert_no_overlap(sim, seen);
    seen = B->n;
    g_assert_cmpint(B->n, ==, (gint64)floor(rate * s * dt * (1 + 1e-12)));
  }
  /* the first balls are through: more than 40 mm below the disc after 50 ms */
  g_assert_cmpfloat(sim->balls.x[0][2], <, 10e-3);
  hdem_sim_free(sim);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/factory/accounting", test_accounting);
  g_test_add_func("/factory/reproducible", test_reproducible);
  g_test_add_func("/factory/region-full", test_region_full);
  g_test_add_func("/factory/bad-input", test_bad_input);
  g_test_add_func("/factory/face", test_face);
  return g_test_run();
}
