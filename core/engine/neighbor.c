/* neighbor.c — cell grid, Verlet lists and history carry-over. */
#include "engine/neighbor.h"

#include <math.h>
#include <string.h>

#include "engine/geometry.h"

static void
pairlist_clear(HdemPairList *l)
{
  g_free(l->start);
  g_free(l->j);
  g_free(l->i);
  g_free(l->hist);
  g_free(l->touching);
  g_free(l->cstart);
  g_free(l->col);
  guint nh = l->n_hist;
  memset(l, 0, sizeof *l);
  l->n_hist = nh;
}

void
hdem_neighbor_init(HdemNeighbor *nb, guint n_hist_pairs, guint n_hist_walls)
{
  memset(nb, 0, sizeof *nb);
  nb->pairs.n_hist = n_hist_pairs;
  nb->walls.n_hist = n_hist_walls;
  nb->ghosts_from = G_MAXINT64;
}

void
hdem_neighbor_clear(HdemNeighbor *nb)
{
  pairlist_clear(&nb->pairs);
  pairlist_clear(&nb->walls);
  g_free(nb->x0);
  g_free(nb->xw);
  g_free(nb->r0);
  g_free(nb->built_id);
  g_free(nb->cell_start);
  g_free(nb->cell_ball);
  memset(nb, 0, sizeof *nb);
}

/* Whether some ball's distance from `from` plus the growth of its radius
 * beyond `r0`, plus `add`, exceeds `limit` (m). A test rather than the
 * largest distance: the same answer (addition rounds monotonically), in one
 * loop the compiler vectorises, whereas the maximum of doubles (NaN rules)
 * stays a scalar chain; it had taken 60 % of this function's time. */
HDEM_HOT static gboolean
moved_beyond(const HdemBalls *b, const double (*from)[3], const double *r0, double add,
             double limit, int threads)
{
  const double(*x)[3] = b->x;
  const double *r = b->radius;
  int beyond = 0;
#pragma omp parallel for schedule(static) reduction(|                                              \
                                                    : beyond)                                      \
    num_threads(threads) if (threads > 1 && b->n > 4096)
  for (gint64 c = 0; c < b->n; c++) {
    double grown = MAX(0.0, r[c] - r0[c]);
    double dx = x[c][0] - from[c][0], dy = x[c][1] - from[c][1], dz = x[c][2] - from[c][2];
    beyond |= sqrt(dx * dx + dy * dy + dz * dz) + grown + add > limit;
  }
  return beyond != 0;
}

HdemRebuild
hdem_neighbor_needs_rebuild(const HdemNeighbor *nb, const HdemBalls *b, const HdemWalls *w)
{
  if (nb->builds == 0 || b->n != nb->n0) return HDEM_REBUILD_ALL;
  /* a ball has moved at most skin/2 since the full build and xw is no older, so it
   * is within skin of xw: the walls' test matters only when a body has moved */
  double moved = 0.0; /* m: the largest body displacement since the ball-wall build */
  for (guint k = 0; k < w->bodies->len; k++)
    moved = MAX(moved, hdem_walls_body(w, (gint32)k)->moved);
  if (moved_beyond(b, nb->x0, nb->r0, 0.0, 0.5 * nb->skin, nb->threads)) return HDEM_REBUILD_ALL;
  if (moved == 0.0) return HDEM_REBUILD_NONE;
  return moved_beyond(b, nb->xw, nb->r0, moved, nb->skin, nb->threads) ? HDEM_REBUILD_WALLS
                                                                       : HDEM_REBUILD_NONE;
}

/* Rows are sorted: a binary search. */
gint64
hdem_pairlist_find(const HdemPairList *l, gint64 row, int32_t partner)
{
  gint64 lo = l->start[row], hi = l->start[row + 1];
  while (lo < hi) {
    gint64 mid = (lo + hi) / 2;
    if (l->j[mid] < partner)
      lo = mid + 1;
    else
      hi = mid;
  }
  return (lo < l->start[row + 1] && l->j[lo] == partner) ? lo : -1;
}

/* Moves the new entries (rows in `rows`, partners in `partners`) into `l`,
 * carrying the history of touching entries of the old list. */
