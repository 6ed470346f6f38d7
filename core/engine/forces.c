/* forces.c — the force phase: contact geometry, batched model calls, and
 * the per-ball gather in a fixed order (DESIGN 4, "Forces").
 *
 * The pair list is cut into chunks of whole rows that depend on the list
 * alone. A chunk adds each contact's force to its own balls directly, in
 * entry order; a contact whose partner is a row of a later chunk writes the
 * partner's share to a slot (pair_f), and each ball then sums its slots in
 * list order. Wall entries work the same way (wall_f, for the wall loads),
 * bonds always through slots. The sums therefore never depend on how the
 * chunks were spread over threads. */
#include "engine/sim.h"

#include "engine/domain.h"
#include "engine/geometry.h"
#include "engine/messages.h"
#include "engine/order.h"
#include "engine/rebuild.h"
#include "parallel/ranks.h"
#include "parallel/threads.h"
#include "plugin/crash.h"

#include <math.h>
#include <string.h>

/* number of double arrays in a batch buffer besides history */
enum { BATCH_ARRAYS = 31 };

HdemBatchBuf *
hdem_batch_new(const HdemModel *m)
{
  HdemBatchBuf *bb = g_new0(HdemBatchBuf, 1);
  bb->n_hist = m->n_history;
  bb->store = g_new0(double, (gsize)(BATCH_ARRAYS + bb->n_hist) * HDEM_BATCH);
  double *s = bb->store;
#define NEXT (s += HDEM_BATCH, s - HDEM_BATCH)
  bb->nx = NEXT, bb->ny = NEXT, bb->nz = NEXT, bb->overlap = NEXT;
  bb->vx = NEXT, bb->vy = NEXT, bb->vz = NEXT;
  bb->wx = NEXT, bb->wy = NEXT, bb->wz = NEXT;
  bb->ri = NEXT, bb->rj = NEXT, bb->mass_i = NEXT, bb->mass_j = NEXT;
  HdemContactBatch *b = &bb->b;
  b->struct_size = sizeof *b;
  b->nx = bb->nx, b->ny = bb->ny, b->nz = bb->nz, b->overlap = bb->overlap;
  b->vx = bb->vx, b->vy = bb->vy, b->vz = bb->vz;
  b->wx = bb->wx, b->wy = bb->wy, b->wz = bb->wz;
  b->ri = bb->ri, b->rj = bb->rj, b->mass_i = bb->mass_i, b->mass_j = bb->mass_j;
  b->fx = NEXT, b->fy = NEXT, b->fz = NEXT;
  b->mix = NEXT, b->miy = NEXT, b->miz = NEXT;
  b->mjx = NEXT, b->mjy = NEXT, b->mjz = NEXT;
  b->energy = NEXT;
  b->dissipation = NEXT;
  for (int a = 0; a < 3; a++) bb->ti[a] = NEXT, bb->tj[a] = NEXT;
  for (guint f = 0; f < bb->n_hist; f++) bb->hist_cols[f] = NEXT;
#undef NEXT
  b->pair = bb->pair;
  b->status = bb->status;
  b->history = bb->hist_cols;
  return bb;
}

void
hdem_batch_free(HdemBatchBuf *bb)
{
  if (!bb) return;
  g_free(bb->store);
  g_free(bb);
}

/* Per-evaluation sums, kept in a fixed order. */
typedef struct {
  double energy;        /* J stored in contacts */
  double bond_energy;   /* J stored in bonds */
  double dissipation;   /* J dissipated this step */
  double bond_released; /* J the bonds that broke this step held (their `dissipation`) */
  gint64 contacts;
  gint64 pair_contacts; /* the ball-ball part of contacts */
  double max_ratio;     /* overlap / smaller radius */
  double sum_ratio;     /* sum of overlap / smaller radius over the contacts */
  gint64 over;          /* contacts above the warning ratio */
  gint64 broken;        /* bonds broken in this evaluation */
  gboolean unmodelled;  /* a touching pair with no model */
  int32_t unmodelled_a, unmodelled_b;
} ForceSums;

/* What a pass over the contacts does: evaluate forces, or only collect the
 * stiffness of every contact per ball for the time-step estimate. */
typedef struct {
  gboolean stiffness; /* FALSE: forces */
  double *K;          /* per ball: sum of translational stiffness (N/m) */
  double *Kr;         /* per ball: sum of rotational stiffness (N m/rad) */
} Pass;

/* Where the results of a list of entries go. */
typedef enum { ENTRY_PAIR, ENTRY_WALL, ENTRY_BOND } EntryKind;
typedef struct {
  EntryKind kind;
  double *hist;      /* history of the entries: hist[k * stride + f] */
  gsize stride;      /* history values per entry */
  double *slots;     /* 9 doubles per entry */
  int32_t *status;   /* per entry break status (bonds), or NULL */
  const int32_t *bi; /* ball i of each entry */
  const int32_t *bj; /* ball j of each entry (NULL for walls) */
  gint64 own_end;    /* pairs: the chunk's rows end here; a partner j below it is the
                      * chunk's own ball and takes its share directly, not via a slot */
} Target;

static Target
pair_target(HdemSim *sim)
{
  HdemPairList *L = &sim->nb.pairs;
  return (Target){ENTRY_PAIR, L->hist, L->n_hist, sim->work.pair_f, NULL, L->i, L->j, 0};
}

static Target
wall_target(HdemSim *sim)
{
  HdemPairList *L = &sim->nb.walls;
  return (Target){ENTRY_WALL, L->hist, L->n_hist, sim->work.wall_f, NULL, L->i, NULL, 0};
}

static Target
bond_target(HdemSim *sim)
{
  HdemBonds *Bd = &sim->bonds;
  return (Target){ENTRY_BOND, Bd->hist, Bd->n_hist, Bd->slots, Bd->status, Bd->i, Bd->j, 0};
}

static void
stiffness_flush(const HdemModel *m, HdemBatchBuf *bb, const Target *t, const Pass *pass)
{
  HdemContactBatch *b = &bb->b;
  HdemCrashFrame saved = hdem_crash_enter(m->plugin, "stiffness");
  m->cls->stiffness(m->self, b, b->fx, b->fy, b->fz);
  hdem_crash_leave(saved);
  for (gsize c = 0; c < b->n; c++) {
    gint64 k = bb->entry[c];
    gint64 i = t->bi[k];
    double kn = b->fx[c], ks = b->fy[c], kr = b->fz[c];
    pass->K[i] += kn;
    pass->Kr[i] += ks * bb->li[c] * bb->li[c] + kr;
    if (t->bj) {
      gint64 j = t->bj[k];
      pass->K[j] += kn;
      pass->Kr[j] += ks * bb->lj[c] * bb->lj[c] + kr;
    }
  }
  b->n = 0;
}

/* The moments of n contact forces F about the balls' centres, into ti and
 * tj: on i (xc - xi) x F = li n x F, on j (xc - xj) x (-F) = lj n x F, plus
 * the model's own moments mi, mj when it has them (`own`). A loop the
 * compiler vectorises, in batch_flush's former per-contact expressions. */
static inline __attribute__((always_inline)) void
lever_loop(gsize n, const gboolean own, const double *restrict nx, const double *restrict ny,
           const double *restrict nz, const double *restrict fx, const double *restrict fy,
           const double *restrict fz, const double *restrict li, const double *restrict lj,
           const double *restrict mix, const double *restrict miy, const double *restrict miz,
           const double *restrict mjx, const double *restrict mjy, const double *restrict mjz,
           double *restrict tix, double *restrict tiy, double *restrict tiz, double *restrict tjx,
           double *restrict tjy, double *restrict tjz)
{
  for (gsize c = 0; c < n; c++) {
    double nxf0 = ny[c] * fz[c] - nz[c] * fy[c], nxf1 = nz[c] * fx[c] - nx[c] * fz[c],
           nxf2 = nx[c] * fy[c] - ny[c] * fx[c];
    double a0 = li[c] * nxf0, a1 = li[c] * nxf1, a2 = li[c] * nxf2;
    double b0 = lj[c] * nxf0, b1 = lj[c] * nxf1, b2 = lj[c] * nxf2;
    if (own) {
      a0 += mix[c], a1 += miy[c], a2 += miz[c];
      b0 += mjx[c], b1 += mjy[c], b2 += mjz[c];
    }
    tix[c] = a0, tiy[c] = a1, tiz[c] = a2;
    tjx[c] = b0, tjy[c] = b1, tjz[c] = b2;
  }
}

