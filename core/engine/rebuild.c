/* rebuild.c — the neighbour lists rebuilt with their history (rebuild.h). */
#include "engine/rebuild.h"

#include "engine/messages.h"

void
hdem_pending_history_free(HdemPendingHistory *p)
{
  if (!p) return;
  g_array_free(p->pair_ids, TRUE);
  g_array_free(p->pair_hist, TRUE);
  g_array_free(p->wall_ids, TRUE);
  g_array_free(p->wall_hist, TRUE);
  g_free(p);
}

/* The contact history of an imported state (sim->build.pending_history) into the
 * entries of the lists just built: pairs found by their balls' ids (the
 * fields that flip negated when the new list orders the pair the other way),
 * ball-wall entries by ball id and primitive. Entries whose pair the lists do
 * not hold (no longer within the skin) are dropped. */
static void
install_pending_history(HdemSim *sim, HdemIdIndexFn index_of)
{
  HdemPendingHistory *p = sim->build.pending_history;
  HdemPairList *P = &sim->nb.pairs, *W = &sim->nb.walls;
  gint64 found = 0;
  const gint64 *ids = (const gint64 *)p->pair_ids->data;
  for (guint e = 0; e < p->pair_ids->len / 2; e++) {
    gint64 a = index_of(sim, ids[2 * e]), b = index_of(sim, ids[2 * e + 1]);
    if (a < 0 || b < 0 || a == b || MAX(a, b) >= P->n_rows) continue;
    gint64 row = MIN(a, b), k = hdem_pairlist_find(P, row, (int32_t)MAX(a, b));
    if (k < 0) continue;
    const double *h = &g_array_index(p->pair_hist, double, (gsize)e * p->n_pair);
    const gboolean *flip = a > b ? hdem_models_pair_flip(sim, row, MAX(a, b)) : NULL;
    for (guint f = 0; f < P->n_hist && f < p->n_pair; f++)
      P->hist[(gsize)k * P->n_hist + f] = flip && flip[f] ? -h[f] : h[f];
    P->touching[k] = 1;
    found++;
  }
  ids = (const gint64 *)p->wall_ids->data;
  for (guint e = 0; e < p->wall_ids->len / 2; e++) {
    gint64 i = index_of(sim, ids[2 * e]);
    if (i < 0 || i >= W->n_rows) continue;
    gint64 k = hdem_pairlist_find(W, i, (int32_t)ids[2 * e + 1]);
    if (k < 0) continue;
    const double *h = &g_array_index(p->wall_hist, double, (gsize)e * p->n_wall);
    for (guint f = 0; f < W->n_hist && f < p->n_wall; f++) W->hist[(gsize)k * W->n_hist + f] = h[f];
    W->touching[k] = 1;
    found++;
  }
  if (found < (gint64)(p->pair_ids->len + p->wall_ids->len) / 2)
    hdem_sim_warn(sim,
                  "import: %" G_GINT64_FORMAT " of %u saved contacts carried their history; "
                  "the others are no longer neighbours",
                  found, (p->pair_ids->len + p->wall_ids->len) / 2);
  hdem_pending_history_free(p);
  sim->build.pending_history = NULL;
}

void
hdem_sim_rebuild_lists(HdemSim *sim, HdemIdIndexFn index_of)
{
  HdemNeighbor *nb = &sim->nb;
  gint64 *map = NULL; /* NULL at the first build: there is no old list */
  if (nb->builds > 0 && nb->built_id) {
    map = g_new(gint64, MAX(nb->n_built, 1));
    for (gint64 k = 0; k < nb->n_built; k++) map[k] = index_of(sim, nb->built_id[k]);
  }
  hdem_neighbor_build(nb, &sim->balls, &sim->walls, map, hdem_models_pair_flip, sim);
  g_free(map);
  if (sim->build.pending_history) install_pending_history(sim, index_of);
}
