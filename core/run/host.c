/* host.c — HdemHost: everything a plugin may do, routed to the engine.
 * Plugins never see engine structs; this file is the only place that turns
 * ABI calls into them (so a distributed engine can later return local views
 * and global reductions here). */
#include "run/host.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "build/cluster.h"
#include "build/generate.h"
#include "build/screen.h"
#include "build/sizedist.h"
#include "build/wallspec.h"
#include "config/units.h"
#include "engine/domain.h"
#include "engine/messages.h"
#include "engine/region.h"
#include "io/checkpoint.h"
#include "io/import.h"
#include "parallel/ranks.h"
#include "run/sweep.h"

static int log_level = HDEM_LOG_WARNING;

void
hdem_host_set_log_level(int level)
{
  log_level = level;
}

/* ---------------- errors and messages ---------------- */

static void
set_sim_error(HdemSim *sim, GError *e)
{
  g_clear_error(&sim->run.error);
  sim->run.error = e;
}

static int
host_error(HdemSim *sim, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  char *msg = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  if (sim)
    set_sim_error(sim, g_error_new_literal(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID, msg));
  else if (hdem_registry_current())
    hdem_registry_set_init_error(hdem_registry_current(), msg);
  else
    g_printerr("hempdem: plugin error: %s\n", msg);
  g_free(msg);
  return HDEM_ERROR;
}

static void
host_log(HdemSim *sim, int level, const char *fmt, ...)
{
  (void)sim;
  if (level < log_level) return;
  va_list ap;
  va_start(ap, fmt);
  char *msg = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  g_printerr("hempdem: %s%s\n", level >= HDEM_LOG_WARNING ? "warning: " : "", msg);
  g_free(msg);
}

static void
host_warn(HdemSim *sim, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  char *msg = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  if (sim)
    hdem_sim_warn(sim, "%s", msg);
  else
    g_printerr("hempdem: warning: %s\n", msg);
  g_free(msg);
}

static void *
host_alloc(size_t size)
{
  return g_malloc0(size);
}

static void
host_free(void *p)
{
  g_free(p);
}

/* ---------------- nodes ---------------- */

static HdemNodeKind
node_kind(const HdemNode *n)
{
  return n ? n->kind : HDEM_NODE_NULL;
}

static size_t
node_len(const HdemNode *n)
{
  return n && n->items ? n->items->len : 0;
}

static const HdemNode *
node_item(const HdemNode *n, size_t i)
{
  return n && n->items && i < n->items->len ? g_ptr_array_index(n->items, i) : NULL;
}

static const char *
node_key(const HdemNode *n, size_t i)
{
  if (!n || n->kind != HDEM_NODE_MAP || i >= n->keys->len) return NULL;
  return ((const HdemNode *)g_ptr_array_index(n->keys, i))->text;
}

static const HdemNode *
node_get(const HdemNode *map, const char *key)
{
  HdemNode *v = hdem_node_lookup(map, key);
  if (v) v->used = TRUE;
  return v;
}

static const char *
node_text(const HdemNode *n)
{
  return n && n->kind == HDEM_NODE_SCALAR ? n->text : NULL;
}

static int
node_read(HdemSim *sim, const HdemNode *map, const HdemParam *table, void *out)
{
  HdemParamContext ctx = hdem_sim_param_context(sim);
  GError *e = NULL;
  if (!hdem_params_read(map, table, out, &ctx, &e)) {
    set_sim_error(sim, e);
    return HDEM_ERROR;
  }
  /* strings belong to the host for the run (HdemParam): freed with the sim */
  for (const HdemParam *p = table; p->name; p++)
    if (p->type == HDEM_PARAM_STRING || p->type == HDEM_PARAM_PATH) {
      char *str = *(char **)((char *)out + p->offset);
      if (str) g_ptr_array_add(sim->owned, str);
    } else if (p->type == HDEM_PARAM_NODE) { /* a default's own tree, not the config's */
      HdemNode *node = *(HdemNode **)((char *)out + p->offset);
      if (node && !node->parent && node != map && hdem_params_node_is_default(node))
        g_ptr_array_add(sim->owned_nodes, node);
    }
  return HDEM_OK;
}