HDEM_HOT static void __attribute__((noinline)) lever_moments(HdemBatchBuf *bb, gboolean own)
{
  HdemContactBatch *b = &bb->b;
  if (own)
    lever_loop(b->n, TRUE, b->nx, b->ny, b->nz, b->fx, b->fy, b->fz, bb->li, bb->lj, b->mix, b->miy,
               b->miz, b->mjx, b->mjy, b->mjz, bb->ti[0], bb->ti[1], bb->ti[2], bb->tj[0],
               bb->tj[1], bb->tj[2]);
  else
    lever_loop(b->n, FALSE, b->nx, b->ny, b->nz, b->fx, b->fy, b->fz, bb->li, bb->lj, b->mix,
               b->miy, b->miz, b->mjx, b->mjy, b->mjz, bb->ti[0], bb->ti[1], bb->ti[2], bb->tj[0],
               bb->tj[1], bb->tj[2]);
}

/* The batch's histories back to their entries. */
static inline void
store_history(const HdemBatchBuf *bb, const Target *t)
{
  for (guint f = 0; f < bb->n_hist; f++) {
    const double *col = bb->hist_cols[f];
    for (gsize c = 0; c < bb->b.n; c++) t->hist[bb->entry[c] * t->stride + f] = col[c];
  }
}

/* Pair entries: ball i, a row of this chunk, takes its share now; ball j
 * too when it is a row of the chunk (j < own_end), else it gathers it from
 * the entry's slot. */
HDEM_HOT static void
pair_results(HdemBalls *B, const HdemBatchBuf *bb, const Target *t, const int32_t *cross)
{
  const HdemContactBatch *b = &bb->b;
  const double *tix = bb->ti[0], *tiy = bb->ti[1], *tiz = bb->ti[2];
  const double *tjx = bb->tj[0], *tjy = bb->tj[1], *tjz = bb->tj[2];
  double(*f)[3] = B->f, (*tq)[3] = B->t;
  for (gsize c = 0; c < b->n; c++) {
    gint64 k = bb->entry[c];
    gint64 i = t->bi[k], j = t->bj[k];
    double F0 = b->fx[c], F1 = b->fy[c], F2 = b->fz[c];
    f[i][0] += F0, f[i][1] += F1, f[i][2] += F2;
    tq[i][0] += tix[c], tq[i][1] += tiy[c], tq[i][2] += tiz[c];
    if (j < t->own_end) {
      f[j][0] -= F0, f[j][1] -= F1, f[j][2] -= F2;
      tq[j][0] += tjx[c], tq[j][1] += tjy[c], tq[j][2] += tjz[c];
    } else {
      double *s = t->slots + 6 * cross[k];
      s[0] = F0, s[1] = F1, s[2] = F2;
      s[3] = tjx[c], s[4] = tjy[c], s[5] = tjz[c];
    }
  }
}

/* Wall entries: the ball takes its share now; the slot keeps the wall's. */
static void
wall_results(HdemBalls *B, const HdemBatchBuf *bb, const Target *t, gboolean own)
{
  const HdemContactBatch *b = &bb->b;
  for (gsize c = 0; c < b->n; c++) {
    gint64 k = bb->entry[c], i = t->bi[k];
    double F[3] = {b->fx[c], b->fy[c], b->fz[c]};
    double Ti[3] = {bb->ti[0][c], bb->ti[1][c], bb->ti[2][c]};
    double Tj[3] = {bb->tj[0][c], bb->tj[1][c], bb->tj[2][c]};
    B->f[i][0] += F[0], B->f[i][1] += F[1], B->f[i][2] += F[2];
    B->t[i][0] += Ti[0], B->t[i][1] += Ti[1], B->t[i][2] += Ti[2];
    double *s = t->slots + 6 * k;
    s[0] = F[0], s[1] = F[1], s[2] = F[2];
    /* on the wall: (xc - pivot) x (-F) + mj = (xi - pivot) x (-F) - li n x F + mj;
     * wall_loads() adds the first term */
    s[3] = Tj[0] - Ti[0] + (own ? b->mix[c] : 0.0);
    s[4] = Tj[1] - Ti[1] + (own ? b->miy[c] : 0.0);
    s[5] = Tj[2] - Ti[2] + (own ? b->miz[c] : 0.0);
  }
}

/* Bonds: everything through their slots, and their break status. */
static void
bond_results(const HdemBatchBuf *bb, const Target *t, ForceSums *sums)
{
  const HdemContactBatch *b = &bb->b;
  for (gsize c = 0; c < b->n; c++) {
    gint64 k = bb->entry[c];
    t->status[k] = bb->status[c];
    if (bb->status[c]) sums->broken++;
    double *s = t->slots + 9 * k;
    s[0] = b->fx[c], s[1] = b->fy[c], s[2] = b->fz[c];
    for (int a = 0; a < 3; a++) s[3 + a] = bb->ti[a][c], s[6 + a] = bb->tj[a][c];
  }
}

/* Calls the model on a full batch and moves the results into their places. */
static void
batch_flush(HdemSim *sim, const HdemModel *m, HdemBatchBuf *bb, const Target *t, ForceSums *sums,
            const Pass *pass)
{
  HdemContactBatch *b = &bb->b;
  gsize n = b->n;
  if (n == 0) return;
  if (pass->stiffness) {
    stiffness_flush(m, bb, t, pass);
    return;
  }
  gboolean moments = (m->flags & HDEM_MODEL_MOMENTS) != 0;
  double *mix = b->mix, *miy = b->miy, *miz = b->miz, *mjx = b->mjx, *mjy = b->mjy, *mjz = b->mjz,
         *energy = b->energy;
  if (!moments) b->mix = b->miy = b->miz = b->mjx = b->mjy = b->mjz = NULL;
  if (!sim->measures.want_energy) b->energy = NULL;
  memset(bb->status, 0, sizeof(int32_t) * n);
  b->dt = sim->run.at_rest ? 0.0 : sim->run.dt;
  b->time = sim->run.time;
  HdemCrashFrame saved = hdem_crash_enter(m->plugin, "compute");
  m->cls->compute(m->self, b);
  hdem_crash_leave(saved);
  b->mix = mix, b->miy = miy, b->miz = miz, b->mjx = mjx, b->mjy = mjy, b->mjz = mjz;
  b->energy = energy;

  lever_moments(bb, moments);
  store_history(bb, t);
  if (t->kind == ENTRY_PAIR)
    pair_results(&sim->balls, bb, t, sim->work.cross_entry);
  else if (t->kind == ENTRY_WALL)
    wall_results(&sim->balls, bb, t, moments);
  else
    bond_results(bb, t, sums);
  /* the sums in registers, in contact order */
  gboolean bond = t->kind == ENTRY_BOND;
  double *estore = bond ? &sums->bond_energy : &sums->energy;
  double *dstore = bond ? &sums->bond_released : &sums->dissipation;
  if (sim->measures.want_energy) {
    double e = *estore;
    for (gsize c = 0; c < n; c++) e += energy[c];
    *estore = e;
  }
  double d = *dstore;
  for (gsize c = 0; c < n; c++) d += b->dissipation[c];
  *dstore = d;
  b->n = 0;
}

/* Hands the contact models their new material pairs when a material came
 * into use or changed (models.h). */
static gboolean
prepare_models(HdemSim *sim, GError **error)
{
  const HdemModel *failed = NULL;
  if (hdem_models_prepare(sim, &failed)) return TRUE;
  GError *e = hdem_sim_take_error(sim, "prepare");
  hdem_propagate_prefixed(error, e, "%s: ", failed->label);
  return FALSE;
}

/* Rebuilds the neighbour lists when the skin is used up: the ball-wall list
 * alone when only a wall body moved far enough and the balls are those of
 * the last rebuild at the same indices (a removal since must rebuild the
 * pair list too), both lists otherwise, after a Morton sort every
 * sort_every rebuilds. */
