/* outflow.c — outlets and the pieces that leave through them (outflow.h). */
#include "engine/outflow.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "config/params.h"
#include "config/schema.h"
#include "engine/domain.h"
#include "engine/messages.h"
#include "engine/region.h"
#include "engine/sim.h"
#include "engine/vec3.h"

/* Pieces of up to this many balls get their length from every pair. */
#define EXACT_LENGTH_BALLS 200

void
hdem_outflow_init(HdemSim *sim)
{
  sim->outflow.outlets = g_array_new(FALSE, TRUE, sizeof(HdemOutletState));
  sim->outflow.records = g_array_new(FALSE, FALSE, sizeof(HdemOutflowRecord));
  sim->classes = g_ptr_array_new_with_free_func(g_free);
}

void
hdem_outflow_clear(HdemSim *sim)
{
  if (sim->outflow.outlets) {
    for (guint k = 0; k < sim->outflow.outlets->len; k++) {
      HdemOutletState *o = &g_array_index(sim->outflow.outlets, HdemOutletState, k);
      g_free(o->name);
      g_array_free(o->class_mass, TRUE);
    }
    g_array_free(sim->outflow.outlets, TRUE);
  }
  if (sim->outflow.records) g_array_free(sim->outflow.records, TRUE);
  if (sim->classes) g_ptr_array_free(sim->classes, TRUE);
  g_free(sim->outflow.mark);
  sim->outflow.outlets = sim->outflow.records = NULL;
  sim->classes = NULL;
  sim->outflow.mark = NULL;
  sim->outflow.mark_cap = 0;
}

/* Names of outlets and classes end up in history names: outflow.<name>.mass. */
static gboolean
valid_label(const char *s)
{
  if (!s || !*s) return FALSE;
  for (; *s; s++)
    if (!g_ascii_isalnum(*s) && *s != '_' && *s != '-') return FALSE;
  return TRUE;
}

/* ---------------- particle classes ---------------- */

gint32
hdem_particle_class_find(const HdemSim *sim, const char *label)
{
  if (!label) return -1;
  for (guint k = 0; k < sim->classes->len; k++)
    if (strcmp(g_ptr_array_index(sim->classes, k), label) == 0) return (gint32)k;
  return -1;
}

gint32
hdem_particle_class_intern(HdemSim *sim, const char *label, GError **error)
{
  if (!label) return -1;
  gint32 k = hdem_particle_class_find(sim, label);
  if (k >= 0) return k;
  if (!valid_label(label)) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "particle class '%s': use letters, digits, '_' and '-' (it names the "
                "outflow.<outlet>.class.<label>.mass histories)",
                label);
    return -1;
  }
  g_ptr_array_add(sim->classes, g_strdup(label));
  return (gint32)sim->classes->len - 1;
}

/* ---------------- outlets ---------------- */

