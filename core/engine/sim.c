/* sim.c — one simulation: lifecycle, the time step and the velocity-Verlet
 * loop with PFC local damping (DESIGN 4). */
#include "engine/sim.h"

#include "engine/domain.h"
#include "engine/geometry.h"
#include "engine/messages.h"
#include "parallel/ranks.h"
#include "parallel/threads.h"
#include "plugin/crash.h"

#include <math.h>
#include <string.h>

static void
quantity_free(gpointer data)
{
  HdemQuantity *q = data;
  g_free(q->name);
  g_free(q->unit);
  g_free(q);
}

static void
history_free(gpointer data)
{
  HdemHistory *h = data;
  g_free(h->name);
  g_free(h->unit);
  g_array_free(h->t, TRUE);
  g_array_free(h->v, TRUE);
  g_free(h);
}

static void
result_clear(gpointer data)
{
  HdemResult *r = data;
  g_free(r->name);
  g_free(r->unit);
}

static void
fill_clear(gpointer data)
{
  HdemFill *f = data;
  g_free((double *)f->size.size);
  g_free((double *)f->size.fraction);
  g_free(f->particle_class);
}

HdemSim *
hdem_sim_new(HdemNode *config, const char *config_path, const HdemRegistry *registry,
             const HdemHost *host)
{
  HdemSim *sim = g_new0(HdemSim, 1);
  sim->config = config;
  sim->config_path = g_strdup(config_path);
  sim->registry = registry;
  sim->host = host;
  sim->solver.dt_mode = HDEM_DT_AUTO;
  sim->solver.dt_safety = 0.2;
  sim->run.duration = INFINITY;
  sim->run.max_steps = G_MAXINT64;
  sim->solver.max_overlap_warn = 0.1;
  sim->run.threads = hdem_default_threads();
  sim->solver.sort_every = 20;
  sim->ghosts_from = G_MAXINT64;
  hdem_materials_init(&sim->materials);
  hdem_balls_init(&sim->balls);
  hdem_walls_init(&sim->walls);
  hdem_bonds_init(&sim->bonds, 0);
  hdem_clumps_init(&sim->clumps);
  sim->models = g_ptr_array_new_with_free_func(hdem_model_free);
  sim->measures.quantities = g_ptr_array_new_with_free_func(quantity_free);
  sim->measures.histories = g_ptr_array_new_with_free_func(history_free);
  sim->measures.results = g_array_new(FALSE, TRUE, sizeof(HdemResult));
  g_array_set_clear_func(sim->measures.results, result_clear);
  sim->measures.warnings = g_ptr_array_new_with_free_func(g_free);
  sim->owned = g_ptr_array_new_with_free_func(g_free);
  sim->owned_nodes = g_ptr_array_new_with_free_func((GDestroyNotify)hdem_node_free);
  sim->work.chunks_pairs = g_array_new(FALSE, FALSE, sizeof(gint64));
  sim->work.chunks_builds = sim->work.chunks_wall_builds = -1;
  sim->build.growths = g_array_new(FALSE, FALSE, sizeof(HdemGrowth));
  sim->build.fills = g_array_new(FALSE, TRUE, sizeof(HdemFill));
  g_array_set_clear_func(sim->build.fills, fill_clear);
  sim->run.dt_probes = g_array_new(FALSE, FALSE, sizeof(HdemDtProbe));
  sim->work.chunks_walls = g_array_new(FALSE, FALSE, sizeof(gint64));
  sim->work.chunks_bonds = g_array_new(FALSE, FALSE, sizeof(gint64));
  hdem_outflow_init(sim);
  hdem_escape_init(&sim->escape);
  return sim;
}

