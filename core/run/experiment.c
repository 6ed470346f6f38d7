/* experiment.c — the host's schema and the setup of one simulation. */
#include "run/experiment.h"

#include <math.h>
#include <string.h>

#include "build/factory.h"
#include "build/wallspec.h"
#include "config/schema.h"
#include "config/units.h"
#include "engine/domain.h"
#include "engine/messages.h"
#include "io/sampler.h"
#include "io/reduce.h"
#include "parallel/ranks.h"
#include "plugin/crash.h"
#include "run/host.h"

#define REQ NULL
#define OPT HDEM_OPTIONAL

typedef struct {
  int64_t hempdem;
  const char *name;
  int64_t seed;
  const HdemNode *plugins, *materials, *contacts, *bonds, *solver, *machine, *outlets, *factories,
      *histories, *results, *output, *sweep;
} TopLevel;

#define T(f) offsetof(TopLevel, f)
static const HdemParam top_table[] = {
    {"hempdem", HDEM_PARAM_INT, T(hempdem), NULL, REQ, 0, 0, 0,
     "schema version of the experiment file; this hempdem reads 1"},
    {"name", HDEM_PARAM_STRING, T(name), NULL, OPT, 0, 0, 0,
     "name of the experiment (default: the file name)"},
    {"seed", HDEM_PARAM_INT, T(seed), NULL, "1", 0, 9007199254740992.0, 0,
     "seed every random choice derives from"},
    {"plugins", HDEM_PARAM_NODE, T(plugins), NULL, OPT, 0, 0, 0,
     "list of extra plugin directories, relative to this file"},
    {"materials", HDEM_PARAM_NODE, T(materials), NULL, OPT, 0, 0, 0,
     "map of material name -> microproperties"},
    {"contacts", HDEM_PARAM_NODE, T(contacts), NULL, OPT, 0, 0, 0,
     "list of {between: [a, b], model, params}; the first match wins"},
    {"bonds", HDEM_PARAM_NODE, T(bonds), NULL, OPT, 0, 0, 0,
     "map of bond type name -> {model, params}"},
    {"solver", HDEM_PARAM_NODE, T(solver), NULL, OPT, 0, 0, 0, "time step, damping, gravity"},
    {"machine", HDEM_PARAM_NODE, T(machine), NULL, REQ, 0, 0, 0, "{plugin, params}"},
    {"outlets", HDEM_PARAM_NODE, T(outlets), NULL, OPT, 0, 0, 0,
     "list of {name, type: plane | region, ...}: pieces that cross one are recorded and removed"},
    {"factories", HDEM_PARAM_NODE, T(factories), NULL, OPT, 0, 0, 0,
     "list of {name, region, material, radius | size, mass_rate | count_rate, ...}: balls "
     "inserted during the run"},
    {"histories", HDEM_PARAM_NODE, T(histories), NULL, OPT, 0, 0, 0, "extra quantities to record"},
    {"results", HDEM_PARAM_NODE, T(results), NULL, OPT, 0, 0, 0,
     "list of {name, history, reduce, from, to, threshold}: results of your own"},
    {"output", HDEM_PARAM_NODE, T(output), NULL, OPT, 0, 0, 0, "where and how often to write"},
    {"sweep", HDEM_PARAM_NODE, T(sweep), NULL, OPT, 0, 0, 0,
     "map of dotted path -> list of values: one run per combination"},
    {NULL}};

typedef struct {
  const HdemNode *timestep;
  double safety;
  const HdemNode *damping;
  double gravity[3];
  double duration;
  double skin;
  double overlap_warning;
  int64_t max_steps;
  int64_t sort_every;
} Solver;