gint32
hdem_outlet_add(HdemSim *sim, const HdemOutlet *o, GError **error)
{
#define FAIL(...)                                                                                  \
  do {                                                                                             \
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID, __VA_ARGS__);                 \
    g_free(name);                                                                                  \
    return -1;                                                                                     \
  } while (0)
  char *name = NULL;
  if (!o || o->struct_size < sizeof(HdemOutlet))
    FAIL("outlet_add: struct_size %zu is smaller than this host's HdemOutlet (%zu): set "
         "struct_size = sizeof(HdemOutlet)",
         o ? o->struct_size : 0, sizeof(HdemOutlet));
  name = o->name ? g_strdup(o->name) : g_strdup_printf("outlet%u", sim->outflow.outlets->len);
  if (!valid_label(name))
    FAIL("outlet name '%s': use letters, digits, '_' and '-' (it names the outflow.<name>.* "
         "histories)",
         name);
  for (guint k = 0; k < sim->outflow.outlets->len; k++)
    if (strcmp(g_array_index(sim->outflow.outlets, HdemOutletState, k).name, name) == 0)
      FAIL("an outlet named '%s' exists already", name);
  HdemOutletState s = {0};
  s.type = o->type;
  if (o->type == HDEM_OUTLET_PLANE) {
    double n = hdem_norm3(o->normal);
    if (!hdem_finite3(o->point) || !(n > 0) || !isfinite(n))
      FAIL("outlet '%s': a plane needs a finite point and a non-zero normal", name);
    memcpy(s.point, o->point, sizeof s.point);
    for (int k = 0; k < 3; k++) s.normal[k] = o->normal[k] / n;
  } else if (o->type == HDEM_OUTLET_REGION) {
    const HdemRegion *R = &o->region;
    s.region = *R;
    s.region.struct_size = sizeof s.region;
    if (R->type == HDEM_REGION_BOX) {
      for (int k = 0; k < 3; k++)
        if (!(R->hi[k] > R->lo[k]) || !isfinite(R->lo[k]) || !isfinite(R->hi[k]))
          FAIL("outlet '%s': a box region needs finite corners with hi > lo on every axis", name);
    } else if (R->type == HDEM_REGION_CYLINDER) {
      double n = hdem_norm3(R->axis);
      if (!hdem_finite3(R->base) || !(n > 0) || !isfinite(n) || !(R->radius > 0) ||
          !(R->height > 0) || !isfinite(R->radius) || !isfinite(R->height))
        FAIL("outlet '%s': a cylinder region needs a finite base, a non-zero axis and a "
             "positive radius and height",
             name);
      for (int k = 0; k < 3; k++) s.region.axis[k] = R->axis[k] / n;
    } else {
      FAIL("outlet '%s': unknown region type %d (HDEM_REGION_BOX or HDEM_REGION_CYLINDER)", name,
           (int)R->type);
    }
  } else {
    FAIL("outlet '%s': unknown type %d (HDEM_OUTLET_PLANE or HDEM_OUTLET_REGION)", name,
         (int)o->type);
  }
#undef FAIL
  s.name = name;
  s.class_mass = g_array_new(FALSE, TRUE, sizeof(double));
  g_array_append_val(sim->outflow.outlets, s);
  return (gint32)sim->outflow.outlets->len - 1;
}

/* `outlets:` entries. */
typedef struct {
  const char *name;
  int type;         /* 0 plane, 1 region */
  double point[3];  /* plane (m) */
  double normal[3]; /* plane, out of the domain */
  const HdemNode *region;
} OutletSpec;

static const char *const outlet_types[] = {"plane", "region", NULL};
#define O(f) offsetof(OutletSpec, f)
#define OUTLET_COMMON                                                                              \
  {"name",                                                                                         \
   HDEM_PARAM_STRING,                                                                              \
   O(name),                                                                                        \
   NULL,                                                                                           \
   HDEM_OPTIONAL,                                                                                  \
   0,                                                                                              \
   0,                                                                                              \
   0,                                                                                              \
   "names the outflow.<name>.* histories (default outlet<index>)"},                                \
  {                                                                                                \
    "type", HDEM_PARAM_CHOICE, O(type), NULL, NULL, 0, 0, 0, "plane or region", outlet_types       \
  }
static const HdemParam plane_table[] = {
    OUTLET_COMMON,
    {"point", HDEM_PARAM_VEC3, O(point), "m", NULL, 0, 0, 0, "a point of the plane"},
    {"normal", HDEM_PARAM_VEC3, O(normal), "1", NULL, 0, 0, 0,
     "normal pointing out of the domain: a piece leaves when beyond the plane"},
    {NULL}};
static const HdemParam region_table[] = {
    OUTLET_COMMON,
    {"region", HDEM_PARAM_NODE, O(region), NULL, NULL, 0, 0, 0,
     "the inside of the domain: {type: box, lo, hi} or {type: cylinder, base, axis, radius, "
     "height}; a piece leaves when outside it"},
    {NULL}};
#undef O

/* A region as the scene's random fills write it. */

