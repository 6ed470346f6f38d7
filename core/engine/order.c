/* order.c — spatial sorting of balls. */
#include "engine/order.h"

#include <math.h>
#include <stdlib.h>

/* Spreads the low 21 bits of x three apart (for a 63-bit Morton code). */
static guint64
spread3(guint64 x)
{
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

typedef struct {
  guint64 key;  /* Morton code of the ball's cell */
  gint64 index; /* current index: the tie-breaker */
} SortItem;

static int
compare_items(const void *a, const void *b)
{
  const SortItem *x = a, *y = b;
  if (x->key != y->key) return x->key < y->key ? -1 : 1;
  return (x->index > y->index) - (x->index < y->index);
}

static const gboolean *
bond_flip(void *data, int16_t type)
{
  const HdemSim *sim = data;
  return ((const HdemModel *)g_ptr_array_index(sim->models, type))->flip;
}

gboolean
hdem_sim_sort_balls(HdemSim *sim)
{
  HdemBalls *B = &sim->balls;
  gint64 n = B->n;
  if (n < 2) return FALSE;
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, rmax = 0;
  for (gint64 i = 0; i < n; i++) {
    for (int k = 0; k < 3; k++) lo[k] = MIN(lo[k], B->x[i][k]);
    rmax = MAX(rmax, B->radius[i]);
  }
  double h = MAX(2 * rmax + sim->nb.skin, 1e-12);
  SortItem *items = g_new(SortItem, n);
  for (gint64 i = 0; i < n; i++) {
    guint64 c[3];
    for (int k = 0; k < 3; k++) c[k] = (guint64)MIN((B->x[i][k] - lo[k]) / h, 2097151.0);
    items[i].key = spread3(c[0]) | spread3(c[1]) << 1 | spread3(c[2]) << 2;
    items[i].index = i;
  }
  qsort(items, (size_t)n, sizeof *items, compare_items);
  gboolean same = TRUE;
  gint64 *order = g_new(gint64, n);
  for (gint64 k = 0; k < n; k++) {
    order[k] = items[k].index;
    same &= order[k] == k;
  }
  g_free(items);
  if (same) {
    g_free(order);
    return FALSE;
  }
  gint64 *map = g_new(gint64, n);
  hdem_balls_permute(B, order, map);
  hdem_bonds_remap(&sim->bonds, map, bond_flip, sim);
  g_free(order);
  g_free(map);
  return TRUE;
}
