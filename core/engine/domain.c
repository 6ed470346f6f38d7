/* domain.c — domain decomposition over MPI ranks (domain.h). */
#include "engine/domain.h"

#include "engine/order.h"
#include "engine/rebuild.h"
#include "engine/sim.h"
#include "parallel/ranks.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define BINS 4096 /* histogram bins of the load-balancing cut */

struct HdemDomain {
  int rank, size;
  int axis;       /* the slabs are cut along x (0), y (1) or z (2) */
  double *cut;    /* size + 1: rank r owns [cut[r], cut[r+1]) along the axis (m) */
  double width;   /* ghost layer beyond a slab: the longest reach of a contact or bond (m) */
  gint64 n_owned; /* balls this rank owns (sim->balls.n outside the force phase) */
  gint64 n_ghost; /* ghosts after them, from rank 0 first */
  gint64 n_total; /* balls over all ranks */
  GArray **send;  /* per rank: gint64 index of each own ball it holds as a ghost */
  GByteArray **xout, **xin; /* per rank: the ghost exchange's buffers, kept from step to step */
  gint64 *recv;             /* size + 1: ghosts of rank r are n_owned + [recv[r], recv[r+1]) */
  GHashTable *ghost;        /* ball id -> ghost index (both as gint64 in a pointer) */
  gint64 owned_built;       /* own balls when the lists were built (their ids: nb.built_id) */
  gboolean replicated;      /* every rank still holds every ball (before the first cut) */
  gboolean debug;           /* HEMPDEM_DEBUG_DOMAIN: check the global counts every step */
  gint64 checked;           /* balls over all ranks at the last check, -1 before the first */
  gint64 removed;           /* own balls removed since the last check */
  GArray *clump_id;         /* int64_t per own clump: its index when the experiment was built */
  gint64 clumps_total;      /* clumps over all ranks when rank 0 gathered */
  gint64 installed0; /* bonds installed before the first cut (each rank counts its own since) */
  /* what rank 0 set aside while the gathered balls are in the store */
  HdemBalls saved_balls;
  HdemBonds saved_bonds;
  GArray *saved_outflow;
  gboolean gathered;
};

/* What travels with a ball: all its state but the forces (the next force
 * evaluation computes them). Ghosts are sent the same record. */
typedef struct {
  int64_t id, cluster;
  double x[3], v[3], w[3];      /* m, m/s, rad/s */
  double radius, mass, inertia; /* m, kg, kg m^2; a ghost member's mass is its clump's */
  double rel[3];                /* clump member: centre in the clump's body frame (m) */
  int32_t material, pclass;
  uint32_t flags;
  int32_t pad;
} BallRecord;

/* The head of a contact history (n_hist doubles follow): a pair by its
 * balls' ids in the order of the entry, a wall contact by ball and primitive. */
typedef struct {
  int64_t a, b; /* ball ids, or ball id and primitive index */
} PairHead;

/* A clump (its member ids follow). */
typedef struct {
  int64_t id, cluster, members; /* index at build, cluster after release, member count */
  double x[3], v[3], L[3], w[3], q[4], I[3], mass; /* clumps.h */
  int64_t released;
} ClumpRecord;

typedef struct {
  int64_t a, b;   /* ball ids: the bond's i and j */
  int64_t type;   /* bond model index */
  int64_t status; /* break status (0: intact) */
} BondHead;

static GByteArray **
buffers_new(int n)
{
  GByteArray **b = g_new(GByteArray *, n);
  for (int r = 0; r < n; r++) b[r] = g_byte_array_new();
  return b;
}

static void
buffers_free(GByteArray **b, int n)
{
  for (int r = 0; r < n; r++) g_byte_array_unref(b[r]);
  g_free(b);
}

static gint64
ghost_lookup(const HdemDomain *d, gint64 id)
{
  gpointer v;
  return g_hash_table_lookup_extended(d->ghost, GSIZE_TO_POINTER((gsize)id), NULL, &v)
             ? (gint64)GPOINTER_TO_SIZE(v)
             : -1;
}

/* Index of a ball in the store (own or ghost), -1 if this rank has no copy. */
static gint64
local_index(const HdemSim *sim, gint64 id)
{
  gint64 i = hdem_balls_index(&sim->balls, id);
  return i >= 0 ? i : ghost_lookup(sim->domain, id);
}

static int
owner_of(const HdemDomain *d, double x)
{
  int lo = 0, hi = d->size - 1; /* the last r with cut[r] <= x */
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (d->cut[mid] <= x)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

gboolean
hdem_domain_start(HdemSim *sim, GError **error)
{
  const HdemMachineClass *mc = sim->machine_cls;
  if (!(HDEM_STRUCT_HAS(mc, HdemMachineClass, flags) && (mc->flags & HDEM_MACHINE_DECOMPOSABLE))) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "%s: machine %s does not declare that it can run over %d MPI ranks (it reads the "
                "balls themselves; HDEM_MACHINE_DECOMPOSABLE): run it without mpirun, which uses "
                "the node's cores as threads",
                sim->config_path, mc->name, hdem_mpi_size());
    return FALSE;
  }
  const char *why = !isnan(sim->output.checkpoint_every) || !isnan(sim->output.checkpoint_wall)
                        ? "checkpoints"
                        : NULL;
  if (why) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "%s: one experiment over %d MPI ranks (domain decomposition) does not support "
                "%s yet: run it without mpirun (it uses the node's cores as threads)",
                sim->config_path, hdem_mpi_size(), why);
    return FALSE;
  }
  HdemDomain *d = g_new0(HdemDomain, 1);
  d->rank = hdem_mpi_rank();
  d->size = hdem_mpi_size();
  d->cut = g_new(double, d->size + 1);
  d->send = g_new(GArray *, d->size);
  for (int r = 0; r < d->size; r++) d->send[r] = g_array_new(FALSE, FALSE, sizeof(gint64));
  d->recv = g_new0(gint64, d->size + 1);
  d->xout = buffers_new(d->size);
  d->xin = buffers_new(d->size);
  d->ghost = g_hash_table_new(g_direct_hash, g_direct_equal);
  d->replicated = TRUE;
  d->axis = -1;
  d->clump_id = g_array_new(FALSE, FALSE, sizeof(int64_t));
  for (int64_t c = 0; c < sim->clumps.n; c++) g_array_append_val(d->clump_id, c);
  d->n_owned = sim->balls.n;
  d->debug = g_getenv("HEMPDEM_DEBUG_DOMAIN") != NULL;
  d->checked = -1;
  sim->domain = d;
  return TRUE;
}

