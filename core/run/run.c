/* run.c — `hempdem run` / `hempdem check`. */
#include "run/run.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <errno.h>
#include <glib/gstdio.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "build/factory.h"
#include "engine/domain.h"
#include "engine/messages.h"
#include "io/checkpoint.h"
#include "io/json.h"
#include "io/sampler.h"
#include "io/reduce.h"
#include "io/summary.h"
#include "io/vtk.h"
#include "io/xdmf.h"
#include "parallel/ranks.h"
#include "parallel/threads.h"
#include "plugin/crash.h"
#include "run/calibrate.h"
#include "run/experiment.h"
#include "run/host.h"
#include "run/sweep.h"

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
    HdemSweepMember *mem = g_ptr_array_index(members, m);
    GError *e = NULL;
    HdemSim *sim =
        hdem_experiment_setup(hdem_node_copy(mem->config), opt->config_path, reg, FALSE, &e);
    if (!sim) {
      if (members->len > 1) g_printerr("sweep member %u: ", m);
      g_printerr("%s\n", e->message);
      g_error_free(e);
      return FALSE;
    }
    /* the unit of each swept parameter, as the table that read it says
     * (summary.json param_values: a bare number is in it) */
    if (mem->paths && !mem->units) {
      mem->units = g_ptr_array_new();
      for (guint k = 0; k < mem->paths->len; k++) {
        const HdemNode *n = hdem_config_get(sim->config, g_ptr_array_index(mem->paths, k));
        g_ptr_array_add(mem->units, n ? (gpointer)n->unit : NULL);
      }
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
  GPtrArray *members;  /* HdemSweepMember * */
  HdemCalibration cal; /* `calibrate:` (parameter NULL when absent) */
} Prepared;