static void
pairlist_install(HdemPairList *l, gint64 n_rows, GArray *row_len, GArray *partners,
                 const gint64 *map, gboolean symmetric, HdemFlipFn flip_fn, void *flip_data)
{
  HdemPairList old = *l;
  HdemPairList nl = {0};
  nl.n_hist = l->n_hist;
  nl.n_rows = n_rows;
  nl.n = partners->len;
  nl.cap = MAX(nl.n, 1);
  nl.start = g_new(gint64, n_rows + 1);
  nl.start[0] = 0;
  for (gint64 r = 0; r < n_rows; r++)
    nl.start[r + 1] = nl.start[r] + g_array_index(row_len, gint64, r);
  nl.j = (int32_t *)g_array_free(partners, FALSE);
  nl.i = g_new(int32_t, nl.cap);
  for (gint64 r = 0; r < n_rows; r++)
    for (gint64 k = nl.start[r]; k < nl.start[r + 1]; k++) nl.i[k] = (int32_t)r;
  nl.hist = g_new0(double, (gsize)nl.n_hist *nl.cap);
  nl.touching = g_new0(uint8_t, nl.cap);

  /* carry the history of old touching entries to their new place */
  for (gint64 k = 0; k < old.n; k++) {
    if (!old.touching[k]) continue;
    gint64 oi = old.i[k], oj = old.j[k];
    gint64 ni = map ? map[oi] : oi;
    gint64 nj = symmetric ? (map ? map[oj] : oj) : oj;
    if (ni < 0 || nj < 0) continue;
    gboolean swapped = FALSE;
    if (symmetric && ni > nj) {
      gint64 t = ni;
      ni = nj;
      nj = t;
      swapped = TRUE;
    }
    if (ni >= n_rows) continue;
    gint64 e = hdem_pairlist_find(&nl, ni, (int32_t)nj);
    if (e < 0) continue;
    nl.touching[e] = 1;
    const gboolean *flip = swapped && flip_fn ? flip_fn(flip_data, ni, nj) : NULL;
    for (guint f = 0; f < nl.n_hist; f++) {
      double h = old.hist[(gsize)k * old.n_hist + f];
      nl.hist[(gsize)e * nl.n_hist + f] = (flip && flip[f]) ? -h : h;
    }
  }

  if (symmetric) {
    nl.cstart = g_new0(gint64, n_rows + 1);
    for (gint64 k = 0; k < nl.n; k++) nl.cstart[nl.j[k] + 1]++;
    for (gint64 r = 0; r < n_rows; r++) nl.cstart[r + 1] += nl.cstart[r];
    nl.col = g_new(gint64, MAX(nl.n, 1));
    gint64 *fill = g_memdup2(nl.cstart, sizeof(gint64) * (gsize)n_rows);
    for (gint64 k = 0; k < nl.n; k++) nl.col[fill[nl.j[k]]++] = k;
    g_free(fill);
  }
  pairlist_clear(&old);
  *l = nl;
}

static void
sort_row(int32_t *a, gint64 n)
{
  for (gint64 x = 1; x < n; x++) {
    int32_t v = a[x];
    gint64 y = x - 1;
    while (y >= 0 && a[y] > v) {
      a[y + 1] = a[y];
      y--;
    }
    a[y + 1] = v;
  }
}

typedef struct {
  HdemNeighbor *nb;
  const HdemBalls *b;
  HdemWalls *w;
  double h;    /* m: cell edge, >= the largest cut-off distance */
  gint64 mask; /* buckets - 1 (a power of two) */
  double skin; /* m */
} BuildCtx;

/* The grid is hashed: cell (cx, cy, cz) = floor(x / h) goes to one of a
 * power-of-two number of buckets, so the cost does not depend on the extent
 * of the balls (a ball thrown far away neither coarsens the grid nor makes
 * it huge). Distinct cells that share a bucket only cost distance tests. */
static inline gint64
cell_coord(double x, double h)
{
  double q = floor(x / h);
  return fabs(q) < 4e18 ? (gint64)q : 0; /* non-finite or absurd: any cell is correct */
}

static inline gint64
bucket_of(gint64 cx, gint64 cy, gint64 cz, gint64 mask)
{
  guint64 k = (guint64)cx * 73856093u ^ (guint64)cy * 19349663u ^ (guint64)cz * 83492791u;
  return (gint64)((k ^ (k >> 29)) & (guint64)mask);
}

/* Appends the partners of rows lo..hi-1 to `partners` and their counts to `lens`. */
typedef void (*RowsFn)(const BuildCtx *c, gint64 lo, gint64 hi, GArray *lens, GArray *partners);

