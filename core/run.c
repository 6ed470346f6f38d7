/* run.c — `hempdem run` / `hempdem check`. */
#include "run.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <errno.h>
#include <unistd.h>

#include "experiment.h"
#include "host.h"
#include "json.h"
#include "sampler.h"
#include "summary.h"
#include "sweep.h"

HdemRegistry *
hdem_registry_for(const HdemNode *root, const char *path, const char *plugin_path, GError **error)
{
  char **extra = root ? hdem_experiment_plugin_dirs(root, path, error) : g_new0(char *, 1);
  if (!extra) return NULL;
  char **dirs = hdem_registry_search_path((const char *const *)extra, plugin_path);
  HdemRegistry *reg = hdem_registry_new(hdem_host());
  hdem_registry_load_dirs(reg, (const char *const *)dirs, g_strv_length(dirs));
  g_strfreev(dirs);
  g_strfreev(extra);
  return reg;
}

/* Loads the file and applies --set; prints the error and returns NULL. */
static HdemNode *
load_config(const HdemRunOptions *opt)
{
  GError *e = NULL;
  HdemNode *root = hdem_config_load_file(opt->config_path, &e);
  for (char **s = opt->sets; root && s && *s; s++)
    if (!hdem_config_set(root, *s, &e)) g_clear_pointer(&root, hdem_node_free);
  if (root && root->kind != HDEM_NODE_MAP) {
    g_set_error(&e, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "%s:1:1: error: an experiment file is a map starting with `hempdem: 1`",
                opt->config_path);
    g_clear_pointer(&root, hdem_node_free);
  }
  if (!root) {
    g_printerr("%s\n", e->message);
    g_error_free(e);
  }
  return root;
}

/* Every member validated (schema and parameter tables) before anything is
 * written, so a typo in member 7 costs nothing. */
static gboolean
validate_members(const GPtrArray *members, const HdemRunOptions *opt, const HdemRegistry *reg)
{
  for (guint m = 0; m < members->len; m++) {
    const HdemSweepMember *mem = g_ptr_array_index(members, m);
    GError *e = NULL;
    HdemSim *sim =
        hdem_experiment_setup(hdem_node_copy(mem->config), opt->config_path, reg, FALSE, &e);
    if (!sim) {
      if (members->len > 1) g_printerr("sweep member %u: ", m);
      g_printerr("%s\n", e->message);
      g_error_free(e);
      return FALSE;
    }
    hdem_sim_free(sim);
  }
  return TRUE;
}

/* Everything before the first member runs: the file with --set applied, the
 * plugins, the sweep members, each member validated. Prints what is wrong. */
typedef struct {
  HdemNode *root;
  HdemRegistry *reg;
  GPtrArray *members; /* HdemSweepMember * */
} Prepared;

static void
prepared_clear(Prepared *p)
{
  if (p->members) g_ptr_array_free(p->members, TRUE);
  hdem_registry_free(p->reg);
  hdem_node_free(p->root);
}

static gboolean
prepare(const HdemRunOptions *opt, Prepared *p)
{
  memset(p, 0, sizeof *p);
  if (!(p->root = load_config(opt))) return FALSE;
  GError *e = NULL;
  p->reg = hdem_registry_for(p->root, opt->config_path, opt->plugin_path, &e);
  if (p->reg) p->members = hdem_sweep_expand(p->root, &e);
  if (!p->members || !validate_members(p->members, opt, p->reg)) {
    if (e) g_printerr("%s\n", e->message);
    g_clear_error(&e);
    prepared_clear(p);
    return FALSE;
  }
  return TRUE;
}

/* ---------------- the run loop ---------------- */

typedef struct {
  double every;     /* > 0 s, < 0 -steps, NAN never */
  double next_time; /* s, for time intervals */
} Schedule;

static gboolean
schedule_due(Schedule *s, gint64 step, double time, double dt)
{
  if (isnan(s->every)) return FALSE;
  if (s->every < 0) return step % (gint64)(-s->every) == 0;
  if (time + 0.5 * dt < s->next_time) return FALSE;
  while (s->next_time <= time + 0.5 * dt) s->next_time += s->every;
  return TRUE;
}

/* Whether the coming step will end on a sample. */
static gboolean
schedule_next_due(const Schedule *s, gint64 step, double time, double dt)
{
  if (isnan(s->every)) return FALSE;
  if (s->every < 0) return (step + 1) % (gint64)(-s->every) == 0;
  return time + dt + 0.5 * dt >= s->next_time;
}