static void
prepared_clear(Prepared *p)
{
  hdem_calibration_clear(&p->cal);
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
  if (!hdem_calibration_read(p->root, &p->cal, &e)) {
    g_printerr("%s\n", e->message);
    g_error_free(e);
    prepared_clear(p);
    return FALSE;
  }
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

/* What a run shows on stderr while it runs: nothing (--quiet, or a member
 * among others), a progress bar (a terminal) or, for logs, a progress line
 * every progress_line_every() seconds. */
typedef enum { PROGRESS_NONE, PROGRESS_BAR, PROGRESS_LINES } Progress;

/* Seconds between progress lines: $HEMPDEM_PROGRESS_EVERY, else 30. */
static double
progress_line_every(void)
{
  const char *env = g_getenv("HEMPDEM_PROGRESS_EVERY");
  double s = env ? g_ascii_strtod(env, NULL) : 0;
  return s > 0 ? s : 30;
}

static Progress
progress_mode(const HdemRunOptions *opt)
{
  return opt->quiet ? PROGRESS_NONE : isatty(STDERR_FILENO) ? PROGRESS_BAR : PROGRESS_LINES;
}

/* Fraction of the run done (NAN when it has no end) and " ETA h:mm:ss". */
static double
progress_eta(const HdemRun *run, double start, char eta[32])
{
  double frac = isfinite(run->duration)       ? run->time / run->duration
                : run->max_steps < G_MAXINT64 ? (double)run->step / (double)run->max_steps
                                              : NAN;
  double elapsed = (g_get_monotonic_time() - start) / 1e6;
  eta[0] = '\0';
  if (isfinite(frac) && frac > 0.001) {
    int left = (int)(elapsed * (1 - frac) / frac);
    g_snprintf(eta, 32, " ETA %d:%02d:%02d", left / 3600, left / 60 % 60, left % 60);
  }
  return frac;
}

/* One line for a log (stderr not a terminal). */
static void
progress_line(const HdemRun *run, const char *dir, double start)
{
  char eta[32];
  double frac = progress_eta(run, start, eta);
  g_printerr("hempdem: %s: step %" G_GINT64_FORMAT ", t = %.4g s", dir, run->step, run->time);
  if (isfinite(frac)) g_printerr(" (%.1f %%)%s", 100 * frac, eta);
  g_printerr("\n");
}

/* Prints the warnings from index `told` on, as they arise; returns their count. */
static guint
tell_warnings(const HdemMeasures *m, const char *dir, guint told, gboolean bar)
{
  for (guint k = told; k < m->warnings->len; k++)
    g_printerr("%shempdem: %s: warning: %s\n", bar ? "\n" : "", dir,
               (const char *)g_ptr_array_index(m->warnings, k));
  return m->warnings->len;
}

static void
progress(const HdemRun *run, double start, gboolean final)
{
  char eta[32];
  double frac = progress_eta(run, start, eta);
  const int width = 30;
  int fill = isfinite(frac) ? (int)(CLAMP(frac, 0, 1) * width) : 0;
  char bar[64];
  for (int k = 0; k < width; k++) bar[k] = k < fill ? '#' : '.';
  bar[width] = '\0';
  fprintf(stderr, "\r[%s] %5.1f%% t=%.4g s step %" G_GINT64_FORMAT "%s   ", bar,
          isfinite(frac) ? 100 * frac : 0.0, run->time, run->step, eta);
  if (final) fprintf(stderr, "\n");
  fflush(stderr);
}

/* Whether the run is stopped or at solver.max_steps or solver.duration (then
 * with that stop reason, unless it has one). */
static gboolean
limit_reached(HdemRun *run)
{
  if (run->stop_requested) return TRUE;
  if (run->step >= run->max_steps) {
    if (!run->stop_reason) run->stop_reason = g_strdup("solver.max_steps reached");
    return TRUE;
  }
  if (run->time >= run->duration - 0.5 * run->dt) {
    if (!run->stop_reason) run->stop_reason = g_strdup("solver.duration reached");
    return TRUE;
  }
  return FALSE;
}

static gboolean
finished(HdemSim *sim, GError **error)
{
  if (limit_reached(&sim->run)) return TRUE;
  const HdemMachineClass *mc = sim->machine_cls;
  if (mc->finished) {
    gboolean clean = sim->run.error == NULL;
    HdemCrashFrame saved = hdem_crash_enter(sim->machine_plugin, "finished");
    int r = mc->finished(sim->machine, sim);
    hdem_crash_leave(saved);
    if (clean &&
        sim->run.error) { /* the hook reported an error: the run fails, whatever it returned */
      GError *e = hdem_sim_take_error(sim, "finished");
      hdem_propagate_prefixed(error, e, "machine %s, finished: ", mc->name);
      return TRUE;
    }
    if (r != 0) {
      if (!sim->run.stop_reason)
        sim->run.stop_reason = g_strdup_printf("machine %s finished", mc->name);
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

static gboolean
snapshot_write_here(HdemSim *sim, HdemResults *res, HdemVtk *vtk, HdemXdmf *xdmf, int index,
                    GError **error)
{
  if (!hdem_snapshot_write(sim, res, index, error)) return FALSE;
  if (xdmf && !(hdem_results_flush(res, error) &&
                hdem_xdmf_add(xdmf, index, sim->run.time, (gsize)sim->balls.n, error)))
    return FALSE;
  return vtk == NULL || hdem_vtk_write(vtk, sim, index, error);
}

/* Snapshot `index` of the current state: results.h5 (flushed for the
 * .xdmf that refers to it), results.xdmf and the VTK files when enabled.
 * Over MPI ranks every rank calls it, rank 0 (res != NULL) writes. */
static gboolean
snapshot_write(HdemSim *sim, HdemResults *res, HdemVtk *vtk, HdemXdmf *xdmf, int index,
               GError **error)
{
  if (sim->domain) {
    hdem_domain_gather_begin(sim);
    gboolean ok = !res || snapshot_write_here(sim, res, vtk, xdmf, index, error);
    hdem_domain_gather_end(sim);
    return hdem_mpi_all(ok);
  }
  return snapshot_write_here(sim, res, vtk, xdmf, index, error);
}

/* ---------------- stops and checkpoints ---------------- */

/* SIGINT / SIGTERM received (its number), 0 none. The handler only sets it;
 * the loop finishes the step, writes a checkpoint and summary.json. A second
 * signal takes the default action (and kills the member processes first). */
static volatile sig_atomic_t stop_signal;
static volatile pid_t child_pids[HDEM_MAX_JOBS]; /* running member processes (sweep parent) */
static gint64 stop_at_step = -1;                 /* --stop-at-step: a SIGINT after that step */
static gboolean run_stopped;                     /* a simulation (or a member) was stopped */

static void
on_signal(int sig)
{
  if (stop_signal) {
    for (int k = 0; k < HDEM_MAX_JOBS; k++)
      if (child_pids[k] > 0) kill(child_pids[k], SIGKILL);
    struct sigaction dfl;
    memset(&dfl, 0, sizeof dfl);
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, NULL);
    raise(sig);
    return;
  }
  stop_signal = sig;
}

/* `restart`: interrupted system calls restart (a running simulation);
 * without, waitpid returns EINTR so a sweep's parent can pass the stop on. */
static void
install_signals(gboolean restart)
{
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = restart ? SA_RESTART : 0;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

/* The exit status of a stop: 128 + the signal (--stop-at-step: as SIGINT). */
static int
stop_exit_code(void)
{
  return stop_signal == SIGTERM ? HDEM_EXIT_SIGTERM : HDEM_EXIT_SIGINT;
}

static gboolean
stop_wanted(const HdemSim *sim)
{
  if (stop_at_step >= 0 && sim->run.step >= stop_at_step && !stop_signal) stop_signal = SIGINT;
  return stop_signal != 0;
}

static void
run_state_init(HdemRunState *rs)
{
  memset(rs, 0, sizeof *rs);
  rs->snapshot_at = rs->sampled_at = -1;
  rs->snap_time = g_array_new(FALSE, FALSE, sizeof(double));
  rs->snap_balls = g_array_new(FALSE, FALSE, sizeof(gint64));
}

/* The last checkpoint written (or resumed from), for the messages. */
typedef struct {
  gint64 step; /* -1 none */
  double time;
  char *path;
} LastCheckpoint;

static gboolean
checkpoint_now(HdemSim *sim, HdemResults *res, HdemRunState *rs, const Schedule *hist,
               const Schedule *snap, const Schedule *ck, const char *dir, LastCheckpoint *last,
               GError **error)
{
  /* results.h5 holds every row the checkpoint counts as flushed */
  if (!hdem_histories_flush(&sim->measures, res, error)) return FALSE;
  rs->hist_next = hist->next_time;
  rs->snap_next = snap->next_time;
  rs->ck_next = ck->next_time;
  if (!hdem_checkpoint_write(sim, rs, dir, error)) return FALSE;
  last->step = sim->run.step;
  last->time = sim->run.time;
  if (!last->path) last->path = g_build_filename(dir, "checkpoint.h5", NULL);
  return TRUE;
}

/* Runs one set-up simulation in `dir` (continuing from `resumed` when not
 * NULL: the state restored from its checkpoint); returns "completed",
 * "stopped" or "failed". */
static const char *
run_sim(HdemSim *sim, const char *dir, Progress shown, HdemRunState *resumed, char **error_out)
{
  gboolean show_progress = shown == PROGRESS_BAR;
  gint64 start = g_get_monotonic_time();
  GError *e = NULL;
  HdemResults *res = NULL;
  gboolean ok = g_mkdir_with_parents(dir, 0755) == 0;
  if (!ok)
    g_set_error(&e, G_FILE_ERROR, g_file_error_from_errno(errno), "cannot create %s: %s", dir,
                g_strerror(errno));
  HdemRunState own;
  run_state_init(&own);
  HdemRunState *rs = resumed ? resumed : &own;
  char *h5 = g_build_filename(dir, "results.h5", NULL);
  gboolean writer = !sim->domain || hdem_mpi_rank() == 0; /* over MPI ranks, rank 0 writes */
  if (ok && writer && resumed) {
    ok = (res = hdem_results_open_resume(h5, rs->snapshots, &e)) != NULL;
    if (ok) { /* the experiment as continued (--resume --set may have changed its end) */
      char *yaml = hdem_node_to_yaml(sim->config);
      ok = hdem_results_write_config(res, yaml, &e);
      g_free(yaml);
    }
    for (guint k = 0; ok && k < sim->measures.histories->len; k++) {
      HdemHistory *h = g_ptr_array_index(sim->measures.histories, k);
      int handle = hdem_results_history_reopen(res, h->name, h->flushed, &e);
      ok = handle != -1;
      h->h5 = handle >= 0 ? handle : -1;
    }
  } else if (ok && writer) {
    ok = (res = hdem_results_create(h5, &e)) != NULL;
    if (ok) {
      char *yaml = hdem_node_to_yaml(sim->config);
      ok = hdem_results_write_config(res, yaml, &e) && hdem_walls_write(sim, res, &e) &&
           hdem_results_strings(res, "/", "materials", sim->materials.n,
                                (const char *const *)sim->materials.names, &e);
      g_free(yaml);
    }
  }
  g_free(h5);
  if (ok && writer && !resumed) hdem_vtk_clear(dir); /* no pictures of an earlier run */
  HdemVtk *vtk = NULL;
  HdemXdmf *xdmf = sim->output.xdmf && writer ? hdem_xdmf_new(dir, "results.h5") : NULL;
  for (guint k = 0; ok && xdmf && resumed && k < rs->snap_time->len; k++)
    ok = hdem_xdmf_add(xdmf, (int)k, g_array_index(rs->snap_time, double, k),
                       (gsize)g_array_index(rs->snap_balls, gint64, k), &e);
  if (ok && sim->output.vtk && writer) ok = (vtk = hdem_vtk_new(dir, &e)) != NULL;
  for (guint k = 0; vtk && resumed && k < rs->snap_time->len; k++)
    hdem_vtk_add_existing(vtk, (int)k, g_array_index(rs->snap_time, double, k));
  if (sim->domain && !hdem_mpi_all(ok) && ok) { /* no rank runs on when rank 0 cannot write */
    g_set_error(&e, G_FILE_ERROR, G_FILE_ERROR_FAILED, "rank 0 could not create the results in %s",
                dir);
    ok = FALSE;
  }
  Schedule hist = {sim->output.history_every, rs->hist_next};
  Schedule snap = {sim->output.snapshot_every, rs->snap_next};
  Schedule ck = {sim->output.checkpoint_every, rs->ck_next};
  double ck_wall = sim->output.checkpoint_wall;
  LastCheckpoint last = {-1, 0.0, NULL};
  if (resumed) {
    last.step = sim->run.step;
    last.time = sim->run.time;
    last.path = g_build_filename(dir, "checkpoint.h5", NULL);
  }
  gint64 last_flush = g_get_monotonic_time(), last_progress = 0, last_ck_wall = last_flush;
  gint64 last_line = last_flush, line_every = (gint64)(progress_line_every() * G_USEC_PER_SEC);
  /* warnings are printed as they arise (rank 0 writes for all) and listed at the end */
  guint told = writer ? tell_warnings(&sim->measures, dir, 0, FALSE) : G_MAXUINT;
#define SNAPSHOT()                                                                                 \
  do {                                                                                             \
    ok = snapshot_write(sim, res, vtk, xdmf, (int)rs->snapshots++, &e);                            \
    rs->snapshot_at = sim->run.step;                                                               \
    double t_ = sim->run.time;                                                                     \
    gint64 n_ = hdem_sim_ball_total(sim);                                                          \
    g_array_append_val(rs->snap_time, t_);                                                         \
    g_array_append_val(rs->snap_balls, n_);                                                        \
  } while (0)
  if (ok && !resumed && schedule_due(&hist, 0, 0.0, sim->run.dt)) {
    ok = hdem_histories_sample(sim, &e);
    rs->sampled_at = 0;
  }
  if (ok && !resumed && schedule_due(&snap, 0, 0.0, sim->run.dt)) SNAPSHOT();
  /* between writes results.h5 is closed, readable while the run goes on */
  if (ok && res) ok = hdem_results_park(res, &e);
  gboolean stopped = FALSE;
  gint64 loop_start = g_get_monotonic_time();
  while (ok && !finished(sim, &e)) {
    sim->measures.want_energy = schedule_next_due(&hist, sim->run.step, sim->run.time, sim->run.dt);
    ok = hdem_sim_step(sim, &e);
    if (ok && schedule_due(&hist, sim->run.step, sim->run.time, sim->run.dt)) {
      ok = hdem_histories_sample(sim, &e);
      rs->sampled_at = sim->run.step;
    }
    gboolean wrote = ok && schedule_due(&snap, sim->run.step, sim->run.time, sim->run.dt);
    if (wrote) SNAPSHOT();
    gint64 now = g_get_monotonic_time();
    gboolean ck_due = schedule_due(&ck, sim->run.step, sim->run.time, sim->run.dt);
    if (!isnan(ck_wall) && (double)(now - last_ck_wall) >= ck_wall * G_USEC_PER_SEC) ck_due = TRUE;
    if (ok && ck_due) {
      ok = checkpoint_now(sim, res, rs, &hist, &snap, &ck, dir, &last, &e);
      last_ck_wall = last_flush = now;
      wrote = TRUE;
    }
    if (ok && now - last_flush > 2 * G_USEC_PER_SEC) {
      ok = hdem_histories_flush(&sim->measures, res, &e);
      last_flush = now;
      wrote = TRUE;
    }
    if (ok && wrote && res) ok = hdem_results_park(res, &e);
    if (show_progress && now - last_progress > G_USEC_PER_SEC / 4) {
      progress(&sim->run, (double)start, FALSE);
      last_progress = now;
    }
    if (shown == PROGRESS_LINES && now - last_line >= line_every) {
      progress_line(&sim->run, dir, (double)start);
      last_line = now;
    }
    if (sim->measures.warnings->len > told)
      told = tell_warnings(&sim->measures, dir, told, show_progress);
    if (ok && stop_wanted(sim)) {
      stopped = TRUE;
      break;
    }
  }
#undef SNAPSHOT
  sim->run.loop_time = (g_get_monotonic_time() - loop_start) / 1e6;
  if (stopped && last.step != sim->run.step &&
      !sim->domain) /* the state at the stop, to resume from */
    ok = checkpoint_now(sim, res, rs, &hist, &snap, &ck, dir, &last, &e);
  /* a run that checkpoints keeps the state at its end, before the closing
   * sample and snapshot (which a continued run cuts back), so that
   * `--resume DIR --set solver.duration=...` goes on from there */
  gboolean checkpoints = !isnan(ck.every) || !isnan(ck_wall);
  if (!stopped && ok && e == NULL && res && !sim->domain && checkpoints &&
      last.step != sim->run.step)
    ok = checkpoint_now(sim, res, rs, &hist, &snap, &ck, dir, &last, &e);
  if (stopped && !sim->run.stop_reason) /* after the checkpoint: the resumed run has none */
    sim->run.stop_reason =
        g_strdup(stop_at_step >= 0 && sim->run.step >= stop_at_step ? "--stop-at-step reached"
                 : stop_signal == SIGTERM                           ? "SIGTERM"
                                                                    : "SIGINT");
  if (e && last.step >= 0) {
    char *msg = g_strdup_printf("%s (the last good checkpoint is %s, step %" G_GINT64_FORMAT
                                ", t = %g s: hempdem run --resume %s continues from it)",
                                e->message, last.path, last.step, last.time, dir);
    g_free(e->message);
    e->message = msg;
  }
  if (e == NULL && ok && !stopped && rs->sampled_at != sim->run.step)
    ok = hdem_histories_sample(sim, &e);
  if (show_progress) progress(&sim->run, (double)start, TRUE);
  gboolean run_ok = ok && e == NULL;
  const HdemMachineClass *mc = sim->machine_cls;
  HdemCrashFrame saved = hdem_crash_enter(sim->machine_plugin, "summarize");
  int summarized = run_ok && mc->summarize ? mc->summarize(sim->machine, sim) : HDEM_OK;
  hdem_crash_leave(saved);
  if (summarized != HDEM_OK) {
    GError *se = hdem_sim_take_error(sim, "summarize");
    if (stopped) { /* results of a protocol cut short may not exist: none then */
      g_error_free(se);
    } else {
      hdem_propagate_prefixed(&e, se, "machine %s, summarize: ", mc->name);
      run_ok = FALSE;
    }
  }
  hdem_outflow_summarize(sim); /* what passed, also when the run failed on the way */
  hdem_factories_summarize(sim);
  hdem_reductions_compute(sim, hdem_node_lookup(sim->config, "results"));
  if (sim->stats.worst_overlap_ratio > sim->solver.max_overlap_warn)
    hdem_sim_warn(sim,
                  "max overlap %.1f%% of radius at t=%g s (%" G_GINT64_FORMAT
                  " contact evaluations above %.0f%%)",
                  100 * sim->stats.worst_overlap_ratio, sim->stats.worst_overlap_time,
                  sim->stats.overlap_warnings, 100 * sim->solver.max_overlap_warn);
  /* whatever happened, keep what was measured */
  GError *fe = NULL;
  if (sim->domain) hdem_domain_gather_begin(sim); /* rank 0 writes every rank's balls */
  if (res) {
    gboolean flushed = hdem_histories_flush(&sim->measures, res, &fe);
    if (flushed && run_ok && !stopped && rs->snapshot_at != sim->run.step) {
      flushed = snapshot_write_here(sim, res, vtk, xdmf, (int)rs->snapshots++, &fe); /* gathered */
      rs->snapshot_at = sim->run.step;
    }
    flushed = flushed && hdem_breakage_write(sim, res, &fe);
    flushed = flushed && hdem_outflow_write(sim, res, &fe);
    for (guint k = 0; flushed && k < sim->measures.results->len; k++) {
      const HdemResult *r = &g_array_index(sim->measures.results, HdemResult, k);
      flushed = hdem_results_summary(res, r->name, r->value, r->unit, &fe);
    }
    if (!flushed && !e) e = g_steal_pointer(&fe);
    g_clear_error(&fe);
    hdem_results_close(res);
  }
  hdem_vtk_free(vtk);
  hdem_xdmf_free(xdmf);
  const char *status = e ? "failed" : stopped ? "stopped" : "completed";
  if (stopped) run_stopped = TRUE;
  double wall = (g_get_monotonic_time() - start) / 1e6;
  if (writer && g_file_test(dir, G_FILE_TEST_IS_DIR) &&
      !write_summary(sim, dir, status, e ? e->message : NULL, wall, &fe)) {
    g_printerr("hempdem: %s\n", fe->message);
    g_clear_error(&fe);
    if (!e) status = "failed";
  }
  if (writer && sim->measures.warnings->len > 0) { /* the new ones, then all once more */
    tell_warnings(&sim->measures, dir, told, FALSE);
    g_printerr("hempdem: %s: %u warning%s (in summary.json too):\n", dir,
               sim->measures.warnings->len, sim->measures.warnings->len == 1 ? "" : "s");
    for (guint k = 0; k < sim->measures.warnings->len; k++)
      g_printerr("  - %s\n", (const char *)g_ptr_array_index(sim->measures.warnings, k));
  }
  if (sim->domain) hdem_domain_gather_end(sim);
  if (e) {
    *error_out = g_strdup(e->message);
    g_error_free(e);
  }
  g_free(last.path);
  g_array_free(own.snap_time, TRUE);
  g_array_free(own.snap_balls, TRUE);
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

/* Sets up and runs one member in `dir`; returns its status and, in *sim_out,
 * the finished simulation (NULL when the setup failed). */
static const char *
run_member(const HdemRunOptions *opt, const HdemRegistry *reg, const HdemSweepMember *mem,
           const char *dir, Progress shown, char **error, HdemSim **sim_out)
{
  GError *e = NULL;
  HdemSim *sim =
      hdem_experiment_setup(hdem_node_copy(mem->config), opt->config_path, reg, TRUE, &e);
  *sim_out = sim;
  if (!sim) {
    if (!opt->quiet || hdem_mpi_rank() == 0) g_printerr("%s\n", e->message);
    *error = g_strdup(e->message);
    g_error_free(e);
    return "failed";
  }
  char *unmodelled = hdem_models_unmodelled(sim);
  if (unmodelled)
    hdem_sim_warn(sim,
                  "no `contacts:` entry covers %s: they pass through each other (hempdem check "
                  "refuses this; `model: none` says it is meant)",
                  unmodelled);
  g_free(unmodelled);
  const char *status = run_sim(sim, dir, shown, NULL, error);
  if (*error)
    g_printerr("hempdem: %s: run failed: %s\n", dir, *error);
  else if (!opt->quiet)
    g_printerr("hempdem: %s: %s, %" G_GINT64_FORMAT " steps, t = %g s -> %s\n", sim->name, status,
               sim->run.step, sim->run.time, dir);
  return status;
}

static void
add_result(void *data, const char *name, double value, const char *unit)
{
  HdemResult r = {g_strdup(name), g_strdup(unit), value};
  g_array_append_val((GArray *)data, r);
}

/* A member run by another process (a child, or an MPI rank): it leaves its
 * status and error in DIR/.status, its results in DIR/results.h5. The
 * status file is removed unless `keep`. */
static HdemSweepEntry *
collect_child(HdemSweep *sweep, const HdemSweepMember *mem, const char *dir, int wait_status,
              gboolean keep)
{
  char *path = g_build_filename(dir, ".status", NULL), *text = NULL;
  g_file_get_contents(path, &text, NULL, NULL);
  if (!keep) g_remove(path);
  g_free(path);
  const char *status = "failed";
  char *error = NULL;
  if (text && g_str_has_prefix(text, "completed")) status = "completed";
  if (text && g_str_has_prefix(text, "stopped")) status = "stopped";
  if (text && strchr(text, '\n') && strchr(text, '\n')[1]) error = g_strdup(strchr(text, '\n') + 1);
  if (!text)
    error = g_strdup_printf("the process of this member ended without a status (wait status %d)",
                            wait_status);
  GArray *results = g_array_new(FALSE, TRUE, sizeof(HdemResult));
  char *h5 = g_build_filename(dir, "results.h5", NULL);
  if (strcmp(status, "failed") != 0) hdem_results_read_summary(h5, add_result, results, NULL);
  g_free(h5);
  char *leaf = g_path_get_basename(dir);
  hdem_sweep_add_results(sweep, mem, leaf, status, error, results);
  g_free(leaf);
  for (guint k = 0; k < results->len; k++) {
    g_free(g_array_index(results, HdemResult, k).name);
    g_free(g_array_index(results, HdemResult, k).unit);
  }
  g_array_free(results, TRUE);
  g_free(error);
  g_free(text);
  return g_ptr_array_index(sweep->members, sweep->members->len - 1);
}

/* Writes DIR/.status for collect_child(). */
static void
leave_status(const char *dir, const char *status, const char *error)
{
  char *path = g_build_filename(dir, ".status", NULL);
  char *text = g_strdup_printf("%s\n%s", status, error ? error : "");
  g_file_set_contents(path, text, -1, NULL);
  g_free(text);
  g_free(path);
}

/* The members over the MPI ranks (ranks.h): member m on rank m mod size, each
 * rank running its own one after the other with its threads; then every
 * rank reads every member's status and results from the shared output
 * directory, so that all ranks hold the same sweep. */
static gboolean
run_members_mpi(const HdemRunOptions *opt, const HdemRegistry *reg, const GPtrArray *members,
                char **dirs, HdemSweep *sweep)
{
  guint n = members->len, rank = (guint)hdem_mpi_rank(), size = (guint)hdem_mpi_size();
  for (guint m = rank; m < n; m += size) {
    char *error = NULL;
    HdemSim *sim = NULL;
    g_mkdir_with_parents(dirs[m], 0755);
    if (!opt->quiet && n > 1)
      g_printerr("hempdem: member %u of %u on rank %u -> %s\n", m + 1, n, rank, dirs[m]);
    const char *status = stop_signal ? "not started"
                                     : run_member(opt, reg, g_ptr_array_index(members, m), dirs[m],
                                                  PROGRESS_NONE, &error, &sim);
    leave_status(dirs[m], status, error);
    g_free(error);
    hdem_sim_free(sim);
  }
  hdem_mpi_barrier();
  gboolean ok = TRUE;
  for (guint m = 0; m < n; m++) {
    HdemSweepEntry *e = collect_child(sweep, g_ptr_array_index(members, m), dirs[m], 0, TRUE);
    e->rank = (int)(m % size);
    if (n == 1) {
      g_free(e->dir);
      e->dir = g_strdup(".");
    }
    if (strcmp(e->status, "completed") != 0) {
      ok = FALSE;
      if (rank == 0)
        g_printerr("hempdem: member %s %s on rank %d%s%s\n", e->dir, e->status, e->rank,
                   e->error ? ": " : "", e->error ? e->error : "");
    }
  }
  hdem_mpi_barrier(); /* every rank has read the status files */
  if (rank == 0)
    for (guint m = 0; m < n; m++) {
      char *path = g_build_filename(dirs[m], ".status", NULL);
      g_remove(path);
      g_free(path);
    }
  return ok;
}

/* One experiment over all MPI ranks by domain decomposition (domain.h):
 * every rank runs it on its share of the balls, rank 0 writes the results. */
static gboolean
run_decomposed(const HdemRunOptions *opt, const HdemRegistry *reg, const HdemSweepMember *mem,
               const char *dir)
{
  int rank = hdem_mpi_rank();
  if (!opt->quiet && rank == 0)
    g_printerr("hempdem: one experiment over %d MPI ranks (domain decomposition) -> %s\n",
               hdem_mpi_size(), dir);
  HdemRunOptions quiet = *opt;
  quiet.quiet = opt->quiet || rank != 0;
  hdem_experiment_decompose(TRUE);
  char *error = NULL;
  HdemSim *sim = NULL;
  const char *status = run_member(&quiet, reg, mem, dir,
                                  rank == 0 ? progress_mode(opt) : PROGRESS_NONE, &error, &sim);
  hdem_experiment_decompose(FALSE);
  gboolean ok = strcmp(status, "completed") == 0;
  g_free(error);
  hdem_sim_free(sim);
  return hdem_mpi_all(ok);
}

/* Runs members[0..n) into dirs[0..n), `jobs` at a time as separate
 * processes when jobs > 1 (always as processes when `fork_always`, so a
 * parent that forks again never has OpenMP threads). Returns FALSE when a
 * member failed. */
static gboolean
run_members(const HdemRunOptions *opt, const HdemRegistry *reg, const GPtrArray *members,
            char **dirs, int jobs, gboolean fork_always, HdemSweep *sweep)
{
  guint n = members->len;
  gboolean ok = TRUE;
  if (hdem_mpi_size() > 1) return run_members_mpi(opt, reg, members, dirs, sweep);
  if (jobs <= 1 || (n == 1 && !fork_always)) {
    Progress shown = progress_mode(opt);
    for (guint m = 0; m < n; m++) {
      const HdemSweepMember *mem = g_ptr_array_index(members, m);
      if (stop_signal) { /* stopped: the members after it do not start */
        char *leaf = g_path_get_basename(dirs[m]);
        hdem_sweep_add(sweep, mem, n > 1 ? leaf : ".", "not started", NULL, NULL);
        g_free(leaf);
        ok = FALSE;
        run_stopped = TRUE;
        continue;
      }
      char *dir = g_strdup(dirs[m]), *error = NULL;
      if (!opt->quiet && n > 1) g_printerr("hempdem: member %u of %u -> %s\n", m + 1, n, dir);
      HdemSim *sim = NULL;
      const char *status = run_member(opt, reg, mem, dir, shown, &error, &sim);
      char *leaf = g_path_get_basename(dir);
      hdem_sweep_add(sweep, mem, n > 1 ? leaf : ".", status, error, sim);
      ok &= strcmp(status, "completed") == 0;
      g_free(leaf);
      g_free(error);
      g_free(dir);
      hdem_sim_free(sim);
    }
    return ok;
  }
  /* members as child processes, each with its share of the threads */
  int per_job = MAX(1, hdem_default_threads() / jobs);
  GPid *pids = g_new0(GPid, n);
  guint next = 0, running = 0, done = 0;
  gboolean forwarded = FALSE;
  install_signals(FALSE); /* waitpid returns on a signal */
  int *wait_status = g_new0(int, n);
  fflush(NULL);
  while (done < n) {
    while (running < (guint)jobs && next < n) {
      char *dir = g_strdup(dirs[next]);
      if (stop_signal) { /* stopped: no new members */
        pids[next] = 0;
        wait_status[next] = -2;
        done++;
        next++;
        g_free(dir);
        continue;
      }
      pid_t pid = fork();
      if (pid == 0) {
        /* its own process group: a terminal's Ctrl-C reaches the parent, which passes
         * the stop on once (a second signal would kill the member) */
        setpgid(0, 0);
        for (int k = 0; k < HDEM_MAX_JOBS; k++) child_pids[k] = 0; /* the parent's list, not ours */
        install_signals(TRUE);
        hdem_set_default_threads(per_job);
        char *error = NULL;
        HdemSim *sim = NULL;
        HdemRunOptions quiet = *opt;
        quiet.quiet = TRUE;
        g_mkdir_with_parents(dir, 0755);
        const char *status = run_member(&quiet, reg, g_ptr_array_index(members, next), dir,
                                        PROGRESS_NONE, &error, &sim);
        leave_status(dir, status, error);
        _exit(strcmp(status, "completed") == 0 ? 0
              : strcmp(status, "stopped") == 0 ? stop_exit_code()
                                               : 1);
      }
      if (pid < 0) {
        g_printerr("hempdem: cannot start a process for member %u: %s\n", next, g_strerror(errno));
        pids[next] = 0;
        wait_status[next] = -1;
        done++;
      } else {
        pids[next] = pid;
        for (int k = 0; k < HDEM_MAX_JOBS; k++)
          if (child_pids[k] == 0) {
            child_pids[k] = pid;
            break;
          }
        running++;
        if (!opt->quiet) g_printerr("hempdem: member %u of %u started -> %s\n", next + 1, n, dir);
      }
      g_free(dir);
      next++;
    }
    if (stop_signal && !forwarded) {
      forwarded = TRUE;
      for (guint m = 0; m < next; m++)
        if (pids[m] > 0) kill(pids[m], stop_signal);
    }
    int st = 0;
    pid_t pid = waitpid(-1, &st, 0);
    if (pid < 0 && errno == EINTR) {
      if (stop_signal && !forwarded) { /* pass the stop on to the running members, once */
        forwarded = TRUE;
        for (guint m = 0; m < next; m++)
          if (pids[m] > 0) kill(pids[m], stop_signal);
      }
      continue;
    }
    if (pid < 0) break;
    for (int k = 0; k < HDEM_MAX_JOBS; k++)
      if (child_pids[k] == pid) child_pids[k] = 0;
    for (guint m = 0; m < next; m++)
      if (pids[m] == pid) {
        wait_status[m] = st;
        pids[m] = 0;
        running--;
        done++;
        if (!opt->quiet)
          g_printerr("hempdem: member %u of %u %s\n", m + 1, n,
                     WIFEXITED(st) && WEXITSTATUS(st) == 0 ? "completed"
                     : WIFEXITED(st) && (WEXITSTATUS(st) == HDEM_EXIT_SIGINT ||
                                         WEXITSTATUS(st) == HDEM_EXIT_SIGTERM)
                         ? "stopped"
                         : "failed");
      }
  }
  for (guint m = 0; m < n; m++) {
    char *dir = g_strdup(dirs[m]);
    if (wait_status[m] == -2) { /* never started: the run was stopped */
      char *leaf = g_path_get_basename(dir);
      hdem_sweep_add(sweep, g_ptr_array_index(members, m), leaf, "not started", NULL, NULL);
      g_free(leaf);
      ok = FALSE;
      run_stopped = TRUE;
      g_free(dir);
      continue;
    }
    collect_child(sweep, g_ptr_array_index(members, m), dir, wait_status[m], FALSE);
    int st = wait_status[m];
    if (WIFEXITED(st) &&
        (WEXITSTATUS(st) == HDEM_EXIT_SIGINT || WEXITSTATUS(st) == HDEM_EXIT_SIGTERM))
      run_stopped = TRUE;
    ok &= !(WIFEXITED(wait_status[m]) && WEXITSTATUS(wait_status[m]) == 0) ? FALSE : TRUE;
    g_free(dir);
  }
  g_free(pids);
  g_free(wait_status);
  return ok;
}

/* The directories of n members under base (base itself for one member). */
static char **
member_dirs(const char *base, guint first, guint n)
{
  char **dirs = g_new0(char *, n + 1);
  for (guint m = 0; m < n; m++) dirs[m] = member_dir(base, first + m, n);
  return dirs;
}

/* ---------------- calibration ---------------- */

static gboolean analyze_sweep(const HdemRunOptions *opt, const HdemRegistry *reg,
                              const HdemMachineClass *machine, HdemSweep *sweep);
static gboolean write_sweep(HdemSweep *sweep, const char *base, const char *name,
                            const HdemMachineClass *machine, gboolean ok);

typedef struct {
  const HdemRunOptions *opt;
  Prepared *p;
  const char *base;
  const char *name;                /* of the experiment */
  const HdemMachineClass *machine; /* its analysis across a trial's sweep */
  guint trials;                    /* trials run so far: their directories are trial_NNN */
  GPtrArray *keep; /* HdemSweepMember arrays of the trials (the sweeps refer to them) */
} TrialCtx;

/* The value `name` of a sweep's analysis, NAN when absent. */
static double
analysis_value(const HdemSweep *sweep, const char *name)
{
  for (guint k = 0; k < sweep->analysis->len; k++) {
    const HdemResult *r = &g_array_index(sweep->analysis, HdemResult, k);
    if (strcmp(r->name, name) == 0) return r->value;
  }
  return NAN;
}

/* Trial t's members of `all` as a sweep of their own (when there are several):
 * its analysis, returned when the calibration's target is an analysis value,
 * and its summary.json in the trial's directory. */
static double
finish_trial(TrialCtx *c, const HdemSweep *all, const GArray *owner, guint t, const char *tdir)
{
  HdemSweep *sweep = hdem_sweep_new();
  for (guint m = 0; m < owner->len; m++) {
    if (g_array_index(owner, guint, m) != t) continue;
    const HdemSweepEntry *e = g_ptr_array_index(all->members, m);
    hdem_sweep_add_results(sweep, e->member, e->dir, e->status, e->error, e->results);
  }
  double v = NAN;
  if (sweep->members->len > 1) {
    gboolean ok = analyze_sweep(c->opt, c->p->reg, c->machine, sweep);
    if (ok && c->p->cal.analysis) v = analysis_value(sweep, c->p->cal.result);
    if (hdem_mpi_rank() == 0) write_sweep(sweep, tdir, c->name, c->machine, ok);
  }
  hdem_sweep_free(sweep);
  return v;
}

/* Runs one trial per value: the experiment with the parameter set, each its
 * own directory trial_NNN (with the sweep's members under it). */
static gboolean
run_trials(void *data, const double *values, gsize n, GArray **results, GError **error)
{
  TrialCtx *c = data;
  const HdemCalibration *cal = &c->p->cal;
  GPtrArray *members = g_ptr_array_new(); /* all members of all these trials */
  GPtrArray *dirs = g_ptr_array_new_with_free_func(g_free);
  GArray *owner = g_array_new(FALSE, FALSE, sizeof(guint)); /* trial of each member */
  gboolean ok = TRUE;
  for (gsize t = 0; ok && t < n; t++) {
    HdemNode *root = hdem_node_copy(c->p->root);
    char value[64];
    g_ascii_formatd(value, sizeof value, "%.17g", values[t]);
    char *set = g_strdup_printf("%s=%s", cal->parameter, value);
    ok = hdem_config_set(root, set, error);
    g_free(set);
    for (char **a = cal->also; ok && *a; a++) {
      set = g_strdup_printf("%s=%s", *a, value);
      ok = hdem_config_set(root, set, error);
      g_free(set);
    }
    GPtrArray *sweep = ok ? hdem_sweep_expand(root, error) : NULL;
    hdem_node_free(root);
    if (!sweep) {
      ok = FALSE;
      break;
    }
    g_ptr_array_add(c->keep, sweep);
    char leaf[32];
    g_snprintf(leaf, sizeof leaf, "trial_%03u", c->trials + (guint)t);
    char *tdir = g_build_filename(c->base, leaf, NULL);
    for (guint m = 0; m < sweep->len; m++) {
      g_ptr_array_add(members, g_ptr_array_index(sweep, m));
      g_ptr_array_add(dirs, member_dir(tdir, m, sweep->len));
      guint tt = (guint)t;
      g_array_append_val(owner, tt);
    }
    g_free(tdir);
    if (!c->opt->quiet && hdem_mpi_rank() == 0) /* every rank takes the same steps */
      g_printerr("hempdem: calibrate: trial %u: %s = %s\n", c->trials + (guint)t, cal->parameter,
                 value);
  }
  if (ok) {
    g_ptr_array_add(dirs, NULL);
    int jobs = c->opt->jobs > 0
                   ? c->opt->jobs
                   : MIN(MIN((int)members->len, hdem_default_threads()), HDEM_MAX_JOBS);
    HdemSweep *sweep = hdem_sweep_new();
    run_members(c->opt, c->p->reg, members, (char **)dirs->pdata, jobs, jobs > 1, sweep);
    for (gsize t = 0; t < n; t++) {
      results[t] = g_array_new(FALSE, FALSE, sizeof(double));
      char leaf[32];
      g_snprintf(leaf, sizeof leaf, "trial_%03u", c->trials + (guint)t);
      char *tdir = g_build_filename(c->base, leaf, NULL);
      double v = finish_trial(c, sweep, owner, (guint)t, tdir);
      if (cal->analysis) g_array_append_val(results[t], v);
      g_free(tdir);
    }
    for (guint m = 0; m < members->len && !cal->analysis; m++) {
      double v = NAN;
      if (hdem_sweep_result(sweep, m, cal->result, &v) != HDEM_OK) v = NAN;
      g_array_append_val(results[g_array_index(owner, guint, m)], v);
    }
    hdem_sweep_free(sweep);
    c->trials += (guint)n;
  }
  g_ptr_array_free(members, TRUE);
  g_ptr_array_free(dirs, TRUE);
  g_array_free(owner, TRUE);
  return ok;
}

static gboolean
run_calibration(const HdemRunOptions *opt, Prepared *p, const char *base, const char *name,
                const HdemMachineClass *machine)
{
  if (!p->cal.sweep && !p->cal.analysis && p->members->len > 1) {
    g_printerr("%s: error: calibrate: a single target value needs an experiment without a "
               "sweep (give values: to match a result across the sweep)\n",
               opt->config_path);
    return FALSE;
  }
  if (p->cal.sweep && p->cal.values->len != p->members->len) {
    g_printerr("%s: error: calibrate: %u target values for a sweep of %u members\n",
               opt->config_path, p->cal.values->len, p->members->len);
    return FALSE;
  }
  TrialCtx c = {opt,
                p,
                base,
                name,
                machine,
                0,
                g_ptr_array_new_with_free_func((GDestroyNotify)g_ptr_array_unref)};
  HdemJson *j = hdem_json_new();
  hdem_json_begin_object(j);
  hdem_json_key(j, "hempdem");
  hdem_json_string(j, HEMPDEM_VERSION);
  hdem_json_key(j, "name");
  hdem_json_string(j, name);
  GError *e = NULL;
  gboolean ok = hdem_calibration_run(&p->cal, run_trials, &c, j, &e);
  hdem_json_key(j, "status");
  hdem_json_string(j, ok ? "completed" : "failed");
  hdem_json_end_object(j);
  char *text = hdem_json_finish(j);
  char *path = g_build_filename(base, "summary.json", NULL);
  GError *we = NULL;
  if (hdem_mpi_rank() == 0 &&
      (g_mkdir_with_parents(base, 0755) != 0 || !hdem_write_file_atomic(path, text, &we))) {
    g_printerr("hempdem: %s\n", we ? we->message : g_strerror(errno));
    g_clear_error(&we);
    ok = FALSE;
  }
  if (e) {
    if (hdem_mpi_rank() == 0) g_printerr("hempdem: %s\n", e->message);
    g_error_free(e);
  } else if (!opt->quiet && hdem_mpi_rank() == 0) {
    g_printerr("hempdem: calibration %s after %u trials -> %s\n", ok ? "converged" : "ended",
               c.trials, path);
  }
  g_free(path);
  g_free(text);
  g_ptr_array_free(c.keep, TRUE);
  return ok;
}

/* Name, machine and output directory of an experiment (its first member). */
static void
probe_experiment(const HdemRunOptions *opt, const HdemRegistry *reg, const GPtrArray *members,
                 char **base, char **name, const HdemMachineClass **machine)
{
  HdemSim *s = hdem_experiment_setup(
      hdem_node_copy(((HdemSweepMember *)g_ptr_array_index(members, 0))->config), opt->config_path,
      reg, FALSE, NULL);
  *base = g_strdup(opt->out_dir ? opt->out_dir : s ? s->output.dir : "out");
  *name = g_strdup(s ? s->name : "experiment");
  *machine = s ? s->machine_cls : NULL;
  hdem_sim_free(s);
}

/* The machine's cross-member analysis (FALSE when it failed, said on stderr). */
static gboolean
analyze_sweep(const HdemRunOptions *opt, const HdemRegistry *reg, const HdemMachineClass *machine,
              HdemSweep *sweep)
{
  if (!machine || !machine->analyze || run_stopped) return TRUE;
  HdemSim *ctx = hdem_sim_new(NULL, opt->config_path, reg, hdem_host());
  const HdemClass *cls = hdem_registry_find(reg, HDEM_CLASS_MACHINE, machine->name, NULL);
  HdemCrashFrame saved = hdem_crash_enter(cls ? cls->plugin : NULL, "analyze");
  int analyzed = machine->analyze(ctx, sweep);
  hdem_crash_leave(saved);
  if (analyzed != HDEM_OK) {
    GError *ae = hdem_sim_take_error(ctx, "analyze");
    if (hdem_mpi_rank() == 0)
      g_printerr("hempdem: machine %s, analyze: %s\n", machine->name, ae->message);
    g_error_free(ae);
  }
  hdem_sim_free(ctx);
  return analyzed == HDEM_OK;
}

/* The machine's cross-member analysis and the sweep's summary.json. */
static gboolean
finish_sweep(const HdemRunOptions *opt, const HdemRegistry *reg, HdemSweep *sweep, const char *base,
             const char *name, const HdemMachineClass *machine, gboolean ok)
{
  if (hdem_mpi_rank() != 0) return ok; /* every rank holds the sweep; rank 0 writes it */
  ok = analyze_sweep(opt, reg, machine, sweep) && ok;
  return write_sweep(sweep, base, name, machine, ok);
}

/* A sweep's summary.json in `base`. */
static gboolean
write_sweep(HdemSweep *sweep, const char *base, const char *name, const HdemMachineClass *machine,
            gboolean ok)
{
  HdemJson *j = hdem_json_new();
  hdem_sweep_write(j, sweep, name, machine ? machine->name : NULL,
                   run_stopped ? "stopped"
                   : ok        ? "completed"
                               : "failed");
  char *text = hdem_json_finish(j);
  char *path = g_build_filename(base, "summary.json", NULL);
  GError *e = NULL;
  if (g_mkdir_with_parents(base, 0755) != 0 || !hdem_write_file_atomic(path, text, &e)) {
    g_printerr("hempdem: %s\n", e ? e->message : g_strerror(errno));
    g_clear_error(&e);
    ok = FALSE;
  }
  g_free(path);
  g_free(text);
  return ok;
}

/* A directory holding a run that can be continued: a checkpoint.h5 and no
 * summary.json saying "completed". */
static gboolean
holds_resumable(const char *dir)
{
  g_autofree char *ck = g_build_filename(dir, "checkpoint.h5", NULL);
  g_autofree char *sum = g_build_filename(dir, "summary.json", NULL);
  g_autofree char *text = NULL;
  if (!g_file_test(ck, G_FILE_TEST_EXISTS)) return FALSE;
  return !g_file_get_contents(sum, &text, NULL, NULL) ||
         strstr(text, "\"status\": \"completed\"") == NULL;
}

/* Refuses to write over a run that --resume could continue (without --overwrite). */
static gboolean
keeps_stopped_runs(const HdemRunOptions *opt, char **dirs)
{
  if (opt->overwrite) return TRUE;
  for (char **d = dirs; *d; d++)
    if (holds_resumable(*d)) {
      g_printerr("hempdem: %s holds a run that stopped before it completed (its checkpoint.h5 "
                 "can continue it): continue it with hempdem run --resume %s, or run again "
                 "into it with --overwrite (or choose another --out)\n",
                 *d, *d);
      return FALSE;
    }
  return TRUE;
}

int
hdem_cmd_run(const HdemRunOptions *opt)
{
  if (opt->resume_dir) return hdem_cmd_resume(opt);
  install_signals(TRUE);
  stop_at_step = opt->stop_at_step > 0 ? opt->stop_at_step : -1;
  Prepared p;
  if (!prepare(opt, &p)) return HDEM_EXIT_INPUT;
  char *base, *name;
  const HdemMachineClass *machine;
  probe_experiment(opt, p.reg, p.members, &base, &name, &machine);
  gboolean ok;
  if (p.cal.parameter) {
    ok = run_calibration(opt, &p, base, name, machine);
  } else {
    int jobs = opt->jobs > 0 ? opt->jobs
                             : MIN(MIN((int)p.members->len, hdem_default_threads()), HDEM_MAX_JOBS);
    char **dirs = member_dirs(base, 0, p.members->len);
    if (!keeps_stopped_runs(opt, dirs)) {
      g_strfreev(dirs);
      g_free(base);
      g_free(name);
      prepared_clear(&p);
      return HDEM_EXIT_INPUT;
    }
    HdemSweep *sweep = hdem_sweep_new();
    if (p.members->len == 1 && hdem_mpi_size() > 1)
      ok = run_decomposed(opt, p.reg, g_ptr_array_index(p.members, 0), dirs[0]);
    else
      ok = run_members(opt, p.reg, p.members, dirs, jobs, FALSE, sweep);
    if (p.members->len > 1) ok = finish_sweep(opt, p.reg, sweep, base, name, machine, ok);
    hdem_sweep_free(sweep);
    g_strfreev(dirs);
  }
  g_free(base);
  g_free(name);
  prepared_clear(&p);
  if (run_stopped) return stop_exit_code();
  return ok ? HDEM_EXIT_OK : HDEM_EXIT_FAILED;
}

/* What `--resume DIR --set` may change: how long the run goes on and how
 * often it writes, nothing that changes the physics of the state saved. */
static const char *const resume_settable[] = {"solver.duration",
                                              "solver.max_steps",
                                              "output.history_every",
                                              "output.snapshot_every",
                                              "output.checkpoint_every",
                                              "output.checkpoint_wall",
                                              NULL};

/* Applies --set to the stored experiment, refusing any other key. */
static gboolean
resume_apply_sets(HdemNode *root, char **sets, const char *dir)
{
  for (char **s = sets; s && *s; s++) {
    const char *eq = strchr(*s, '=');
    g_autofree char *key = g_strstrip(g_strndup(*s, eq ? (gsize)(eq - *s) : strlen(*s)));
    if (!g_strv_contains(resume_settable, key)) {
      g_autofree char *allowed = g_strjoinv(", ", (char **)resume_settable);
      g_printerr("hempdem: --resume %s --set %s: a resumed run may change only %s (its "
                 "length and output intervals); any other change makes another experiment: "
                 "run it anew into another --out\n",
                 dir, key, allowed);
      return FALSE;
    }
    GError *e = NULL;
    if (!hdem_config_set(root, *s, &e)) {
      g_printerr("hempdem: --resume %s: %s\n", dir, e->message);
      g_error_free(e);
      return FALSE;
    }
  }
  return TRUE;
}

int
hdem_cmd_resume(const HdemRunOptions *opt)
{
  install_signals(TRUE);
  stop_at_step = opt->stop_at_step > 0 ? opt->stop_at_step : -1;
  const char *dir = opt->resume_dir;
  char *ck = g_build_filename(dir, "checkpoint.h5", NULL);
  char *summary = g_build_filename(dir, "summary.json", NULL), *text = NULL;
  GError *e = NULL;
  char *yaml = NULL, *config_path = NULL;
  gint64 step = 0;
  double time = 0;
  int code = HDEM_EXIT_INPUT;
  if (g_file_get_contents(summary, &text, NULL, NULL) &&
      strstr(text, "\"status\": \"completed\"") && !opt->sets) {
    g_printerr("hempdem: %s: this run completed already (summary.json): to continue it, give "
               "it a new end, e.g. hempdem run --resume %s --set solver.duration=2s\n",
               dir, dir);
    goto out;
  }
  gboolean completed = text && strstr(text, "\"status\": \"completed\"");
  if (completed && !g_file_test(ck, G_FILE_TEST_EXISTS)) {
    g_printerr("hempdem: %s: this completed run kept no checkpoint.h5 to go on from: a run "
               "keeps the state at its end when it writes checkpoints (output.checkpoint_every "
               "or output.checkpoint_wall); run it again with one\n",
               dir);
    goto out;
  }
  if (!hdem_checkpoint_info(ck, &yaml, &config_path, &step, &time, &e)) {
    char *member = g_build_filename(dir, "000", "checkpoint.h5", NULL);
    if (g_file_test(member, G_FILE_TEST_EXISTS))
      g_printerr("hempdem: %s is a sweep: resume each member by its directory, e.g. "
                 "hempdem run --resume %s%s000\n",
                 dir, dir, G_DIR_SEPARATOR_S);
    else
      g_printerr("hempdem: %s\n", e->message);
    g_free(member);
    goto out;
  }
  HdemNode *root = hdem_config_load_string(yaml, config_path, &e);
  if (root && !resume_apply_sets(root, opt->sets, dir)) {
    hdem_node_free(root);
    goto out;
  }
  HdemRegistry *reg = root ? hdem_registry_for(root, config_path, opt->plugin_path, &e) : NULL;
  HdemSim *sim = reg ? hdem_experiment_setup(root, config_path, reg, TRUE, &e) : NULL;
  if (!reg) hdem_node_free(root);
  HdemRunState rs;
  run_state_init(&rs);
  if (sim && hdem_checkpoint_restore(sim, &rs, ck, &e)) {
    if (!opt->quiet)
      g_printerr("hempdem: %s: resuming from step %" G_GINT64_FORMAT ", t = %g s\n", dir, step,
                 time);
    char *error = NULL;
    const char *status = run_sim(sim, dir, progress_mode(opt), &rs, &error);
    if (error)
      g_printerr("hempdem: %s: run failed: %s\n", dir, error);
    else if (!opt->quiet)
      g_printerr("hempdem: %s: %s, %" G_GINT64_FORMAT " steps, t = %g s -> %s\n", sim->name, status,
                 sim->run.step, sim->run.time, dir);
    code = strcmp(status, "completed") == 0 ? HDEM_EXIT_OK
           : strcmp(status, "stopped") == 0 ? stop_exit_code()
                                            : HDEM_EXIT_FAILED;
    g_free(error);
  } else if (e) {
    g_printerr("hempdem: %s: cannot resume: %s\n", dir, e->message);
  }
  g_array_free(rs.snap_time, TRUE);
  g_array_free(rs.snap_balls, TRUE);
  hdem_sim_free(sim);
  hdem_registry_free(reg);
out:
  g_clear_error(&e);
  g_free(yaml);
  g_free(config_path);
  g_free(text);
  g_free(summary);
  g_free(ck);
  return code;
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
    char *unmodelled = hdem_models_unmodelled(sim);
    if (unmodelled) { /* balls would pass through each other, or through a wall, unnoticed */
      const HdemNode *at = hdem_node_lookup(sim->config, "contacts");
      g_printerr("%s:%d:%d: error: contacts: no entry covers %s, which the experiment can bring "
                 "together: add one ({between: [a, b], model: linear}), or {between: [a, b], "
                 "model: none} if they are to pass through each other\n",
                 opt->config_path, at ? at->line : 1, at ? at->col : 1, unmodelled);
      g_free(unmodelled);
      hdem_sim_free(sim);
      code = HDEM_EXIT_INPUT;
      break;
    }
    if (!opt->quiet)
      g_printerr("%s: ok: %s, machine %s, %" G_GINT64_FORMAT " balls, %u walls, dt = %g s%s\n",
                 opt->config_path, sim->name, sim->machine_cls->name, sim->balls.n,
                 sim->walls.bodies->len, sim->run.dt, p.members->len > 1 ? " (sweep member)" : "");
    hdem_sim_free(sim);
  }
  prepared_clear(&p);
  return code;
}