#define S(f) offsetof(Solver, f)
static const HdemParam solver_table[] = {
    {"timestep", HDEM_PARAM_NODE, S(timestep), NULL, "auto", 0, 0, 0,
     "auto (safety x critical step) or a time such as \"2e-6 s\""},
    {"safety", HDEM_PARAM_DOUBLE, S(safety), "1", "0.2", 0, 1, HDEM_PARAM_MIN_EXCLUSIVE,
     "fraction of the critical time step used by timestep: auto"},
    {"damping", HDEM_PARAM_NODE, S(damping), NULL, OPT, 0, 0, 0,
     "{local: alpha}: PFC local damping coefficient (default 0: none)"},
    {"gravity", HDEM_PARAM_VEC3, S(gravity), "m/s^2", "[0, 0, 0]", 0, 0, 0,
     "gravitational acceleration"},
    {"duration", HDEM_PARAM_DOUBLE, S(duration), "s", OPT, 0, HUGE_VAL, HDEM_PARAM_MIN_EXCLUSIVE,
     "simulated time after which the run stops (machines may stop earlier)"},
    {"skin", HDEM_PARAM_DOUBLE, S(skin), "m", OPT, 0, HUGE_VAL, HDEM_PARAM_MIN_EXCLUSIVE,
     "Verlet skin of the neighbour lists (default: a quarter of the mean radius)"},
    {"overlap_warning", HDEM_PARAM_DOUBLE, S(overlap_warning), "1", "0.1", 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE, "overlap / radius above which the summary warns"},
    {"max_steps", HDEM_PARAM_INT, S(max_steps), NULL, OPT, 1, 9.2e18, 0,
     "upper bound on the number of steps"},
    {"sort_every", HDEM_PARAM_INT, S(sort_every), NULL, "20", 0, 1e9, 0,
     "reorder balls along a space-filling curve every this many neighbour rebuilds (0: never)"},
    {NULL}};

typedef struct {
  double local;
} Damping;
static const HdemParam damping_table[] = {
    {"local", HDEM_PARAM_DOUBLE, 0, "1", "0", 0, 1, HDEM_PARAM_MAX_EXCLUSIVE,
     "PFC local damping: F -= alpha |F| sign(v) per component"},
    {NULL}};

typedef struct {
  const char *dir;
  double history_every;
  double snapshot_every;
  int vtk, xdmf;
  double checkpoint_every;
  double checkpoint_wall;
} Output;
#define U(f) offsetof(Output, f)
static const HdemParam output_table[] = {
    {"dir", HDEM_PARAM_STRING, U(dir), NULL, OPT, 0, 0, 0,
     "output directory (default out/<name>; --out overrides)"},
    {"history_every", HDEM_PARAM_QUANTITY_OR_STEPS, U(history_every), NULL, "100", 0, 0, 0,
     "history sampling interval: steps (bare integer) or a time"},
    {"snapshot_every", HDEM_PARAM_QUANTITY_OR_STEPS, U(snapshot_every), NULL, OPT, 0, 0, 0,
     "particle snapshot interval: steps or a time (default: none)"},
    {"vtk", HDEM_PARAM_BOOL, U(vtk), NULL, "false", 0, 0, 0,
     "also write each snapshot as ParaView files: vtk/*.vtp and particles/bonds/walls.pvd"},
    {"xdmf", HDEM_PARAM_BOOL, U(xdmf), NULL, "true", 0, 0, 0,
     "keep results.xdmf (ParaView's view of the snapshots in results.h5) up to date"},
    {"checkpoint_every", HDEM_PARAM_QUANTITY_OR_STEPS, U(checkpoint_every), NULL, OPT, 0, 0, 0,
     "write checkpoint.h5 (for hempdem run --resume) every this many steps (bare integer) or "
     "this much simulated time (default: none, besides the one at a stop; with it, also one at the "
     "end, to continue the run from)"},
    {"checkpoint_wall", HDEM_PARAM_DOUBLE, U(checkpoint_wall), "s", OPT, 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE,
     "also write checkpoint.h5 whenever this much wall-clock time has passed since the last "
     "one, e.g. \"10 min\" (default: none)"},
    {NULL}};