void
hdem_sim_free(HdemSim *sim)
{
  if (!sim) return;
  if (sim->machine && sim->machine_cls->destroy) {
    HdemCrashFrame saved = hdem_crash_enter(sim->machine_plugin, "destroy");
    sim->machine_cls->destroy(sim->machine);
    hdem_crash_leave(saved);
  }
  if (sim->machine_params && sim->machine_cls->params)
    hdem_params_clear(sim->machine_cls->params, sim->machine_params);
  g_free(sim->machine_params);
  if (sim->work.batch)
    for (gsize k = 0; k < (gsize)sim->models->len * (gsize)sim->run.threads; k++)
      hdem_batch_free(sim->work.batch[k]);
  g_free(sim->work.batch);
  g_ptr_array_free(sim->models, TRUE);
  g_ptr_array_free(sim->measures.quantities, TRUE);
  g_ptr_array_free(sim->measures.histories, TRUE);
  g_array_free(sim->measures.results, TRUE);
  g_ptr_array_free(sim->measures.warnings, TRUE);
  g_ptr_array_free(sim->owned, TRUE);
  g_ptr_array_free(sim->owned_nodes, TRUE);
  g_array_free(sim->work.chunks_pairs, TRUE);
  for (guint k = 0; k < sim->build.growths->len; k++)
    g_free(g_array_index(sim->build.growths, HdemGrowth, k).radius);
  g_array_free(sim->build.growths, TRUE);
  g_array_free(sim->build.fills, TRUE);
  g_array_free(sim->run.dt_probes, TRUE);
  if (sim->build.factories) g_ptr_array_free(sim->build.factories, TRUE);
  g_array_free(sim->work.chunks_walls, TRUE);
  g_array_free(sim->work.chunks_bonds, TRUE);
  hdem_outflow_clear(sim);
  hdem_neighbor_clear(&sim->nb);
  hdem_domain_free(sim->domain);
  hdem_bonds_clear(&sim->bonds);
  hdem_clumps_clear(&sim->clumps);
  hdem_walls_clear(&sim->walls);
  hdem_balls_clear(&sim->balls);
  hdem_materials_clear(&sim->materials);
  hdem_models_clear(&sim->model_tables);
  g_free(sim->work.pair_f);
  g_free(sim->work.cross_entry);
  g_free(sim->work.cross_col);
  g_aligned_free(sim->work.hot_pos);
  g_aligned_free(sim->work.hot);
  g_free(sim->work.wall_f);
  hdem_pending_history_free(sim->build.pending_history);
  g_free(sim->run.stop_reason);
  g_clear_error(&sim->run.error);
  g_free(sim->name);
  g_free(sim->output.dir);
  g_free(sim->config_path);
  hdem_node_free(sim->config);
  g_free(sim);
}

/* ---------------- materials and time step ---------------- */

gboolean
hdem_sim_set_material(HdemSim *sim, int32_t material, const char *key, double value)
{
  if (!hdem_materials_set(&sim->materials, material, key, value)) return FALSE;
  hdem_models_reprepare(sim);
  return TRUE;
}

gboolean
hdem_sim_update_timestep(HdemSim *sim, GError **error)
{
  sim->run.dt_stale = FALSE;
  if (sim->solver.dt_mode != HDEM_DT_AUTO) return TRUE;
  double crit = hdem_sim_critical_timestep(sim, error);
  if (crit < 0) return FALSE;
  if (!isfinite(crit)) {
    if (sim->run.dt > 0) return TRUE; /* nothing stiff yet: keep the step we have */
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "solver.timestep: auto found no contact stiffness (no balls, or no contact model "
                "for their materials): give solver.timestep as a time, e.g. \"1e-5 s\"");
    return FALSE;
  }
  sim->run.dt = sim->solver.dt_safety * crit;
  return TRUE;
}

/* ---------------- integration ---------------- */

/* PFC local damping of one component: -alpha |F| sign(v). */
static inline double
local_damping(double alpha, double F, double v)
{
  return -alpha * fabs(F) * (double)((v > 0) - (v < 0));
}

/* Member velocities and spins follow their clump's rigid motion. */
static void
clump_members_follow(HdemSim *sim, gint64 c, gboolean positions)
{
  HdemBalls *B = &sim->balls;
  HdemClumps *C = &sim->clumps;
  const double *X = C->x[c], *V = C->v[c], *W = C->w[c];
  for (gint64 m = C->start[c]; m < C->start[c + 1]; m++) {
    gint64 i = hdem_sim_ball_index(sim, g_array_index(C->member, int64_t, m));
    if (i < 0) continue;
    if (positions) {
      double r[3];
      hdem_quat_rotate(C->q[c], B->rel[i], r);
      for (int k = 0; k < 3; k++) B->x[i][k] = X[k] + r[k];
    }
    double r[3] = {B->x[i][0] - X[0], B->x[i][1] - X[1], B->x[i][2] - X[2]};
    B->v[i][0] = V[0] + W[1] * r[2] - W[2] * r[1];
    B->v[i][1] = V[1] + W[2] * r[0] - W[0] * r[2];
    B->v[i][2] = V[2] + W[0] * r[1] - W[1] * r[0];
    memcpy(B->w[i], W, sizeof B->w[i]);
  }
}

