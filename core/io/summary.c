/* summary.c — summary.json of one run. */
#include "io/summary.h"

#include "parallel/ranks.h"

#include <math.h>

void
hdem_summary_results(HdemJson *j, const GArray *results)
{
  hdem_json_begin_object(j);
  for (guint i = 0; results && i < results->len; i++) {
    const HdemResult *r = &g_array_index(results, HdemResult, i);
    hdem_json_key(j, r->name);
    hdem_json_begin_object(j);
    hdem_json_key(j, "value");
    hdem_json_number(j, r->value);
    hdem_json_key(j, "unit");
    hdem_json_string(j, r->unit);
    hdem_json_end_object(j);
  }
  hdem_json_end_object(j);
}

static void
size_stats(HdemJson *j, const HdemSizeStats *st)
{
  static const char *const d_names[3] = {"d10", "d50", "d90"};
  hdem_json_key(j, "mean_radius_m");
  hdem_json_number(j, st->mean);
  hdem_json_key(j, "sd_radius_m");
  hdem_json_number(j, st->sd);
  hdem_json_key(j, "radius_min_m");
  hdem_json_number(j, st->min);
  hdem_json_key(j, "radius_max_m");
  hdem_json_number(j, st->max);
  for (int by = 0; by < 2; by++) {
    hdem_json_key(j, by ? "diameter_by_mass_m" : "diameter_by_number_m");
    hdem_json_begin_object(j);
    for (int q = 0; q < 3; q++) {
      hdem_json_key(j, d_names[q]);
      hdem_json_number(j, by ? st->d_mass[q] : st->d_number[q]);
    }
    hdem_json_end_object(j);
  }
}

static const char *const size_kinds[] = {"uniform", "normal", "lognormal", "discrete", "sieve"};

/* `"fills": [...]`: per host->generate call, the size distribution asked
 * for, its expected statistics and those of the radii drawn. */
static void
summary_fills(HdemJson *j, const HdemSim *sim)
{
  hdem_json_begin_array(j);
  for (guint k = 0; k < sim->build.fills->len; k++) {
    const HdemFill *f = &g_array_index(sim->build.fills, HdemFill, k);
    const HdemSizeDistribution *d = &f->size;
    hdem_json_begin_object(j);
    hdem_json_key(j, "material");
    hdem_json_string(j, f->material >= 0 && (gsize)f->material < sim->materials.n
                            ? sim->materials.names[f->material]
                            : NULL);
    hdem_json_key(j, "particle_class");
    hdem_json_string(j, f->particle_class);
    hdem_json_key(j, "requested");
    hdem_json_begin_object(j);
    hdem_json_key(j, "count");
    hdem_json_int(j, f->count);
    if (!isnan(f->porosity)) {
      hdem_json_key(j, "porosity");
      hdem_json_number(j, f->porosity);
    }
    hdem_json_key(j, "distribution");
    hdem_json_string(j, d->kind >= HDEM_SIZE_UNIFORM && d->kind <= HDEM_SIZE_SIEVE
                            ? size_kinds[d->kind - 1]
                            : NULL);
    if (d->kind == HDEM_SIZE_NORMAL) {
      hdem_json_key(j, "mean_radius_m");
      hdem_json_number(j, d->mean);
      hdem_json_key(j, "sd_radius_m");
      hdem_json_number(j, d->sd);
    } else if (d->kind == HDEM_SIZE_LOGNORMAL) {
      hdem_json_key(j, "median_radius_m");
      hdem_json_number(j, d->median);
      hdem_json_key(j, "sigma");
      hdem_json_number(j, d->sd);
    }
    if (d->kind <= HDEM_SIZE_LOGNORMAL) {
      hdem_json_key(j, "radius_min_m");
      hdem_json_number(j, d->radius_min);
      hdem_json_key(j, "radius_max_m");
      hdem_json_number(j, d->radius_max);
    } else {
      gboolean sieve = d->kind == HDEM_SIZE_SIEVE;
      hdem_json_key(j, sieve ? "sieve_diameter_m" : "radii_m");
      hdem_json_begin_array(j);
      for (gsize i = 0; i < d->n; i++) hdem_json_number(j, d->size[i]);
      hdem_json_end_array(j);
      hdem_json_key(j, sieve ? "passing" : "fractions");
      hdem_json_begin_array(j);
      for (gsize i = 0; i < d->n; i++) hdem_json_number(j, d->fraction[i]);
      hdem_json_end_array(j);
      hdem_json_key(j, "by");
      hdem_json_string(j, d->basis == HDEM_SIZE_BY_MASS ? "mass" : "number");
    }
    hdem_json_end_object(j);
    hdem_json_key(j, "expected");
    hdem_json_begin_object(j);
    size_stats(j, &f->expected);
    hdem_json_end_object(j);
    hdem_json_key(j, "achieved");
    hdem_json_begin_object(j);
    hdem_json_key(j, "count");
    hdem_json_int(j, f->placed);
    size_stats(j, &f->achieved);
    hdem_json_end_object(j);
    hdem_json_end_object(j);
  }
  hdem_json_end_array(j);
}

