/* sampler.c — histories and snapshots. */
#include "io/sampler.h"

#include <math.h>
#include <string.h>

#include "config/schema.h"
#include "engine/messages.h"
#include "plugin/crash.h"

static HdemHistory *
series_new(HdemMeasures *m, const char *name, const HdemQuantity *q, gint64 select, int component)
{
  HdemHistory *h = g_new0(HdemHistory, 1);
  h->name = g_strdup(name);
  h->unit = g_strdup(q->unit);
  h->q = q;
  h->select = select;
  h->component = component;
  h->t = g_array_new(FALSE, FALSE, sizeof(double));
  h->v = g_array_new(FALSE, FALSE, sizeof(double));
  h->h5 = -1;
  h->min = HUGE_VAL;
  h->max = -HUGE_VAL;
  h->last = NAN;
  g_ptr_array_add(m->histories, h);
  return h;
}

static gboolean
name_taken(const HdemMeasures *m, const char *name)
{
  for (guint i = 0; i < m->histories->len; i++)
    if (strcmp(((HdemHistory *)g_ptr_array_index(m->histories, i))->name, name) == 0) return TRUE;
  return FALSE;
}

/* One quantity (scalar or vector) as one or three series. */
static gboolean
add_series(HdemSim *sim, const char *name, const HdemQuantity *q, gint64 select, int component,
           const HdemNode *where, GError **error)
{
  static const char *const axes[] = {"x", "y", "z"};
  for (int c = 0; c < 3; c++) {
    if (q->dims == 1 || component >= 0) {
      if (c > 0) break;
    }
    char *series =
        (q->dims == 3 && component < 0) ? g_strdup_printf("%s.%s", name, axes[c]) : g_strdup(name);
    if (name_taken(&sim->measures, series)) {
      if (where)
        hdem_node_set_error(error, where, "a history named '%s' exists already", series);
      else
        g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                    "a history named '%s' exists already", series);
      g_free(series);
      return FALSE;
    }
    series_new(&sim->measures, series, q, select,
               q->dims == 1 ? 0 : (component >= 0 ? component : c));
    g_free(series);
  }
  return TRUE;
}

typedef struct {
  const char *name;
  const char *quantity;
  int64_t id;
  const char *wall;
  int component;
} Entry;

static const char *const components[] = {"x", "y", "z", NULL};
static const HdemParam entry_table[] = {
    {"name", HDEM_PARAM_STRING, offsetof(Entry, name), NULL, NULL, 0, 0, 0,
     "name of the series in results.h5 (/histories/<name>)"},
    {"quantity", HDEM_PARAM_STRING, offsetof(Entry, quantity), NULL, NULL, 0, 0, 0,
     "quantity to sample (energy.kinetic, ball.velocity, wall.force, ...)"},
    {"id", HDEM_PARAM_INT, offsetof(Entry, id), NULL, HDEM_OPTIONAL, 0, 9.2e18, 0,
     "ball id for ball.* quantities"},
    {"wall", HDEM_PARAM_STRING, offsetof(Entry, wall), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "wall name for wall.* quantities"},
    {"component", HDEM_PARAM_CHOICE, offsetof(Entry, component), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "one component of a vector; without it a vector gives <name>.x/.y/.z", components},
    {NULL}};