typedef struct {
  HdemSim *sim;
  double h; /* half step (s) */
} KickCtx;

/* Damped half kick of balls lo..hi-1; returns the damping work, or NaN when
 * a velocity is not finite. */
HDEM_HOT static double
kick_block(void *data, long lo, long hi)
{
  KickCtx *c = data;
  HdemBalls *B = &c->sim->balls;
  double alpha = c->sim->solver.damping, h = c->h, work = 0.0, poison = 0.0;
  if (alpha == 0.0) { /* undamped: the plain kick */
    for (gint64 i = lo; i < hi; i++) {
      uint32_t fl = B->flags[i];
      gboolean member = B->clump[i] >= 0;
      double lin = (fl & HDEM_BALL_FIX_VELOCITY) || member ? 0.0 : h * B->inv_mass[i];
      double rot = (fl & HDEM_BALL_FIX_SPIN) || member ? 0.0 : h * B->inv_inertia[i];
      for (int k = 0; k < 3; k++) {
        double vn = B->v[i][k] + B->f[i][k] * lin, wn = B->w[i][k] + B->t[i][k] * rot;
        B->v[i][k] = vn;
        B->w[i][k] = wn;
        poison += (vn - vn) + (wn - wn);
      }
    }
    return poison;
  }
  for (gint64 i = lo; i < hi; i++) {
    uint32_t fl = B->flags[i];
    gboolean member = B->clump[i] >= 0;
    double lin = (fl & HDEM_BALL_FIX_VELOCITY) || member ? 0.0 : h * B->inv_mass[i];
    double rot = (fl & HDEM_BALL_FIX_SPIN) || member ? 0.0 : h * B->inv_inertia[i];
    for (int k = 0; k < 3; k++) {
      double F = B->f[i][k], v = B->v[i][k];
      double Fd = local_damping(alpha, F, v);
      double vn = v + (F + Fd) * lin;
      work += Fd * 0.5 * (v + vn) * h * (lin != 0.0);
      B->v[i][k] = vn;
      double T = B->t[i][k], w = B->w[i][k];
      double Td = local_damping(alpha, T, w);
      double wn = w + (T + Td) * rot;
      work += Td * 0.5 * (w + wn) * h * (rot != 0.0);
      B->w[i][k] = wn;
      poison += (vn - vn) + (wn - wn); /* NaN once anything is not finite */
    }
  }
  return work + poison;
}

/* Damped half kick: v += h (F + Fd) / m with Fd = -alpha |F| sign(v) per
 * component (PFC local damping), likewise for spin; clumps kick their
 * momentum and angular momentum. Returns FALSE when a velocity is not
 * finite. */
static gboolean
kick(HdemSim *sim, double h)
{
  KickCtx ctx = {sim, h};
  gint64 nr;
  const gint64 *ranges = hdem_sim_ball_ranges(sim, &nr);
  double work =
      ranges ? hdem_range_sum(ranges, nr, sim->run.threads, kick_block, &ctx)
             : hdem_block_sum(sim->balls.n, HDEM_BALL_BLOCK, sim->run.threads, kick_block, &ctx);
  double alpha = sim->solver.damping, poison = 0.0;
  HdemClumps *C = &sim->clumps;
  for (gint64 c = 0; c < C->n; c++) {
    if (C->released[c]) continue;
    for (int k = 0; k < 3; k++) {
      double F = C->f[c][k], v = C->v[c][k];
      double Fd = local_damping(alpha, F, v);
      double vn = v + (F + Fd) * h / C->mass[c];
      work += Fd * 0.5 * (v + vn) * h;
      C->v[c][k] = vn;
      double T = C->t[c][k], w = C->w[c][k];
      double Td = local_damping(alpha, T, w);
      C->L[c][k] += (T + Td) * h;
      work += Td * w * h; /* w at the start of the half step */
      poison += (vn - vn) + (C->L[c][k] - C->L[c][k]);
    }
    hdem_clumps_update_spin(C, c);
    clump_members_follow(sim, c, FALSE);
  }
  work += poison;
  if (sim->domain) hdem_mpi_reduce(&work, 1, HDEM_MPI_SUM); /* NaN on one rank stops all */
  if (isnan(work)) return FALSE;
  sim->energy.damping -= work;
  return TRUE;
}