typedef struct {
  const char *plugin;
  const HdemNode *params;
} Machine;
static const HdemParam machine_table[] = {
    {"plugin", HDEM_PARAM_STRING, offsetof(Machine, plugin), NULL, REQ, 0, 0, 0,
     "machine class (hempdem plugins lists them)"},
    {"params", HDEM_PARAM_NODE, offsetof(Machine, params), NULL, OPT, 0, 0, 0,
     "the machine's parameters (hempdem describe MACHINE)"},
    {NULL}};

typedef struct {
  const HdemNode *between;
  const char *model;
  const HdemNode *params;
} Contact;
static const HdemParam contact_table[] = {
    {"between", HDEM_PARAM_NODE, offsetof(Contact, between), NULL, REQ, 0, 0, 0,
     "[material, material]; \"*\" matches any"},
    {"model", HDEM_PARAM_STRING, offsetof(Contact, model), NULL, REQ, 0, 0, 0,
     "contact model, or none: the two materials pass through each other (on purpose)"},
    {"params", HDEM_PARAM_NODE, offsetof(Contact, params), NULL, OPT, 0, 0, 0,
     "the model's parameters (hempdem describe MODEL)"},
    {NULL}};

typedef struct {
  const char *model;
  const HdemNode *params;
} Bond;
static const HdemParam bond_table[] = {
    {"model", HDEM_PARAM_STRING, offsetof(Bond, model), NULL, REQ, 0, 0, 0, "bond model"},
    {"params", HDEM_PARAM_NODE, offsetof(Bond, params), NULL, OPT, 0, 0, 0,
     "the model's parameters (hempdem describe MODEL)"},
    {NULL}};

static gboolean
find_class(const HdemRegistry *reg, HdemClassKind kind, const char *name, const HdemNode *where,
           const HdemClass **out, GError **error)
{
  GError *e = NULL;
  *out = hdem_registry_find(reg, kind, name, &e);
  if (*out) return TRUE;
  hdem_node_set_error(error, where, "%s", e->message);
  g_error_free(e);
  return FALSE;
}

/* `between: [a, b]` to material indices (-1 for "*"). */
static gboolean
read_between(HdemSim *sim, const HdemNode *node, gint32 out[2], GError **error)
{
  if (node->kind != HDEM_NODE_SEQ || node->items->len != 2) {
    hdem_node_set_error(error, node, "expected [material, material]");
    return FALSE;
  }
  for (int k = 0; k < 2; k++) {
    const HdemNode *item = g_ptr_array_index(node->items, k);
    if (item->kind == HDEM_NODE_SCALAR && strcmp(item->text, "*") == 0) {
      out[k] = -1;
      continue;
    }
    out[k] = item->kind == HDEM_NODE_SCALAR ? hdem_materials_find(&sim->materials, item->text) : -1;
    if (out[k] < 0) {
      const char *close =
          item->kind == HDEM_NODE_SCALAR
              ? hdem_did_you_mean(item->text, (const char *const *)sim->materials.names,
                                  sim->materials.n)
              : NULL;
      hdem_node_set_error(error, item, "unknown material '%s'%s%s%s", item->text ? item->text : "?",
                          close ? ": did you mean '" : "", close ? close : "",
                          close ? "'?" : " (define it under materials:)");
      return FALSE;
    }
  }
  return TRUE;
}

/* The parameter table of a class that has none. */
static const HdemParam no_params[] = {{NULL}};