static gboolean
add_entry(HdemSim *sim, const HdemNode *item, GError **error)
{
  Entry e = {0};
  if (!hdem_params_read(item, entry_table, &e, NULL, error)) return FALSE;
  gboolean ok = TRUE;
  const HdemQuantity *q = hdem_quantity_find(&sim->measures, e.quantity);
  const HdemNode *qnode = hdem_node_lookup(item, "quantity");
  if (!q) {
    const char **names = g_new(const char *, sim->measures.quantities->len);
    for (guint k = 0; k < sim->measures.quantities->len; k++)
      names[k] = ((HdemQuantity *)g_ptr_array_index(sim->measures.quantities, k))->name;
    const char *close = hdem_did_you_mean(e.quantity, names, sim->measures.quantities->len);
    GString *known = g_string_new(NULL);
    for (guint k = 0; k < sim->measures.quantities->len; k++)
      g_string_append_printf(known, "%s%s", k ? ", " : "", names[k]);
    if (close)
      hdem_node_set_error(error, qnode, "unknown quantity '%s': did you mean '%s'?", e.quantity,
                          close);
    else
      hdem_node_set_error(error, qnode, "unknown quantity '%s' (known: %s)", e.quantity,
                          known->str);
    g_string_free(known, TRUE);
    g_free(names);
    ok = FALSE;
  }
  gint64 select = -1;
  if (ok && (q->flags & HDEM_QUANTITY_BY_BALL)) {
    if (e.id == INT64_MIN) {
      hdem_node_set_error(error, item, "%s needs `id:` (the ball's id)", e.quantity);
      ok = FALSE;
    } else if (hdem_sim_ball_index(sim, e.id) < 0) {
      hdem_node_set_error(error, hdem_node_lookup(item, "id"),
                          "no ball with id %" G_GINT64_FORMAT " (ids run 0..%" G_GINT64_FORMAT ")",
                          (gint64)e.id, sim->balls.next_id - 1);
      ok = FALSE;
    }
    select = e.id;
  } else if (ok && (q->flags & HDEM_QUANTITY_BY_WALL)) {
    if (!e.wall) {
      hdem_node_set_error(error, item, "%s needs `wall:` (the wall's name)", e.quantity);
      ok = FALSE;
    } else if ((select = hdem_walls_find(&sim->walls, e.wall)) < 0) {
      hdem_node_set_error(error, hdem_node_lookup(item, "wall"), "no wall named '%s'", e.wall);
      ok = FALSE;
    }
  } else if (ok && (e.id != INT64_MIN || e.wall)) {
    hdem_node_set_error(error, item, "%s takes neither id: nor wall:", e.quantity);
    ok = FALSE;
  }
  if (ok && q->dims == 1 && e.component >= 0) {
    hdem_node_set_error(error, hdem_node_lookup(item, "component"), "%s is a scalar", e.quantity);
    ok = FALSE;
  }
  ok = ok && add_series(sim, e.name, q, select, e.component, item, error);
  hdem_params_clear(entry_table, &e);
  return ok;
}

gboolean
hdem_histories_setup(HdemSim *sim, const HdemNode *list, GError **error)
{
  for (guint k = 0; k < sim->measures.quantities->len; k++) {
    const HdemQuantity *q = g_ptr_array_index(sim->measures.quantities, k);
    if ((q->flags & HDEM_QUANTITY_RECORD) && !add_series(sim, q->name, q, -1, -1, NULL, error))
      return FALSE;
  }
  if (!list || list->kind == HDEM_NODE_NULL) return TRUE;
  if (list->kind != HDEM_NODE_SEQ) {
    hdem_node_set_error(error, list, "expected a list of {name, quantity, ...}");
    return FALSE;
  }
  for (guint k = 0; k < list->items->len; k++)
    if (!add_entry(sim, g_ptr_array_index(list->items, k), error)) return FALSE;
  return TRUE;
}