HDEM_HOT static void
drift_balls(HdemBalls *B, double dt, gint64 lo, gint64 hi)
{
  for (gint64 i = lo; i < hi; i++) {
    if (B->clump[i] >= 0) continue;
    for (int k = 0; k < 3; k++) B->x[i][k] += dt * B->v[i][k];
  }
}

static void
drift(HdemSim *sim, double dt)
{
  HdemBalls *B = &sim->balls;
  gint64 nr;
  const gint64 *r = hdem_sim_ball_ranges(sim, &nr);
  if (!r || sim->run.threads == 1) {
    drift_balls(B, dt, 0, B->n);
  } else {
#pragma omp parallel for schedule(static) num_threads(sim->run.threads)
    for (gint64 c = 0; c < nr; c++) drift_balls(B, dt, r[c], r[c + 1]);
  }
  HdemClumps *C = &sim->clumps;
  for (gint64 c = 0; c < C->n; c++) {
    if (C->released[c]) continue;
    for (int k = 0; k < 3; k++) C->x[c][k] += dt * C->v[c][k];
    hdem_quat_integrate(C->q[c], C->w[c], dt);
    hdem_clumps_update_spin(C, c);
    clump_members_follow(sim, c, TRUE);
  }
  hdem_walls_move(&sim->walls, sim->run.time + dt, dt);
}

static gboolean
report_non_finite(HdemSim *sim, GError **error)
{
  HdemBalls *B = &sim->balls;
  for (gint64 i = 0; i < B->n; i++) {
    const char *what = NULL;
    for (int k = 0; k < 3 && !what; k++) {
      if (!isfinite(B->f[i][k]))
        what = "force";
      else if (!isfinite(B->x[i][k]))
        what = "position";
      else if (!isfinite(B->v[i][k]))
        what = "velocity";
      else if (!isfinite(B->w[i][k]))
        what = "angular velocity";
    }
    if (what) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                  "non-finite %s of ball id %" G_GINT64_FORMAT " (index %" G_GINT64_FORMAT
                  ", material %s, radius %g m) at step %" G_GINT64_FORMAT " (t = %g s); the usual "
                  "cause is a time step too large for the contact stiffness (dt = %g s)",
                  what, B->id[i], i, sim->materials.names[B->material[i]], B->radius[i],
                  sim->run.step, sim->run.time, sim->run.dt);
      return FALSE;
    }
  }
  g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
              "non-finite state at step %" G_GINT64_FORMAT, sim->run.step);
  return FALSE;
}

static gboolean
hook(HdemSim *sim, int (*fn)(void *, HdemSim *), const char *name, GError **error)
{
  if (!fn) return TRUE;
  HdemCrashFrame saved = hdem_crash_enter(sim->machine_plugin, name);
  int rc = fn(sim->machine, sim);
  hdem_crash_leave(saved);
  if (rc == HDEM_OK) return TRUE;
  GError *e = hdem_sim_take_error(sim, name);
  hdem_propagate_prefixed(error, e, "machine %s, %s at step %" G_GINT64_FORMAT ": ",
                          sim->machine_cls->name, name, sim->run.step);
  return FALSE;
}

/* The growth of `material` that sets its friction, other than `skip`, or NULL. */
static const HdemGrowth *
friction_growth(const HdemSim *sim, int32_t material, const HdemGrowth *skip)
{
  for (guint k = 0; k < sim->build.growths->len; k++) {
    const HdemGrowth *g = &g_array_index(sim->build.growths, HdemGrowth, k);
    if (g != skip && g->material == material && !isnan(g->friction)) return g;
  }
  return NULL;
}

void
hdem_sim_add_growth(HdemSim *sim, HdemGrowth *gr)
{
  if (!isnan(gr->friction)) {
    const HdemGrowth *other = friction_growth(sim, gr->material, NULL);
    gr->own_friction = NAN;
    if (other)
      gr->own_friction = other->own_friction;
    else
      hdem_materials_get(&sim->materials, gr->material, "friction", &gr->own_friction);
    hdem_sim_set_material(sim, gr->material, "friction", gr->friction);
  }
  g_array_append_val(sim->build.growths, *gr);
}