/* Creates one model instance from its class and params node. */
static HdemModel *
model_create(HdemSim *sim, const HdemClass *cls, const HdemNode *params, char *label,
             GError **error)
{
  const HdemContactModelClass *mc = cls->model;
  HdemModel *m = g_new0(HdemModel, 1);
  m->cls = mc;
  m->plugin = cls->plugin;
  m->label = label;
  m->pairs = g_array_new(FALSE, FALSE, sizeof(HdemMaterialPair));
  m->params = g_malloc0(MAX(mc->params_size, 1));
  for (guint f = 0; f < mc->n_history; f++) m->flip[f] = mc->history[f].flip_on_swap != 0;
  g_ptr_array_add(sim->models, m); /* freed with the sim from here on */
  HdemParamContext ctx = hdem_sim_param_context(sim);
  /* a class without a table takes no keys: any given is refused, not ignored */
  if (!hdem_params_read(params, mc->params ? mc->params : no_params, m->params, &ctx, error))
    return NULL;
  HdemCrashFrame saved = hdem_crash_enter(m->plugin, "create");
  m->self = mc->create(sim, m->params);
  hdem_crash_leave(saved);
  if (!m->self) {
    GError *e = hdem_sim_take_error(sim, "create");
    hdem_propagate_prefixed(error, e, "%s: ", label);
    return NULL;
  }
  uint32_t n_history = mc->n_history, flags = mc->flags;
  if (mc->instance_needs) {
    saved = hdem_crash_enter(m->plugin, "instance_needs");
    mc->instance_needs(m->self, &n_history, &flags);
    hdem_crash_leave(saved);
    if (n_history > mc->n_history ||
        (flags | HDEM_MODEL_MOMENTS) != (mc->flags | HDEM_MODEL_MOMENTS) || (flags & ~mc->flags)) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                  "%s: instance_needs() asked for %u history fields and flags 0x%x, but the "
                  "class %s declares %u and 0x%x: an instance may only use fewer fields and "
                  "clear HDEM_MODEL_MOMENTS (a bug in the plugin)",
                  label, n_history, flags, mc->name, mc->n_history, mc->flags);
      return NULL;
    }
  }
  m->n_history = n_history;
  m->flags = flags;
  return m;
}

static gboolean
setup_models(HdemSim *sim, const TopLevel *top, const HdemRegistry *reg, GError **error)
{
  const HdemNode *contacts = top->contacts;
  if (contacts && contacts->kind != HDEM_NODE_SEQ && contacts->kind != HDEM_NODE_NULL) {
    hdem_node_set_error(error, contacts, "expected a list of {between, model, params}");
    return FALSE;
  }
  guint n_contacts = contacts && contacts->items ? contacts->items->len : 0;
  for (guint k = 0; k < n_contacts; k++) {
    const HdemNode *item = g_ptr_array_index(contacts->items, k);
    Contact c = {0};
    if (!hdem_params_read(item, contact_table, &c, NULL, error)) return FALSE;
    if (strcmp(c.model, "none") == 0) { /* these materials pass through each other, as asked */
      gint32 between[2];
      gboolean ok = read_between(sim, c.between, between, error);
      if (ok && c.params && c.params->kind != HDEM_NODE_NULL) {
        hdem_node_set_error(error, c.params, "model: none takes no params");
        ok = FALSE;
      }
      if (ok) hdem_models_add_none(&sim->model_tables, between[0], between[1], sim->models->len);
      hdem_params_clear(contact_table, &c);
      if (!ok) return FALSE;
      continue;
    }
    const HdemClass *cls;
    gboolean ok = find_class(reg, HDEM_CLASS_CONTACT_MODEL, c.model,
                             hdem_node_lookup(item, "model"), &cls, error);
    if (ok && (cls->model->flags & HDEM_MODEL_BOND)) {
      hdem_node_set_error(error, hdem_node_lookup(item, "model"),
                          "'%s' is a bond model: declare it under bonds: and let a machine "
                          "install it",
                          c.model);
      ok = FALSE;
    }
    gint32 between[2];
    ok = ok && read_between(sim, c.between, between, error);
    HdemModel *m = ok ? model_create(sim, cls, c.params,
                                     g_strdup_printf("contacts[%u] (%s)", k, c.model), error)
                      : NULL;
    hdem_params_clear(contact_table, &c);
    if (!m) return FALSE;
    m->between[0] = between[0];
    m->between[1] = between[1];
    if (m->cls->flags & HDEM_MODEL_NONLINEAR) sim->nonlinear = TRUE;
  }
  sim->n_contact_models = sim->models->len;

  const HdemNode *bonds = top->bonds;
  if (bonds && bonds->kind != HDEM_NODE_MAP && bonds->kind != HDEM_NODE_NULL) {
    hdem_node_set_error(error, bonds, "expected a map of bond type name -> {model, params}");
    return FALSE;
  }
  guint n_bonds = bonds && bonds->items ? bonds->items->len : 0;
  for (guint k = 0; k < n_bonds; k++) {
    const HdemNode *item = g_ptr_array_index(bonds->items, k);
    const char *name = ((const HdemNode *)g_ptr_array_index(bonds->keys, k))->text;
    Bond b = {0};
    if (!hdem_params_read(item, bond_table, &b, NULL, error)) return FALSE;
    const HdemClass *cls;
    gboolean ok = find_class(reg, HDEM_CLASS_CONTACT_MODEL, b.model,
                             hdem_node_lookup(item, "model"), &cls, error);
    if (ok && !(cls->model->flags & HDEM_MODEL_BOND)) {
      hdem_node_set_error(error, hdem_node_lookup(item, "model"),
                          "'%s' is not a bond model: use it under contacts:", b.model);
      ok = FALSE;
    }
    HdemModel *m = ok ? model_create(sim, cls, b.params,
                                     g_strdup_printf("bonds.%s (%s)", name, b.model), error)
                      : NULL;
    hdem_params_clear(bond_table, &b);
    if (!m) return FALSE;
    m->between[0] = m->between[1] = -1;
    m->name = g_strdup(name);
  }
  return TRUE;
}