static gboolean
neighbor_update(HdemSim *sim)
{
  HdemRebuild need = hdem_neighbor_needs_rebuild(&sim->nb, &sim->balls, &sim->walls);
  if (need == HDEM_REBUILD_NONE) return FALSE;
  if (need == HDEM_REBUILD_WALLS && hdem_neighbor_same_balls(&sim->nb, &sim->balls)) {
    hdem_neighbor_build_walls(&sim->nb, &sim->balls, &sim->walls);
    return FALSE; /* the pair list, and so the time step's basis, is unchanged */
  }
  if (sim->solver.sort_every > 0 && sim->nb.builds % sim->solver.sort_every == 0)
    hdem_sim_sort_balls(sim);
  hdem_sim_rebuild_lists(sim, hdem_sim_ball_index);
  return TRUE;
}

/* Pair and wall entries keep 6 doubles each (the force and the moment the
 * other side takes). */
static void
ensure_slots(double **slots, gint64 *cap, gint64 need)
{
  if (need <= *cap) return;
  *cap = MAX(need, *cap * 2);
  *slots = g_renew(double, *slots, 6 * (gsize)*cap);
}

static void
note_overlap(HdemSim *sim, ForceSums *sums, double overlap, double rmin)
{
  double ratio = overlap / rmin;
  sums->contacts++;
  if (ratio > sums->max_ratio) sums->max_ratio = ratio;
  sums->sum_ratio += ratio;
  if (ratio > sim->solver.max_overlap_warn) sums->over++;
}

/* The packed records as flat arrays of doubles, for loops the compiler
 * vectorises with gathers: HOT_POS per ball (x, y, z, r), HOT per ball
 * (v[3], m, w[3], material and clump). */
enum { HOT_POS = sizeof(HdemHotPos) / sizeof(double), HOT = sizeof(HdemHot) / sizeof(double) };
G_STATIC_ASSERT(sizeof(HdemHotPos) == 4 * sizeof(double) && sizeof(HdemHot) == 8 * sizeof(double));

/* Refreshes the packed records of balls lo .. hi-1. The mass a model sees:
 * a clump member moves with its clump; a ball with prescribed velocity is
 * infinitely heavy. */
HDEM_HOT static void
pack_rows(HdemSim *sim, gint64 lo, gint64 hi)
{
  const HdemBalls *B = &sim->balls;
  const double *clump_mass = sim->clumps.mass;
  for (gint64 i = lo; i < hi; i++) {
    HdemHot *h = &sim->work.hot[i];
    memcpy(sim->work.hot_pos[i].x, B->x[i], sizeof sim->work.hot_pos[i].x);
    sim->work.hot_pos[i].r = B->radius[i];
    memcpy(h->v, B->v[i], sizeof h->v);
    memcpy(h->w, B->w[i], sizeof h->w);
    h->material = B->material[i];
    h->clump = (int32_t)B->clump[i];
    h->m = (B->flags[i] & HDEM_BALL_FIX_VELOCITY) ? INFINITY
           : h->clump >= 0                        ? clump_mass[h->clump]
                                                  : B->mass[i];
  }
}

/* Refreshes every ball's packed records, each thread those of its balls. */
static void
pack_balls(HdemSim *sim)
{
  HdemBalls *B = &sim->balls;
  /* pair_geometry's int indices into the flat records; 2.7e8 balls need some 240 GB */
  if (G_UNLIKELY(B->n > G_MAXINT32 / HOT))
    g_error("hempdem: %" G_GINT64_FORMAT " balls: the force phase indexes at most %d", (gint64)B->n,
            G_MAXINT32 / HOT);
  if (B->n > sim->work.hot_cap) {
    sim->work.hot_cap = MAX(B->n, 2 * sim->work.hot_cap);
    g_aligned_free(sim->work.hot_pos);
    g_aligned_free(sim->work.hot);
    sim->work.hot_pos = g_aligned_alloc((gsize)sim->work.hot_cap, sizeof(HdemHotPos), 64);
    sim->work.hot = g_aligned_alloc((gsize)sim->work.hot_cap, sizeof(HdemHot), 64);
  }
  gint64 nr;
  const gint64 *r = hdem_sim_ball_ranges(sim, &nr);
  if (!r || sim->run.threads == 1) {
    pack_rows(sim, 0, B->n);
    return;
  }
#pragma omp parallel for schedule(static) num_threads(sim->run.threads)
  for (gint64 c = 0; c < nr; c++) pack_rows(sim, r[c], r[c + 1]);
}

/* Appends one contact (entry k of the target; t = NULL: no history) to a
 * model's batch. */
static inline void
batch_push(HdemBatchBuf *bb, const Target *t, gint64 k, int32_t pair, const double n[3],
           double overlap, const double v[3], const double w[3], double ri, double rj, double mi,
           double mj, double li, double lj)
{
  gsize c = bb->b.n++;
  bb->entry[c] = k;
  bb->li[c] = li;
  bb->lj[c] = lj;
  bb->pair[c] = pair;
  bb->nx[c] = n[0], bb->ny[c] = n[1], bb->nz[c] = n[2];
  bb->overlap[c] = overlap;
  bb->vx[c] = v[0], bb->vy[c] = v[1], bb->vz[c] = v[2];
  bb->wx[c] = w[0], bb->wy[c] = w[1], bb->wz[c] = w[2];
  bb->ri[c] = ri, bb->rj[c] = rj;
  bb->mass_i[c] = mi, bb->mass_j[c] = mj;
  for (guint f = 0; f < bb->n_hist; f++) bb->hist_cols[f][c] = t ? t->hist[k * t->stride + f] : 0.0;
}

/* The batch buffer of model m for thread tid. */
static inline HdemBatchBuf *
thread_batch(const HdemSim *sim, int tid, gint16 m)
{
  return sim->work.batch[(gsize)tid * sim->models->len + (gsize)m];
}

static void
flush_all(HdemSim *sim, int tid, guint first, guint last, const Target *t, ForceSums *sums,
          const Pass *pass)
{
  for (guint m = first; m < last; m++)
    batch_flush(sim, g_ptr_array_index(sim->models, m), thread_batch(sim, tid, (gint16)m), t, sums,
                pass);
}

/* Forces on balls r0 .. r1-1 start from gravity. */
static void
init_rows(HdemSim *sim, gint64 r0, gint64 r1)
{
  HdemBalls *B = &sim->balls;
  for (gint64 i = r0; i < r1; i++) {
    double m = i < sim->ghosts_from ? B->mass[i] : 0.0; /* a ghost's gravity is its owner's */
    for (int k = 0; k < 3; k++) {
      B->f[i][k] = m * sim->solver.gravity[k];
      B->t[i][k] = 0.0;
    }
  }
}

/* Entries per sweep of the first pass of pairs_phase. */
enum { SWEEP = 256 };

/* The geometry of n touching pairs (balls ti[c], tj[c]) into a model's batch
 * from slot `at` on, and their overlap / smaller radius into ratio[]: one
 * loop without branches over the flat records, which the compiler
 * vectorises (gathers, and the square roots and divisions four or eight at
 * a time instead of one long dependency chain per pair). The bonds' geometry
 * goes through it too. Ball indices are int32 as in the lists, and HOT i fits in an
 * int (pack_balls refuses more than G_MAXINT32 / HOT balls). */
