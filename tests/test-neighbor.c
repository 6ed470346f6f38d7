/* test-neighbor.c — Verlet lists on the cell grid equal brute force, also
 * after motion and rebuilds, and history follows its pair. */
#include <string.h>

#include "engine/neighbor.h"
#include "engine/rebuild.h"
#include "engine/rng.h"
#include "testutil.h"

static void
random_balls(HdemBalls *b, gint64 n, double box, double rmin, double rmax, HdemRng *rng)
{
  hdem_balls_init(b);
  for (gint64 i = 0; i < n; i++) {
    double x[3] = {box * hdem_rng_uniform(rng), box * hdem_rng_uniform(rng),
                   0.3 * box * hdem_rng_uniform(rng)};
    double r = rmin + (rmax - rmin) * hdem_rng_uniform(rng);
    hdem_balls_append(b, x, r, 1.0, 0);
  }
}

/* Every brute-force pair is in the list exactly once, and nothing else. */
static void
assert_equal_to_brute_force(const HdemNeighbor *nb, const HdemBalls *b)
{
  GArray *ref = g_array_new(FALSE, FALSE, sizeof(gint64));
  gint64 n_ref = hdem_neighbor_brute_force(b, nb->skin, ref);
  g_assert_cmpint(nb->pairs.n, ==, n_ref);
  for (gint64 k = 0; k < n_ref; k++) {
    gint64 i = g_array_index(ref, gint64, 2 * k), j = g_array_index(ref, gint64, 2 * k + 1);
    gboolean found = FALSE;
    for (gint64 e = nb->pairs.start[i]; e < nb->pairs.start[i + 1]; e++)
      found |= nb->pairs.j[e] == j;
    g_assert_true(found);
  }
  /* rows sorted, transposed index consistent */
  for (gint64 i = 0; i < b->n; i++)
    for (gint64 e = nb->pairs.start[i] + 1; e < nb->pairs.start[i + 1]; e++)
      g_assert_cmpint(nb->pairs.j[e - 1], <, nb->pairs.j[e]);
  gint64 col_total = 0;
  for (gint64 i = 0; i < b->n; i++)
    for (gint64 c = nb->pairs.cstart[i]; c < nb->pairs.cstart[i + 1]; c++) {
      g_assert_cmpint(nb->pairs.j[nb->pairs.col[c]], ==, i);
      col_total++;
    }
  g_assert_cmpint(col_total, ==, nb->pairs.n);
  g_array_free(ref, TRUE);
}

static void
test_brute_force(void)
{
  HdemRng rng;
  hdem_rng_seed(&rng, 42, 0);
  HdemBalls b;
  random_balls(&b, 3000, 0.05, 0.4e-3, 1.0e-3, &rng);
  HdemWalls w;
  hdem_walls_init(&w);
  HdemNeighbor nb;
  hdem_neighbor_init(&nb, 1, 1);
  nb.skin = 0.2e-3;
  hdem_neighbor_build(&nb, &b, &w, NULL, NULL, NULL);
  g_assert_cmpint(nb.pairs.n, >, 1000); /* the case is not trivial */
  assert_equal_to_brute_force(&nb, &b);

  /* move every ball by less than skin/2: no rebuild needed, and every pair
   * that now touches (surface gap < 0) is still in the list */
  double(*x0)[3] = g_memdup2(b.x, sizeof(double[3]) * (gsize)b.n);
  for (int round = 0; round < 5; round++) {
    for (gint64 i = 0; i < b.n; i++)
      for (int k = 0; k < 3; k++)
        b.x[i][k] = x0[i][k] + 0.099e-3 / sqrt(3.0) * (2 * hdem_rng_uniform(&rng) - 1);
    g_assert_false(hdem_neighbor_needs_rebuild(&nb, &b, &w));
    GArray *touch = g_array_new(FALSE, FALSE, sizeof(gint64));
    gint64 nt = hdem_neighbor_brute_force(&b, 0.0, touch);
    for (gint64 k = 0; k < nt; k++) {
      gint64 i = g_array_index(touch, gint64, 2 * k), j = g_array_index(touch, gint64, 2 * k + 1);
      gboolean found = FALSE;
      for (gint64 e = nb.pairs.start[i]; e < nb.pairs.start[i + 1]; e++)
        found |= nb.pairs.j[e] == j;
      g_assert_true(found);
    }
    g_array_free(touch, TRUE);
  }
  g_free(x0);
  /* a large move requires a rebuild, after which the list is exact again */
  for (gint64 i = 0; i < b.n; i++) b.x[i][0] += 0.3e-3 * hdem_rng_uniform(&rng);
  g_assert_true(hdem_neighbor_needs_rebuild(&nb, &b, &w));
  hdem_neighbor_build(&nb, &b, &w, NULL, NULL, NULL);
  assert_equal_to_brute_force(&nb, &b);
  g_assert_cmpint(nb.builds, ==, 2);

  /* balls thrown far away (and to negative coordinates), two of them
   * touching each other: the hashed grid still finds exactly the pairs */
  static const double far[4][3] = {
      {1e3, -2e3, 5e2}, {1e3 + 1.5e-3, -2e3, 5e2}, {-7.5, 3.25, -1e4}, {-0.02, -0.02, -0.02}};
  for (int k = 0; k < 4; k++) hdem_balls_append(&b, far[k], 1e-3, 1.0, 0);
  hdem_neighbor_build(&nb, &b, &w, NULL, NULL, NULL);
  assert_equal_to_brute_force(&nb, &b);
  gint64 a = b.n - 4;
  g_assert_cmpint(nb.pairs.start[a + 1] - nb.pairs.start[a], ==, 1);
  g_assert_cmpint(nb.pairs.j[nb.pairs.start[a]], ==, a + 1);
  hdem_neighbor_clear(&nb);
  hdem_walls_clear(&w);
  hdem_balls_clear(&b);
}