static gboolean
outlet_entry(HdemSim *sim, const HdemNode *item, GError **error)
{
  static const HdemParam *const tables[] = {plane_table, region_table};
  if (item->kind != HDEM_NODE_MAP) {
    hdem_node_set_error(error, item, "expected an outlet: {name, type: plane | region, ...}");
    return FALSE;
  }
  OutletSpec s = {0};
  if (!hdem_param_choose(item, &plane_table[1], &s.type, NULL,
                         "missing required key 'type' (one of: plane, region)", error))
    return FALSE;
  const HdemParam *table = tables[s.type];
  if (!hdem_params_read(item, table, &s, NULL, error)) return FALSE;
  HdemOutlet o = {sizeof o};
  o.name = s.name;
  gboolean ok = TRUE;
  if (s.type == 0) {
    o.type = HDEM_OUTLET_PLANE;
    memcpy(o.point, s.point, sizeof o.point);
    memcpy(o.normal, s.normal, sizeof o.normal);
  } else {
    o.type = HDEM_OUTLET_REGION;
    ok = hdem_region_from_node(s.region, &o.region, error);
  }
  GError *e = NULL;
  if (ok && hdem_outlet_add(sim, &o, &e) < 0) {
    hdem_node_set_error(error, item, "%s", e->message);
    g_error_free(e);
    ok = FALSE;
  }
  hdem_params_clear(table, &s);
  return ok;
}

gboolean
hdem_outlets_from_node(HdemSim *sim, const HdemNode *seq, GError **error)
{
  if (!seq || seq->kind == HDEM_NODE_NULL) return TRUE;
  if (seq->kind != HDEM_NODE_SEQ) {
    hdem_node_set_error(error, seq, "expected a list of outlets: [{name, type, ...}]");
    return FALSE;
  }
  for (guint k = 0; k < seq->items->len; k++)
    if (!outlet_entry(sim, g_ptr_array_index(seq->items, k), error)) return FALSE;
  return TRUE;
}

/* ---------------- quantities and results ---------------- */

/* Over MPI ranks (domain.h) the masses, counts and energy below are summed
 * over the ranks, each of which records the pieces that leave from it. */
double
hdem_domain_mass(const HdemSim *sim)
{
  const HdemBalls *B = &sim->balls;
  const HdemClumps *C = &sim->clumps;
  double m = 0.0;
  for (gint64 i = 0; i < B->n; i++)
    if (B->clump[i] < 0 && !B->doomed[i]) m += B->mass[i];
  for (gint64 c = 0; c < C->n; c++)
    if (!C->released[c]) m += C->mass[c];
  return hdem_domain_sum(sim, m);
}

double
hdem_outflow_energy(const HdemSim *sim)
{
  return hdem_domain_sum(sim, sim->energy.outflow);
}

gint64
hdem_outflow_count(const HdemSim *sim, gint32 outlet)
{
  gint64 n = 0;
  for (guint k = 0; k < sim->outflow.outlets->len; k++)
    if (outlet < 0 || (guint)outlet == k)
      n += g_array_index(sim->outflow.outlets, HdemOutletState, k).count;
  return (gint64)hdem_domain_sum(sim, (double)n);
}

static double
outlet_class_mass(const HdemOutletState *o, gint32 pclass)
{
  return pclass >= 0 && (guint)pclass < o->class_mass->len
             ? g_array_index(o->class_mass, double, pclass)
             : 0.0;
}

double
hdem_outflow_mass(const HdemSim *sim, gint32 outlet, gint32 pclass)
{
  double m = 0.0;
  for (guint k = 0; k < sim->outflow.outlets->len; k++) {
    if (outlet >= 0 && (guint)outlet != k) continue;
    const HdemOutletState *o = &g_array_index(sim->outflow.outlets, HdemOutletState, k);
    m += pclass < 0 ? o->mass : outlet_class_mass(o, pclass);
  }
  return hdem_domain_sum(sim, m);
}

typedef enum { OQ_MASS, OQ_COUNT, OQ_CLASS_MASS, OQ_DOMAIN, OQ_ENERGY } OutflowTag;

typedef struct {
  OutflowTag tag;
  gint32 outlet, pclass;
} OutflowQuantity;

static int
outflow_fn(void *data, HdemSim *sim, int64_t select, double *out)
{
  (void)select;
  const OutflowQuantity *q = data;
  switch (q->tag) {
    case OQ_MASS:
      *out = hdem_outflow_mass(sim, q->outlet, -1);
      break;
    case OQ_COUNT:
      *out = (double)hdem_outflow_count(sim, q->outlet);
      break;
    case OQ_CLASS_MASS:
      *out = hdem_outflow_mass(sim, q->outlet, q->pclass);
      break;
    case OQ_DOMAIN:
      *out = hdem_domain_mass(sim);
      break;
    case OQ_ENERGY:
      *out = hdem_outflow_energy(sim);
      break;
  }
  return HDEM_OK;
}