/* `"histories": {...}`: unit, samples, last, min and max of each series. */
static void
summary_histories(HdemJson *j, const HdemMeasures *m)
{
  hdem_json_begin_object(j);
  for (guint k = 0; k < m->histories->len; k++) {
    const HdemHistory *h = g_ptr_array_index(m->histories, k);
    hdem_json_key(j, h->name);
    hdem_json_begin_object(j);
    hdem_json_key(j, "unit");
    hdem_json_string(j, h->unit);
    hdem_json_key(j, "samples");
    hdem_json_int(j, h->t->len);
    hdem_json_key(j, "last");
    hdem_json_number(j, h->last);
    hdem_json_key(j, "min");
    hdem_json_number(j, h->t->len ? h->min : NAN);
    hdem_json_key(j, "max");
    hdem_json_number(j, h->t->len ? h->max : NAN);
    hdem_json_end_object(j);
  }
  hdem_json_end_object(j);
}

/* The run's clock and stop with the wall-clock times: summary.json's
 * stop_reason, steps, timestep_s, simulated_time_s, wall_time_s, loop_time_s,
 * phase_times_s and threads. */
static void
summary_run(HdemJson *j, const HdemRun *run, double wall_time)
{
  if (run->stop_reason) {
    hdem_json_key(j, "stop_reason");
    hdem_json_string(j, run->stop_reason);
  }
  hdem_json_key(j, "steps");
  hdem_json_int(j, run->step);
  hdem_json_key(j, "timestep_s");
  hdem_json_number(j, run->dt);
  hdem_json_key(j, "simulated_time_s");
  hdem_json_number(j, run->time);
  hdem_json_key(j, "wall_time_s");
  hdem_json_number(j, wall_time);
  hdem_json_key(j, "loop_time_s");
  hdem_json_number(j, run->loop_time);
  /* where the loop's time went; "output" is the rest: histories, snapshots, progress */
  hdem_json_key(j, "phase_times_s");
  hdem_json_begin_object(j);
  const double phases[] = {run->phase.integrate, run->phase.neighbor, run->phase.forces,
                           run->phase.machine, run->phase.outflow};
  const char *names[] = {"integrate", "neighbor", "forces", "machine", "outflow"};
  double rest = run->loop_time;
  for (guint k = 0; k < G_N_ELEMENTS(phases); k++) {
    hdem_json_key(j, names[k]);
    hdem_json_number(j, phases[k]);
    rest -= phases[k];
  }
  hdem_json_key(j, "output");
  hdem_json_number(j, MAX(rest, 0.0));
  hdem_json_end_object(j);
  hdem_json_key(j, "threads");
  hdem_json_int(j, run->threads);
}