static int
node_quantity(HdemSim *sim, const HdemNode *node, const char *unit, double *out)
{
  GError *e = NULL;
  if (node && node->kind == HDEM_NODE_SCALAR && hdem_quantity_parse(node->text, unit, out, &e))
    return HDEM_OK;
  GError *located = NULL;
  if (node)
    hdem_node_set_error(&located, node, "%s", e ? e->message : "expected a quantity");
  else
    located = g_error_new(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID, "missing quantity");
  g_clear_error(&e);
  set_sim_error(sim, located);
  return HDEM_ERROR;
}

static int
node_error(HdemSim *sim, const HdemNode *node, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  char *msg = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  GError *e = NULL;
  hdem_node_set_error(&e, node, "%s", msg);
  g_free(msg);
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

static int
error_at(HdemSim *sim, const HdemNode *node)
{
  if (!node) return HDEM_ERROR;
  GError *e = NULL;
  hdem_node_set_error(&e, node, "%s", sim->run.error ? sim->run.error->message : "failed");
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

/* ---------------- clock ---------------- */

static double
host_time(HdemSim *sim)
{
  return sim->run.time;
}

static double
host_timestep(HdemSim *sim)
{
  return sim->run.dt;
}

static int64_t
host_step(HdemSim *sim)
{
  return sim->run.step;
}

static double
host_duration(HdemSim *sim)
{
  return sim->run.duration;
}

static void
request_stop(HdemSim *sim, const char *reason)
{
  sim->run.stop_requested = TRUE;
  if (!sim->run.stop_reason) sim->run.stop_reason = g_strdup(reason ? reason : "machine");
}

/* ---------------- materials ---------------- */

static int32_t
material_count(HdemSim *sim)
{
  return (int32_t)sim->materials.n;
}

static int32_t
material_find(HdemSim *sim, const char *name)
{
  return hdem_materials_find(&sim->materials, name);
}

static const char *
material_name(HdemSim *sim, int32_t m)
{
  return m >= 0 && (gsize)m < sim->materials.n ? sim->materials.names[m] : NULL;
}

static int
material_get(HdemSim *sim, int32_t m, const char *key, double *value)
{
  return hdem_materials_get(&sim->materials, m, key, value) ? 1 : 0;
}

/* ---------------- balls ---------------- */

static int64_t
ball_add(HdemSim *sim, const HdemBallInit *init)
{
  GError *e = NULL;
  gint64 i = hdem_sim_add_ball(sim, init, &e);
  if (i < 0) set_sim_error(sim, e);
  return i;
}

static void
ball_view(HdemSim *sim, HdemBallView *view)
{
  HdemBalls *B = &sim->balls;
  HdemBallView v = {sizeof v};
  v.n = B->n;
  v.id = B->id;
  v.x = B->x;
  v.v = B->v;
  v.w = B->w;
  v.f = (const double(*)[3])B->f;
  v.t = (const double(*)[3])B->t;
  v.radius = B->radius;
  v.mass = B->mass;
  v.inertia = B->inertia;
  v.material = B->material;
  v.cluster = B->cluster;
  v.flags = B->flags;
  v.particle_class = B->pclass;
  size_t size = view->struct_size ? MIN(view->struct_size, sizeof v) : sizeof v;
  v.struct_size = size;
  memcpy(view, &v, size);
}

static int64_t
ball_index(HdemSim *sim, int64_t id)
{
  return hdem_sim_ball_index(sim, id);
}

static void
ball_set_radius(HdemSim *sim, int64_t i, double r)
{
  if (i >= 0 && i < sim->balls.n && r > 0 && isfinite(r)) hdem_sim_set_radius(sim, i, r);
}

static void
ball_remove(HdemSim *sim, int64_t i)
{
  HdemBalls *B = &sim->balls;
  if (i < 0 || i >= B->n || B->doomed[i]) return;
  B->doomed[i] = TRUE;
  B->n_doomed++;
}

static int
generate(HdemSim *sim, HdemGenerate *spec)
{
  GError *e = NULL;
  if (hdem_generate(sim, spec, &e)) return HDEM_OK;
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

/* ---------------- walls ---------------- */

static int32_t
wall_create(HdemSim *sim, const char *name, int32_t material, const double pivot[3])
{
  if (!name || hdem_walls_find(&sim->walls, name) >= 0) {
    host_error(sim, "wall_create: the wall name '%s' is %s", name ? name : "(null)",
               name ? "taken" : "missing");
    return -1;
  }
  if (material < 0 || (gsize)material >= sim->materials.n) {
    host_error(sim, "wall_create: wall '%s' needs a valid material", name);
    return -1;
  }
  hdem_models_use_material(sim, material, TRUE);
  static const double origin[3] = {0, 0, 0};
  return hdem_walls_create(&sim->walls, name, material, pivot ? pivot : origin);
}

static int
wall_add_primitive(HdemSim *sim, int32_t wall, const HdemPrimitive *prim)
{
  if (wall < 0 || (guint)wall >= sim->walls.bodies->len)
    return host_error(sim, "wall_add_primitive: no wall %d", wall);
  if (wall != (int32_t)sim->walls.bodies->len - 1)
    return host_error(sim, "wall_add_primitive: primitives go to the newest wall only");
  GError *e = NULL;
  if (hdem_walls_add_primitive(&sim->walls, wall, prim, &e)) return HDEM_OK;
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

static int
walls_from_node(HdemSim *sim, const HdemNode *seq)
{
  GError *e = NULL;
  if (hdem_walls_from_node(sim, seq, &e)) return HDEM_OK;
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

static int32_t
wall_find(HdemSim *sim, const char *name)
{
  return hdem_walls_find(&sim->walls, name);
}

static int32_t
wall_count(HdemSim *sim)
{
  return (int32_t)sim->walls.bodies->len;
}

static const char *
wall_name(HdemSim *sim, int32_t w)
{
  return w >= 0 && (guint)w < sim->walls.bodies->len ? hdem_walls_body(&sim->walls, w)->name : NULL;
}

static void
wall_state(HdemSim *sim, int32_t w, HdemWallState *out)
{
  if (w >= 0 && (guint)w < sim->walls.bodies->len)
    hdem_walls_state(hdem_walls_body(&sim->walls, w), out);
}

static void
wall_set_velocity(HdemSim *sim, int32_t w, const double v[3], const double omega[3])
{
  if (w < 0 || (guint)w >= sim->walls.bodies->len) return;
  HdemWall *b = hdem_walls_body(&sim->walls, w);
  if (b->motion) hdem_walls_set_motion(&sim->walls, w, NULL, sim->run.time); /* cancels it */
  if (v) memcpy(b->v, v, sizeof b->v);
  if (omega) memcpy(b->w, omega, sizeof b->w);
}

static int
wall_set_motion(HdemSim *sim, int32_t w, const HdemWallMotion *motion)
{
  if (w < 0 || (guint)w >= sim->walls.bodies->len)
    return host_error(sim, "wall_set_motion: no wall %d", w);
  HdemMotion *m = NULL;
  if (motion) {
    GError *e = NULL;
    if (!(m = hdem_motion_new(motion, &e))) {
      set_sim_error(sim, e);
      return HDEM_ERROR;
    }
  }
  hdem_walls_set_motion(&sim->walls, w, m, sim->run.time);
  return HDEM_OK;
}

static int
wall_add_screen(HdemSim *sim, int32_t wall, HdemScreen *screen)
{
  if (wall < 0 || (guint)wall >= sim->walls.bodies->len)
    return host_error(sim, "wall_add_screen: no wall %d", wall);
  if (wall != (int32_t)sim->walls.bodies->len - 1)
    return host_error(sim, "wall_add_screen: wires go to the newest wall only");
  GError *e = NULL;
  if (hdem_walls_add_screen(&sim->walls, wall, screen, &e)) return HDEM_OK;
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

/* ---------------- quantities and results ---------------- */

static int
quantity_add(HdemSim *sim, const char *name, const char *unit, int dims, uint32_t flags,
             HdemQuantityFn fn, void *data)
{
  double scale;
  HdemDim dim;
  GError *e = NULL;
  if (unit && !hdem_unit_parse(unit, &scale, &dim, &e)) {
    int r = host_error(sim, "quantity '%s': bad unit: %s", name, e->message);
    g_error_free(e);
    return r;
  }
  return hdem_quantity_add(sim, name, unit, dims, flags, fn, data);
}

/* quantity_add_value: the value lives in the machine's state */
static int
value1_fn(void *data, HdemSim *sim, int64_t select, double *out)
{
  (void)sim, (void)select;
  out[0] = *(const double *)data;
  return HDEM_OK;
}

static int
value3_fn(void *data, HdemSim *sim, int64_t select, double *out)
{
  (void)sim, (void)select;
  memcpy(out, data, 3 * sizeof *out);
  return HDEM_OK;
}

static int
quantity_add_value(HdemSim *sim, const char *name, const char *unit, int dims, uint32_t flags,
                   const double *value)
{
  if (!value) return host_error(sim, "quantity_add_value: quantity '%s' has no value", name);
  if (flags & (HDEM_QUANTITY_BY_BALL | HDEM_QUANTITY_BY_WALL))
    return host_error(sim,
                      "quantity_add_value: quantity '%s' is one value, not one per ball "
                      "or wall: publish it with quantity_add",
                      name);
  return quantity_add(sim, name, unit, dims, flags, dims == 3 ? value3_fn : value1_fn,
                      (void *)value);
}

static void
result(HdemSim *sim, const char *name, const char *unit, double value)
{
  for (guint i = 0; i < sim->measures.results->len; i++) {
    HdemResult *r = &g_array_index(sim->measures.results, HdemResult, i);
    if (strcmp(r->name, name) == 0) {
      g_free(r->unit);
      r->unit = g_strdup(unit ? unit : "1");
      r->value = value;
      return;
    }
  }
  HdemResult r = {g_strdup(name), g_strdup(unit ? unit : "1"), value};
  g_array_append_val(sim->measures.results, r);
}

static double
energy(HdemSim *sim, HdemEnergy which)
{
  switch (which) {
    case HDEM_ENERGY_KINETIC:
      return hdem_sim_kinetic_energy(sim);
    case HDEM_ENERGY_STRAIN:
      return sim->energy.strain + sim->energy.bond;
    case HDEM_ENERGY_BOND:
      return sim->energy.bond;
    case HDEM_ENERGY_POTENTIAL:
      return hdem_sim_potential_energy(sim);
    case HDEM_ENERGY_DAMPING:
      return sim->energy.damping;
    case HDEM_ENERGY_CONTACT_DISSIPATION:
      return sim->energy.contact_dissipation;
    case HDEM_ENERGY_BOUNDARY:
      return sim->energy.boundary;
    case HDEM_ENERGY_BOND_BROKEN:
      return sim->energy.bond_broken;
  }
  return NAN;
}

static int64_t
contact_count(HdemSim *sim)
{
  return sim->stats.contacts;
}

static double
random_uniform(HdemSim *sim)
{
  return hdem_rng_uniform(&sim->rng);
}

/* ---------------- bonds, templates, clumps ---------------- */

static gboolean
valid_bond_type(HdemSim *sim, int32_t type)
{
  if (type >= (int32_t)sim->n_contact_models && (guint)type < sim->models->len) return TRUE;
  host_error(sim, "bond type %d is not one of the `bonds:` types (use host->bond_type)", type);
  return FALSE;
}

static int32_t
bond_type(HdemSim *sim, const char *name)
{
  return hdem_sim_bond_type(sim, name);
}

static int
bond_type_get(HdemSim *sim, int32_t type, const char *key, double *value)
{
  if (!key || !valid_bond_type(sim, type)) return 0;
  const HdemModel *m = g_ptr_array_index(sim->models, type);
  for (const HdemParam *p = m->cls->params; p && p->name; p++) {
    if (strcmp(p->name, key) != 0 || p->type != HDEM_PARAM_DOUBLE) continue;
    double x = *(const double *)((const char *)m->params + p->offset);
    if (isnan(x)) return 0;
    if (value) *value = x;
    return 1;
  }
  return 0;
}

static int
bond_add(HdemSim *sim, int32_t type, int64_t i, int64_t j)
{
  if (!valid_bond_type(sim, type)) return HDEM_ERROR;
  if (i < 0 || j < 0 || i >= sim->balls.n || j >= sim->balls.n || i == j)
    return host_error(sim,
                      "bond_add: balls %" G_GINT64_FORMAT " and %" G_GINT64_FORMAT
                      " are not two different balls",
                      (gint64)i, (gint64)j);
  hdem_bonds_index(&sim->bonds, hdem_sim_store_len(sim));
  if (hdem_bonds_has(&sim->bonds, i, j))
    return host_error(
        sim, "bond_add: balls %" G_GINT64_FORMAT " and %" G_GINT64_FORMAT " are bonded already",
        (gint64)i, (gint64)j);
  hdem_bonds_add(&sim->bonds, i, j, (gint16)type);
  sim->run.dt_stale = TRUE; /* bond stiffness enters the time step */
  return HDEM_OK;
}

static int64_t
bond_touching(HdemSim *sim, int32_t type, int64_t first, int64_t count, double gap)
{
  if (!valid_bond_type(sim, type)) return -1;
  if (first < 0 || count < 0 || first + count > sim->balls.n || !(gap >= 0)) {
    host_error(sim,
               "bond_touching: balls %" G_GINT64_FORMAT "..%" G_GINT64_FORMAT
               " or gap %g m out of range",
               (gint64)first, (gint64)(first + count - 1), gap);
    return -1;
  }
  gint64 *balls = g_new(gint64, MAX(count, 1));
  for (gint64 k = 0; k < count; k++) balls[k] = first + k;
  gint64 n = hdem_sim_bond_touching(sim, (gint16)type, balls, count, gap);
  g_free(balls);
  return n;
}

static int64_t
bond_count(HdemSim *sim)
{
  return (int64_t)hdem_domain_sum(sim, (double)sim->bonds.n);
}

static int64_t
bonds_broken(HdemSim *sim)
{
  return (int64_t)hdem_domain_sum(sim, (double)sim->bonds.breaks->len);
}

static int64_t
fragments_here(HdemSim *sim)
{
  gint64 *frag = g_new(gint64, MAX(sim->balls.n, 1));
  gint64 n = hdem_bonds_fragments(&sim->bonds, sim->balls.n, sim->balls.cluster, frag);
  g_free(frag);
  return n;
}

/* Over ranks the bonds' connectivity is whole on rank 0 once it gathered
 * every rank's balls and bonds (while it writes, it has them already). */
static int64_t
fragment_count(HdemSim *sim)
{
  if (!sim->domain || hdem_domain_gathered(sim->domain)) return fragments_here(sim);
  hdem_domain_gather_begin(sim);
  double n = hdem_domain_gathered(sim->domain) ? (double)fragments_here(sim) : 0.0;
  hdem_domain_gather_end(sim);
  return (int64_t)hdem_domain_sum(sim, n);
}

static int
place(HdemSim *sim, HdemPlace *spec)
{
  GError *e = NULL;
  if (hdem_place(sim, spec, &e)) return HDEM_OK;
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

static void
sum(HdemSim *sim, double *values, size_t n)
{
  if (sim->domain) hdem_mpi_reduce(values, (int)n, HDEM_MPI_SUM);
}

static int
material_pair_value(HdemSim *sim, const HdemMaterialPair *pair, const char *key, HdemCombine rule,
                    const char *needed_by, double *out)
{
  double v[2];
  int32_t m[2] = {pair->a, pair->b};
  int has[2];
  for (int k = 0; k < 2; k++) {
    has[k] = material_get(sim, m[k], key, &v[k]);
    if (!has[k] && needed_by && (k == 0 || !pair->wall)) {
      const char *name = material_name(sim, m[k]);
      host_error(sim,
                 "material '%s' has no %s, which the %s model needs: set materials.%s.%s (or the "
                 "contact's params.%s)",
                 name, key, needed_by, name, key, key);
      return -1;
    }
  }
  if (has[0] && has[1]) {
    switch (rule) {
      case HDEM_COMBINE_SERIES:
        *out = v[0] + v[1] > 0.0 ? v[0] * v[1] / (v[0] + v[1]) : 0.0;
        break;
      case HDEM_COMBINE_MEAN:
        *out = 0.5 * (v[0] + v[1]);
        break;
      case HDEM_COMBINE_MIN:
        *out = fmin(v[0], v[1]);
        break;
      default:
        host_error(sim, "material_pair_value: unknown combining rule %d for '%s'", (int)rule, key);
        return -1;
    }
  } else if (has[0] || has[1]) {
    *out = has[0] ? v[0] : v[1];
  }
  return has[0] + has[1];
}

static int
material_set(HdemSim *sim, int32_t material, const char *key, double value)
{
  if (key && hdem_sim_set_material(sim, material, key, value)) return HDEM_OK;
  return sim->host->error(sim, "material_set: no material %d or no material key '%s'", material,
                          key ? key : "");
}

static int
quantity_get(HdemSim *sim, const char *name, int64_t select, double *out)
{
  const HdemQuantity *q = name ? hdem_quantity_find(&sim->measures, name) : NULL;
  if (!q) return sim->host->error(sim, "quantity_get: no quantity is named '%s'", name ? name : "");
  return q->fn(q->data, sim, select, out);
}

static int64_t
clump_count(HdemSim *sim)
{
  if (sim->domain && hdem_domain_gathered(sim->domain))
    return hdem_domain_clumps_total(sim->domain);
  gint64 n = 0;
  for (gint64 c = 0; c < sim->clumps.n; c++) n += !sim->clumps.released[c];
  return (int64_t)hdem_domain_sum(sim, (double)n);
}

/* `clump` counts the clumps as they were made; over MPI ranks the rank that
 * holds it releases it, the others have nothing to do. */
static int
clump_release(HdemSim *sim, int64_t clump, int32_t type, double gap)
{
  if (type >= 0 && !valid_bond_type(sim, type)) return HDEM_ERROR;
  if (sim->domain && (clump = hdem_domain_clump_index(sim->domain, clump)) < 0) return HDEM_OK;
  GError *e = NULL;
  if (hdem_sim_clump_release(sim, clump, (gint16)type, gap, &e)) return HDEM_OK;
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

static double
coordination(HdemSim *sim)
{
  gint64 n = hdem_sim_ball_total(sim);
  return n ? 2.0 * (double)sim->stats.pair_contacts / (double)n : 0.0;
}

static int
linear_fit(const double *x, const double *y, size_t n, int through_origin, double *a, double *b,
           double *r2)
{
  if (n < 2) return HDEM_ERROR;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t k = 0; k < n; k++) sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
  double slope, icpt;
  if (through_origin) {
    if (sxx == 0) return HDEM_ERROR;
    slope = sxy / sxx, icpt = 0.0;
  } else {
    double det = n * sxx - sx * sx;
    if (det == 0) return HDEM_ERROR;
    slope = (n * sxy - sx * sy) / det;
    icpt = (sy - slope * sx) / n;
  }
  double mean = sy / n, res = 0, tot = 0;
  for (size_t k = 0; k < n; k++) {
    double e = y[k] - (icpt + slope * x[k]);
    res += e * e;
    tot += (y[k] - mean) * (y[k] - mean);
  }
  if (a) *a = icpt;
  if (b) *b = slope;
  if (r2) *r2 = tot > 0 ? 1.0 - res / tot : 1.0;
  return HDEM_OK;
}

/* ---------------- outlets and particle classes ---------------- */

static int32_t
outlet_add(HdemSim *sim, const HdemOutlet *outlet)
{
  GError *e = NULL;
  gint32 k = hdem_outlet_add(sim, outlet, &e);
  if (k < 0) set_sim_error(sim, e);
  return k;
}

static int
outlets_from_node(HdemSim *sim, const HdemNode *seq)
{
  GError *e = NULL;
  if (hdem_outlets_from_node(sim, seq, &e)) return HDEM_OK;
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

/* The records of this process (over MPI ranks, of the pieces that left from
 * this rank's balls: outflow_mass is the one summed over the ranks). */
static int64_t
outflow_count(HdemSim *sim)
{
  return sim->outflow.records->len;
}

static int
outflow_record(HdemSim *sim, int64_t k, HdemOutflowRecord *out)
{
  if (!out || k < 0 || k >= (int64_t)sim->outflow.records->len)
    return host_error(sim, "outflow_record: no record %" G_GINT64_FORMAT " (%u so far)", (gint64)k,
                      sim->outflow.records->len);
  HdemOutflowRecord r = g_array_index(sim->outflow.records, HdemOutflowRecord, k);
  size_t size = out->struct_size ? MIN(out->struct_size, sizeof r) : sizeof r;
  r.struct_size = size;
  memcpy(out, &r, size);
  return HDEM_OK;
}

static double
outflow_mass(HdemSim *sim, int32_t outlet, int32_t particle_class)
{
  return hdem_outflow_mass(sim, outlet, particle_class);
}

static double
domain_mass(HdemSim *sim)
{
  return hdem_domain_mass(sim);
}

static int32_t
particle_class_find(HdemSim *sim, const char *name)
{
  return hdem_particle_class_find(sim, name);
}

static int32_t
particle_class_count(HdemSim *sim)
{
  return (int32_t)sim->classes->len;
}

static int
region_from_node(HdemSim *sim, const HdemNode *node, HdemRegion *out)
{
  GError *e = NULL;
  if (hdem_region_from_node(node, out, &e)) return HDEM_OK;
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

static int
size_from_node(HdemSim *sim, const HdemNode *node, HdemSizeDistribution *out)
{
  GError *e = NULL;
  if (hdem_size_from_node(node, out, sim->owned, &e)) return HDEM_OK;
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

static int
import_state(HdemSim *sim, HdemImport *spec)
{
  GError *e = NULL;
  if (spec && hdem_import_state(sim, spec, &e)) return HDEM_OK;
  if (!spec)
    e = g_error_new_literal(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                            "import_state: no HdemImport given");
  set_sim_error(sim, e);
  return HDEM_ERROR;
}

static const char *
particle_class_name(HdemSim *sim, int32_t k)
{
  return k >= 0 && (guint)k < sim->classes->len ? g_ptr_array_index(sim->classes, k) : NULL;
}

/* ---------------- the table ---------------- */

static const HdemHost host_table = {
    .struct_size = sizeof(HdemHost),
    .abi_major = HDEM_ABI_MAJOR,
    .abi_minor = HDEM_ABI_MINOR,
    .register_contact_model = hdem_registry_register_contact_model,
    .register_machine = hdem_registry_register_machine,
    .error = host_error,
    .log = host_log,
    .warn = host_warn,
    .alloc = host_alloc,
    .free = host_free,
    .node_kind = node_kind,
    .node_len = node_len,
    .node_item = node_item,
    .node_key = node_key,
    .node_get = node_get,
    .node_text = node_text,
    .node_read = node_read,
    .node_quantity = node_quantity,
    .node_error = node_error,
    .error_at = error_at,
    .time = host_time,
    .timestep = host_timestep,
    .step = host_step,
    .duration = host_duration,
    .request_stop = request_stop,
    .material_count = material_count,
    .material_find = material_find,
    .material_name = material_name,
    .material_get = material_get,
    .ball_add = ball_add,
    .ball_view = ball_view,
    .ball_index = ball_index,
    .ball_set_radius = ball_set_radius,
    .ball_remove = ball_remove,
    .generate = generate,
    .wall_create = wall_create,
    .wall_add_primitive = wall_add_primitive,
    .walls_from_node = walls_from_node,
    .wall_find = wall_find,
    .wall_count = wall_count,
    .wall_name = wall_name,
    .wall_state = wall_state,
    .wall_set_velocity = wall_set_velocity,
    .wall_set_motion = wall_set_motion,
    .wall_add_screen = wall_add_screen,
    .quantity_add = quantity_add,
    .result = result,
    .energy = energy,
    .contact_count = contact_count,
    .bond_type = bond_type,
    .bond_add = bond_add,
    .bond_touching = bond_touching,
    .bond_count = bond_count,
    .bonds_broken = bonds_broken,
    .fragment_count = fragment_count,
    .place = place,
    .clump_count = clump_count,
    .clump_release = clump_release,
    .coordination = coordination,
    .linear_fit = linear_fit,
    .random_uniform = random_uniform,
    .sweep_size = hdem_sweep_size,
    .sweep_param = hdem_sweep_param,
    .sweep_result = hdem_sweep_result,
    .analysis = hdem_sweep_analysis,
    .outlet_add = outlet_add,
    .outlets_from_node = outlets_from_node,
    .outflow_count = outflow_count,
    .outflow_record = outflow_record,
    .outflow_mass = outflow_mass,
    .domain_mass = domain_mass,
    .particle_class_find = particle_class_find,
    .particle_class_count = particle_class_count,
    .particle_class_name = particle_class_name,
    .region_from_node = region_from_node,
    .checkpoint_put = hdem_checkpoint_put,
    .checkpoint_count = hdem_checkpoint_count,
    .checkpoint_get = hdem_checkpoint_get,
    .sum = sum,
    .quantity_get = quantity_get,
    .material_set = material_set,
    .bond_type_get = bond_type_get,
    .quantity_add_value = quantity_add_value,
    .material_pair_value = material_pair_value,
    .size_from_node = size_from_node,
    .import_state = import_state,
};

const HdemHost *
hdem_host(void)
{
  return &host_table;
}