static void
publish(HdemSim *sim, const char *name, const char *unit, guint32 flags, OutflowTag tag,
        gint32 outlet, gint32 pclass)
{
  if (hdem_quantity_find(&sim->measures, name)) return; /* a machine published it already */
  OutflowQuantity *q = g_new(OutflowQuantity, 1);
  q->tag = tag, q->outlet = outlet, q->pclass = pclass;
  g_ptr_array_add(sim->owned, q); /* freed with the sim */
  hdem_quantity_add(sim, name, unit, 1, flags, outflow_fn, q);
}

void
hdem_outflow_publish(HdemSim *sim)
{
  guint32 rec = sim->outflow.outlets->len ? HDEM_QUANTITY_RECORD : 0;
  publish(sim, "domain.mass", "kg", rec, OQ_DOMAIN, -1, -1);
  publish(sim, "energy.outflow", "J", 0, OQ_ENERGY, -1, -1);
  for (guint k = 0; k < sim->outflow.outlets->len; k++) {
    const char *name = g_array_index(sim->outflow.outlets, HdemOutletState, k).name;
    char *q = g_strdup_printf("outflow.%s.mass", name);
    publish(sim, q, "kg", rec, OQ_MASS, (gint32)k, -1);
    g_free(q);
    q = g_strdup_printf("outflow.%s.count", name);
    publish(sim, q, "1", rec, OQ_COUNT, (gint32)k, -1);
    g_free(q);
    for (guint c = 0; c < sim->classes->len; c++) {
      q = g_strdup_printf("outflow.%s.class.%s.mass", name,
                          (const char *)g_ptr_array_index(sim->classes, c));
      publish(sim, q, "kg", rec, OQ_CLASS_MASS, (gint32)k, (gint32)c);
      g_free(q);
    }
  }
}

void
hdem_outflow_summarize(HdemSim *sim)
{
  if (sim->outflow.outlets->len == 0) return;
  for (guint k = 0; k < sim->outflow.outlets->len; k++) {
    const HdemOutletState *o = &g_array_index(sim->outflow.outlets, HdemOutletState, k);
    char *r = g_strdup_printf("outflow.%s.mass", o->name);
    sim->host->result(sim, r, "kg", hdem_outflow_mass(sim, (gint32)k, -1));
    g_free(r);
    r = g_strdup_printf("outflow.%s.count", o->name);
    sim->host->result(sim, r, "1", (double)hdem_outflow_count(sim, (gint32)k));
    g_free(r);
    for (guint c = 0; c < sim->classes->len; c++) {
      r = g_strdup_printf("outflow.%s.class.%s.mass", o->name,
                          (const char *)g_ptr_array_index(sim->classes, c));
      sim->host->result(sim, r, "kg", hdem_outflow_mass(sim, (gint32)k, (gint32)c));
      g_free(r);
    }
  }
  gint64 across = (gint64)hdem_domain_sum(sim, (double)sim->outflow.across);
  if (across > 0)
    hdem_sim_warn(sim,
                  "%" G_GINT64_FORMAT " times a bonded piece reached an outlet while its balls "
                  "were on two MPI ranks: it stayed in until it was on one (domain.h)",
                  across);
  sim->host->result(sim, "domain.mass", "kg", hdem_domain_mass(sim));
}

/* ---------------- leaving ---------------- */

/* The first outlet that position x is beyond, or -1. */
static gint32
beyond(const HdemSim *sim, const double x[3])
{
  for (guint k = 0; k < sim->outflow.outlets->len; k++) {
    const HdemOutletState *o = &g_array_index(sim->outflow.outlets, HdemOutletState, k);
    if (o->type == HDEM_OUTLET_PLANE) {
      double s = 0.0;
      for (int a = 0; a < 3; a++) s += (x[a] - o->point[a]) * o->normal[a];
      if (s > 0) return (gint32)k;
      continue;
    }
    const HdemRegion *R = &o->region;
    if (R->type == HDEM_REGION_BOX) {
      for (int a = 0; a < 3; a++)
        if (x[a] < R->lo[a] || x[a] > R->hi[a]) return (gint32)k;
      continue;
    }
    double d[3], z = 0.0, rho2 = 0.0;
    for (int a = 0; a < 3; a++) d[a] = x[a] - R->base[a], z += d[a] * R->axis[a];
    for (int a = 0; a < 3; a++) {
      double p = d[a] - z * R->axis[a];
      rho2 += p * p;
    }
    if (z < 0 || z > R->height || rho2 > R->radius * R->radius) return (gint32)k;
  }
  return -1;
}