void
hdem_summary_write(HdemJson *j, const HdemSim *sim, const char *status, const char *error,
                   double wall_time)
{
  hdem_json_begin_object(j);
  hdem_json_key(j, "hempdem");
  hdem_json_string(j, HEMPDEM_VERSION);
  hdem_json_key(j, "name");
  hdem_json_string(j, sim->name);
  hdem_json_key(j, "machine");
  hdem_json_string(j, sim->machine_cls ? sim->machine_cls->name : NULL);
  hdem_json_key(j, "status");
  hdem_json_string(j, status);
  if (error) {
    hdem_json_key(j, "error");
    hdem_json_string(j, error);
  }
  summary_run(j, &sim->run, wall_time);
  if (sim->domain) { /* written while rank 0 holds every rank's balls (domain.h) */
    hdem_json_key(j, "ranks");
    hdem_json_int(j, hdem_mpi_size());
    gint64 bytes, calls;
    hdem_mpi_traffic(&bytes, &calls);
    hdem_json_key(j, "rank0_communication"); /* what rank 0 sent to the others */
    hdem_json_begin_object(j);
    hdem_json_key(j, "bytes_sent");
    hdem_json_int(j, bytes);
    hdem_json_key(j, "collective_calls");
    hdem_json_int(j, calls);
    hdem_json_end_object(j);
  }
  hdem_json_key(j, "seed");
  hdem_json_int(j, (gint64)sim->seed);
  hdem_json_key(j, "balls");
  hdem_json_int(j, sim->balls.n);
  hdem_json_key(j, "bonds");
  hdem_json_int(j, sim->bonds.n);
  hdem_json_key(j, "bonds_broken");
  hdem_json_int(j, sim->bonds.breaks->len);
  if (sim->clumps.n > 0) {
    hdem_json_key(j, "clumps");
    hdem_json_int(j, sim->host->clump_count((HdemSim *)sim));
  }
  if (sim->bonds.installed > 0) {
    hdem_json_key(j, "fragments");
    hdem_json_int(j, sim->host->fragment_count((HdemSim *)sim));
  }
  if (sim->build.fills->len > 0) {
    hdem_json_key(j, "fills");
    summary_fills(j, sim);
  }
  hdem_json_key(j, "contacts_final");
  hdem_json_int(j, sim->stats.contacts);
  hdem_json_key(j, "coordination_final");
  hdem_json_number(j, sim->balls.n ? 2.0 * (double)sim->stats.pair_contacts / (double)sim->balls.n
                                   : 0.0);
  gint64 ball_bytes, list_bytes;
  hdem_sim_memory(sim, &ball_bytes, &list_bytes);
  hdem_json_key(j, "memory");
  hdem_json_begin_object(j);
  hdem_json_key(j, "balls_bytes");
  hdem_json_int(j, ball_bytes);
  hdem_json_key(j, "neighbor_bytes");
  hdem_json_int(j, list_bytes);
  hdem_json_key(j, "bytes_per_ball");
  hdem_json_number(j,
                   sim->balls.n ? (double)(ball_bytes + list_bytes) / (double)sim->balls.n : 0.0);
  hdem_json_key(j, "neighbor_entries");
  hdem_json_int(j, sim->nb.pairs.n + sim->nb.walls.n);
  hdem_json_end_object(j);
  hdem_json_key(j, "results");
  hdem_summary_results(j, sim->measures.results);
  hdem_json_key(j, "histories");
  summary_histories(j, &sim->measures);
  hdem_json_key(j, "warnings");
  hdem_json_begin_array(j);
  for (guint k = 0; k < sim->measures.warnings->len; k++)
    hdem_json_string(j, g_ptr_array_index(sim->measures.warnings, k));
  char *escaped = hdem_escape_warning(sim);
  if (escaped) hdem_json_string(j, escaped);
  g_free(escaped);
  hdem_json_end_array(j);
  hdem_json_end_object(j);
}