static void
progress(const HdemSim *sim, double start, gboolean final)
{
  double frac = isfinite(sim->duration)       ? sim->time / sim->duration
                : sim->max_steps < G_MAXINT64 ? (double)sim->step / (double)sim->max_steps
                                              : NAN;
  double elapsed = (g_get_monotonic_time() - start) / 1e6;
  char eta[32] = "";
  if (isfinite(frac) && frac > 0.001) {
    int left = (int)(elapsed * (1 - frac) / frac);
    g_snprintf(eta, sizeof eta, " ETA %d:%02d:%02d", left / 3600, left / 60 % 60, left % 60);
  }
  const int width = 30;
  int fill = isfinite(frac) ? (int)(CLAMP(frac, 0, 1) * width) : 0;
  char bar[64];
  for (int k = 0; k < width; k++) bar[k] = k < fill ? '#' : '.';
  bar[width] = '\0';
  fprintf(stderr, "\r[%s] %5.1f%% t=%.4g s step %" G_GINT64_FORMAT "%s   ", bar,
          isfinite(frac) ? 100 * frac : 0.0, sim->time, sim->step, eta);
  if (final) fprintf(stderr, "\n");
  fflush(stderr);
}

static gboolean
finished(HdemSim *sim, GError **error)
{
  if (sim->stop_requested) return TRUE;
  if (sim->step >= sim->max_steps) {
    if (!sim->stop_reason) sim->stop_reason = g_strdup("solver.max_steps reached");
    return TRUE;
  }
  if (sim->time >= sim->duration - 0.5 * sim->dt) {
    if (!sim->stop_reason) sim->stop_reason = g_strdup("solver.duration reached");
    return TRUE;
  }
  const HdemMachineClass *mc = sim->machine_cls;
  if (mc->finished) {
    int r = mc->finished(sim->machine, sim);
    if (r < 0) {
      GError *e = hdem_sim_take_error(sim, "finished");
      hdem_propagate_prefixed(error, e, "machine %s, finished: ", mc->name);
      return TRUE;
    }
    if (r > 0) {
      if (!sim->stop_reason) sim->stop_reason = g_strdup_printf("machine %s finished", mc->name);
      return TRUE;
    }
  }
  return FALSE;
}

static gboolean
write_summary(HdemSim *sim, const char *dir, const char *status, const char *error, double wall,
              GError **err)
{
  HdemJson *j = hdem_json_new();
  hdem_summary_write(j, sim, status, error, wall);
  char *text = hdem_json_finish(j);
  char *path = g_build_filename(dir, "summary.json", NULL);
  gboolean ok = hdem_write_file_atomic(path, text, err);
  g_free(path);
  g_free(text);
  return ok;
}