/* |xi - xj| + ri + rj: the extent of two balls along the line through them. */
static inline double
span(const HdemBalls *B, gint64 i, gint64 j)
{
  double d[3] = {B->x[i][0] - B->x[j][0], B->x[i][1] - B->x[j][1], B->x[i][2] - B->x[j][2]};
  return hdem_norm3(d) + B->radius[i] + B->radius[j];
}

/* The longest dimension of a piece: the largest span over its ball pairs
 * (a ball alone: its diameter). Exact up to EXACT_LENGTH_BALLS balls; for
 * larger pieces, farthest-ball sweeps (from a ball to the one farthest from
 * it, and on while the span grows), which never exceed the exact value and
 * reach it for fibres, rods and other elongated pieces. */
static double
piece_length(const HdemBalls *B, const gint64 *ball, guint n)
{
  double L = 0.0;
  if (n <= EXACT_LENGTH_BALLS) {
    for (guint a = 0; a < n; a++)
      for (guint b = a; b < n; b++) L = MAX(L, span(B, ball[a], ball[b]));
    return L;
  }
  gint64 from = ball[0];
  for (int sweep = 0; sweep < 8; sweep++) {
    gint64 far = from;
    double best = 0.0;
    for (guint a = 0; a < n; a++) {
      double s = span(B, from, ball[a]);
      if (s > best) best = s, far = ball[a];
    }
    if (best <= L) break;
    L = best;
    from = far;
  }
  return L;
}

/* Grows a per-ball scratch stamp array to the ball count; a new stamp. */
static void
mark_begin(HdemSim *sim)
{
  gint64 n = hdem_sim_store_len(sim);
  if (sim->outflow.mark_cap < n) {
    gint64 cap = MAX(n, 2 * sim->outflow.mark_cap);
    sim->outflow.mark = g_renew(guint32, sim->outflow.mark, cap);
    memset(sim->outflow.mark + sim->outflow.mark_cap, 0,
           sizeof(guint32) * (gsize)(cap - sim->outflow.mark_cap));
    sim->outflow.mark_cap = cap;
  }
  if (++sim->outflow.stamp == 0) { /* wrapped: forget every old stamp */
    memset(sim->outflow.mark, 0, sizeof(guint32) * (gsize)sim->outflow.mark_cap);
    sim->outflow.stamp = 1;
  }
}

typedef struct {
  GArray *balls;   /* gint64: ball indices of the piece */
  GArray *clumps;  /* gint64: clumps of the piece */
  GArray *stack;   /* gint64: balls still to expand */
  gboolean across; /* a bond leads to another rank's ball (a ghost, domain.h) */
} Piece;

static void
visit(HdemSim *sim, Piece *p, gint64 i)
{
  if (i >= sim->ghosts_from) { /* not this rank's: the piece cannot be judged here */
    p->across = TRUE;
    return;
  }
  if (sim->outflow.mark[i] == sim->outflow.stamp || sim->balls.doomed[i]) return;
  sim->outflow.mark[i] = sim->outflow.stamp;
  g_array_append_val(p->stack, i);
}