void
hdem_domain_free(HdemDomain *d)
{
  if (!d) return;
  for (int r = 0; r < d->size; r++) g_array_free(d->send[r], TRUE);
  g_free(d->send);
  g_free(d->recv);
  buffers_free(d->xout, d->size);
  buffers_free(d->xin, d->size);
  g_free(d->cut);
  g_hash_table_destroy(d->ghost);
  g_array_free(d->clump_id, TRUE);
  g_free(d);
}

double
hdem_domain_sum(const HdemSim *sim, double v)
{
  if (sim->domain) hdem_mpi_reduce(&v, 1, HDEM_MPI_SUM);
  return v;
}

gint64
hdem_domain_ball_total(const HdemDomain *d)
{
  return d->n_total;
}

void
hdem_domain_removing(HdemDomain *d, gint64 count)
{
  d->removed += count;
}

gint64
hdem_domain_store_len(const HdemDomain *d)
{
  return d->n_owned + d->n_ghost;
}

gint64
hdem_sim_ball_total(const HdemSim *sim)
{
  return sim->domain ? hdem_domain_ball_total(sim->domain) : sim->balls.n;
}

gint64
hdem_sim_store_len(const HdemSim *sim)
{
  return sim->domain ? MAX(sim->balls.n, hdem_domain_store_len(sim->domain)) : sim->balls.n;
}

/* ---------------- the cut ---------------- */

/* Cuts the slabs where the cumulative ball count along the axis reaches
 * r N / size (a histogram over the ranks' balls; rebalanced at every full
 * rebuild). Before the first cut every rank holds all balls, so only rank
 * 0's count. The axis is the assembly's longest, chosen once. */
static void
cut_slabs(HdemSim *sim)
{
  HdemDomain *d = sim->domain;
  const HdemBalls *B = &sim->balls;
  gboolean counts = !d->replicated || d->rank == 0;
  double box[6] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (gint64 i = 0; i < B->n; i++)
    for (int k = 0; k < 3; k++) {
      box[k] = MAX(box[k], -B->x[i][k]); /* -min */
      box[3 + k] = MAX(box[3 + k], B->x[i][k]);
    }
  hdem_mpi_reduce(box, 6, HDEM_MPI_MAX);
  if (d->axis < 0) {
    d->axis = 0;
    for (int k = 1; k < 3; k++)
      if (box[3 + k] + box[k] > box[3 + d->axis] + box[d->axis]) d->axis = k;
  }
  int a = d->axis;
  double lo = -box[a], hi = box[3 + a], span = hi - lo;
  double *hist = g_new0(double, BINS);
  for (gint64 i = 0; counts && i < B->n && span > 0; i++)
    hist[MIN((gint64)((B->x[i][a] - lo) / span * BINS), BINS - 1)] += 1.0;
  hdem_mpi_reduce(hist, BINS, HDEM_MPI_SUM);
  double total = 0.0;
  for (int k = 0; k < BINS; k++) total += hist[k];
  d->cut[0] = -HUGE_VAL;
  d->cut[d->size] = HUGE_VAL;
  double sum = 0.0;
  int bin = 0;
  for (int r = 1; r < d->size; r++) {
    double want = total * r / d->size;
    while (bin < BINS && sum + hist[bin] < want) sum += hist[bin++];
    double frac = bin < BINS && hist[bin] > 0 ? (want - sum) / hist[bin] : 0.0;
    d->cut[r] = span > 0 ? lo + span * (bin + frac) / BINS : lo;
  }
  g_free(hist);
  /* the reach of a contact (two of the largest balls), or of the longest bond */
  double reach = 0.0;
  for (gint64 i = 0; i < B->n; i++) reach = MAX(reach, 2.0 * B->radius[i]);
  const HdemBonds *Bd = &sim->bonds;
  for (gint64 k = 0; k < Bd->n; k++) {
    const double *a = B->x[Bd->i[k]], *b = B->x[Bd->j[k]];
    reach = MAX(reach, sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                            (a[2] - b[2]) * (a[2] - b[2])));
  }
  hdem_mpi_reduce(&reach, 1, HDEM_MPI_MAX);
  d->width = reach + sim->nb.skin; /* a ball moves at most skin / 2 between rebuilds */
}

/* ---------------- records ---------------- */

/* A ghost member of a clump shows the clump's mass, which the contact
 * models see (forces.c pack_rows). */
static void
pack_ball(GByteArray *out, const HdemSim *sim, gint64 i, gboolean ghost)
{
  const HdemBalls *B = &sim->balls;
  gint64 c = B->clump[i];
  BallRecord r = {B->id[i],
                  B->cluster[i],
                  {0},
                  {0},
                  {0},
                  B->radius[i],
                  ghost && c >= 0 ? sim->clumps.mass[c] : B->mass[i],
                  B->inertia[i],
                  {0},
                  B->material[i],
                  B->pclass[i],
                  B->flags[i],
                  0};
  memcpy(r.rel, B->rel[i], sizeof r.rel);
  memcpy(r.x, B->x[i], sizeof r.x);
  memcpy(r.v, B->v[i], sizeof r.v);
  memcpy(r.w, B->w[i], sizeof r.w);
  g_byte_array_append(out, (const guint8 *)&r, sizeof r);
}