/* Material keys of every model class named in contacts: and bonds:. */
static gboolean
add_model_material_keys(HdemSim *sim, const TopLevel *top, const HdemRegistry *reg, GError **error)
{
  const HdemNode *lists[2] = {top->contacts, top->bonds};
  for (int l = 0; l < 2; l++) {
    const HdemNode *list = lists[l];
    if (!list || !list->items) continue;
    for (guint k = 0; k < list->items->len; k++) {
      const HdemNode *model = hdem_node_lookup(g_ptr_array_index(list->items, k), "model");
      if (!model || model->kind != HDEM_NODE_SCALAR) continue;  /* reported later */
      if (l == 0 && strcmp(model->text, "none") == 0) continue; /* no model: no keys */
      const HdemClass *cls;
      if (!find_class(reg, HDEM_CLASS_CONTACT_MODEL, model->text, model, &cls, error)) return FALSE;
      if (cls->model->material_keys)
        hdem_materials_add_keys(&sim->materials, cls->model->material_keys);
    }
  }
  return TRUE;
}

static gboolean
setup_solver(HdemSim *sim, const HdemNode *node, GError **error)
{
  Solver s = {0};
  if (!hdem_params_read(node, solver_table, &s, NULL, error)) return FALSE;
  const HdemNode *ts = s.timestep;
  gboolean ok = TRUE;
  if (ts && ts->kind == HDEM_NODE_SCALAR && strcmp(ts->text, "auto") == 0) {
    sim->solver.dt_mode = HDEM_DT_AUTO;
  } else {
    GError *e = NULL;
    double dt = 0;
    if (!ts || ts->kind != HDEM_NODE_SCALAR || !hdem_quantity_parse(ts->text, "s", &dt, &e) ||
        !(dt > 0)) {
      hdem_node_set_error(error, ts, "expected auto or a positive time such as \"2e-6 s\"%s%s",
                          e ? ": " : "", e ? e->message : "");
      g_clear_error(&e);
      ok = FALSE;
    }
    sim->solver.dt_mode = HDEM_DT_FIXED;
    sim->run.dt = dt;
  }
  Damping d = {0};
  ok = ok && hdem_params_read(s.damping, damping_table, &d, NULL, error);
  sim->solver.damping = d.local;
  sim->solver.dt_safety = s.safety;
  memcpy(sim->solver.gravity, s.gravity, sizeof sim->solver.gravity);
  sim->run.duration = isnan(s.duration) ? INFINITY : s.duration;
  sim->run.max_steps = s.max_steps == INT64_MIN ? G_MAXINT64 : s.max_steps;
  sim->solver.max_overlap_warn = s.overlap_warning;
  sim->solver.sort_every = s.sort_every;
  sim->nb.skin = s.skin; /* NAN = from the mean radius once balls exist */
  hdem_params_clear(solver_table, &s);
  return ok;
}