/* History of touching pairs moves with the pair across a rebuild in which
 * balls were removed (indices shift). */
static void
test_history_carry_over(void)
{
  HdemRng rng;
  hdem_rng_seed(&rng, 7, 0);
  HdemBalls b;
  random_balls(&b, 800, 0.02, 0.5e-3, 0.8e-3, &rng);
  HdemWalls w;
  hdem_walls_init(&w);
  HdemNeighbor nb;
  hdem_neighbor_init(&nb, 2, 0);
  nb.skin = 0.1e-3;
  hdem_neighbor_build(&nb, &b, &w, NULL, NULL, NULL);
  /* tag every pair: history = (id_i, id_j), all touching */
  for (gint64 e = 0; e < nb.pairs.n; e++) {
    nb.pairs.touching[e] = 1;
    nb.pairs.hist[2 * e] = (double)b.id[nb.pairs.i[e]];
    nb.pairs.hist[2 * e + 1] = (double)b.id[nb.pairs.j[e]];
  }
  gint64 before = nb.pairs.n;
  /* remove every third ball */
  for (gint64 i = 0; i < b.n; i += 3) {
    b.doomed[i] = TRUE;
    b.n_doomed++;
  }
  gint64 old_n = b.n;
  gint64 *map = g_new(gint64, old_n);
  hdem_balls_sweep(&b, map);
  hdem_neighbor_build(&nb, &b, &w, map, NULL, NULL);
  g_assert_cmpint(nb.pairs.n, <, before);
  gint64 carried = 0;
  for (gint64 e = 0; e < nb.pairs.n; e++) {
    if (!nb.pairs.touching[e]) continue;
    carried++;
    g_assert_cmpfloat(nb.pairs.hist[2 * e], ==, (double)b.id[nb.pairs.i[e]]);
    g_assert_cmpfloat(nb.pairs.hist[2 * e + 1], ==, (double)b.id[nb.pairs.j[e]]);
  }
  g_assert_cmpint(carried, ==,
                  nb.pairs.n); /* nobody moved: every surviving pair kept its history */
  g_free(map);
  hdem_neighbor_clear(&nb);
  hdem_walls_clear(&w);
  hdem_balls_clear(&b);
}

/* A pair's tag in history field f: fields that flip when the pair's order
 * reverses get a value odd in (a, b), the others one even in it. */
static double
pair_tag(const gboolean *flip, guint f, gint64 a, gint64 b)
{
  return flip && flip[f] ? (double)(a - b) * (f + 1) : (double)(a + b) * (f + 1) + 0.25;
}