static void
unpack_ball(HdemBalls *B, gint64 i, const BallRecord *r)
{
  B->id[i] = r->id;
  B->cluster[i] = r->cluster;
  memcpy(B->x[i], r->x, sizeof r->x);
  memcpy(B->v[i], r->v, sizeof r->v);
  memcpy(B->w[i], r->w, sizeof r->w);
  for (int k = 0; k < 3; k++) B->f[i][k] = B->t[i][k] = 0.0;
  memcpy(B->rel[i], r->rel, sizeof r->rel);
  B->radius[i] = r->radius;
  B->mass[i] = r->mass;
  B->inertia[i] = r->inertia;
  B->inv_mass[i] = 1.0 / r->mass;
  B->inv_inertia[i] = 1.0 / r->inertia;
  B->material[i] = r->material;
  B->pclass[i] = r->pclass;
  B->flags[i] = r->flags;
  B->clump[i] = -1;
  B->doomed[i] = FALSE;
}

/* Bond k by its balls' ids, with its history. */
static void
pack_bond(GByteArray *out, const HdemSim *sim, gint64 k)
{
  const HdemBalls *B = &sim->balls;
  const HdemBonds *Bd = &sim->bonds;
  BondHead h = {B->id[Bd->i[k]], B->id[Bd->j[k]], Bd->type[k], Bd->status[k]};
  g_byte_array_append(out, (const guint8 *)&h, sizeof h);
  g_byte_array_append(out, (const guint8 *)(Bd->hist + (gsize)k * Bd->n_hist),
                      (guint)(Bd->n_hist * sizeof(double)));
}

static void
pack_history(GByteArray *out, int64_t a, int64_t b, const double *h, guint n)
{
  PairHead head = {a, b};
  g_byte_array_append(out, (const guint8 *)&head, sizeof head);
  g_byte_array_append(out, (const guint8 *)h, (guint)(n * sizeof(double)));
}

/* ---------------- a full rebuild ---------------- */

/* The pair and wall histories and the bonds that leave with the balls
 * moving to another rank; the bonds that stay, as records for rebuilding
 * the list after the store changed. */
typedef struct {
  GByteArray **balls, **pairs, **walls, **bonds; /* per destination rank */
  GByteArray *kept_bonds;
} Outgoing;

/* Rank of each own ball after the cut (-1 for the ones that stay); the
 * members of a clump go where its centre of mass goes. */
static int *
destinations(HdemSim *sim, int **clump_dest)
{
  HdemDomain *d = sim->domain;
  const HdemBalls *B = &sim->balls;
  const HdemClumps *C = &sim->clumps;
  int *cd = g_new(int, MAX(C->n, 1));
  for (gint64 c = 0; c < C->n; c++) {
    int r = owner_of(d, C->x[c][d->axis]);
    cd[c] = C->released[c] || r == d->rank ? -1 : r; /* a released clump is inert: it stays */
  }
  int *dest = g_new(int, MAX(B->n, 1));
  for (gint64 i = 0; i < B->n; i++) {
    int r = owner_of(d, B->x[i][d->axis]);
    gint64 c = B->clump[i];
    dest[i] = c >= 0 && !C->released[c] ? cd[c] : r == d->rank ? -1 : r;
  }
  *clump_dest = cd;
  return dest;
}

/* The clumps that leave: sent (after the first cut) and dropped here. */
static void
pack_clumps(HdemSim *sim, const int *cd, GByteArray **out)
{
  HdemDomain *d = sim->domain;
  HdemClumps *C = &sim->clumps;
  gboolean *keep = g_new(gboolean, MAX(C->n, 1));
  for (gint64 c = 0; c < C->n; c++) {
    keep[c] = cd[c] < 0;
    if (keep[c] || d->replicated) continue;
    ClumpRecord r = {g_array_index(d->clump_id, int64_t, c), C->cluster[c],
                     C->start[c + 1] - C->start[c]};
    memcpy(r.x, C->x[c], sizeof r.x), memcpy(r.v, C->v[c], sizeof r.v);
    memcpy(r.L, C->L[c], sizeof r.L), memcpy(r.w, C->w[c], sizeof r.w);
    memcpy(r.q, C->q[c], sizeof r.q), memcpy(r.I, C->I[c], sizeof r.I);
    r.mass = C->mass[c];
    g_byte_array_append(out[cd[c]], (const guint8 *)&r, sizeof r);
    g_byte_array_append(out[cd[c]], (const guint8 *)&g_array_index(C->member, int64_t, C->start[c]),
                        (guint)(r.members * (gint64)sizeof(int64_t)));
  }
  gint64 *map = g_new(gint64, MAX(C->n, 1));
  hdem_clumps_keep(C, keep, map);
  gint64 m = 0;
  for (guint c = 0; c < d->clump_id->len; c++)
    if (map[c] >= 0)
      g_array_index(d->clump_id, int64_t, m++) = g_array_index(d->clump_id, int64_t, c);
  g_array_set_size(d->clump_id, (guint)m);
  HdemBalls *B = &sim->balls; /* members of the clumps that left are doomed already */
  for (gint64 i = 0; i < B->n; i++)
    if (B->clump[i] >= 0) B->clump[i] = map[B->clump[i]];
  g_free(map);
  g_free(keep);
}