/* Porosity fills grow linearly from r / factor to r over their duration; a
 * finished growth is dropped, and its material gets its own friction back
 * once no growth of it sets another. */
static void
grow(HdemSim *sim, double t)
{
  for (guint k = 0; k < sim->build.growths->len;) {
    HdemGrowth *g = &g_array_index(sim->build.growths, HdemGrowth, k);
    double s = CLAMP((t - g->t0) / g->duration, 0.0, 1.0);
    double scale = 1.0 / g->factor + (1.0 - 1.0 / g->factor) * s;
    for (gint64 b = 0; b < g->count; b++) {
      gint64 i = hdem_sim_ball_index(sim, g->first_id + b);
      if (i >= 0) hdem_sim_set_radius(sim, i, g->radius[b] * scale);
    }
    if (s < 1.0) {
      k++;
      continue;
    }
    if (!isnan(g->friction)) {
      const HdemGrowth *other = friction_growth(sim, g->material, g);
      hdem_sim_set_material(sim, g->material, "friction",
                            other ? other->friction : g->own_friction);
    }
    g_free(g->radius);
    g_array_remove_index(sim->build.growths, k);
  }
}

gboolean
hdem_sim_step(HdemSim *sim, GError **error)
{
  const HdemMachineClass *mc = sim->machine_cls;
  double t0 = hdem_clock(), t1;
  if (!hook(sim, mc->pre_step, "pre_step", error)) return FALSE;
  if (sim->build.growths->len) grow(sim, sim->run.time + sim->run.dt);
  if (sim->domain && sim->solver.dt_mode == HDEM_DT_AUTO) { /* bonds a rank installed stiffen it */
    double stale = sim->run.dt_stale;
    hdem_mpi_reduce(&stale, 1, HDEM_MPI_MAX);
    sim->run.dt_stale = stale > 0;
  }
  if (sim->run.dt_stale && !hdem_sim_update_timestep(sim, error)) return FALSE;
  double dt = sim->run.dt;
  t1 = hdem_clock();
  sim->run.phase.machine += t1 - t0;
  if (!kick(sim, 0.5 * dt)) return report_non_finite(sim, error);
  drift(sim, dt);
  sim->run.time += dt;
  sim->run.step++;
  t0 = hdem_clock();
  sim->run.phase.integrate += t0 - t1;
  if (!hook(sim, mc->pre_force, "pre_force", error)) return FALSE;
  t1 = hdem_clock();
  sim->run.phase.machine += t1 - t0;
  double neighbor_before = sim->run.phase.neighbor;
  if (!hdem_sim_forces(sim, error)) return FALSE;
  t0 = hdem_clock();
  sim->run.phase.forces += t0 - t1 - (sim->run.phase.neighbor - neighbor_before);
  if (!hook(sim, mc->post_force, "post_force", error)) return FALSE;
  t1 = hdem_clock();
  sim->run.phase.machine += t1 - t0;
  if (!kick(sim, 0.5 * dt)) return report_non_finite(sim, error);
  for (guint b = 0; b < sim->walls.bodies->len; b++) {
    HdemWall *body = hdem_walls_body(&sim->walls, (gint32)b);
    double dw = 0.5 * (body->power_prev + body->power) * dt; /* trapezoidal, as Verlet's kick */
    body->work += dw;
    sim->energy.boundary += dw;
  }
  t0 = hdem_clock();
  sim->run.phase.integrate += t0 - t1;
  if (!hook(sim, mc->end_of_step, "end_of_step", error)) return FALSE;
  t1 = hdem_clock();
  sim->run.phase.machine += t1 - t0;
  /* pieces beyond an outlet leave; then every removal of this step is swept */
  if (!hdem_outflow_step(sim, error)) return FALSE;
  if (sim->balls.n_doomed > 0) {
    gint64 old_n = sim->balls.n;
    /* the ghosts after the own balls (domain.h) keep their places */
    gint64 len = hdem_sim_store_len(sim);
    if (sim->domain) hdem_domain_removing(sim->domain, sim->balls.n_doomed);
    gint64 *map = g_new(gint64, MAX(len, 1));
    hdem_balls_sweep(&sim->balls, map);
    for (gint64 k = old_n; k < len; k++) map[k] = k;
    hdem_bonds_remap(&sim->bonds, map, NULL, NULL); /* removal keeps the order */
    g_free(map); /* the neighbour lists find their balls by id at the next rebuild */
  }
  sim->run.phase.outflow += hdem_clock() - t1;
  /* particle factories add their balls last, into the space the removals left */
  if (sim->build.factories_step && !sim->build.factories_step(sim, error)) return FALSE;
  return TRUE;
}