/* Balls j > i within the skin, row by row, each row sorted. */
static void
pair_rows(const BuildCtx *c, gint64 lo, gint64 hi, GArray *lens, GArray *partners)
{
  const HdemNeighbor *nb = c->nb;
  const HdemBalls *b = c->b;
  gint64 ghosts = nb->ghosts_from;
  for (gint64 i = lo; i < hi; i++) {
    if (i >= ghosts) { /* a ghost's pairs are some other rank's, or its own ball's row */
      gint64 none = 0;
      g_array_append_val(lens, none);
      continue;
    }
    gint64 cx = cell_coord(b->x[i][0], c->h), cy = cell_coord(b->x[i][1], c->h),
           cz = cell_coord(b->x[i][2], c->h);
    /* the buckets of the 27 neighbouring cells, each visited once */
    gint64 buckets[27];
    int nbk = 0;
    for (gint64 z = cz - 1; z <= cz + 1; z++)
      for (gint64 y = cy - 1; y <= cy + 1; y++)
        for (gint64 x = cx - 1; x <= cx + 1; x++) {
          gint64 k = bucket_of(x, y, z, c->mask);
          int seen = 0;
          for (int q = 0; q < nbk && !seen; q++) seen = buckets[q] == k;
          if (!seen) buckets[nbk++] = k;
        }
    guint before = partners->len;
    for (int q = 0; q < nbk; q++)
      for (gint64 s = nb->cell_start[buckets[q]]; s < nb->cell_start[buckets[q] + 1]; s++) {
        gint64 j = nb->cell_ball[s];
        if (j <= i || (j >= ghosts && b->id[j] < b->id[i])) continue;
        double dx = b->x[j][0] - b->x[i][0];
        double dy = b->x[j][1] - b->x[i][1];
        double dz = b->x[j][2] - b->x[i][2];
        double cut = b->radius[i] + b->radius[j] + c->skin;
        if (dx * dx + dy * dy + dz * dz < cut * cut) {
          int32_t jj = (int32_t)j;
          g_array_append_val(partners, jj);
        }
      }
    gint64 len = partners->len - before;
    sort_row(&g_array_index(partners, int32_t, before), len);
    g_array_append_val(lens, len);
  }
}

/* Wall primitives within the skin of each ball, in increasing index (the
 * bodies' grids prune, the exact test decides: as a loop over all). */
static void
wall_rows(const BuildCtx *c, gint64 lo, gint64 hi, GArray *lens, GArray *partners)
{
  const HdemBalls *b = c->b;
  GArray *scratch = g_array_new(FALSE, FALSE, sizeof(int32_t));
  for (gint64 i = lo; i < hi; i++) {
    guint before = partners->len;
    if (i < c->nb->ghosts_from)
      hdem_walls_candidates(c->w, b->x[i], b->radius[i], c->skin, partners, scratch);
    gint64 len = partners->len - before;
    g_array_append_val(lens, len);
  }
  g_array_free(scratch, TRUE);
}

/* Runs `rows` over contiguous blocks of rows on the threads and joins the
 * blocks in order: the result does not depend on the number of threads. */
static void
build_rows(const BuildCtx *c, RowsFn rows, GArray **lens_out, GArray **partners_out)
{
  gint64 n = c->b->n;
  int T = (n > 8192 && c->nb->threads > 1) ? c->nb->threads : 1;
  GArray **lens = g_new(GArray *, T), **parts = g_new(GArray *, T);
#pragma omp parallel for schedule(static, 1) num_threads(T) if (T > 1)
  for (int t = 0; t < T; t++) {
    gint64 lo = n * t / T, hi = n * (t + 1) / T;
    lens[t] = g_array_sized_new(FALSE, FALSE, sizeof(gint64), (guint)(hi - lo));
    parts[t] = g_array_sized_new(FALSE, FALSE, sizeof(int32_t), (guint)(4 * (hi - lo)));
    rows(c, lo, hi, lens[t], parts[t]);
  }
  for (int t = 1; t < T; t++) {
    g_array_append_vals(lens[0], lens[t]->data, lens[t]->len);
    g_array_append_vals(parts[0], parts[t]->data, parts[t]->len);
    g_array_free(lens[t], TRUE);
    g_array_free(parts[t], TRUE);
  }
  *lens_out = lens[0];
  *partners_out = parts[0];
  g_free(lens);
  g_free(parts);
}

/* The ball-wall list from the present positions; its reference positions
 * and the bodies' displacement counters start again. */
static void
wall_list_build(HdemNeighbor *nb, const HdemBalls *b, HdemWalls *w, const gint64 *map)
{
  BuildCtx ctx = {nb, b, w, 0.0, 0, nb->skin};
  GArray *row_len, *partners;
  hdem_walls_index_update(w);
  build_rows(&ctx, wall_rows, &row_len, &partners);
  pairlist_install(&nb->walls, b->n, row_len, partners, map, FALSE, NULL, NULL);
  g_array_free(row_len, TRUE);
  nb->xw = g_realloc_n(nb->xw, (gsize)MAX(b->n, 1), sizeof(double[3]));
  if (b->n > 0) memcpy(nb->xw, b->x, sizeof(double[3]) * (gsize)b->n); /* b->x NULL with no balls */
  for (guint k = 0; k < w->bodies->len; k++) hdem_walls_body(w, (gint32)k)->moved = 0.0;
}

