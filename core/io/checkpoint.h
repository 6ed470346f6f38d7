/* checkpoint.h — checkpoint.h5: the complete state of a run, to continue it
 * bit-identically with `hempdem run --resume DIR` (issue 8).
 *
 * The file holds the resolved experiment (attribute `yaml`), the time,
 * step and time step, the random stream, every ball array, the neighbour
 * lists exactly as they are (entries, contact history, the reference
 * positions and counters that decide the next rebuild), bonds with their
 * history and the breaks, clumps, wall bodies (pose, velocities, motion,
 * loads and work), energy accumulators, outlets and outflow records, the
 * histories sampled so far, the run loop's schedules and snapshot counter,
 * and the machine's own state under /machine (written by its save hook
 * through host->checkpoint_put).
 *
 * Resuming rebuilds the simulation from the stored experiment exactly as
 * the first run did (plugins' create included), then overwrites every piece
 * of state above: whatever create or the initial force evaluation
 * computed is replaced by the saved values, so the next step starts from
 * the same bits. Arrays are stored in their native layout (same build, same
 * platform: the file carries a layout fingerprint and is refused by
 * another build's layout).
 *
 * Written atomically: checkpoint.h5.tmp, fsync, rename, fsync of the
 * directory. */
#pragma once

#include <glib.h>
#include "engine/sim.h"

G_BEGIN_DECLS

/* The run loop's state (run.c) that a resumed run continues from. */
typedef struct {
  double hist_next, snap_next, ck_next; /* next sample time of time-based schedules (s) */
  gint64 snapshots;                     /* snapshots written so far (next index) */
  gint64 snapshot_at, sampled_at;       /* step of the last snapshot / history sample, -1 */
  GArray *snap_time;                    /* double: time of each snapshot (results.xdmf) */
  GArray *snap_balls;                   /* gint64: balls in each snapshot */
} HdemRunState;

/* Writes DIR/checkpoint.h5 atomically (machine save hook included). A
 * machine without a save hook that is not HDEM_MACHINE_STATELESS gets a
 * checkpoint with the attribute `resumable` = 0 and the reason. */
gboolean hdem_checkpoint_write(HdemSim *sim, const HdemRunState *rs, const char *dir,
                               GError **error);

/* Header of a checkpoint: the experiment YAML, the experiment file's path
 * as it was given, step and time. */
/* The UTF-8 string attribute `name` of object `obj` ("." the file itself) of
 * an open HDF5 file, newly allocated, or NULL when there is none. */
char *hdem_h5_string_attribute(gint64 file, const char *obj, const char *name);

gboolean hdem_checkpoint_info(const char *path, char **yaml, char **config_path, gint64 *step,
                              double *time, GError **error);

/* Restores the state into `sim` (freshly set up from the stored experiment,
 * same plugins) and the run loop's state into `rs` (arrays allocated). */
gboolean hdem_checkpoint_restore(HdemSim *sim, HdemRunState *rs, const char *path, GError **error);

/* host->checkpoint_put / _count / _get (the machine's arrays, valid only
 * inside the save and restore hooks). */
int hdem_checkpoint_put(HdemSim *sim, const char *name, HdemCheckpointType type, size_t count,
                        const void *data);
int64_t hdem_checkpoint_count(HdemSim *sim, const char *name);
int hdem_checkpoint_get(HdemSim *sim, const char *name, HdemCheckpointType type, size_t count,
                        void *data);

/* A run's saved state as stored (host->import_state): every ball array, the
 * neighbour lists with their history (indices as at the last rebuild, the
 * ids of the balls then in `built_id`, -1 for one removed since), bonds, clumps, the wall
 * primitives at their pose, and the names the indices refer to: names[0]
 * materials, [1] bond types, [2] their models, [3] particle classes (bond type
 * k is model n_contact_models + k). */
typedef struct {
  double time; /* s */
  HdemBalls balls;
  HdemPairList pairs, walls;
  gint64 n0;         /* balls at the last rebuild */
  int64_t *built_id; /* n_built: the id of the ball at each index at the last rebuild */
  gint64 n_built;
  HdemBonds bonds;
  HdemClumps clumps;
  GArray *prims; /* HdemPrimitive at the pose of the checkpoint */
  GPtrArray *names[4];
  gint64 n_contact_models;
} HdemSaved;
gboolean hdem_checkpoint_read_saved(const char *path, HdemSaved *s, GError **error);
void hdem_saved_clear(HdemSaved *s);

G_END_DECLS