static gboolean
setup_output(HdemSim *sim, const HdemNode *node, GError **error)
{
  Output o = {0};
  if (!hdem_params_read(node, output_table, &o, NULL, error)) return FALSE;
  sim->output.dir = o.dir ? g_strdup(o.dir) : g_strdup_printf("out/%s", sim->name);
  sim->output.history_every = o.history_every;
  sim->output.snapshot_every = o.snapshot_every;
  sim->output.vtk = o.vtk;
  sim->output.xdmf = o.xdmf;
  sim->output.checkpoint_every = o.checkpoint_every;
  sim->output.checkpoint_wall = o.checkpoint_wall;
  hdem_params_clear(output_table, &o);
  return TRUE;
}

static gboolean
setup_machine(HdemSim *sim, const HdemNode *node, const HdemRegistry *reg, gboolean build,
              GError **error)
{
  Machine m = {0};
  if (!hdem_params_read(node, machine_table, &m, NULL, error)) return FALSE;
  const HdemClass *cls;
  gboolean ok =
      find_class(reg, HDEM_CLASS_MACHINE, m.plugin, hdem_node_lookup(node, "plugin"), &cls, error);
  if (ok) {
    sim->machine_cls = cls->machine;
    sim->machine_plugin = cls->plugin;
    sim->machine_params = g_malloc0(MAX(cls->machine->params_size, 1));
    HdemParamContext ctx = hdem_sim_param_context(sim);
    ok = hdem_params_read(m.params, cls->machine->params ? cls->machine->params : no_params,
                          sim->machine_params, &ctx, error);
  }
  if (ok && !sim->machine_cls->finished && !isfinite(sim->run.duration) &&
      sim->run.max_steps == G_MAXINT64) {
    hdem_node_set_error(error, node,
                        "nothing ends this run: machine %s has no stop rule of its own, so give "
                        "solver.duration (or solver.max_steps)",
                        m.plugin);
    ok = FALSE;
  }
  if (ok && build) {
    HdemCrashFrame saved = hdem_crash_enter(sim->machine_plugin, "create");
    sim->machine = sim->machine_cls->create(sim, sim->machine_params);
    hdem_crash_leave(saved);
    if (!sim->machine) {
      GError *e = hdem_sim_take_error(sim, "create");
      hdem_propagate_prefixed(error, e, "machine %s: ", m.plugin);
      ok = FALSE;
    }
  }
  hdem_params_clear(machine_table, &m);
  return ok;
}

char **
hdem_experiment_plugin_dirs(const HdemNode *root, const char *path, GError **error)
{
  GPtrArray *dirs = g_ptr_array_new();
  const HdemNode *list = hdem_node_lookup(root, "plugins");
  char *dir = g_path_get_dirname(path);
  char *base = g_canonicalize_filename(dir, NULL); /* absolute, as relative_to must be */
  g_free(dir);
  gboolean ok = TRUE;
  if (list && list->kind != HDEM_NODE_NULL) {
    if (list->kind != HDEM_NODE_SEQ) {
      hdem_node_set_error(error, list, "expected a list of directories");
      ok = FALSE;
    }
    for (guint k = 0; ok && k < list->items->len; k++) {
      const HdemNode *item = g_ptr_array_index(list->items, k);
      if (item->kind != HDEM_NODE_SCALAR) {
        hdem_node_set_error(error, item, "expected a directory path");
        ok = FALSE;
        break;
      }
      char *abs = g_canonicalize_filename(item->text, base);
      g_ptr_array_add(dirs, abs);
      if (!g_file_test(abs, G_FILE_TEST_IS_DIR)) {
        hdem_node_set_error(error, item,
                            "no directory '%s'%s; give the folder that holds the plugin .so files",
                            abs, g_file_test(abs, G_FILE_TEST_EXISTS) ? " (that is a file)" : "");
        ok = FALSE;
      }
    }
  }
  g_free(base);
  g_ptr_array_add(dirs, NULL);
  char **out = (char **)g_ptr_array_free(dirs, FALSE);
  if (!ok) g_clear_pointer(&out, g_strfreev);
  return out;
}