void
hdem_neighbor_build(HdemNeighbor *nb, const HdemBalls *b, HdemWalls *w, const gint64 *map,
                    HdemFlipFn flip, void *flip_data)
{
  gint64 n = b->n;
  double skin = nb->skin;

  /* --- hashed cell grid: cells of edge h in 2N..4N buckets --- */
  double rmax = 0.0;
  for (gint64 i = 0; i < n; i++) rmax = MAX(rmax, b->radius[i]);
  double h = MAX(2.0 * rmax + skin, 1e-12);
  gint64 n_buckets = 1024;
  while (n_buckets < 2 * n) n_buckets *= 2;
  if (n_buckets + 1 > nb->n_cells_alloc) {
    nb->n_cells_alloc = n_buckets + 1;
    nb->cell_start = g_renew(gint64, nb->cell_start, nb->n_cells_alloc);
  }
  nb->cell_ball = g_renew(gint64, nb->cell_ball, MAX(n, 1));
  gint64 *cell_of = g_new(gint64, MAX(n, 1));
  memset(nb->cell_start, 0, sizeof(gint64) * (gsize)(n_buckets + 1));
  for (gint64 i = 0; i < n; i++) {
    cell_of[i] = bucket_of(cell_coord(b->x[i][0], h), cell_coord(b->x[i][1], h),
                           cell_coord(b->x[i][2], h), n_buckets - 1);
    nb->cell_start[cell_of[i] + 1]++;
  }
  for (gint64 c = 0; c < n_buckets; c++) nb->cell_start[c + 1] += nb->cell_start[c];
  gint64 *fill = g_memdup2(nb->cell_start, sizeof(gint64) * (gsize)n_buckets);
  for (gint64 i = 0; i < n; i++) nb->cell_ball[fill[cell_of[i]]++] = i;
  g_free(fill);
  g_free(cell_of);

  /* --- ball-ball half list, then ball-wall candidates, built in parallel
   * over contiguous blocks of rows and joined in row order --- */
  BuildCtx ctx = {nb, b, w, h, n_buckets - 1, skin};
  GArray *row_len, *partners;
  build_rows(&ctx, pair_rows, &row_len, &partners);
  pairlist_install(&nb->pairs, n, row_len, partners, map, TRUE, flip, flip_data);
  g_array_free(row_len, TRUE);
  wall_list_build(nb, b, w, map);

  /* --- reference state for the rebuild test --- */
  nb->x0 = g_realloc_n(nb->x0, (gsize)MAX(n, 1), sizeof(double[3]));
  nb->r0 = g_renew(double, nb->r0, MAX(n, 1));
  if (n > 0) { /* memcpy from NULL (no balls yet) is undefined even for 0 bytes */
    memcpy(nb->x0, b->x, sizeof(double[3]) * (gsize)n);
    memcpy(nb->r0, b->radius, sizeof(double) * (gsize)n);
  }
  nb->built_id = g_renew(int64_t, nb->built_id, MAX(n, 1));
  if (n > 0) memcpy(nb->built_id, b->id, sizeof(int64_t) * (gsize)n);
  nb->n0 = n;
  nb->n_built = n;
  nb->builds++;
}

void
hdem_neighbor_build_walls(HdemNeighbor *nb, const HdemBalls *b, HdemWalls *w)
{
  g_return_if_fail(nb->builds > 0 && b->n == nb->n0);
  wall_list_build(nb, b, w, NULL);
  nb->wall_builds++;
}

gboolean
hdem_neighbor_same_balls(const HdemNeighbor *nb, const HdemBalls *b)
{
  return nb->built_id && b->n == nb->n_built &&
         (b->n == 0 || memcmp(b->id, nb->built_id, sizeof(int64_t) * (gsize)b->n) == 0);
}

gint64
hdem_neighbor_brute_force(const HdemBalls *b, double skin, GArray *out)
{
  gint64 count = 0;
  for (gint64 i = 0; i < b->n; i++)
    for (gint64 j = i + 1; j < b->n; j++) {
      double d2 = 0;
      for (int k = 0; k < 3; k++) d2 += (b->x[j][k] - b->x[i][k]) * (b->x[j][k] - b->x[i][k]);
      double cut = b->radius[i] + b->radius[j] + skin;
      if (d2 < cut * cut) {
        count++;
        if (out) {
          gint64 p[2] = {i, j};
          g_array_append_vals(out, p, 2);
        }
      }
    }
  return count;
}