/* The clumps that arrived, linked to their members (arrived already). */
static void
add_clumps(HdemSim *sim, GByteArray **in)
{
  HdemDomain *d = sim->domain;
  HdemClumps *C = &sim->clumps;
  for (int r = 0; r < d->size; r++)
    for (gsize off = 0; off + sizeof(ClumpRecord) <= in[r]->len;) {
      ClumpRecord rec;
      memcpy(&rec, in[r]->data + off, sizeof rec);
      const int64_t *ids = (const int64_t *)(in[r]->data + off + sizeof rec);
      off += sizeof rec + (gsize)rec.members * sizeof(int64_t);
      gint64 c = hdem_clumps_add(C, rec.x, rec.q, rec.I, rec.mass, rec.cluster);
      memcpy(C->v[c], rec.v, sizeof rec.v), memcpy(C->L[c], rec.L, sizeof rec.L);
      memcpy(C->w[c], rec.w, sizeof rec.w);
      g_array_append_val(d->clump_id, rec.id);
      for (int64_t k = 0; k < rec.members; k++) {
        hdem_clumps_add_member(C, c, ids[k]);
        gint64 i = hdem_balls_index(&sim->balls, ids[k]);
        if (i >= 0) sim->balls.clump[i] = c;
      }
    }
}

/* The rank a ball leaves for (by id), -1 if it stays or is not ours. */
static int
leaving(const HdemSim *sim, const int *dest, gint64 id)
{
  gint64 i = hdem_balls_index(&sim->balls, id);
  return i >= 0 ? dest[i] : -1;
}

static void
pack_outgoing(HdemSim *sim, const int *dest, Outgoing *o)
{
  HdemDomain *d = sim->domain;
  HdemBalls *B = &sim->balls;
  for (gint64 i = 0; i < B->n; i++)
    if (dest[i] >= 0) {
      if (!d->replicated) pack_ball(o->balls[dest[i]], sim, i, FALSE);
      hdem_balls_doom(B, i);
    }
  if (!d->replicated) {
    /* a touching pair goes with its ball of lower id, which evaluates it */
    const int64_t *built_id = sim->nb.built_id; /* the lists' balls by id */
    const HdemPairList *P = &sim->nb.pairs;
    for (gint64 k = 0; k < P->n && built_id; k++) {
      if (!P->touching[k]) continue;
      int64_t a = built_id[P->i[k]], b = built_id[P->j[k]];
      int r = leaving(sim, dest, MIN(a, b));
      if (r >= 0) pack_history(o->pairs[r], a, b, P->hist + (gsize)k * P->n_hist, P->n_hist);
    }
    const HdemPairList *W = &sim->nb.walls;
    for (gint64 k = 0; k < W->n && built_id; k++) {
      if (!W->touching[k]) continue;
      int64_t a = built_id[W->i[k]];
      int r = leaving(sim, dest, a);
      if (r >= 0) pack_history(o->walls[r], a, W->j[k], W->hist + (gsize)k * W->n_hist, W->n_hist);
    }
  }
  /* every bond becomes a record: it leaves with its ball of lower id or stays */
  HdemBonds *Bd = &sim->bonds;
  for (gint64 k = 0; k < Bd->n; k++) {
    /* an own ball: its rank keeps the bond */
    gint64 li = hdem_balls_index(B, MIN(B->id[Bd->i[k]], B->id[Bd->j[k]]));
    g_assert(li >= 0);
    if (dest[li] >= 0 && d->replicated) continue; /* before the first cut: its owner has it too */
    pack_bond(dest[li] >= 0 ? o->bonds[dest[li]] : o->kept_bonds, sim, k);
  }
  Bd->n = 0;
  Bd->dirty = TRUE;
}

/* Own balls within reach of another rank's slab go to it as ghosts. */
static void
send_ghosts(HdemSim *sim, GByteArray **out)
{
  HdemDomain *d = sim->domain;
  const HdemBalls *B = &sim->balls;
  for (int r = 0; r < d->size; r++) {
    g_array_set_size(d->send[r], 0);
    if (r == d->rank) continue;
    double lo = d->cut[r] - d->width, hi = d->cut[r + 1] + d->width;
    for (gint64 i = 0; i < B->n; i++) {
      double x = B->x[i][d->axis];
      if (x >= lo && x < hi) {
        g_array_append_val(d->send[r], i);
        pack_ball(out[r], sim, i, TRUE);
      }
    }
  }
}

/* Re-creates the bonds from records, with the indices of this store. */
static gboolean
add_bonds(HdemSim *sim, const GByteArray *in, GError **error)
{
  HdemBonds *Bd = &sim->bonds;
  gsize rec = sizeof(BondHead) + Bd->n_hist * sizeof(double);
  gint64 installed = Bd->installed;
  for (gsize off = 0; off + rec <= in->len; off += rec) {
    BondHead h;
    memcpy(&h, in->data + off, sizeof h);
    const double *hist = (const double *)(in->data + off + sizeof h);
    gint64 i = local_index(sim, h.a), j = local_index(sim, h.b);
    if (i < 0 || j < 0) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                  "domain decomposition: the bond of balls %" G_GINT64_FORMAT
                  " and %" G_GINT64_FORMAT " is longer than the ghost layer (%g m) of rank %d",
                  (gint64)h.a, (gint64)h.b, sim->domain->width, sim->domain->rank);
      return FALSE;
    }
    gint64 k = hdem_bonds_add(Bd, i, j, (gint16)h.type);
    Bd->status[k] = (int32_t)h.status;
    const gboolean *flip =
        i > j ? ((const HdemModel *)g_ptr_array_index(sim->models, h.type))->flip : NULL;
    for (guint f = 0; f < Bd->n_hist; f++)
      Bd->hist[(gsize)k * Bd->n_hist + f] = flip && flip[f] ? -hist[f] : hist[f];
  }
  Bd->installed = installed;
  return TRUE;
}