HDEM_HOT static void __attribute__((noinline))
pair_geometry(const double *restrict P, const double *restrict H, const int32_t *restrict ti,
              const int32_t *restrict tj, gsize n, double *restrict nx, double *restrict ny,
              double *restrict nz, double *restrict ov, double *restrict li_, double *restrict lj_,
              double *restrict vx, double *restrict vy, double *restrict vz, double *restrict wx,
              double *restrict wy, double *restrict wz, double *restrict ri_, double *restrict rj_,
              double *restrict mi_, double *restrict mj_, double *restrict ratio)
{
  /* the arrays come as restrict parameters: GCC 12 gathers only then */
  for (gsize c = 0; c < n; c++) {
    int32_t i = ti[c], j = tj[c];
    double dx = P[HOT_POS * j] - P[HOT_POS * i], dy = P[HOT_POS * j + 1] - P[HOT_POS * i + 1],
           dz = P[HOT_POS * j + 2] - P[HOT_POS * i + 2];
    double ri = P[HOT_POS * i + 3], rj = P[HOT_POS * j + 3];
    double d = sqrt(dx * dx + dy * dy + dz * dz);
    /* 1 / d, and 0 for coincident centres, whose normal is then +z (a
     * select: with -fno-trapping-math the division runs in every lane) */
    double inv = 1.0 / d;
    inv = d > 0.0 ? inv : 0.0;
    double ez = dz * inv;
    double ex = dx * inv, ey = dy * inv;
    ez = d == 0.0 ? 1.0 : ez;
    double overlap = ri + rj - d;
    double li = ri - 0.5 * overlap, lj = rj - 0.5 * overlap;
    /* H: v at 0, m at 3, w at 4 (an index, not a pointer per ball: GCC 12 gathers only then) */
    double wsx = li * H[HOT * i + 4] + lj * H[HOT * j + 4],
           wsy = li * H[HOT * i + 5] + lj * H[HOT * j + 5],
           wsz = li * H[HOT * i + 6] + lj * H[HOT * j + 6];
    nx[c] = ex, ny[c] = ey, nz[c] = ez;
    ov[c] = overlap, li_[c] = li, lj_[c] = lj;
    vx[c] = H[HOT * i + 0] - H[HOT * j + 0] + wsy * ez - wsz * ey;
    vy[c] = H[HOT * i + 1] - H[HOT * j + 1] + wsz * ex - wsx * ez;
    vz[c] = H[HOT * i + 2] - H[HOT * j + 2] + wsx * ey - wsy * ex;
    wx[c] = H[HOT * i + 4] - H[HOT * j + 4], wy[c] = H[HOT * i + 5] - H[HOT * j + 5],
    wz[c] = H[HOT * i + 6] - H[HOT * j + 6];
    ri_[c] = ri, rj_[c] = rj;
    mi_[c] = H[HOT * i + 3], mj_[c] = H[HOT * j + 3];
    double rmin = ri < rj ? ri : rj;
    ratio[c] = overlap / rmin;
  }
}

static inline void
batch_geometry(HdemBatchBuf *bb, gsize at, const double *P, const double *H, const int32_t *ti,
               const int32_t *tj, gsize n, double *ratio)
{
  pair_geometry(P, H, ti, tj, n, bb->nx + at, bb->ny + at, bb->nz + at, bb->overlap + at,
                bb->li + at, bb->lj + at, bb->vx + at, bb->vy + at, bb->vz + at, bb->wx + at,
                bb->wy + at, bb->wz + at, bb->ri + at, bb->rj + at, bb->mass_i + at,
                bb->mass_j + at, ratio);
}

/* Whether each of n list entries (balls li[c], lj[c]) touches, as 0 or 1:
 * one loop of gathers without a branch, which the compiler vectorises. */
HDEM_HOT static void __attribute__((noinline))
pair_hits(const double *restrict P, const int32_t *restrict li, const int32_t *restrict lj, gsize n,
          int64_t *restrict hit)
{
  for (gsize c = 0; c < n; c++) {
    int32_t i = li[c], j = lj[c];
    double dx = P[HOT_POS * j] - P[HOT_POS * i], dy = P[HOT_POS * j + 1] - P[HOT_POS * i + 1],
           dz = P[HOT_POS * j + 2] - P[HOT_POS * i + 2];
    double rs = P[HOT_POS * i + 3] + P[HOT_POS * j + 3];
    hit[c] = dx * dx + dy * dy + dz * dz < rs * rs;
  }
}

/* Ball-ball entries of rows r0 .. r1-1, with thread tid's batches, a sweep
 * of entries at a time: which pairs touch (pair_hits), the model of each
 * touching pair, and runs of pairs of one model to batch_geometry, in entry
 * order. */
HDEM_HOT static void
pairs_phase(HdemSim *sim, gint64 r0, gint64 r1, int tid, ForceSums *sums, const Pass *pass)
{
  const HdemHot *hot = sim->work.hot;
  const double *P = (const double *)sim->work.hot_pos, *H = (const double *)hot;
  gboolean clumps = sim->clumps.n > 0;
  const HdemModelTables *tables = &sim->model_tables;
  /* one material: every pair is material 0's with itself, so no records to
   * read for it, and when a model takes that pair (`uniform`) every touching
   * pair goes to it */
  gboolean one_material = tables->n_materials == 1;
  gint32 upair = -1;
  gint16 umodel = one_material ? hdem_models_ball(tables, 0, 0, &upair) : -1;
  gboolean uniform = umodel >= 0;
  HdemPairList *L = &sim->nb.pairs;
  Target t = pair_target(sim);
  t.own_end = r1;
  if (!pass->stiffness) init_rows(sim, r0, r1);
  gint64 touch[SWEEP], gone[SWEEP], hit[SWEEP];
  int32_t ti[SWEEP], tj[SWEEP], tpair[SWEEP]; /* the balls and material pair of touch[] */
  gint16 tmodel[SWEEP];
  double ratio[SWEEP];
  /* the overlap statistics in registers, in entry order (sums->... is memory) */
  gint64 contacts = 0, over = 0;
  double max_ratio = sums->max_ratio, sum_ratio = sums->sum_ratio,
         warn = sim->solver.max_overlap_warn;
  for (gint64 k0 = L->start[r0]; k0 < L->start[r1]; k0 += SWEEP) {
    gint64 k1 = MIN(k0 + SWEEP, L->start[r1]);
    gsize nt = 0, ng = 0;
    pair_hits(P, L->i + k0, L->j + k0, (gsize)(k1 - k0), hit);
    for (gint64 k = k0; k < k1; k++) {
      int32_t i = L->i[k], j = L->j[k];
      gboolean h = (gboolean)hit[k - k0];
      __builtin_prefetch(&hot[j]); /* read next if they touch */
      /* members of one clump do not interact */
      if (clumps) h &= !(hot[i].clump >= 0 && hot[i].clump == hot[j].clump);
      touch[nt] = k, ti[nt] = i, tj[nt] = j, nt += h;
      gone[ng] = k, ng += (!h) & L->touching[k];
    }
    if (!pass->stiffness)
      for (gsize c = 0; c < ng; c++) {
        gint64 k = gone[c];
        L->touching[k] = 0;
        for (guint f = 0; f < L->n_hist; f++) L->hist[(gsize)k * L->n_hist + f] = 0.0;
      }
    /* the model of each touching pair; those no model takes drop out */
    gsize nk = 0;
    if (uniform) {
      nk = nt;
      if (!pass->stiffness)
        for (gsize c = 0; c < nt; c++) L->touching[touch[c]] = 1;
    }
    for (gsize c = 0; !uniform && c < nt; c++) {
      gint32 pair, ma = 0, mb = 0;
      if (!one_material) ma = hot[ti[c]].material, mb = hot[tj[c]].material;
      gint16 model = hdem_models_ball(tables, ma, mb, &pair);
      if (model < 0) {
        if (model == HDEM_MODEL_NONE) continue; /* passing through, as asked */
        sums->unmodelled = TRUE;
        sums->unmodelled_a = ma;
        sums->unmodelled_b = mb;
        continue;
      }
      if (!pass->stiffness) L->touching[touch[c]] = 1;
      touch[nk] = touch[c], ti[nk] = ti[c], tj[nk] = tj[c];
      tpair[nk] = pair, tmodel[nk] = model, nk++;
    }
    /* runs of one model that fit in its batch */
    for (gsize c0 = 0, c1; c0 < nk; c0 = c1) {
      gint16 model = uniform ? umodel : tmodel[c0];
      HdemBatchBuf *bb = thread_batch(sim, tid, model);
      gsize at = bb->b.n, room = HDEM_BATCH - at;
      if (uniform)
        c1 = MIN(nk, c0 + room);
      else
        for (c1 = c0 + 1; c1 < nk && c1 - c0 < room && tmodel[c1] == model; c1++) {
        }
      batch_geometry(bb, at, P, H, ti + c0, tj + c0, c1 - c0, ratio);
      for (gsize c = c0; c < c1; c++) {
        bb->entry[at + (c - c0)] = touch[c];
        bb->pair[at + (c - c0)] = uniform ? upair : tpair[c];
      }
      /* the model's history values of each (the list keeps as many as the model with the most) */
      for (gsize c = c0; c < c1; c++)
        for (guint f = 0; f < bb->n_hist; f++)
          bb->hist_cols[f][at + (c - c0)] = L->hist[touch[c] * L->n_hist + f];
      if (!pass->stiffness)
        for (gsize c = 0; c < c1 - c0; c++) {
          double r = ratio[c];
          contacts++;
          if (r > max_ratio) max_ratio = r;
          sum_ratio += r;
          over += r > warn;
        }
      bb->b.n = at + (c1 - c0);
      if (bb->b.n == HDEM_BATCH)
        batch_flush(sim, g_ptr_array_index(sim->models, model), bb, &t, sums, pass);
    }
  }
  sums->contacts += contacts;
  sums->pair_contacts += contacts;
  sums->over += over;
  sums->max_ratio = max_ratio;
  sums->sum_ratio = sum_ratio;
  flush_all(sim, tid, 0, sim->n_contact_models, &t, sums, pass);
}