/* A quarter of the mean radius: few rebuilds in quasi-static runs, short
 * lists in dense beds. */
static void
default_skin(HdemSim *sim)
{
  if (!isnan(sim->nb.skin)) return;
  double sum = 0;
  for (gint64 i = 0; i < sim->balls.n; i++) sum += sim->balls.radius[i];
  sim->nb.skin = sim->balls.n ? 0.25 * sum / (double)sim->balls.n : 1e-4;
}

static gboolean decompose; /* hdem_experiment_decompose */

void
hdem_experiment_decompose(gboolean on)
{
  decompose = on;
}

HdemSim *
hdem_experiment_setup(HdemNode *config, const char *path, const HdemRegistry *reg, gboolean build,
                      GError **error)
{
  HdemSim *sim = hdem_sim_new(config, path, reg, hdem_host());
  TopLevel top = {0};
  gboolean ok = hdem_params_read(config, top_table, &top, NULL, error);
  if (ok) {
    char *base = g_path_get_basename(path);
    char *dot = strrchr(base, '.');
    if (dot && dot != base) *dot = '\0';
    sim->name = g_strdup(top.name ? top.name : base);
    g_free(base);
    sim->seed = (guint64)top.seed;
    hdem_rng_seed(&sim->rng, sim->seed, 1);
  }
  if (ok && top.hempdem != 1) {
    hdem_node_set_error(error, hdem_node_lookup(config, "hempdem"),
                        "this is schema version %" G_GINT64_FORMAT "; this hempdem (%s) reads "
                        "version 1: write `hempdem: 1` or use a newer hempdem",
                        (gint64)top.hempdem, HEMPDEM_VERSION);
    ok = FALSE;
  }
  ok = ok && add_model_material_keys(sim, &top, reg, error);
  ok = ok && hdem_materials_read(&sim->materials, top.materials, error);
  ok = ok && setup_models(sim, &top, reg, error);
  if (ok) {
    guint nh = 0;
    for (guint m = sim->n_contact_models; m < sim->models->len; m++)
      nh = MAX(nh, ((HdemModel *)g_ptr_array_index(sim->models, m))->n_history);
    hdem_bonds_clear(&sim->bonds);
    hdem_bonds_init(&sim->bonds, nh);
  }
  ok = ok && setup_solver(sim, top.solver, error);
  ok = ok && setup_output(sim, top.output, error);
  ok = ok && hdem_outlets_from_node(sim, top.outlets, error);
  if (ok) hdem_quantities_register_builtin(sim);
  ok = ok && setup_machine(sim, top.machine, reg, build, error);
  if (ok && build) hdem_outflow_publish(sim); /* the outlets the machine added count too */
  ok = ok && hdem_factories_from_node(sim, top.factories, build, error);
  if (ok && build) {
    guint nh = 0;
    for (guint m = 0; m < sim->n_contact_models; m++)
      nh = MAX(nh, ((HdemModel *)g_ptr_array_index(sim->models, m))->n_history);
    double skin = sim->nb.skin;
    hdem_neighbor_init(&sim->nb, nh, nh);
    sim->nb.skin = skin;
    sim->nb.threads = sim->run.threads;
    default_skin(sim);
    guint nm = sim->models->len;
    sim->work.batch = g_new0(HdemBatchBuf *, MAX(nm, 1) * (gsize)sim->run.threads);
    for (int t = 0; t < sim->run.threads; t++)
      for (guint m = 0; m < nm; m++)
        sim->work.batch[(gsize)t * nm + m] = hdem_batch_new(g_ptr_array_index(sim->models, m));
    if (decompose && hdem_mpi_size() > 1 && sim->build.factories) {
      hdem_node_set_error(error, top.factories,
                          "factories: inserting balls during a run over MPI ranks is not "
                          "supported yet: run this experiment without mpirun (or without "
                          "--decompose)");
      ok = FALSE;
    }
    if (ok && decompose && hdem_mpi_size() > 1) ok = hdem_domain_start(sim, error);
    ok = ok && hdem_histories_setup(sim, top.histories, error) &&
         hdem_reductions_check(sim, top.results, error) && hdem_sim_update_timestep(sim, error);
    if (ok && !(sim->run.dt > 0)) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                  "%s: solver.timestep: auto needs balls with a contact model; give a time step",
                  path);
      ok = FALSE;
    }
    if (ok && sim->solver.dt_mode == HDEM_DT_FIXED) {
      double crit = hdem_sim_critical_timestep(sim, error);
      ok = crit >= 0;
      /* velocity Verlet on a spring of period 2 pi sqrt(m/k) is unstable above
       * dt = 2 sqrt(m/k), twice the critical step: such a run can only blow up */
      if (ok && sim->run.dt > 2.0 * crit) {
        hdem_node_set_error(error, hdem_config_get(config, "solver.timestep"),
                            "%g s is more than twice the critical time step %g s that the "
                            "contact stiffness and the lightest ball allow (above 2x velocity "
                            "Verlet is unstable: the run would blow up); use timestep: auto "
                            "(%.3g s here) or at most %.3g s",
                            sim->run.dt, crit, sim->solver.dt_safety * crit, crit);
        ok = FALSE;
      } else if (ok && sim->run.dt > crit)
        hdem_sim_warn(sim,
                      "solver.timestep %g s is larger than the critical time step %g s the "
                      "contact stiffness allows: expect the run to blow up (use timestep: auto "
                      "or a smaller step)",
                      sim->run.dt, crit);
    }
    sim->run.at_rest = TRUE;
    ok = ok && hdem_sim_forces(sim, error);
    sim->run.at_rest = FALSE;
  }
  hdem_params_clear(top_table, &top);
  if (!ok) {
    /* every message names the file; located ones do already */
    if (error && *error && !strstr((*error)->message, ": error: ")) {
      GError *e = *error;
      *error = NULL;
      hdem_propagate_prefixed(error, e, "%s: error: ", path);
    }
    hdem_sim_free(sim);
    return NULL;
  }
  return sim;
}