/* Every ball connected to `seed` by intact bonds and clump membership. */
static void
trace(HdemSim *sim, Piece *p, gint64 seed)
{
  HdemBalls *B = &sim->balls;
  HdemBonds *Bd = &sim->bonds;
  HdemClumps *C = &sim->clumps;
  g_array_set_size(p->balls, 0);
  g_array_set_size(p->clumps, 0);
  g_array_set_size(p->stack, 0);
  p->across = FALSE;
  visit(sim, p, seed);
  while (p->stack->len) {
    gint64 i = g_array_index(p->stack, gint64, p->stack->len - 1);
    g_array_set_size(p->stack, p->stack->len - 1);
    g_array_append_val(p->balls, i);
    gint64 c = B->clump[i];
    if (c >= 0) {
      gboolean seen = FALSE;
      for (guint k = 0; k < p->clumps->len && !seen; k++)
        seen = g_array_index(p->clumps, gint64, k) == c;
      if (!seen) {
        g_array_append_val(p->clumps, c);
        for (gint64 m = C->start[c]; m < C->start[c + 1]; m++) {
          gint64 j = hdem_balls_index(B, g_array_index(C->member, int64_t, m));
          if (j >= 0) visit(sim, p, j);
        }
      }
    }
    for (gint64 r = Bd->start[i]; r < Bd->start[i + 1]; r++) {
      gint64 ref = Bd->ref[r], k = ref / 2;
      visit(sim, p, (ref & 1) ? Bd->i[k] : Bd->j[k]);
    }
  }
}

/* Records the piece if its centre of mass is beyond an outlet, and marks
 * it for removal. */
static void
leave_if_out(HdemSim *sim, Piece *p)
{
  HdemBalls *B = &sim->balls;
  HdemClumps *C = &sim->clumps;
  const gint64 *ball = (const gint64 *)p->balls->data;
  const gint64 *clump = (const gint64 *)p->clumps->data;
  guint n = p->balls->len, nc = p->clumps->len;
  double mass = 0.0, mx[3] = {0, 0, 0}, mv[3] = {0, 0, 0};
  if (p->across) {
    sim->outflow.across++;
    return;
  }
  for (guint a = 0; a < n; a++) {
    gint64 i = ball[a];
    if (B->clump[i] >= 0) continue; /* counted with its clump */
    mass += B->mass[i];
    for (int k = 0; k < 3; k++) mx[k] += B->mass[i] * B->x[i][k], mv[k] += B->mass[i] * B->v[i][k];
  }
  for (guint a = 0; a < nc; a++) {
    gint64 c = clump[a];
    mass += C->mass[c];
    for (int k = 0; k < 3; k++) mx[k] += C->mass[c] * C->x[c][k], mv[k] += C->mass[c] * C->v[c][k];
  }
  if (!(mass > 0)) return;
  HdemOutflowRecord r = {sizeof r};
  for (int k = 0; k < 3; k++) r.position[k] = mx[k] / mass, r.velocity[k] = mv[k] / mass;
  gint32 outlet = beyond(sim, r.position);
  if (outlet < 0) return;

  r.time = sim->run.time;
  r.mass = mass;
  r.balls = n;
  r.length = piece_length(B, ball, n);
  r.outlet = outlet;
  r.material = B->material[ball[0]];
  r.particle_class = B->pclass[ball[0]];
  r.cluster = B->cluster[ball[0]];
  r.id = B->id[ball[0]];
  gboolean in_clump = TRUE;
  for (guint a = 0; a < n; a++) {
    gint64 i = ball[a];
    if (B->material[i] != r.material) r.material = -1;
    if (B->pclass[i] != r.particle_class) r.particle_class = -1;
    if (B->cluster[i] != r.cluster) r.cluster = -1;
    r.id = MIN(r.id, B->id[i]);
    in_clump &= B->clump[i] >= 0;
  }
  r.kind = nc == 1 && in_clump ? HDEM_PIECE_CLUMP
           : n == 1 && nc == 0 ? HDEM_PIECE_BALL
                               : HDEM_PIECE_CLUSTER;
  g_array_append_val(sim->outflow.records, r);

  /* per-class mass: each ball's own, a clump's rigid-body mass shared among
   * its members in proportion to theirs */
  HdemOutletState *o = &g_array_index(sim->outflow.outlets, HdemOutletState, outlet);
  o->mass += mass;
  o->count++;
  double *member_sum = g_new0(double, MAX(nc, 1));
  for (guint a = 0; a < n; a++)
    for (guint b = 0; b < nc && B->clump[ball[a]] >= 0; b++)
      if (clump[b] == B->clump[ball[a]]) member_sum[b] += B->mass[ball[a]];
  const double *g = sim->solver.gravity;
  double energy = 0.0;
  for (guint a = 0; a < n; a++) {
    gint64 i = ball[a], c = B->clump[i];
    double m = B->mass[i];
    if (c >= 0) {
      for (guint b = 0; b < nc; b++)
        if (clump[b] == c) m = C->mass[c] * B->mass[i] / member_sum[b];
    } else {
      const double *v = B->v[i], *w = B->w[i];
      energy += 0.5 * (B->mass[i] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
                       B->inertia[i] * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2])) -
                B->mass[i] * (g[0] * B->x[i][0] + g[1] * B->x[i][1] + g[2] * B->x[i][2]);
    }
    gint32 pc = B->pclass[i];
    if (pc >= 0) {
      if ((guint)pc >= o->class_mass->len) g_array_set_size(o->class_mass, (guint)pc + 1);
      g_array_index(o->class_mass, double, pc) += m;
    }
    hdem_balls_doom(B, i);
  }
  for (guint a = 0; a < nc; a++) {
    gint64 c = clump[a];
    const double *v = C->v[c], *w = C->w[c], *L = C->L[c], *x = C->x[c];
    energy += 0.5 * (C->mass[c] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + w[0] * L[0] +
                     w[1] * L[1] + w[2] * L[2]) -
              C->mass[c] * (g[0] * x[0] + g[1] * x[1] + g[2] * x[2]);
    hdem_clumps_remove(C, c, B);
  }
  g_free(member_sum);
  sim->energy.outflow += energy;
}