/* Ball-wall entries of rows r0 .. r1-1. */
/* One ball-wall entry of this step: touching (after the mesh rule of
 * walls.h), its distance and normal. */
typedef struct {
  gboolean touch;
  double dist, n[3];
} WallHit;

enum { WALL_ROW_MAX = 32 }; /* a row with more wall entries passes no springs */

static inline void
wall_hit(const HdemWalls *W, const HdemPairList *L, const HdemBalls *B, gint64 k0, gint64 m,
         gint64 e, double ri, WallHit *h)
{
  gint64 i = L->i[k0 + e];
  gint32 p = L->j[k0 + e];
  const HdemPrimitive *prim = &g_array_index(W->prims, HdemPrimitive, p);
  gboolean hit = hdem_primitive_query(prim, B->x[i], ri, 0.0, &h->dist, h->n);
  /* where mesh triangles meet, one of them takes the contact (walls.h) */
  if (hit && h->dist < ri) hit = hdem_walls_contact_owned(W, p, B->x[i], ri, h->dist, L->j + k0, m);
  h->touch = hit && h->dist < ri;
}

/* A ball that comes onto a triangle as it leaves another of the same body
 * (rolling across a mesh edge) keeps its contact's history: the new entry
 * takes the one of the entry it leaves, so static friction holds across
 * the edge instead of a new shear spring building up from zero. */
static void
hand_over(const HdemWalls *W, HdemPairList *L, gint64 k0, gint64 m, const WallHit *hit)
{
  const int32_t *prim_body = (const int32_t *)W->prim_body->data;
  for (gint64 e = 0; e < m; e++) {
    gint64 k = k0 + e;
    const HdemPrimitive *pe = &g_array_index(W->prims, HdemPrimitive, L->j[k]);
    if (!hit[e].touch || L->touching[k] || pe->type != HDEM_PRIM_TRIANGLE) continue;
    for (gint64 f = 0; f < m; f++) {
      gint64 q = k0 + f;
      const HdemPrimitive *pf = &g_array_index(W->prims, HdemPrimitive, L->j[q]);
      if (hit[f].touch || !L->touching[q] || pf->type != HDEM_PRIM_TRIANGLE ||
          prim_body[L->j[q]] != prim_body[L->j[k]])
        continue;
      memcpy(L->hist + (gsize)k * L->n_hist, L->hist + (gsize)q * L->n_hist,
             L->n_hist * sizeof(double));
      break;
    }
  }
}

HDEM_HOT static void
walls_phase(HdemSim *sim, gint64 r0, gint64 r1, int tid, ForceSums *sums, const Pass *pass)
{
  HdemBalls *B = &sim->balls;
  HdemPairList *L = &sim->nb.walls;
  HdemWalls *W = &sim->walls;
  const Target t = wall_target(sim);
  const HdemModelTables *tables = &sim->model_tables;
  const int32_t *prim_body = (const int32_t *)W->prim_body->data;
  for (gint64 row = r0; row < r1; row++) {
    gint64 k0 = L->start[row], m = L->start[row + 1] - k0;
    if (m == 0) continue;
    gint64 i = L->i[k0];
    double ri = B->radius[i];
    /* the row's contacts first, so that a shear spring can pass from the
     * triangle a ball leaves to the one of the same body it comes onto */
    WallHit hit[WALL_ROW_MAX];
    gboolean first = m <= WALL_ROW_MAX;
    for (gint64 e = 0; first && e < m; e++) wall_hit(W, L, B, k0, m, e, ri, &hit[e]);
    if (first && !pass->stiffness) hand_over(W, L, k0, m, hit);
    for (gint64 e = 0; e < m; e++) {
      gint64 k = k0 + e;
      gint32 p = L->j[k];
      WallHit h;
      if (first)
        h = hit[e];
      else
        wall_hit(W, L, B, k0, m, e, ri, &h);
      double dist = h.dist, *n = h.n;
      if (!h.touch) {
        if (L->touching[k] && !pass->stiffness) {
          L->touching[k] = 0;
          for (guint f = 0; f < L->n_hist; f++) L->hist[(gsize)k * L->n_hist + f] = 0.0;
        }
        continue;
      }
      const HdemWall *body = hdem_walls_body(W, prim_body[p]);
      gint32 mi = B->material[i], mw = body->material;
      gint32 pair;
      gint16 model = hdem_models_wall(tables, mi, mw, &pair);
      if (model < 0) {
        if (model == HDEM_MODEL_NONE) continue; /* passing through, as asked */
        sums->unmodelled = TRUE;
        sums->unmodelled_a = mi;
        sums->unmodelled_b = mw;
        continue;
      }
      if (!pass->stiffness) L->touching[k] = 1;
      double overlap = ri - dist;
      double li = ri - 0.5 * overlap;
      double xc[3], vw[3];
      for (int a = 0; a < 3; a++) xc[a] = B->x[i][a] + li * n[a];
      hdem_walls_point_velocity(body, xc, vw);
      const double *wi = B->w[i];
      double v[3] = {B->v[i][0] - vw[0] + li * (wi[1] * n[2] - wi[2] * n[1]),
                     B->v[i][1] - vw[1] + li * (wi[2] * n[0] - wi[0] * n[2]),
                     B->v[i][2] - vw[2] + li * (wi[0] * n[1] - wi[1] * n[0])};
      double w[3] = {wi[0] - body->w[0], wi[1] - body->w[1], wi[2] - body->w[2]};
      HdemBatchBuf *bb = thread_batch(sim, tid, model);
      batch_push(bb, &t, k, pair, n, overlap, v, w, ri, 0.0, sim->work.hot[i].m, INFINITY, li, 0.0);
      if (!pass->stiffness) note_overlap(sim, sums, overlap, ri);
      if (bb->b.n == HDEM_BATCH)
        batch_flush(sim, g_ptr_array_index(sim->models, model), bb, &t, sums, pass);
    }
  }
  flush_all(sim, tid, 0, sim->n_contact_models, &t, sums, pass);
}

/* Bonds k0 .. k1-1: every intact bond, touching or not. */
HDEM_HOT static void
bonds_phase(HdemSim *sim, gint64 k0, gint64 k1, int tid, ForceSums *sums, const Pass *pass)
{
  const double *P = (const double *)sim->work.hot_pos, *H = (const double *)sim->work.hot;
  HdemBonds *Bd = &sim->bonds;
  const Target t = bond_target(sim);
  double ratio[HDEM_BATCH]; /* pair_geometry's overlap ratios, of no use for bonds */
  /* runs of bonds of one model that fit in its batch, through the pairs' geometry */
  for (gint64 c0 = k0, c1; c0 < k1; c0 = c1) {
    gint16 model = Bd->type[c0];
    HdemBatchBuf *bb = thread_batch(sim, tid, model);
    gsize at = bb->b.n, room = HDEM_BATCH - at;
    for (c1 = c0 + 1; c1 < k1 && (gsize)(c1 - c0) < room && Bd->type[c1] == model; c1++) {
    }
    gsize n = (gsize)(c1 - c0);
    batch_geometry(bb, at, P, H, Bd->i + c0, Bd->j + c0, n, ratio);
    for (gsize c = 0; c < n; c++) {
      gint64 k = c0 + (gint64)c;
      bb->entry[at + c] = k;
      bb->pair[at + c] = 0;
      for (guint f = 0; f < bb->n_hist; f++) bb->hist_cols[f][at + c] = t.hist[k * t.stride + f];
    }
    bb->b.n = at + n;
    if (bb->b.n == HDEM_BATCH)
      batch_flush(sim, g_ptr_array_index(sim->models, model), bb, &t, sums, pass);
  }
  flush_all(sim, tid, sim->n_contact_models, sim->models->len, &t, sums, pass);
}

