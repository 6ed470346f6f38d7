/* neighbor.h — Verlet lists built on a hashed cell grid, with per-pair
 * contact history carried across rebuilds (DESIGN 4, "Neighbours").
 *
 * Ball-ball pairs form a half list in CSR layout: row i holds the balls
 * j > i whose surfaces were within `skin` at the last rebuild, sorted by j.
 * A transposed index (column lists) gives, for each ball, the pairs in which
 * it is the second ball, so forces can be gathered per ball in a fixed order
 * whatever the number of threads. Ball-wall candidates use the same CSR
 * layout per ball over wall primitives.
 *
 * History lives entry by entry: hist[k * n_hist + f] is field f of entry k. When a
 * pair stops touching its history is zeroed, so a pair that touches again
 * starts afresh. */
#pragma once

#include <glib.h>
#include <stdint.h>
#include "engine/balls.h"
#include "engine/walls.h"

G_BEGIN_DECLS

typedef struct {
  gint64 n_rows;     /* balls when built */
  gint64 n;          /* pairs (or candidates) */
  gint64 cap;        /* allocated pairs */
  gint64 *start;     /* n_rows + 1: row i is [start[i], start[i+1]) */
  int32_t *j;        /* partner: ball index (pairs) or primitive index (walls) */
  int32_t *i;        /* row of each entry (derived, for loops over entries) */
  guint n_hist;      /* history columns */
  double *hist;      /* n_hist values per entry: hist[k * n_hist + f] */
  uint8_t *touching; /* 1 while the pair is in contact */
  /* transposed index (ball-ball only): col[cstart[b] .. cstart[b+1]) are the
   * entries whose j == b, in increasing entry order */
  gint64 *cstart;
  gint64 *col;
} HdemPairList;

typedef struct {
  double skin;        /* Verlet skin: extra gap kept in the lists (m) */
  HdemPairList pairs; /* ball-ball */
  HdemPairList walls; /* ball-primitive */
  double (*x0)[3];    /* positions at the last rebuild (m) */
  double (*xw)[3];    /* positions at the last build of the ball-wall list (m) */
  double *r0;         /* radii at the last rebuild (m) */
  gint64 n0;          /* balls at the last rebuild (a decomposed run: its own balls) */
  int64_t *built_id;  /* n_built: the id of the ball at each index at the last rebuild, -1 for
                         one known only as removed (a checkpoint of format 1), NULL before */
  gint64 n_built;     /* balls (own balls and ghosts) at the last rebuild */
  gint64 builds;      /* rebuilds so far */
  gint64 wall_builds; /* rebuilds of the ball-wall list alone (a wall moved) */
  int threads;        /* threads the build may use */
  gint64 ghosts_from; /* balls from here on are ghosts (domain.h): no rows of their own, and
                         a partner of an own ball only when its id is the higher */
  /* cell grid scratch */
  gint64 *cell_start, *cell_ball;
  gint64 n_cells_alloc;
} HdemNeighbor;

void hdem_neighbor_init(HdemNeighbor *nb, guint n_hist_pairs, guint n_hist_walls);
void hdem_neighbor_clear(HdemNeighbor *nb);

typedef enum {
  HDEM_REBUILD_NONE = 0,
  HDEM_REBUILD_WALLS, /* the ball-wall list only */
  HDEM_REBUILD_ALL
} HdemRebuild;

/* ALL when some ball moved (plus grew) by more than skin/2 since the last
 * rebuild or the ball count changed; WALLS when a wall body's largest
 * displacement plus the largest ball displacement, both since the last
 * build of the ball-wall list, exceed the skin (a fast rotor then costs a
 * rebuild of the ball-wall list, not of the pair list); NONE otherwise. */
HdemRebuild hdem_neighbor_needs_rebuild(const HdemNeighbor *nb, const HdemBalls *b,
                                        const HdemWalls *w);

/* Which history fields of the pair (i, j) (new indices) are negated when the
 * pair's order is reversed; NULL = none. */
typedef const gboolean *(*HdemFlipFn)(void *data, gint64 i, gint64 j);

/* Rebuilds both lists and carries the history of touching pairs over.
 * `map` (old index -> new index or -1, length = balls at the last rebuild)
 * describes balls removed or reordered since; NULL when indices did not
 * change. Ball-wall entries never reverse. Records the balls' ids
 * (`built_id`) for the next rebuild's map. */
void hdem_neighbor_build(HdemNeighbor *nb, const HdemBalls *b, HdemWalls *w, const gint64 *map,
                         HdemFlipFn flip, void *flip_data);

/* Rebuilds the ball-wall list alone (balls neither removed nor reordered
 * since the last full rebuild), carrying the history of touching entries. */
void hdem_neighbor_build_walls(HdemNeighbor *nb, const HdemBalls *b, HdemWalls *w);

/* TRUE when `b` holds the balls of the last rebuild, each at its index then:
 * none removed, added or reordered since, so the lists' indices still hold. */
gboolean hdem_neighbor_same_balls(const HdemNeighbor *nb, const HdemBalls *b);

/* Entry (row, partner) of a list, -1 if absent. */
gint64 hdem_pairlist_find(const HdemPairList *l, gint64 row, int32_t partner);

/* Brute-force reference of the ball-ball half list (tests): returns the
 * number of pairs and fills `out` (2 per pair, sorted) if not NULL. */
gint64 hdem_neighbor_brute_force(const HdemBalls *b, double skin, GArray *out);

G_END_DECLS
