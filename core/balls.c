/* balls.c — the ball store. */
#include "balls.h"

#include <string.h>

void
hdem_balls_init(HdemBalls *b)
{
  memset(b, 0, sizeof *b);
}

void
hdem_balls_clear(HdemBalls *b)
{
  g_free(b->id);
  g_free(b->x);
  g_free(b->v);
  g_free(b->w);
  g_free(b->f);
  g_free(b->t);
  g_free(b->radius);
  g_free(b->mass);
  g_free(b->inertia);
  g_free(b->material);
  g_free(b->cluster);
  g_free(b->clump);
  g_free(b->rel);
  g_free(b->flags);
  g_free(b->doomed);
  hdem_balls_init(b);
}

#define GROW(field, cap) (b->field = g_realloc_n(b->field, (cap), sizeof *b->field))

static void
balls_reserve(HdemBalls *b, gint64 need)
{
  if (need <= b->cap) return;
  gint64 cap = MAX(need, MAX(64, b->cap * 2));
  GROW(id, cap);
  GROW(x, cap);
  GROW(v, cap);
  GROW(w, cap);
  GROW(f, cap);
  GROW(t, cap);
  GROW(radius, cap);
  GROW(mass, cap);
  GROW(inertia, cap);
  GROW(material, cap);
  GROW(cluster, cap);
  GROW(clump, cap);
  GROW(rel, cap);
  GROW(flags, cap);
  GROW(doomed, cap);
  b->cap = cap;
}

gint64
hdem_balls_append(HdemBalls *b, const double x[3], double radius, double mass, int32_t material)
{
  balls_reserve(b, b->n + 1);
  gint64 i = b->n++;
  b->id[i] = b->next_id++;
  for (int k = 0; k < 3; k++) {
    b->x[i][k] = x[k];
    b->v[i][k] = b->w[i][k] = b->f[i][k] = b->t[i][k] = 0.0;
  }
  b->radius[i] = radius;
  b->mass[i] = mass;
  b->inertia[i] = 0.4 * mass * radius * radius;
  b->material[i] = material;
  b->cluster[i] = -1;
  b->clump[i] = -1;
  b->flags[i] = 0;
  b->doomed[i] = FALSE;
  return i;
}

#define MOVE(field)  b->field[k] = b->field[i]
#define MOVE3(field) memcpy(b->field[k], b->field[i], sizeof b->field[i])

void
hdem_balls_sweep(HdemBalls *b, gint64 *map)
{
  gint64 k = 0;
  for (gint64 i = 0; i < b->n; i++) {
    if (b->doomed[i]) {
      if (map) map[i] = -1;
      continue;
    }
    if (map) map[i] = k;
    if (k != i) {
      MOVE(id);
      MOVE3(x);
      MOVE3(v);
      MOVE3(w);
      MOVE3(f);
      MOVE3(t);
      MOVE(radius);
      MOVE(mass);
      MOVE(inertia);
      MOVE(material);
      MOVE(cluster);
      MOVE(clump);
      MOVE3(rel);
      MOVE(flags);
      b->doomed[k] = FALSE;
    }
    k++;
  }
  b->n = k;
  b->n_doomed = 0;
}