/* Entries per unit of work. Fixed, so that every partial sum covers the same
 * entries whatever the number of threads, and the totals are bit-identical. */
#define CHUNK      2048
#define WALL_CHUNK 512 /* wall lists are short: smaller chunks, so that they split too */
/* Extra weight of a touching pair against an untouched entry of the pair
 * list in its chunk's work (the profile of the 10k Hertz bed: the test of an
 * entry against the geometry, model and scatter of a touching pair) */
#define TOUCH_WEIGHT 3

/* Entries per chunk of the pair list: CHUNK, larger for long lists so that
 * fewer partners lie in another chunk (their share goes through a slot and
 * the gather), about 64 chunks in between so the threads stay balanced. It depends
 * on the list only, never on the number of threads. */
static gint64
pair_chunk(const HdemPairList *L)
{
  return CLAMP(L->n / 64, CHUNK, 8 * CHUNK);
}

/* How many chunks of about `size` entries n entries make, rounded up to a
 * multiple of 4, so that 2 or 4 threads, each taking a contiguous run of
 * chunks, get equal shares: 17 chunks of 2,048 had given one of 2 threads
 * 9 chunks and the other 8 less a part (10k Hertz bed, 1.14x the work). A
 * function of the list alone, as the chunks must be. */
static gint64
chunk_count(gint64 n, gint64 size)
{
  gint64 count = (n + size - 1) / size;
  return count <= 1 ? 1 : (count + 3) / 4 * 4;
}

typedef void (*PhaseFn)(HdemSim *sim, gint64 k0, gint64 k1, int tid, ForceSums *sums,
                        const Pass *pass);

static void
sums_merge(ForceSums *total, const ForceSums *part)
{
  total->energy += part->energy;
  total->bond_energy += part->bond_energy;
  total->dissipation += part->dissipation;
  total->bond_released += part->bond_released;
  total->contacts += part->contacts;
  total->pair_contacts += part->pair_contacts;
  total->over += part->over;
  total->broken += part->broken;
  total->max_ratio = MAX(total->max_ratio, part->max_ratio);
  total->sum_ratio += part->sum_ratio;
  if (part->unmodelled && !total->unmodelled) {
    total->unmodelled = TRUE;
    total->unmodelled_a = part->unmodelled_a;
    total->unmodelled_b = part->unmodelled_b;
  }
}

/* Splits a list into `count` chunks of whole rows of about equal work:
 * bounds[c] .. bounds[c+1] are the rows of chunk c. An entry weighs 1 and,
 * with x0 and r0 (the balls' positions and radii at the last full rebuild),
 * TOUCH_WEIGHT more if its balls touched then: the touching pairs cost the
 * geometry, the model and the scatter, and they are not spread evenly (the
 * bottom of a bed has more of them than its surface). Positions at the
 * build, not the touching flags of the last evaluation, so that a resumed
 * run, which cuts the chunks again from the checkpoint's x0 and r0, gets
 * the chunks, and so the sums, of the run it continues. */
static GArray *
row_chunks(const HdemPairList *L, gint64 count, const double (*x0)[3], const double *r0,
           GArray *bounds)
{
  gint64 *work = g_new(gint64, L->n_rows + 1); /* work[row]: of the rows before it */
  work[0] = 0;
  for (gint64 row = 0; row < L->n_rows; row++) {
    gint64 w = L->start[row + 1] - L->start[row];
    for (gint64 k = L->start[row]; x0 && k < L->start[row + 1]; k++) {
      gint64 i = L->i[k], j = L->j[k];
      double dx = x0[j][0] - x0[i][0], dy = x0[j][1] - x0[i][1], dz = x0[j][2] - x0[i][2];
      double rs = r0[i] + r0[j];
      w += TOUCH_WEIGHT * (dx * dx + dy * dy + dz * dz < rs * rs);
    }
    work[row + 1] = work[row] + w;
  }
  gint64 target = MAX(1, (work[L->n_rows] + count - 1) / count), r = 0;
  g_array_set_size(bounds, 0);
  g_array_append_val(bounds, r);
  for (gint64 row = 1; row <= L->n_rows; row++)
    if (row == L->n_rows || work[row] - work[r] >= target) {
      g_array_append_val(bounds, row);
      r = row;
    }
  g_free(work);
  return bounds;
}

void
hdem_sim_chunk_pairs(HdemSim *sim)
{
  const HdemPairList *L = &sim->nb.pairs;
  row_chunks(L, chunk_count(L->n, pair_chunk(L)), (const double(*)[3])sim->nb.x0, sim->nb.r0,
             sim->work.chunks_pairs);
}

const gint64 *
hdem_sim_ball_ranges(const HdemSim *sim, gint64 *n)
{
  const GArray *b = sim->work.chunks_pairs;
  *n = 0;
  if (b->len < 3 || g_array_index(b, gint64, b->len - 1) != sim->balls.n) return NULL;
  *n = (gint64)b->len - 1;
  return (const gint64 *)b->data;
}

/* Fixed chunks of CHUNK entries (bonds). */
static GArray *
entry_chunks(gint64 n, GArray *bounds)
{
  g_array_set_size(bounds, 0);
  for (gint64 k = 0; k < n; k += CHUNK) g_array_append_val(bounds, k);
  g_array_append_val(bounds, n);
  return bounds;
}

/* Runs a phase over the chunks in `bounds` on the threads; the stiffness
 * pass adds into per-ball arrays and stays on one thread. Each thread takes
 * one contiguous run of chunks, so it works on the same balls from step to
 * step, in its own cache: measured 1.5-1.9x from 1 to 2 threads at 10k balls
 * against 1.2-1.4x with dynamic scheduling of single chunks
 * (docs/performance.md). */
static void
run_phase(HdemSim *sim, PhaseFn fn, const GArray *bounds, ForceSums *total, const Pass *pass)
{
  gint64 chunks = (gint64)bounds->len - 1;
  const gint64 *b = (const gint64 *)bounds->data;
  if (chunks <= 0) return;
  if (pass->stiffness || chunks == 1 || sim->run.threads == 1) {
    for (gint64 c = 0; c < chunks; c++) {
      ForceSums part = {0};
      fn(sim, b[c], b[c + 1], 0, &part, pass);
      sums_merge(total, &part);
    }
    return;
  }
  ForceSums *part = g_new0(ForceSums, chunks);
#pragma omp parallel num_threads(sim->run.threads)
  {
    int tid = hdem_thread_id();
#pragma omp for schedule(static)
    for (gint64 c = 0; c < chunks; c++) {
      ForceSums local = {0}; /* on the stack: no cache line shared with another thread */
      fn(sim, b[c], b[c + 1], tid, &local, pass);
      part[c] = local;
    }
  }
  for (gint64 c = 0; c < chunks; c++) sums_merge(total, &part[c]);
  g_free(part);
}