gboolean
hdem_histories_sample(HdemSim *sim, GError **error)
{
  hdem_escape_check(sim); /* summary.json warns about balls that left the domain */
  const HdemQuantity *cached = NULL;
  gint64 cached_select = -2;
  double value[3] = {0, 0, 0};
  for (guint k = 0; k < sim->measures.histories->len; k++) {
    HdemHistory *h = g_ptr_array_index(sim->measures.histories, k);
    /* the three series of one vector share one evaluation */
    if (h->q != cached || h->select != cached_select) {
      HdemCrashFrame saved = hdem_crash_enter(h->q->plugin, "quantity");
      int rc = h->q->fn(h->q->data, sim, h->select, value);
      hdem_crash_leave(saved);
      if (rc != HDEM_OK) {
        GError *e = hdem_sim_take_error(sim, "quantity");
        hdem_propagate_prefixed(error, e, "quantity %s: ", h->q->name);
        return FALSE;
      }
      cached = h->q;
      cached_select = h->select;
    }
    double v = value[h->component];
    g_array_append_val(h->t, sim->run.time);
    g_array_append_val(h->v, v);
    h->last = v;
    if (v < h->min) h->min = v;
    if (v > h->max) h->max = v;
  }
  return TRUE;
}

gboolean
hdem_histories_flush(HdemMeasures *m, HdemResults *res, GError **error)
{
  if (!res) return TRUE; /* a rank that does not write (domain.h) */
  for (guint k = 0; k < m->histories->len; k++) {
    HdemHistory *h = g_ptr_array_index(m->histories, k);
    if (h->h5 < 0 && (h->h5 = hdem_results_history_add(res, h->name, h->unit, error)) < 0)
      return FALSE;
    guint n = h->t->len - h->flushed;
    if (n == 0) continue;
    if (!hdem_results_history_append(res, h->h5, &g_array_index(h->t, double, h->flushed),
                                     &g_array_index(h->v, double, h->flushed), n, error))
      return FALSE;
    h->flushed = h->t->len;
  }
  return hdem_results_flush(res, error);
}

static gboolean walls_write(HdemSim *sim, HdemResults *res, int index, GError **error);

gboolean
hdem_snapshot_write(HdemSim *sim, HdemResults *res, int index, GError **error)
{
  const HdemBalls *B = &sim->balls;
  gint64 *frag = g_new(gint64, MAX(B->n, 1));
  hdem_bonds_fragments(&sim->bonds, B->n, B->cluster, frag);
  HdemSnapshotData d = {(gsize)B->n,
                        B->id,
                        (const double(*)[3])B->x,
                        (const double(*)[3])B->v,
                        (const double(*)[3])B->w,
                        B->radius,
                        B->material,
                        B->cluster,
                        (const int64_t *)frag};
  gboolean written = hdem_results_snapshot(res, index, sim->run.time, &d, error);
  g_free(frag);
  if (!written || !walls_write(sim, res, index, error)) return FALSE;
  if (sim->bonds.installed == 0) return TRUE;
  /* every bond installed so far: intact (0) or broken in mode k */
  const HdemBonds *Bd = &sim->bonds;
  gsize n = (gsize)Bd->n + Bd->breaks->len;
  int64_t *bi = g_new(int64_t, MAX(n, 1)), *bj = g_new(int64_t, MAX(n, 1));
  int32_t *state = g_new(int32_t, MAX(n, 1));
  for (gint64 k = 0; k < Bd->n; k++) {
    bi[k] = B->id[Bd->i[k]];
    bj[k] = B->id[Bd->j[k]];
    state[k] = 0;
  }
  for (guint k = 0; k < Bd->breaks->len; k++) {
    const HdemBondBreak *br = &g_array_index(Bd->breaks, HdemBondBreak, k);
    bi[Bd->n + k] = br->id_i;
    bj[Bd->n + k] = br->id_j;
    state[Bd->n + k] = br->mode;
  }
  HdemBondData bd = {n, bi, bj, state};
  gboolean ok = hdem_results_bonds(res, index, sim->run.time, &bd, error);
  g_free(bi), g_free(bj), g_free(state);
  return ok;
}