/* Runs one set-up simulation in `dir`; returns "completed" or "failed". */
static const char *
run_sim(HdemSim *sim, const char *dir, gboolean show_progress, char **error_out)
{
  gint64 start = g_get_monotonic_time();
  GError *e = NULL;
  HdemResults *res = NULL;
  gboolean ok = g_mkdir_with_parents(dir, 0755) == 0;
  if (!ok)
    g_set_error(&e, G_FILE_ERROR, g_file_error_from_errno(errno), "cannot create %s: %s", dir,
                g_strerror(errno));
  char *h5 = g_build_filename(dir, "results.h5", NULL);
  ok = ok && (res = hdem_results_create(h5, &e)) != NULL;
  g_free(h5);
  if (ok) {
    char *yaml = hdem_node_to_yaml(sim->config);
    ok = hdem_results_write_config(res, yaml, &e) && hdem_walls_write(sim, res, &e);
    g_free(yaml);
  }
  Schedule hist = {sim->output.history_every, 0.0};
  Schedule snap = {sim->output.snapshot_every, 0.0};
  int snapshots = 0;
  gint64 snapshot_at = -1; /* step of the last snapshot */
  gint64 last_flush = g_get_monotonic_time(), last_progress = 0;
  gint64 sampled_at = -1;
  if (ok && schedule_due(&hist, 0, 0.0, sim->dt)) {
    ok = hdem_histories_sample(sim, &e);
    sampled_at = 0;
  }
  if (ok && schedule_due(&snap, 0, 0.0, sim->dt)) {
    ok = hdem_snapshot_write(sim, res, snapshots++, &e);
    snapshot_at = 0;
  }
  gint64 loop_start = g_get_monotonic_time();
  while (ok && !finished(sim, &e)) {
    sim->want_energy = schedule_next_due(&hist, sim->step, sim->time, sim->dt);
    ok = hdem_sim_step(sim, &e);
    if (ok && schedule_due(&hist, sim->step, sim->time, sim->dt)) {
      ok = hdem_histories_sample(sim, &e);
      sampled_at = sim->step;
    }
    if (ok && schedule_due(&snap, sim->step, sim->time, sim->dt)) {
      ok = hdem_snapshot_write(sim, res, snapshots++, &e);
      snapshot_at = sim->step;
    }
    gint64 now = g_get_monotonic_time();
    if (ok && now - last_flush > 2 * G_USEC_PER_SEC) {
      ok = hdem_histories_flush(sim, res, &e);
      last_flush = now;
    }
    if (show_progress && now - last_progress > G_USEC_PER_SEC / 4) {
      progress(sim, (double)start, FALSE);
      last_progress = now;
    }
  }
  sim->loop_time = (g_get_monotonic_time() - loop_start) / 1e6;
  if (e == NULL && ok && sampled_at != sim->step) ok = hdem_histories_sample(sim, &e);
  if (show_progress) progress(sim, (double)start, TRUE);
  gboolean run_ok = ok && e == NULL;
  const HdemMachineClass *mc = sim->machine_cls;
  if (run_ok && mc->summarize && mc->summarize(sim->machine, sim) != HDEM_OK) {
    GError *se = hdem_sim_take_error(sim, "summarize");
    hdem_propagate_prefixed(&e, se, "machine %s, summarize: ", mc->name);
    run_ok = FALSE;
  }
  if (sim->worst_overlap_ratio > sim->max_overlap_warn)
    hdem_sim_warn(sim,
                  "max overlap %.1f%% of radius at t=%g s (%" G_GINT64_FORMAT
                  " contact evaluations above %.0f%%)",
                  100 * sim->worst_overlap_ratio, sim->worst_overlap_time, sim->overlap_warnings,
                  100 * sim->max_overlap_warn);
  /* whatever happened, keep what was measured */
  GError *fe = NULL;
  if (res) {
    gboolean flushed =
        hdem_histories_flush(sim, res, &fe) &&
        (!run_ok || snapshot_at == sim->step || hdem_snapshot_write(sim, res, snapshots++, &fe));
    flushed = flushed && hdem_breakage_write(sim, res, &fe);
    for (guint k = 0; flushed && k < sim->results->len; k++) {
      const HdemResult *r = &g_array_index(sim->results, HdemResult, k);
      flushed = hdem_results_summary(res, r->name, r->value, r->unit, &fe);
    }
    if (!flushed && !e) e = g_steal_pointer(&fe);
    g_clear_error(&fe);
    hdem_results_close(res);
  }
  const char *status = e ? "failed" : "completed";
  double wall = (g_get_monotonic_time() - start) / 1e6;
  if (g_file_test(dir, G_FILE_TEST_IS_DIR) &&
      !write_summary(sim, dir, status, e ? e->message : NULL, wall, &fe)) {
    g_printerr("hempdem: %s\n", fe->message);
    g_clear_error(&fe);
    if (!e) status = "failed";
  }
  if (e) {
    *error_out = g_strdup(e->message);
    g_error_free(e);
  }
  return status;
}

static char *
member_dir(const char *base, guint index, guint count)
{
  if (count == 1) return g_strdup(base);
  char name[16];
  g_snprintf(name, sizeof name, "%03u", index);
  return g_build_filename(base, name, NULL);
}