/* Loads on the wall bodies: serial, in entry order. */
static void
wall_loads(HdemSim *sim)
{
  HdemBalls *B = &sim->balls;
  HdemPairList *L = &sim->nb.walls;
  HdemWalls *W = &sim->walls;
  const int32_t *prim_body = (const int32_t *)W->prim_body->data;
  for (guint b = 0; b < W->bodies->len; b++) {
    HdemWall *body = hdem_walls_body(W, (gint32)b);
    memset(body->force, 0, sizeof body->force);
    memset(body->torque, 0, sizeof body->torque);
    body->contacts = 0;
  }
  for (gint64 k = 0; k < L->n; k++) {
    if (!L->touching[k]) continue;
    gint64 i = L->i[k];
    HdemWall *body = hdem_walls_body(W, prim_body[L->j[k]]);
    const double *s = sim->work.wall_f + 6 * k;
    double r[3];
    for (int a = 0; a < 3; a++) r[a] = B->x[i][a] - (body->pivot0[a] + body->d[a]);
    double Fw[3] = {-s[0], -s[1], -s[2]};
    body->contacts++;
    body->force[0] += Fw[0];
    body->force[1] += Fw[1];
    body->force[2] += Fw[2];
    body->torque[0] += r[1] * Fw[2] - r[2] * Fw[1] + s[3];
    body->torque[1] += r[2] * Fw[0] - r[0] * Fw[2] + s[4];
    body->torque[2] += r[0] * Fw[1] - r[1] * Fw[0] + s[5];
  }
  if (sim->domain) { /* the loads over all ranks */
    double *v = g_new(double, 7 * MAX(W->bodies->len, 1));
    for (guint b = 0; b < W->bodies->len; b++) {
      HdemWall *body = hdem_walls_body(W, (gint32)b);
      memcpy(v + 7 * b, body->force, 3 * sizeof(double));
      memcpy(v + 7 * b + 3, body->torque, 3 * sizeof(double));
      v[7 * b + 6] = (double)body->contacts;
    }
    hdem_mpi_reduce(v, 7 * (int)W->bodies->len, HDEM_MPI_SUM);
    for (guint b = 0; b < W->bodies->len; b++) {
      HdemWall *body = hdem_walls_body(W, (gint32)b);
      memcpy(body->force, v + 7 * b, 3 * sizeof(double));
      memcpy(body->torque, v + 7 * b + 3, 3 * sizeof(double));
      body->contacts = (gint64)v[7 * b + 6];
    }
    g_free(v);
  }
  for (guint b = 0; b < W->bodies->len; b++) {
    HdemWall *body = hdem_walls_body(W, (gint32)b);
    body->power_prev = body->power;
    body->power = -(body->force[0] * body->v[0] + body->force[1] * body->v[1] +
                    body->force[2] * body->v[2] + body->torque[0] * body->w[0] +
                    body->torque[1] * body->w[1] + body->torque[2] * body->w[2]);
  }
}

/* The sums of the ranks' contacts (domain.h). */
static void
reduce_sums(ForceSums *s)
{
  double v[8] = {s->energy,           s->bond_energy,           s->dissipation,  s->bond_released,
                 (double)s->contacts, (double)s->pair_contacts, (double)s->over, s->sum_ratio};
  hdem_mpi_reduce(v, 8, HDEM_MPI_SUM);
  s->energy = v[0], s->bond_energy = v[1], s->dissipation = v[2], s->bond_released = v[3];
  s->contacts = (gint64)v[4], s->pair_contacts = (gint64)v[5], s->over = (gint64)v[6];
  s->sum_ratio = v[7];
  hdem_mpi_reduce(&s->max_ratio, 1, HDEM_MPI_MAX);
}

/* Numbers the slots of the pair entries whose partner is a row of a later
 * chunk, in entry order (so a chunk writes its slots one after another),
 * for each entry and each column entry. */
static void
cross_slots(HdemSim *sim)
{
  const HdemPairList *L = &sim->nb.pairs;
  sim->work.cross_entry = g_renew(int32_t, sim->work.cross_entry, MAX(L->n, 1));
  sim->work.cross_col = g_renew(int32_t, sim->work.cross_col, MAX(L->n, 1));
  gint64 n = 0, chunks = (gint64)sim->work.chunks_pairs->len - 1;
  const gint64 *b = (const gint64 *)sim->work.chunks_pairs->data;
  for (gint64 c = 0; c < chunks; c++)
    for (gint64 k = L->start[b[c]]; k < L->start[b[c + 1]]; k++)
      sim->work.cross_entry[k] = L->j[k] >= b[c + 1] ? (int32_t)n++ : -1;
  for (gint64 c = 0; c < L->n; c++) sim->work.cross_col[c] = sim->work.cross_entry[L->col[c]];
  ensure_slots(&sim->work.pair_f, &sim->work.pair_f_cap, n);
}

/* The chunks of both lists and the cross slots: they depend on the lists
 * alone, so they are cut again only when a list was rebuilt. */
static void
cut_chunks(HdemSim *sim)
{
  if (sim->work.chunks_builds != sim->nb.builds) {
    hdem_sim_chunk_pairs(sim);
    cross_slots(sim);
    sim->work.chunks_builds = sim->nb.builds;
    sim->work.chunks_wall_builds = -1; /* a full rebuild renews the ball-wall list too */
  }
  if (sim->work.chunks_wall_builds != sim->nb.wall_builds) {
    row_chunks(&sim->nb.walls, chunk_count(sim->nb.walls.n, WALL_CHUNK), NULL, NULL,
               sim->work.chunks_walls);
    sim->work.chunks_wall_builds = sim->nb.wall_builds;
  }
}

/* Completes the force on balls r0 .. r1-1, the rows of one pair chunk:
 * gravity, its own rows, the column entries of the chunk's own rows and
 * its wall contacts are in already (added in entry order); here come its
 * column entries from earlier chunks and its bonds, in list order. */
HDEM_HOT static void
gather_rows(HdemSim *sim, gint64 r0, gint64 r1)
{
  HdemBalls *B = &sim->balls;
  const HdemPairList *P = &sim->nb.pairs;
  HdemBonds *Bd = &sim->bonds;
  const double *pf = sim->work.pair_f, *bf = Bd->slots;
  const int32_t *slot = sim->work.cross_col;
  for (gint64 i = r0; i < r1; i++) {
    double f0 = B->f[i][0], f1 = B->f[i][1], f2 = B->f[i][2];
    double t0 = B->t[i][0], t1 = B->t[i][1], t2 = B->t[i][2];
    /* a ball's column lists its entries in increasing order: those from
     * earlier chunks, which have slots, come first */
    for (gint64 c = P->cstart[i]; c < P->cstart[i + 1] && slot[c] >= 0; c++) {
      if (!P->touching[P->col[c]]) continue;
      const double *s = pf + 6 * slot[c];
      f0 -= s[0], f1 -= s[1], f2 -= s[2];
      t0 += s[3], t1 += s[4], t2 += s[5];
    }
    for (gint64 r = Bd->start[i]; r < Bd->start[i + 1]; r++) {
      gint64 ref = Bd->ref[r];
      const double *s = bf + 9 * (ref >> 1);
      if (ref & 1) {
        f0 -= s[0], f1 -= s[1], f2 -= s[2];
        t0 += s[6], t1 += s[7], t2 += s[8];
      } else {
        f0 += s[0], f1 += s[1], f2 += s[2];
        t0 += s[3], t1 += s[4], t2 += s[5];
      }
    }
    B->f[i][0] = f0, B->f[i][1] = f1, B->f[i][2] = f2;
    B->t[i][0] = t0, B->t[i][1] = t1, B->t[i][2] = t2;
  }
}

/* Completes every ball's force over the pair chunks (on the threads, split
 * as the pair phase was). */
static void
gather(HdemSim *sim)
{
  hdem_bonds_index(&sim->bonds, sim->balls.n);
  gint64 chunks = (gint64)sim->work.chunks_pairs->len - 1;
  const gint64 *b = (const gint64 *)sim->work.chunks_pairs->data;
#pragma omp parallel for schedule(static) num_threads(sim->run.threads) if (chunks > 1)
  for (gint64 c = 0; c < chunks; c++) gather_rows(sim, b[c], b[c + 1]);
}

/* Sums the members' forces into their clumps. */
static void
gather_clumps(HdemSim *sim)
{
  HdemBalls *B = &sim->balls;
  HdemClumps *C = &sim->clumps;
#pragma omp parallel for schedule(static) num_threads(sim->run.threads) if (C->n > 256)
  for (gint64 c = 0; c < C->n; c++) {
    if (C->released[c]) continue;
    double F[3] = {0, 0, 0}, T[3] = {0, 0, 0};
    for (gint64 m = C->start[c]; m < C->start[c + 1]; m++) {
      gint64 i = hdem_sim_ball_index(sim, g_array_index(C->member, int64_t, m));
      if (i < 0) continue;
      /* the member's gravity is replaced by the clump's, M g at the centre of mass */
      double mi = B->mass[i];
      double f[3] = {B->f[i][0] - mi * sim->solver.gravity[0],
                     B->f[i][1] - mi * sim->solver.gravity[1],
                     B->f[i][2] - mi * sim->solver.gravity[2]};
      double r[3] = {B->x[i][0] - C->x[c][0], B->x[i][1] - C->x[c][1], B->x[i][2] - C->x[c][2]};
      F[0] += f[0], F[1] += f[1], F[2] += f[2];
      T[0] += B->t[i][0] + r[1] * f[2] - r[2] * f[1];
      T[1] += B->t[i][1] + r[2] * f[0] - r[0] * f[2];
      T[2] += B->t[i][2] + r[0] * f[1] - r[1] * f[0];
    }
    for (int k = 0; k < 3; k++) C->f[c][k] = F[k] + C->mass[c] * sim->solver.gravity[k];
    memcpy(C->t[c], T, sizeof T);
  }
}