/* Puts the histories that came with arriving balls into the new lists. */
static void
restore_histories(HdemSim *sim, const GByteArray *in, gboolean walls)
{
  HdemPairList *L = walls ? &sim->nb.walls : &sim->nb.pairs;
  gsize rec = sizeof(PairHead) + L->n_hist * sizeof(double);
  for (gsize off = 0; off + rec <= in->len; off += rec) {
    PairHead h;
    memcpy(&h, in->data + off, sizeof h);
    const double *hist = (const double *)(in->data + off + sizeof h);
    gint64 i = local_index(sim, h.a), j = walls ? h.b : local_index(sim, h.b);
    if (i < 0 || j < 0) continue;
    gboolean swapped = !walls && i > j;
    if (swapped) {
      gint64 t = i;
      i = j, j = t;
    }
    gint64 e = hdem_pairlist_find(L, i, (int32_t)j);
    if (e < 0) continue; /* no longer within the skin: it does not touch */
    const gboolean *flip = swapped ? hdem_models_pair_flip(sim, i, j) : NULL;
    L->touching[e] = 1;
    for (guint f = 0; f < L->n_hist; f++)
      L->hist[(gsize)e * L->n_hist + f] = flip && flip[f] ? -hist[f] : hist[f];
  }
}

static void
concat(GByteArray *all, GByteArray **parts, int n)
{
  for (int r = 0; r < n; r++) g_byte_array_append(all, parts[r]->data, parts[r]->len);
}

/* Migration, new ghosts, new lists. */
static gboolean
rebuild(HdemSim *sim, GError **error)
{
  HdemDomain *d = sim->domain;
  HdemBalls *B = &sim->balls;
  int n = d->size;
  cut_slabs(sim);
  int *clump_dest;
  int *dest = destinations(sim, &clump_dest);
  Outgoing o = {buffers_new(n), buffers_new(n), buffers_new(n), buffers_new(n), g_byte_array_new()};
  pack_outgoing(sim, dest, &o);
  GByteArray **out_clumps = buffers_new(n), **in_clumps = buffers_new(n);
  pack_clumps(sim, clump_dest, out_clumps);
  g_free(dest);
  g_free(clump_dest);
  GByteArray **in_balls = buffers_new(n), **in_pairs = buffers_new(n), **in_walls = buffers_new(n),
             **in_bonds = buffers_new(n);
  hdem_mpi_exchange(o.balls, in_balls, FALSE);
  hdem_mpi_exchange(o.pairs, in_pairs, FALSE);
  hdem_mpi_exchange(o.walls, in_walls, FALSE);
  hdem_mpi_exchange(o.bonds, in_bonds, FALSE);
  hdem_mpi_exchange(out_clumps, in_clumps, FALSE);

  /* the own balls: those that stay, then the arrivals; old ghosts are gone */
  g_hash_table_remove_all(d->ghost);
  hdem_balls_sweep(B, NULL);
  for (int r = 0; r < n; r++)
    for (gsize off = 0; off + sizeof(BallRecord) <= in_balls[r]->len; off += sizeof(BallRecord)) {
      BallRecord rec;
      memcpy(&rec, in_balls[r]->data + off, sizeof rec);
      unpack_ball(B, hdem_balls_insert(B, rec.id), &rec);
    }
  add_clumps(sim, in_clumps);
  buffers_free(out_clumps, n);
  buffers_free(in_clumps, n);
  if (sim->solver.sort_every > 0 && sim->nb.builds % sim->solver.sort_every == 0)
    hdem_sim_sort_balls(sim);
  d->n_owned = B->n;
  gint64 moved = 0; /* balls that arrived here */
  for (int r = 0; r < n; r++) moved += (gint64)(in_balls[r]->len / sizeof(BallRecord));

  /* ghosts after them, by rank */
  GByteArray **out_ghosts = buffers_new(n), **in_ghosts = buffers_new(n);
  send_ghosts(sim, out_ghosts);
  hdem_mpi_exchange(out_ghosts, in_ghosts, FALSE);
  gint64 count = 0;
  for (int r = 0; r < n; r++) count += (gint64)(in_ghosts[r]->len / sizeof(BallRecord));
  hdem_balls_reserve(B, d->n_owned + count);
  gint64 g = d->n_owned;
  for (int r = 0; r < n; r++) {
    d->recv[r] = g - d->n_owned;
    for (gsize off = 0; off + sizeof(BallRecord) <= in_ghosts[r]->len; off += sizeof(BallRecord)) {
      BallRecord rec;
      memcpy(&rec, in_ghosts[r]->data + off, sizeof rec);
      unpack_ball(B, g, &rec);
      g_hash_table_insert(d->ghost, GSIZE_TO_POINTER((gsize)rec.id), GSIZE_TO_POINTER((gsize)g));
      g++;
    }
  }
  d->recv[n] = g - d->n_owned;
  d->n_ghost = count;
  buffers_free(out_ghosts, n);
  buffers_free(in_ghosts, n);

  /* bonds, by the ids of their balls */
  GByteArray *arrived = g_byte_array_new();
  concat(arrived, in_bonds, n);
  gboolean ok = add_bonds(sim, o.kept_bonds, error) && add_bonds(sim, arrived, error);
  g_byte_array_unref(arrived);
  if (!hdem_mpi_all(ok) && ok) { /* another rank failed: all stop */
    g_set_error(
        error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
        "domain decomposition: another rank failed in the rebuild at step %" G_GINT64_FORMAT,
        sim->run.step);
    ok = FALSE;
  }

  /* the lists over own balls and ghosts, histories by id */
  B->n = d->n_owned + d->n_ghost;
  sim->nb.ghosts_from = d->n_owned;
  if (ok) {
    hdem_sim_rebuild_lists(sim, local_index);
    GByteArray *h = g_byte_array_new();
    concat(h, in_pairs, n);
    restore_histories(sim, h, FALSE);
    g_byte_array_set_size(h, 0);
    concat(h, in_walls, n);
    restore_histories(sim, h, TRUE);
    g_byte_array_unref(h);
  }
  sim->nb.n0 = d->n_owned; /* the rebuild test looks at the own balls only */
  d->owned_built = d->n_owned;
  if (d->replicated) d->installed0 = sim->bonds.installed;
  d->replicated = FALSE;
  gint64 crossing = 0; /* bonds with an end on another rank */
  for (gint64 k = 0; k < sim->bonds.n; k++) crossing += sim->bonds.j[k] >= d->n_owned;
  double totals[3] = {(double)d->n_owned, (double)moved, (double)crossing};
  hdem_mpi_reduce(totals, 3, HDEM_MPI_SUM);
  d->n_total = (gint64)totals[0];
  if (d->debug && d->rank == 0)
    g_printerr("hempdem: domain: step %" G_GINT64_FORMAT ": rebuilt, %g balls moved to another "
               "rank, %g bonds across ranks\n",
               sim->run.step, totals[1], totals[2]);

  buffers_free(o.balls, n), buffers_free(o.pairs, n), buffers_free(o.walls, n);
  buffers_free(o.bonds, n);
  g_byte_array_unref(o.kept_bonds);
  buffers_free(in_balls, n), buffers_free(in_pairs, n), buffers_free(in_walls, n);
  buffers_free(in_bonds, n);
  return ok;
}