/* The one rebuild (rebuild.h) of a simulation finds the balls of the last
 * build by id: after balls were removed and the rest reordered (the store
 * reversed, as a sort may do), every surviving pair keeps its history, with
 * the fields that flip negated, and the lists hold the present indices. */
static void
test_rebuild_by_id(void)
{
  GString *y = g_string_new(
      "hempdem: 1\n"
      "materials: {m: {density: 1000 kg/m^3, kn: 100 N/m, ks: 100 N/m, friction: 0.5}}\n"
      "contacts: [{between: [m, m], model: linear}]\n"
      "solver: {timestep: 1e-5 s, gravity: [0, 0, 0], duration: 1 s}\n"
      "machine: {plugin: scene, params: {balls: [");
  for (int k = 0; k < 24; k++) /* two rows of touching balls */
    g_string_append_printf(y, "%s{position: [%g mm, %g mm, 0], radius: 1 mm, material: m}",
                           k ? ", " : "", 1.95 * (k % 12), 1.95 * (k / 12));
  g_string_append(y, "]}}\n");
  HdemSim *sim = test_sim(y->str);
  g_string_free(y, TRUE);
  HdemNeighbor *nb = &sim->nb;
  HdemBalls *B = &sim->balls;
  HdemPairList *P = &nb->pairs;
  g_assert_cmpint(nb->builds, >, 0);
  g_assert_true(hdem_neighbor_same_balls(nb, B));
  g_assert_cmpuint(P->n_hist, >, 0);
  gint64 before = P->n;
  g_assert_cmpint(before, >, 30);
  for (gint64 e = 0; e < P->n; e++) {
    const gboolean *flip = hdem_models_pair_flip(sim, P->i[e], P->j[e]);
    P->touching[e] = 1;
    for (guint f = 0; f < P->n_hist; f++)
      P->hist[(gsize)e * P->n_hist + f] = pair_tag(flip, f, B->id[P->i[e]], B->id[P->j[e]]);
  }
  gint64 *old_index = g_new(gint64, B->next_id); /* ball id -> its index in the lists */
  for (gint64 i = 0; i < B->n; i++) old_index[B->id[i]] = i;
  /* remove every fifth ball, then reverse the order of the others */
  GHashTable *gone = g_hash_table_new(g_direct_hash, g_direct_equal);
  for (gint64 i = 0; i < B->n; i += 5) {
    g_hash_table_add(gone, GSIZE_TO_POINTER((gsize)B->id[i]));
    hdem_balls_doom(B, i);
  }
  hdem_balls_sweep(B, NULL);
  g_assert_false(hdem_neighbor_same_balls(nb, B));
  gint64 *order = g_new(gint64, B->n);
  for (gint64 k = 0; k < B->n; k++) order[k] = B->n - 1 - k;
  hdem_balls_permute(B, order, NULL);
  g_free(order);
  /* the pairs of the old list between surviving balls, by id */
  gint64 expected = 0;
  for (gint64 e = 0; e < before; e++)
    expected += !g_hash_table_contains(gone, GSIZE_TO_POINTER((gsize)nb->built_id[P->i[e]])) &&
                !g_hash_table_contains(gone, GSIZE_TO_POINTER((gsize)nb->built_id[P->j[e]]));
  hdem_sim_rebuild_lists(sim, hdem_sim_ball_index);
  g_assert_true(hdem_neighbor_same_balls(nb, B));
  g_assert_cmpint(P->n, ==, expected); /* nobody moved: the same pairs */
  for (gint64 e = 0; e < P->n; e++) {
    g_assert_true(P->touching[e]);
    gint64 a = B->id[P->i[e]], b = B->id[P->j[e]];
    g_assert_cmpint(old_index[a], >, old_index[b]); /* reversed: the old partner is the row */
    const gboolean *flip = hdem_models_pair_flip(sim, P->i[e], P->j[e]);
    for (guint f = 0; f < P->n_hist; f++)
      g_assert_cmpfloat(P->hist[(gsize)e * P->n_hist + f], ==, pair_tag(flip, f, a, b));
  }
  g_hash_table_destroy(gone);
  g_free(old_index);
  hdem_sim_free(sim);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/neighbor/brute-force", test_brute_force);
  g_test_add_func("/neighbor/history-carry-over", test_history_carry_over);
  g_test_add_func("/neighbor/rebuild-by-id", test_rebuild_by_id);
  return g_test_run();
}