/* ---------------- balls ---------------- */

gint64
hdem_sim_add_ball(HdemSim *sim, const HdemBallInit *init, GError **error)
{
  const HdemMaterials *M = &sim->materials;
  if (sim->domain) { /* the ghosts follow the own balls in the store (domain.h) */
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "ball_add: adding balls during a run over MPI ranks is not supported yet: run "
                "this experiment without mpirun");
    return -1;
  }
  if (init->material < 0 || (gsize)init->material >= M->n) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "ball_add: material index %d does not exist", init->material);
    return -1;
  }
  if (!(init->radius > 0) || !isfinite(init->radius)) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "ball_add: radius must be > 0 (got %g m)", init->radius);
    return -1;
  }
  for (int k = 0; k < 3; k++)
    if (!isfinite(init->position[k]) || !isfinite(init->velocity[k]) ||
        !isfinite(init->angular_velocity[k])) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                  "ball_add: position and velocities must be finite");
      return -1;
    }
  double mass = init->mass;
  if (!(mass > 0)) {
    double rho;
    if (!hdem_materials_get(M, init->material, "density", &rho)) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                  "material '%s' has no density, which balls need: set materials.%s.density",
                  M->names[init->material], M->names[init->material]);
      return -1;
    }
    mass = rho * 4.0 / 3.0 * G_PI * init->radius * init->radius * init->radius;
  }
  gint32 pclass = -1;
  if (HDEM_STRUCT_HAS(init, HdemBallInit, particle_class) && init->particle_class) {
    GError *e = NULL;
    if ((pclass = hdem_particle_class_intern(sim, init->particle_class, &e)) < 0) {
      hdem_propagate_prefixed(error, e, "ball_add: ");
      return -1;
    }
  }
  gint64 i = hdem_balls_append(&sim->balls, init->position, init->radius, mass, init->material);
  memcpy(sim->balls.v[i], init->velocity, sizeof(double[3]));
  memcpy(sim->balls.w[i], init->angular_velocity, sizeof(double[3]));
  sim->balls.cluster[i] = init->cluster;
  sim->balls.flags[i] = init->flags;
  sim->balls.pclass[i] = pclass;
  hdem_models_use_material(sim, init->material, FALSE);
  return i;
}

void
hdem_sim_set_radius(HdemSim *sim, gint64 i, double radius)
{
  HdemBalls *B = &sim->balls;
  double s = radius / B->radius[i];
  hdem_balls_set_mass(B, i, B->mass[i] * s * s * s, radius);
}

void
hdem_sim_memory(const HdemSim *sim, gint64 *ball_bytes, gint64 *list_bytes)
{
  const HdemBalls *B = &sim->balls;
  /* per ball: id, x, v, w, f, t, radius, mass, inertia, material, cluster, clump, rel,
   * flags, pclass, doomed, index_of, neighbour x0 and r0 */
  gsize per_ball = 8 + 6 * 24 + 3 * 8 + 4 + 8 + 8 + 24 + 4 + 4 + sizeof(gboolean) + 8 + 24 + 8;
  *ball_bytes = (gint64)per_ball * B->cap;
  const HdemPairList *P = &sim->nb.pairs, *W = &sim->nb.walls;
  /* per entry: j, i, touching, history, 9 result slots; per row: start (+ cstart); col */
  gsize per_entry = 4 + 4 + 1 + 8 * P->n_hist + 9 * 8;
  *list_bytes = (gint64)(per_entry * (gsize)(P->cap + W->cap) + 8 * (gsize)P->cap +
                         16 * (gsize)(P->n_rows + 1) + 8 * (gsize)(W->n_rows + 1));
}