void
hdem_domain_note_breaks(HdemSim *sim)
{
  HdemDomain *d = sim->domain;
  const HdemBonds *Bd = &sim->bonds;
  for (gint64 k = 0; d->debug && k < Bd->n; k++)
    if (Bd->status[k] && Bd->j[k] >= d->n_owned)
      g_printerr("hempdem: domain: step %" G_GINT64_FORMAT ": bond %" G_GINT64_FORMAT
                 "-%" G_GINT64_FORMAT " broke across ranks (on rank %d)\n",
                 sim->run.step, (gint64)sim->balls.id[Bd->i[k]], (gint64)sim->balls.id[Bd->j[k]],
                 d->rank);
}

/* ---------------- the debug check ---------------- */

static int
compare_i64(const void *a, const void *b)
{
  int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
  return (x > y) - (x < y);
}

/* The int64 keys every rank put in out[0], on rank 0: TRUE there when no
 * two are equal, with their number in *count. */
static gboolean
unique_on_root(HdemDomain *d, GByteArray **out, gint64 *count)
{
  GByteArray **in = buffers_new(d->size);
  hdem_mpi_exchange(out, in, FALSE);
  gboolean ok = TRUE;
  *count = 0;
  if (d->rank == 0) {
    GByteArray *all = g_byte_array_new();
    concat(all, in, d->size);
    gsize n = all->len / sizeof(int64_t);
    int64_t *key = (int64_t *)all->data;
    if (n > 1) qsort(key, n, sizeof *key, compare_i64);
    for (gsize k = 1; k < n && ok; k++) ok = key[k - 1] != key[k];
    *count = (gint64)n;
    g_byte_array_unref(all);
  }
  buffers_free(in, d->size);
  return ok;
}

/* Every ball on exactly one rank, every intact bond on exactly one, none
 * lost: the ball count falls only by removals, and intact plus broken
 * bonds are all that were installed. Collective; rank 0 judges. */
static gboolean
debug_check(HdemSim *sim, GError **error)
{
  HdemDomain *d = sim->domain;
  const HdemBalls *B = &sim->balls;
  const HdemBonds *Bd = &sim->bonds;
  GByteArray **ids = buffers_new(d->size), **bonds = buffers_new(d->size);
  g_byte_array_append(ids[0], (const guint8 *)B->id, (guint)(d->n_owned * sizeof(int64_t)));
  for (gint64 k = 0; k < Bd->n; k++) {
    int64_t a = B->id[Bd->i[k]], b = B->id[Bd->j[k]];
    int64_t key = MIN(a, b) * (1 << 30) + MAX(a, b); /* ids below 2^30 in a debug run */
    g_byte_array_append(bonds[0], (const guint8 *)&key, sizeof key);
  }
  double counts[3] = {(double)d->removed, (double)Bd->breaks->len,
                      (double)(Bd->installed - d->installed0)};
  hdem_mpi_reduce(counts, 3, HDEM_MPI_SUM);
  gint64 installed = d->installed0 + (gint64)counts[2];
  d->removed = 0;
  gint64 n_balls, n_bonds;
  gboolean ok = unique_on_root(d, ids, &n_balls);
  gboolean bonds_ok = unique_on_root(d, bonds, &n_bonds);
  buffers_free(ids, d->size);
  buffers_free(bonds, d->size);
  char *why = NULL;
  if (d->rank == 0) {
    if (!ok)
      why = g_strdup("a ball is on two ranks");
    else if (!bonds_ok)
      why = g_strdup("a bond is on two ranks");
    else if (d->checked >= 0 && n_balls != d->checked - (gint64)counts[0])
      why = g_strdup_printf("%" G_GINT64_FORMAT " balls, expected %" G_GINT64_FORMAT, n_balls,
                            d->checked - (gint64)counts[0]);
    else if (n_bonds + (gint64)counts[1] != installed)
      why = g_strdup_printf("%" G_GINT64_FORMAT " intact and %g broken bonds of %" G_GINT64_FORMAT
                            " installed",
                            n_bonds, counts[1], installed);
  }
  d->checked = n_balls;
  ok = hdem_mpi_all(why == NULL);
  if (!ok)
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "domain decomposition check failed at step %" G_GINT64_FORMAT ": %s", sim->run.step,
                why ? why : "(see rank 0)");
  g_free(why);
  return ok;
}

/* ---------------- every step ---------------- */

/* Values of the ghosts move between the ranks in a fixed order: rank r
 * sends its balls send[r][k], k = 0, 1, ..., and they are its ghosts
 * recv[r] + k here. `pack` fills `width` doubles of a ball; `unpack` takes
 * them for a ghost (forward) or adds them to an own ball (reverse). */