gboolean
hdem_outflow_step(HdemSim *sim, GError **error)
{
  (void)error;
  if (sim->outflow.outlets->len == 0) return TRUE;
  HdemBalls *B = &sim->balls;
  HdemClumps *C = &sim->clumps;
  /* the quick pass: free balls (and bonded ones) by their centres, clumps by theirs */
  GArray *seeds = NULL;
  for (gint64 i = 0; i < B->n; i++) {
    if (B->clump[i] >= 0 || B->doomed[i] || beyond(sim, B->x[i]) < 0) continue;
    if (!seeds) seeds = g_array_new(FALSE, FALSE, sizeof(gint64));
    g_array_append_val(seeds, i);
  }
  for (gint64 c = 0; c < C->n; c++) {
    if (C->released[c] || beyond(sim, C->x[c]) < 0) continue;
    for (gint64 m = C->start[c]; m < C->start[c + 1]; m++) {
      gint64 i = hdem_balls_index(B, g_array_index(C->member, int64_t, m));
      if (i < 0 || B->doomed[i]) continue;
      if (!seeds) seeds = g_array_new(FALSE, FALSE, sizeof(gint64));
      g_array_append_val(seeds, i);
      break;
    }
  }
  if (!seeds) return TRUE;
  /* trace the pieces of those balls only */
  mark_begin(sim);
  hdem_bonds_index(&sim->bonds, hdem_sim_store_len(sim));
  Piece p = {g_array_new(FALSE, FALSE, sizeof(gint64)), g_array_new(FALSE, FALSE, sizeof(gint64)),
             g_array_new(FALSE, FALSE, sizeof(gint64))};
  for (guint s = 0; s < seeds->len; s++) {
    gint64 i = g_array_index(seeds, gint64, s);
    if (sim->outflow.mark[i] == sim->outflow.stamp || B->doomed[i]) continue;
    trace(sim, &p, i);
    leave_if_out(sim, &p);
  }
  g_array_free(p.balls, TRUE);
  g_array_free(p.clumps, TRUE);
  g_array_free(p.stack, TRUE);
  g_array_free(seeds, TRUE);
  return TRUE;
}

/* For the config reference (schema.h). */
const HdemSchemaSection *
hdem_outlets_schema(void)
{
  static const HdemSchemaSection list[] = {
      {"outlets[i] (type: plane)",
       "A piece (free ball, clump, bonded cluster) whose centre of mass crosses an outlet is "
       "recorded in `/outflow/records` and removed; histories `outflow.<name>.mass`, "
       "`.count`, `.class.<label>.mass`.",
       plane_table},
      {"outlets[i] (type: region)", NULL, region_table},
      {NULL}};
  return list;
}