gboolean
hdem_breakage_write(HdemSim *sim, HdemResults *res, GError **error)
{
  const HdemBonds *Bd = &sim->bonds;
  gboolean ok = TRUE;
  if (Bd->breaks->len > 0) {
    /* /bonds/breaks: time, ball ids, type, mode and the bond's history at failure */
    guint n = Bd->breaks->len, nh = Bd->n_hist;
    gsize n_cols = 5 + nh;
    double **cols = g_new(double *, n_cols);
    const char **names = g_new(const char *, n_cols), **units = g_new0(const char *, n_cols);
    for (gsize c = 0; c < n_cols; c++) cols[c] = g_new(double, n);
    names[0] = "time", names[1] = "i", names[2] = "j", names[3] = "type", names[4] = "mode";
    units[0] = "s"; /* ids and indices (into the bond types and break modes) have none */
    const HdemModel *first = NULL;
    for (guint m = sim->n_contact_models; m < sim->models->len && !first; m++)
      first = g_ptr_array_index(sim->models, m);
    for (guint f = 0; f < nh; f++) {
      gboolean known = first && f < first->cls->n_history;
      names[5 + f] = known ? first->cls->history[f].name : "h";
      units[5 + f] = known ? first->cls->history[f].unit : NULL;
    }
    for (guint k = 0; k < n; k++) {
      const HdemBondBreak *br = &g_array_index(Bd->breaks, HdemBondBreak, k);
      cols[0][k] = br->time, cols[1][k] = (double)br->id_i, cols[2][k] = (double)br->id_j;
      cols[3][k] = br->type, cols[4][k] = br->mode;
      for (guint f = 0; f < nh; f++)
        cols[5 + f][k] = g_array_index(Bd->break_hist, double, (gsize)k *nh + f);
    }
    ok = hdem_results_table(res, "/bonds/breaks", n, n_cols, names, units,
                            (const double *const *)cols, error);
    for (gsize c = 0; c < n_cols; c++) g_free(cols[c]);
    g_free(cols);
    g_free(names);
    g_free(units);
  }
  if (ok && sim->bonds.installed > 0) {
    /* /fragments: balls per piece (connected over intact bonds) at the end */
    gint64 nb = sim->balls.n, *frag = g_new(gint64, MAX(nb, 1));
    gint64 nf = hdem_bonds_fragments(&sim->bonds, nb, sim->balls.cluster, frag);
    double *size = g_new0(double, MAX(nf, 1)), *mass = g_new0(double, MAX(nf, 1));
    for (gint64 i = 0; i < nb; i++)
      if (frag[i] >= 0) size[frag[i]] += 1, mass[frag[i]] += sim->balls.mass[i];
    const char *names[] = {"balls", "mass"}, *units[] = {"1", "kg"};
    const double *cols[] = {size, mass};
    ok = hdem_results_table(res, "/fragments", (gsize)nf, 2, names, units, cols, error);
    g_free(frag), g_free(size), g_free(mass);
  }
  return ok;
}

gboolean
hdem_walls_write(HdemSim *sim, HdemResults *res, GError **error)
{
  return walls_write(sim, res, -1, error);
}