typedef void (*GhostFn)(HdemSim *sim, gint64 i, double *v, void *data);
enum { GHOST_WIDTH = 11 }; /* the most doubles a ghost exchange moves per ball */

static void
ghost_exchange(HdemSim *sim, gboolean reverse, int width, GhostFn pack, GhostFn unpack, void *data)
{
  HdemDomain *d = sim->domain;
  int n = d->size;
  GByteArray **out = d->xout, **in = d->xin;
  double v[GHOST_WIDTH];
  g_assert(width <= GHOST_WIDTH);
  for (int r = 0; r < n; r++) {
    g_byte_array_set_size(out[r], 0);
    gint64 sends = (gint64)d->send[r]->len, ghosts = d->recv[r + 1] - d->recv[r];
    gint64 k_out = reverse ? ghosts : sends, k_in = reverse ? sends : ghosts;
    for (gint64 k = 0; k < k_out; k++) {
      pack(sim, reverse ? d->n_owned + d->recv[r] + k : g_array_index(d->send[r], gint64, k), v,
           data);
      g_byte_array_append(out[r], (const guint8 *)v, (guint)(width * sizeof(double)));
    }
    g_byte_array_set_size(in[r], (guint)(k_in * width * (gint64)sizeof(double)));
  }
  hdem_mpi_exchange(out, in, TRUE);
  for (int r = 0; r < n; r++) {
    const double *s = (const double *)in[r]->data;
    gint64 k_in = reverse ? (gint64)d->send[r]->len : d->recv[r + 1] - d->recv[r];
    for (gint64 k = 0; k < k_in; k++, s += width) {
      memcpy(v, s, width * sizeof(double));
      unpack(sim, reverse ? g_array_index(d->send[r], gint64, k) : d->n_owned + d->recv[r] + k, v,
             data);
    }
  }
}

/* Position, velocity, spin; and radius and mass while balls grow. */
static void
pack_motion(HdemSim *sim, gint64 i, double *v, void *data)
{
  memcpy(v, sim->balls.x[i], 3 * sizeof(double));
  memcpy(v + 3, sim->balls.v[i], 3 * sizeof(double));
  memcpy(v + 6, sim->balls.w[i], 3 * sizeof(double));
  if (data) v[9] = sim->balls.radius[i], v[10] = sim->balls.mass[i];
}

static void
unpack_motion(HdemSim *sim, gint64 g, double *v, void *data)
{
  memcpy(sim->balls.x[g], v, 3 * sizeof(double));
  memcpy(sim->balls.v[g], v + 3, 3 * sizeof(double));
  memcpy(sim->balls.w[g], v + 6, 3 * sizeof(double));
  if (data) sim->balls.radius[g] = v[9], sim->balls.mass[g] = v[10];
}

static void
pack_load(HdemSim *sim, gint64 g, double *v, void *data)
{
  (void)data;
  memcpy(v, sim->balls.f[g], 3 * sizeof(double));
  memcpy(v + 3, sim->balls.t[g], 3 * sizeof(double));
}

static void
add_load(HdemSim *sim, gint64 i, double *v, void *data)
{
  (void)data;
  for (int k = 0; k < 3; k++) {
    sim->balls.f[i][k] += v[k];
    sim->balls.t[i][k] += v[3 + k];
  }
}

typedef struct {
  double *a;
  int stride;
} PerBall;

static void
pack_per_ball(HdemSim *sim, gint64 g, double *v, void *data)
{
  (void)sim;
  const PerBall *p = data;
  memcpy(v, p->a + g * p->stride, (gsize)p->stride * sizeof(double));
}

static void
add_per_ball(HdemSim *sim, gint64 i, double *v, void *data)
{
  (void)sim;
  const PerBall *p = data;
  for (int c = 0; c < p->stride; c++) p->a[i * p->stride + c] += v[c];
}

void
hdem_domain_reverse_add(HdemSim *sim, double *a, int stride)
{
  PerBall p = {a, stride};
  ghost_exchange(sim, TRUE, stride, pack_per_ball, add_per_ball, &p);
}

int
hdem_domain_begin_forces(HdemSim *sim, GError **error)
{
  HdemDomain *d = sim->domain;
  HdemBalls *B = &sim->balls;
  double need = sim->nb.builds == 0 || B->n != d->owned_built ||
                hdem_neighbor_needs_rebuild(&sim->nb, B, &sim->walls) != HDEM_REBUILD_NONE;
  hdem_mpi_reduce(&need, 1, HDEM_MPI_MAX);
  int rebuilt = need > 0;
  if (rebuilt) {
    if (!rebuild(sim, error)) return -1;
  } else { /* the ghosts' positions and velocities from their owners */
    gboolean growing = sim->build.growths->len > 0; /* the same on every rank */
    ghost_exchange(sim, FALSE, growing ? 11 : 9, pack_motion, unpack_motion, growing ? sim : NULL);
  }
  if (d->debug && !debug_check(sim, error)) return -1;
  B->n = d->n_owned + d->n_ghost;
  sim->ghosts_from = d->n_owned;
  return rebuilt;
}

void
hdem_domain_end_forces(HdemSim *sim, gboolean forces)
{
  HdemDomain *d = sim->domain;
  if (forces) ghost_exchange(sim, TRUE, 6, pack_load, add_load, NULL);
  sim->balls.n = d->n_owned;
}

/* ---------------- output ---------------- */

static int
compare_id(gconstpointer a, gconstpointer b)
{
  int64_t x = ((const BallRecord *)a)->id, y = ((const BallRecord *)b)->id;
  return (x > y) - (x < y);
}

/* Outflow records by time, then the piece's lowest ball id. */
static int
compare_outflow(gconstpointer a, gconstpointer b)
{
  const HdemOutflowRecord *x = a, *y = b;
  if (x->time != y->time) return x->time < y->time ? -1 : 1;
  return (x->id > y->id) - (x->id < y->id);
}