/* The tables above for the config reference (schema.h): a new key goes into
 * its table, a new section here. */
const HdemSchemaSection *
hdem_experiment_schema(void)
{
  static HdemSchemaSection list[12];
  if (!list[0].path) {
    const HdemSchemaSection s[] = {
        {"(top level)",
         "An experiment file is one YAML map. Unknown keys are errors everywhere (with \"did "
         "you mean\" for near misses).",
         top_table},
        {"materials.NAME",
         "`materials:` maps a material name to its microproperties; every key is an optional "
         "quantity. The host knows the keys below; each contact model adds its own (listed "
         "with the models) and reads the ones it needs.",
         hdem_material_host_keys()},
        {"contacts[i]",
         "For each pair of materials that touch, the first entry whose `between` matches (in "
         "either order) decides the contact model; ball-wall contacts use the wall's material.",
         contact_table},
        {"bonds.NAME", "A named bond type that machines install (`model:` a bond model).",
         bond_table},
        {"solver", NULL, solver_table},
        {"solver.damping", NULL, damping_table},
        {"machine", NULL, machine_table},
        {"output", NULL, output_table},
        {"sweep",
         "`sweep:` maps a dotted path (`machine.params.normal_stress`, `contacts[0].params.kn`; "
         "several comma-separated paths vary together) to a list of values, each a YAML value "
         "as the path would take. One member runs per combination, the first path varying "
         "slowest.",
         NULL},
        {NULL}};
    G_STATIC_ASSERT(G_N_ELEMENTS(s) <= G_N_ELEMENTS(list));
    memcpy(list, s, sizeof s);
  }
  return list;
}