gboolean
hdem_outflow_write(HdemSim *sim, HdemResults *res, GError **error)
{
  if (sim->outflow.outlets->len == 0) return TRUE;
  enum { N_COLS = 16 };
  static const char *const names[N_COLS] = {
      "time", "mass",   "balls",    "length",         "x",    "y",  "z",      "vx", "vy",
      "vz",   "outlet", "material", "particle_class", "kind", "id", "cluster"};
  /* indices into /outflow/outlets, materials, classes, the kind and the ids have none */
  static const char *const units[N_COLS] = {"s",   "kg",  "1",  "m",  "m",  "m",  "m",  "m/s",
                                            "m/s", "m/s", NULL, NULL, NULL, NULL, NULL, NULL};
  guint n = sim->outflow.records->len;
  double *cols[N_COLS];
  for (int c = 0; c < N_COLS; c++) cols[c] = g_new(double, MAX(n, 1));
  for (guint k = 0; k < n; k++) {
    const HdemOutflowRecord *r = &g_array_index(sim->outflow.records, HdemOutflowRecord, k);
    double row[N_COLS] = {r->time,           r->mass,        (double)r->balls, r->length,
                          r->position[0],    r->position[1], r->position[2],   r->velocity[0],
                          r->velocity[1],    r->velocity[2], r->outlet,        r->material,
                          r->particle_class, r->kind,        (double)r->id,    (double)r->cluster};
    for (int c = 0; c < N_COLS; c++) cols[c][k] = row[c];
  }
  gboolean ok = hdem_results_table(res, "/outflow/records", n, N_COLS, names, units,
                                   (const double *const *)cols, error);
  for (int c = 0; c < N_COLS; c++) g_free(cols[c]);
  const char **outlets = g_new(const char *, sim->outflow.outlets->len);
  for (guint k = 0; k < sim->outflow.outlets->len; k++)
    outlets[k] = g_array_index(sim->outflow.outlets, HdemOutletState, k).name;
  ok = ok &&
       hdem_results_strings(res, "/outflow", "outlets", sim->outflow.outlets->len, outlets, error);
  ok = ok && hdem_results_strings(res, "/outflow", "classes", sim->classes->len,
                                  (const char *const *)sim->classes->pdata, error);
  ok = ok && hdem_results_strings(res, "/outflow", "materials", sim->materials.n,
                                  (const char *const *)sim->materials.names, error);
  g_free(outlets);
  return ok;
}

/* Every body's primitives at the current pose: /walls/<name> (index < 0)
 * or /snapshots/<index>/walls/<name>. */
static gboolean
walls_write(HdemSim *sim, HdemResults *res, int index, GError **error)
{
  const HdemWalls *W = &sim->walls;
  for (guint b = 0; b < W->bodies->len; b++) {
    const HdemWall *body = hdem_walls_body(W, (gint32)b);
    guint n = body->n_prims;
    int32_t *type = g_new(int32_t, MAX(n, 1)), *side = g_new(int32_t, MAX(n, 1));
    double(*p)[3] = g_malloc_n(MAX(n, 1), sizeof(double[3])),
    (*nn)[3] = g_malloc_n(MAX(n, 1), sizeof(double[3]));
    double(*u)[3] = g_malloc_n(MAX(n, 1), sizeof(double[3])),
    (*q)[3] = g_malloc_n(MAX(n, 1), sizeof(double[3]));
    double *a = g_new(double, MAX(n, 1)), *bb = g_new(double, MAX(n, 1));
    for (guint k = 0; k < n; k++) {
      const HdemPrimitive *prim = &g_array_index(W->prims, HdemPrimitive, body->first_prim + k);
      type[k] = prim->type;
      side[k] = prim->side;
      memcpy(p[k], prim->p, sizeof p[k]);
      memcpy(nn[k], prim->n, sizeof nn[k]);
      memcpy(u[k], prim->u, sizeof u[k]);
      memcpy(q[k], prim->q, sizeof q[k]);
      a[k] = prim->a;
      bb[k] = prim->b;
    }
    HdemWallData d = {n,
                      type,
                      (const double(*)[3])p,
                      (const double(*)[3])nn,
                      (const double(*)[3])u,
                      (const double(*)[3])q,
                      a,
                      bb,
                      side};
    gboolean ok = index < 0 ? hdem_results_walls(res, body->name, &d, error)
                            : hdem_results_snapshot_walls(res, index, body->name, &d, error);
    g_free(type), g_free(side), g_free(p), g_free(nn), g_free(u), g_free(q), g_free(a), g_free(bb);
    if (!ok) return FALSE;
  }
  return TRUE;
}

/* For the config reference (schema.h). */
const HdemSchemaSection *
hdem_histories_schema(void)
{
  static const HdemSchemaSection list[] = {
      {"histories[i]",
       "Each entry records one quantity as `/histories/<name>` in results.h5, sampled every "
       "`output.history_every`. The quantities are listed below.",
       entry_table},
      {NULL}};
  return list;
}