int
hdem_cmd_run(const HdemRunOptions *opt)
{
  Prepared p;
  if (!prepare(opt, &p)) return HDEM_EXIT_INPUT;
  HdemRegistry *reg = p.reg;
  GPtrArray *members = p.members;
  GError *e = NULL;
  gboolean show_progress = !opt->quiet && isatty(STDERR_FILENO);
  HdemSweep *sweep = hdem_sweep_new();
  char *base = NULL, *name = NULL;
  const HdemMachineClass *machine = NULL;
  int exit_code = HDEM_EXIT_OK;
  for (guint m = 0; m < members->len; m++) {
    const HdemSweepMember *mem = g_ptr_array_index(members, m);
    HdemSim *sim =
        hdem_experiment_setup(hdem_node_copy(mem->config), opt->config_path, reg, TRUE, &e);
    if (!base) {
      /* the sweep's directory: --out, else the first member's output.dir */
      HdemSim *probe = sim ? NULL
                           : hdem_experiment_setup(hdem_node_copy(mem->config), opt->config_path,
                                                   reg, FALSE, NULL);
      const HdemSim *s = sim ? sim : probe;
      base = g_strdup(opt->out_dir ? opt->out_dir : s ? s->output.dir : "out");
      name = g_strdup(s ? s->name : "experiment");
      machine = s ? s->machine_cls : NULL;
      hdem_sim_free(probe);
    }
    char *dir = member_dir(base, m, members->len);
    if (!opt->quiet && members->len > 1)
      g_printerr("hempdem: sweep member %u of %u -> %s\n", m + 1, members->len, dir);
    if (!sim) {
      g_printerr("%s\n", e->message);
      hdem_sweep_add(sweep, mem, dir, "failed", e->message, NULL);
      g_clear_error(&e);
      exit_code = HDEM_EXIT_FAILED;
      g_free(dir);
      continue;
    }
    char *error = NULL;
    const char *status = run_sim(sim, dir, show_progress, &error);
    if (error) {
      g_printerr("hempdem: run failed: %s\n", error);
      exit_code = HDEM_EXIT_FAILED;
    } else if (!opt->quiet) {
      g_printerr("hempdem: %s: %s, %" G_GINT64_FORMAT " steps, t = %g s -> %s\n", sim->name, status,
                 sim->step, sim->time, dir);
    }
    char *leaf = g_path_get_basename(dir);
    hdem_sweep_add(sweep, mem, leaf, status, error, sim);
    g_free(leaf);
    g_free(error);
    g_free(dir);
    hdem_sim_free(sim);
  }
  if (members->len > 1) {
    if (machine && machine->analyze) {
      HdemSim *ctx = hdem_sim_new(NULL, opt->config_path, reg, hdem_host());
      if (machine->analyze(ctx, sweep) != HDEM_OK) {
        GError *ae = hdem_sim_take_error(ctx, "analyze");
        g_printerr("hempdem: machine %s, analyze: %s\n", machine->name, ae->message);
        g_error_free(ae);
        exit_code = HDEM_EXIT_FAILED;
      }
      hdem_sim_free(ctx);
    }
    HdemJson *j = hdem_json_new();
    hdem_sweep_write(j, sweep, name, machine ? machine->name : NULL,
                     exit_code == HDEM_EXIT_OK ? "completed" : "failed");
    char *text = hdem_json_finish(j);
    char *path = g_build_filename(base, "summary.json", NULL);
    if (g_mkdir_with_parents(base, 0755) != 0 || !hdem_write_file_atomic(path, text, &e)) {
      g_printerr("hempdem: %s\n", e ? e->message : g_strerror(errno));
      g_clear_error(&e);
      exit_code = HDEM_EXIT_FAILED;
    }
    g_free(path);
    g_free(text);
  }
  hdem_sweep_free(sweep);
  g_free(base);
  g_free(name);
  prepared_clear(&p);
  return exit_code;
}

int
hdem_cmd_check(const HdemRunOptions *opt)
{
  Prepared p;
  if (!prepare(opt, &p)) return HDEM_EXIT_INPUT;
  /* then the machine's own setup (walls, particles) of every member */
  int code = HDEM_EXIT_OK;
  for (guint m = 0; m < p.members->len; m++) {
    const HdemSweepMember *mem = g_ptr_array_index(p.members, m);
    GError *e = NULL;
    HdemSim *sim =
        hdem_experiment_setup(hdem_node_copy(mem->config), opt->config_path, p.reg, TRUE, &e);
    if (!sim) {
      g_printerr("%s\n", e->message);
      g_error_free(e);
      code = HDEM_EXIT_INPUT;
      break;
    }
    if (!opt->quiet)
      g_printerr("%s: ok: %s, machine %s, %" G_GINT64_FORMAT " balls, %u walls, dt = %g s%s\n",
                 opt->config_path, sim->name, sim->machine_cls->name, sim->balls.n,
                 sim->walls.bodies->len, sim->dt, p.members->len > 1 ? " (sweep member)" : "");
    hdem_sim_free(sim);
  }
  prepared_clear(&p);
  return code;
}