gboolean
hdem_sim_forces(HdemSim *sim, GError **error)
{
  if (!prepare_models(sim, error)) return FALSE;
  double t0 = hdem_clock();
  int rebuilt = sim->domain ? hdem_domain_begin_forces(sim, error) : neighbor_update(sim);
  if (rebuilt < 0) return FALSE;
  if (rebuilt && sim->nonlinear && sim->solver.dt_mode == HDEM_DT_AUTO && sim->run.step > 0)
    sim->run.dt_stale = TRUE;
  sim->run.phase.neighbor += hdem_clock() - t0;
  ensure_slots(&sim->work.wall_f, &sim->work.wall_f_cap, sim->nb.walls.n);
  cut_chunks(sim);
  entry_chunks(sim->bonds.n, sim->work.chunks_bonds);
  pack_balls(sim);

  ForceSums sums = {0};
  const Pass pass = {FALSE, NULL, NULL};
  run_phase(sim, pairs_phase, sim->work.chunks_pairs, &sums, &pass);
  run_phase(sim, walls_phase, sim->work.chunks_walls, &sums, &pass);
  run_phase(sim, bonds_phase, sim->work.chunks_bonds, &sums, &pass);
  if (sums.broken) {
    if (sim->domain) hdem_domain_note_breaks(sim);
    /* a bond that breaks in this step has already stopped acting */
    hdem_bonds_remove_broken(&sim->bonds, sim->run.time, sim->balls.id);
  }
  gather(sim);
  if (sim->domain) { /* the ghosts' shares to their owners, before the clumps sum them */
    hdem_domain_end_forces(sim, TRUE);
    reduce_sums(&sums);
  }
  gather_clumps(sim);
  wall_loads(sim);

  sim->stats.contacts = sums.contacts;
  sim->stats.pair_contacts = sums.pair_contacts;
  sim->stats.max_overlap_ratio = sums.max_ratio;
  sim->stats.mean_overlap_ratio = sums.contacts > 0 ? sums.sum_ratio / (double)sums.contacts : 0.0;
  if (sums.max_ratio > sim->stats.worst_overlap_ratio) {
    sim->stats.worst_overlap_ratio = sums.max_ratio;
    sim->stats.worst_overlap_time = sim->run.time;
  }
  sim->stats.overlap_warnings += sums.over;
  sim->energy.contact_dissipation += sums.dissipation;
  sim->energy.bond_broken += sums.bond_released;
  if (sim->measures.want_energy) {
    sim->energy.strain = sums.energy;
    sim->energy.bond = sums.bond_energy;
  }
  if (sums.unmodelled && !sim->stats.warned_unmodelled) {
    sim->stats.warned_unmodelled = TRUE;
    const HdemMaterials *M = &sim->materials;
    hdem_sim_warn(sim,
                  "materials '%s' and '%s' touched at t=%g s but no `contacts:` entry covers "
                  "that pair: they pass through each other",
                  sums.unmodelled_a >= 0 ? M->names[sums.unmodelled_a] : "?",
                  sums.unmodelled_b >= 0 ? M->names[sums.unmodelled_b] : "(wall without material)",
                  sim->run.time);
  }
  return TRUE;
}

/* Probe stiffness of a ball that touches nothing yet: a contact at zero
 * overlap with a twin of itself and with each wall material it may meet
 * (see HdemContactModelClass.stiffness); the stiffest counts. */
static void
probe_one(HdemSim *sim, double r, double mass, gint16 model, gint32 pair, gboolean wall, double *K,
          double *Kr)
{
  const HdemModel *m = g_ptr_array_index(sim->models, model);
  HdemBatchBuf *bb = thread_batch(sim, 0, model);
  HdemContactBatch *b = &bb->b;
  static const double up[3] = {0, 0, 1}, zero[3] = {0, 0, 0};
  b->n = 0;
  batch_push(bb, NULL, 0, pair, up, 0.0, zero, zero, r, wall ? 0.0 : r, mass,
             wall ? INFINITY : mass, r, wall ? 0.0 : r);
  HdemCrashFrame saved = hdem_crash_enter(m->plugin, "stiffness");
  m->cls->stiffness(m->self, b, b->fx, b->fy, b->fz);
  hdem_crash_leave(saved);
  b->n = 0;
  *K = MAX(*K, b->fx[0]);
  *Kr = MAX(*Kr, b->fy[0] * r * r + b->fz[0]);
}

/* A ball of radius r, mass `mass` and material mi against its twin and the walls. */
static void
probe(HdemSim *sim, double r, double mass, gint32 mi, double *K, double *Kr)
{
  const HdemModelTables *tables = &sim->model_tables;
  gint32 nmat = (gint32)sim->materials.n, pair;
  gint16 model = hdem_models_ball(tables, mi, mi, &pair);
  if (model >= 0) probe_one(sim, r, mass, model, pair, FALSE, K, Kr);
  for (gint32 w = 0; w < nmat; w++) {
    if (!hdem_models_wall_material_used(tables, w)) continue;
    model = hdem_models_wall(tables, mi, w, &pair);
    if (model >= 0) probe_one(sim, r, mass, model, pair, TRUE, K, Kr);
  }
}

double
hdem_sim_critical_timestep(HdemSim *sim, GError **error)
{
  if (!prepare_models(sim, error)) return -1.0;
  if (!sim->domain)
    neighbor_update(sim);
  else if (hdem_domain_begin_forces(sim, error) < 0)
    return -1.0;
  HdemBalls *B = &sim->balls;
  pack_balls(sim);
  Pass pass = {TRUE, g_new0(double, MAX(B->n, 1)), g_new0(double, MAX(B->n, 1))};
  ForceSums sums = {0};
  cut_chunks(sim);
  run_phase(sim, pairs_phase, sim->work.chunks_pairs, &sums, &pass);
  run_phase(sim, walls_phase, sim->work.chunks_walls, &sums, &pass);
  run_phase(sim, bonds_phase, entry_chunks(sim->bonds.n, sim->work.chunks_bonds), &sums, &pass);
  if (sim->domain) { /* the ghosts' stiffness goes to their owners */
    hdem_domain_reverse_add(sim, pass.K, 1);
    hdem_domain_reverse_add(sim, pass.Kr, 1);
    hdem_domain_end_forces(sim, FALSE);
  }
  double dt = HUGE_VAL;
  for (gint64 i = 0; i < B->n; i++) {
    if (B->flags[i] & HDEM_BALL_FIX_VELOCITY) continue;
    double K = pass.K[i], Kr = pass.Kr[i], pk = 0, pkr = 0;
    probe(sim, B->radius[i], B->mass[i], B->material[i], &pk, &pkr);
    K = MAX(K, pk);
    Kr = MAX(Kr, pkr);
    if (K > 0) dt = MIN(dt, sqrt(B->mass[i] / K));
    if (Kr > 0 && !(B->flags[i] & HDEM_BALL_FIX_SPIN)) dt = MIN(dt, sqrt(B->inertia[i] / Kr));
  }
  g_free(pass.K);
  g_free(pass.Kr);
  for (guint k = 0; k < sim->run.dt_probes->len; k++) { /* balls to come (factories) */
    const HdemDtProbe *p = &g_array_index(sim->run.dt_probes, HdemDtProbe, k);
    double K = 0, Kr = 0, inertia = 0.4 * p->mass * p->radius * p->radius;
    probe(sim, p->radius, p->mass, p->material, &K, &Kr);
    if (K > 0) dt = MIN(dt, sqrt(p->mass / K));
    if (Kr > 0) dt = MIN(dt, sqrt(inertia / Kr));
  }
  if (sim->domain) hdem_mpi_reduce(&dt, 1, HDEM_MPI_MIN);
  return dt;
}