/* Break records (time, i, j, ...) by time, then ball ids. */
static int
compare_break(const void *a, const void *b)
{
  const double *x = a, *y = b;
  for (int k = 0; k < 3; k++)
    if (x[k] != y[k]) return x[k] < y[k] ? -1 : 1;
  return 0;
}

void
hdem_domain_gather_begin(HdemSim *sim)
{
  HdemDomain *d = sim->domain;
  HdemBalls *B = &sim->balls;
  HdemBonds *Bd = &sim->bonds;
  int n = d->size;
  GByteArray **out = buffers_new(n), **in = buffers_new(n);
  for (gint64 i = 0; i < B->n; i++) pack_ball(out[0], sim, i, FALSE);
  GByteArray **bout = buffers_new(n), **bin = buffers_new(n);
  for (gint64 k = 0; k < Bd->n; k++) pack_bond(bout[0], sim, k);
  /* the pieces that left through outlets */
  GByteArray **oout = buffers_new(n), **oin = buffers_new(n);
  g_byte_array_append(oout[0], (const guint8 *)sim->outflow.records->data,
                      (guint)(sim->outflow.records->len * sizeof(HdemOutflowRecord)));
  hdem_mpi_exchange(oout, oin, FALSE);
  /* the breaks: time, ids, type, mode and history, as doubles */
  gsize nbh = 5 + Bd->n_hist;
  GByteArray **kout = buffers_new(n), **kin = buffers_new(n);
  for (guint k = 0; k < Bd->breaks->len; k++) {
    const HdemBondBreak *br = &g_array_index(Bd->breaks, HdemBondBreak, k);
    double v[5] = {br->time, (double)br->id_i, (double)br->id_j, br->type, br->mode};
    g_byte_array_append(kout[0], (const guint8 *)v, sizeof v);
    g_byte_array_append(kout[0],
                        (const guint8 *)&g_array_index(Bd->break_hist, double, k * Bd->n_hist),
                        (guint)(Bd->n_hist * sizeof(double)));
  }
  hdem_mpi_exchange(out, in, FALSE);
  hdem_mpi_exchange(bout, bin, FALSE);
  hdem_mpi_exchange(kout, kin, FALSE);
  double totals[2] = {0.0, (double)(Bd->installed - d->installed0)};
  for (gint64 c = 0; c < sim->clumps.n; c++) totals[0] += !sim->clumps.released[c];
  hdem_mpi_reduce(totals, 2, HDEM_MPI_SUM);
  d->clumps_total = (gint64)totals[0];
  if (d->rank == 0) {
    GArray *all = g_array_new(FALSE, FALSE, sizeof(BallRecord));
    for (int r = 0; r < n; r++)
      g_array_append_vals(all, in[r]->data, in[r]->len / sizeof(BallRecord));
    g_array_sort(all, compare_id);
    d->saved_balls = *B;
    d->saved_bonds = *Bd;
    hdem_balls_init(B);
    for (guint k = 0; k < all->len; k++) {
      const BallRecord *rec = &g_array_index(all, BallRecord, k);
      unpack_ball(B, hdem_balls_insert(B, rec->id), rec);
    }
    g_array_free(all, TRUE);
    hdem_bonds_init(Bd, d->saved_bonds.n_hist);
    GByteArray *breaks = g_byte_array_new(); /* in order of time, as on one rank */
    concat(breaks, kin, n);
    gsize nb = breaks->len / (nbh * sizeof(double));
    if (nb > 1) qsort(breaks->data, nb, nbh * sizeof(double), compare_break);
    for (gsize k = 0; k < nb; k++) {
      const double *v = (const double *)breaks->data + k * nbh;
      HdemBondBreak br = {v[0], (int64_t)v[1], (int64_t)v[2], (int32_t)v[3], (int32_t)v[4]};
      g_array_append_val(Bd->breaks, br);
      g_array_append_vals(Bd->break_hist, v + 5, Bd->n_hist);
    }
    g_byte_array_unref(breaks);
    GByteArray *bonds = g_byte_array_new();
    concat(bonds, bin, n);
    add_bonds(sim, bonds, NULL); /* every ball is here: it cannot fail */
    g_byte_array_unref(bonds);
    Bd->installed = d->installed0 + (gint64)totals[1];
    d->saved_outflow = sim->outflow.records;
    sim->outflow.records = g_array_new(FALSE, FALSE, sizeof(HdemOutflowRecord));
    for (int r = 0; r < n; r++)
      g_array_append_vals(sim->outflow.records, oin[r]->data,
                          oin[r]->len / sizeof(HdemOutflowRecord));
    g_array_sort(sim->outflow.records, compare_outflow);
    d->gathered = TRUE;
  }
  buffers_free(out, n), buffers_free(in, n);
  buffers_free(bout, n), buffers_free(bin, n);
  buffers_free(kout, n), buffers_free(kin, n);
  buffers_free(oout, n), buffers_free(oin, n);
}

void
hdem_domain_gather_end(HdemSim *sim)
{
  HdemDomain *d = sim->domain;
  if (!d->gathered) return;
  hdem_balls_clear(&sim->balls);
  hdem_bonds_clear(&sim->bonds);
  sim->balls = d->saved_balls;
  sim->bonds = d->saved_bonds;
  g_array_free(sim->outflow.records, TRUE);
  sim->outflow.records = d->saved_outflow;
  d->gathered = FALSE;
}

gboolean
hdem_domain_gathered(const HdemDomain *d)
{
  return d->gathered;
}

gint64
hdem_domain_clumps_total(const HdemDomain *d)
{
  return d->clumps_total;
}

gint64
hdem_domain_clump_index(const HdemDomain *d, gint64 id)
{
  for (guint c = 0; c < d->clump_id->len; c++)
    if (g_array_index(d->clump_id, int64_t, c) == id) return c;
  return -1;
}
