/* sim.h — one simulation: the state the engine advances and the plugins
 * act on (DESIGN 2 and 4). HdemSim is opaque to plugins; they reach it
 * through the host table (host.c). */
#pragma once

#include <glib.h>
#include <time.h>
#include "hempdem-plugin.h"
#include "config/config.h"
#include "config/materials.h"
#include "config/params.h"
#include "engine/balls.h"
#include "engine/bonds.h"
#include "engine/clumps.h"
#include "engine/energy.h"
#include "engine/escape.h"
#include "engine/factory.h"
#include "engine/models.h"
#include "engine/neighbor.h"
#include "engine/outflow.h"
#include "engine/rng.h"
#include "engine/walls.h"
#include "plugin/registry.h"

G_BEGIN_DECLS

#define HDEM_BATCH 256 /* contacts per model call */
/* balls per block of a deterministic parallel sum over the balls (the kicks, the energies) */
#define HDEM_BALL_BLOCK 4096

/* What the contact loops read of a ball, packed in two records rebuilt
 * from the ball store before every force evaluation: the test of whether a
 * pair touches reads only the dense positions (two balls per cache line);
 * a touching pair then reads one aligned cache line per ball of the rest. */
typedef struct {
  double x[3]; /* position (m) */
  double r;    /* radius (m) */
} HdemHotPos;

typedef struct {
  double v[3];      /* velocity (m/s) */
  double m;         /* mass a model sees (kg): INFINITY if prescribed, the clump's if a member */
  double w[3];      /* angular velocity (rad/s) */
  int32_t material; /* material index */
  int32_t clump;    /* clump index, -1 for none */
} HdemHot;

/* Balls growing to full size (PFC radius expansion of a porosity fill). */
typedef struct {
  gint64 first_id, count; /* ids first_id .. first_id + count - 1 */
  double factor;          /* placed at r / factor */
  double t0, duration;    /* growth from t0 over duration (s) */
  double *radius;         /* full radius of each (m) */
  int32_t material;       /* material of the balls */
  double friction;        /* friction coefficient of the material while growing, NAN = its own */
  double own_friction;    /* the material's friction before the growth, NAN = unset */
} HdemGrowth;

/* Statistics of a set of ball radii, or of a radius distribution. "By mass"
 * weighs each ball by r^3 (the balls of one fill share a material). */
typedef struct {
  double mean, sd;    /* mean and standard deviation of the radius (m) */
  double min, max;    /* smallest and largest radius (m) */
  double d_number[3]; /* DIAMETERS d10, d50, d90 by number (m): the smallest d with at least
                         10, 50, 90 % of the balls no larger */
  double d_mass[3];   /* the same by mass (m) */
} HdemSizeStats;

/* One fill made by host->generate (summary.json "fills"). */
typedef struct {
  HdemSizeDistribution size; /* what was asked; its size / fraction arrays are owned */
  gint64 count;              /* balls asked for (porosity fills: from the porosity) */
  double porosity;           /* porosity fills: the target; NAN for a count */
  int32_t material;          /* material index */
  char *particle_class;      /* label, NULL = none */
  gint64 placed;             /* balls made */
  HdemSizeStats expected;    /* of the distribution asked for */
  HdemSizeStats achieved;    /* of the full-size radii drawn */
} HdemFill;

/* A contact batch with its own storage (one per model and thread). */
typedef struct {
  HdemContactBatch b; /* the ABI view, pointing into the arrays below */
  guint n_hist;
  gint64 entry[HDEM_BATCH]; /* pair-list entry of each contact */
  double li[HDEM_BATCH];    /* lever arm from ball i to the contact point (m) */
  double lj[HDEM_BATCH];    /* lever arm from ball j (0 for walls) (m) */
  double *store;            /* all double arrays of `b`, contiguous */
  double *nx, *ny, *nz, *overlap, *vx, *vy, *vz, *wx, *wy, *wz, *ri, *rj, *mass_i,
      *mass_j;           /* writable views of b's inputs (same arrays) */
  double *ti[3], *tj[3]; /* the moments on i and j about their centres (N m), after compute */
  int32_t pair[HDEM_BATCH];
  int32_t status[HDEM_BATCH];
  double *hist_cols[HDEM_MAX_HISTORY];
} HdemBatchBuf;

/* The force phase's work arrays and chunks: forces.c owns them (sim.c frees
 * them with the sim, experiment.c makes the batch buffers, a checkpoint
 * resets the chunk counters). */
typedef struct {
  double *pair_f;       /* 6 per cross entry (a partner in a later chunk): F on i, moment on j */
  int32_t *cross_entry; /* per pair entry: its slot in pair_f, -1 if the partner is in its chunk */
  int32_t *cross_col;   /* per column entry of the pair list: the slot of that entry, or -1 */
  gint64 chunks_builds; /* nb.builds the pair chunks and cross slots were cut for, -1: none */
  gint64 chunks_wall_builds; /* nb.wall_builds the wall chunks were cut for, -1: none */
  double *wall_f;            /* 6 per ball-wall entry: F on the ball, moment on the wall
                                beyond (x_ball - pivot) x (-F) */
  GArray *chunks_pairs, *chunks_walls, *chunks_bonds; /* gint64: chunk bounds (rows or bonds) */
  gint64 pair_f_cap, wall_f_cap;                      /* entries allocated in pair_f and wall_f */
  HdemHotPos *hot_pos; /* packed copy of the balls for the contact loops: positions, radii */
  HdemHot *hot;        /* and the rest (motion, mass, material, clump); both 64-byte aligned */
  gint64 hot_cap;
  HdemBatchBuf **batch; /* threads x models: the batch buffer of model m for thread t */
} HdemForceWork;

/* The outlets and what has left through them: outflow.c owns them (the
 * sampler writes the records, a checkpoint saves them, the domain
 * decomposition gathers them). */
typedef struct {
  GArray *outlets; /* HdemOutletState, in the order declared */
  GArray *records; /* HdemOutflowRecord of every piece that left, in leaving order */
  guint32 *mark;   /* per ball: stamp of the last outflow search that visited it */
  gint64 mark_cap; /* allocated length of mark */
  guint32 stamp;   /* stamp of the current outflow search */
  gint64 across;   /* pieces beyond an outlet left in because they span MPI ranks */
} HdemOutflowState;

/* A published quantity (DESIGN 3.2 `histories:`). */
typedef struct {
  char *name;    /* "energy.kinetic", "wall.force", "shear_stress" */
  char *unit;    /* SI unit */
  int dims;      /* 1 or 3 */
  guint32 flags; /* HDEM_QUANTITY_* */
  HdemQuantityFn fn;
  void *data;
  const HdemPlugin *plugin; /* whose code fn is (crash reports); NULL: the engine's */
} HdemQuantity;

/* One recorded series: /histories/<name>. */
typedef struct {
  char *name;
  char *unit;
  const HdemQuantity *q;
  gint64 select; /* ball id or wall index, -1 */
  int component; /* 0..2 for vectors, 0 for scalars */
  GArray *t, *v; /* samples so far (s, unit) */
  guint flushed; /* samples already in results.h5 */
  int h5;        /* results.h5 handle, -1 before the file exists */
  double min, max, last;
} HdemHistory;

typedef struct {
  char *name;
  char *unit;
  double value;
} HdemResult;

typedef enum { HDEM_DT_FIXED, HDEM_DT_AUTO } HdemDtMode;

/* `output:` of the experiment file. Intervals: > 0 seconds, < 0 minus a
 * step count, NAN never. */
typedef struct {
  char *dir;               /* output directory */
  double history_every;    /* sampling interval of histories */
  double snapshot_every;   /* interval of particle snapshots */
  gboolean vtk;            /* also VTK XML files (vtk.h) at each snapshot */
  gboolean xdmf;           /* keep results.xdmf (xdmf.h) up to date */
  double checkpoint_every; /* interval of checkpoint.h5 (steps or s as above), NAN never */
  double checkpoint_wall;  /* wall-clock interval of checkpoint.h5 (s), NAN never */
} HdemOutputSettings;

/* Contact history waiting for the first neighbour build (an imported state):
 * each pair entry is two ball ids (a, b) and n_pair values as the pair (a, b)
 * had them, a acting as the list's row; each wall entry a ball id, a
 * primitive index and n_wall values. */
typedef struct HdemPendingHistory {
  guint n_pair, n_wall; /* history fields per entry */
  GArray *pair_ids;     /* gint64: a, b per entry */
  GArray *pair_hist;    /* double */
  GArray *wall_ids;     /* gint64: ball id, primitive index per entry */
  GArray *wall_hist;    /* double */
  gint64 installed;     /* entries found in the lists (set by the build) */
} HdemPendingHistory;
void hdem_pending_history_free(HdemPendingHistory *p); /* NULL-safe (rebuild.c) */

/* Wall-clock seconds of the steps, by phase (summary.json phase_times_s). */
typedef struct {
  double integrate; /* kicks, drift, wall motion (s) */
  double neighbor;  /* rebuild checks and rebuilds of the neighbour lists (s) */
  double forces;    /* contact, bond and wall forces, without the neighbour part (s) */
  double machine;   /* the machine's hooks (s) */
  double outflow;   /* outlets and the sweep of removed balls (s) */
} HdemPhaseTimes;

/* The run's clock, its limits and its control. Owner: the step loop
 * (engine/sim.c advances time and step and sets dt; run/run.c's loop checks
 * the limits, sets the stop and times the phases). run/experiment.c sets the
 * limits and threads from `solver:` and the command line; host->stop() and
 * host->error() (run/host.c) set stop_requested / stop_reason and error; a
 * checkpoint saves and restores time, step, dt and the stop. */
typedef struct {
  double time;             /* simulated time (s) */
  gint64 step;             /* steps done (1) */
  double dt;               /* current time step (s) */
  gboolean dt_stale;       /* the automatic time step must be re-estimated */
  GArray *dt_probes;       /* HdemDtProbe: balls to come that the time step allows for */
  double duration;         /* simulated time to stop at (s), INFINITY when unset */
  gint64 max_steps;        /* steps to stop after (1), G_MAXINT64 when unset */
  gboolean at_rest;        /* evaluation of the initial state: no time has passed, so
                              models see dt = 0 (no history increment) */
  gboolean stop_requested; /* the run ends after this step (a machine, a limit, Ctrl-C) */
  char *stop_reason;       /* why it stopped (summary.json stop_reason), NULL = not stopped */
  GError *error;           /* set by host->error(), taken by hdem_sim_take_error */
  int threads;             /* OpenMP threads of the run (1) */
  double loop_time;        /* wall-clock time spent in the step loop (s) */
  HdemPhaseTimes phase;    /* that time by phase */
} HdemRun;

/* The solver's settings: run/experiment.c sets them from `solver:` (and
 * the defaults of hdem_sim_new); the engine only reads them. */
typedef struct {
  HdemDtMode dt_mode;      /* fixed step or estimated from the critical step */
  double dt_safety;        /* fraction of the critical step used by auto (1) */
  double damping;          /* PFC local damping coefficient alpha (1) */
  double gravity[3];       /* gravitational acceleration (m/s^2) */
  double max_overlap_warn; /* overlap / radius ratio above which a warning is kept (1) */
  gint64 sort_every;       /* reorder balls in space every this many rebuilds, 0 never */
} HdemSolverSettings;

/* What the run measures and reports. Owners: engine/quantities.c
 * registers the quantities; the sampler of run/run.c records the histories
 * and sets want_energy; machines (host->result, run/host.c) add the results;
 * hdem_sim_warn (engine/messages.c) keeps the warnings. summary.c and the
 * results file write them out. */
typedef struct {
  GPtrArray *quantities; /* HdemQuantity *: what can be sampled */
  GPtrArray *histories;  /* HdemHistory *: the series recorded */
  GArray *results;       /* HdemResult: the machine's scalar results */
  GPtrArray *warnings;   /* char *: the warnings of the run, unique */
  gboolean want_energy;  /* the current evaluation must compute strain energy */
} HdemMeasures;

/* Statistics of the contacts: engine/forces.c writes them in every force
 * evaluation; quantities, summary.json and checkpoints read them. */
typedef struct {
  gint64 contacts;            /* ball-ball + ball-wall contacts touching in the last evaluation */
  gint64 pair_contacts;       /* the ball-ball part of `contacts` */
  double max_overlap_ratio;   /* largest overlap / min radius in the last evaluation (1) */
  double mean_overlap_ratio;  /* mean overlap / min radius of its contacts (1) */
  gint64 overlap_warnings;    /* contact-evaluations beyond solver.max_overlap_warn */
  double worst_overlap_ratio; /* largest overlap ratio seen in the run (1) */
  double worst_overlap_time;  /* when it was seen (s) */
  gboolean warned_unmodelled; /* the "no contact model for this pair" warning was given */
} HdemContactStats;

/* What the builders keep between calls. Owners: build/generate.c (growths,
 * fills), build/cluster.c and io/import.c (next_cluster), build/factory.c
 * (factories), io/import.c (pending_history, which the first neighbour
 * build, engine/rebuild.c, installs and frees). engine/sim.c grows the
 * growths every step; summary.c writes the fills; checkpoints save them. */
typedef struct {
  GArray *growths;      /* HdemGrowth still in progress */
  GArray *fills;        /* HdemFill of every host->generate call, in order */
  gint64 next_cluster;  /* cluster id given to the next cluster or clump */
  GPtrArray *factories; /* HdemFactoryState * (each the head of a factory), owns them;
                           NULL when there are none */
  gboolean (*factories_step)(HdemSim *sim, GError **error); /* inserts at the end of a step */
  /* contact history of an imported state, NULL when there is none */
  struct HdemPendingHistory *pending_history;
} HdemBuildState;

struct HdemSim {
  /* experiment */
  HdemNode *config;  /* this member's resolved config (owned) */
  char *config_path; /* the experiment file */
  char *name;        /* the experiment's name */
  guint64 seed;      /* seed of the random streams */
  const HdemRegistry *registry;
  const HdemHost *host;
  HdemRng rng;            /* plugin-visible stream (host->random_uniform) */
  GPtrArray *owned;       /* char *: strings handed to plugins, freed with the sim (host.c) */
  GPtrArray *owned_nodes; /* HdemNode *: parsed defaults of NODE parameters handed to
                             plugins (host->node_read), freed with the sim */

  HdemSolverSettings solver; /* `solver:` (experiment.c) */
  HdemRun run;               /* clock, limits, stop, error, threads (the step loop) */

  /* state */
  HdemMaterials materials;
  HdemBalls balls;
  HdemWalls walls;
  HdemNeighbor nb;
  HdemBonds bonds;              /* parallel bonds and the like */
  HdemClumps clumps;            /* rigid multi-ball bodies */
  GPtrArray *models;            /* HdemModel *: contacts: entries then bonds: types */
  guint n_contact_models;       /* the first n are proximity models */
  HdemModelTables model_tables; /* material pair -> contact model (models.h) */
  gboolean nonlinear;           /* a model has HDEM_MODEL_NONLINEAR */
  GPtrArray *classes;           /* char *: particle-class labels; balls.pclass indexes them */

  /* per-entry results of the force phase */
  HdemForceWork work;     /* the force phase's arrays (forces.c) */
  HdemContactStats stats; /* contacts and overlaps of the evaluations (forces.c) */

  /* machine */
  const HdemMachineClass *machine_cls;
  const HdemPlugin *machine_plugin; /* that registered machine_cls (crash reports), or NULL */
  void *machine;
  void *machine_params;

  /* measurements */
  HdemMeasures measures;   /* quantities, histories, results, warnings */
  HdemEnergyLedger energy; /* energies stored, dissipated, put in, carried out (energy.h) */

  HdemBuildState build; /* growths, fills, factories, imported history (build/) */

  /* leaving the domain */
  HdemOutflowState outflow; /* outlets and what left through them (outflow.c) */
  HdemEscape escape;        /* balls that left the domain (escape.c) */

  HdemOutputSettings output; /* `output:` */

  /* checkpoint being written or read (checkpoint.c), NULL outside the
   * machine's save / restore hooks */
  void *checkpoint;

  /* one experiment over several MPI ranks (domain.h), NULL on one */
  struct HdemDomain *domain;
  gint64 ghosts_from; /* balls from this index on are ghosts (G_MAXINT64: none) */
};

HdemBatchBuf *hdem_batch_new(const HdemModel *m);
void hdem_batch_free(HdemBatchBuf *bb);

/* Lifecycle. hdem_sim_new takes ownership of `config`. */
HdemSim *hdem_sim_new(HdemNode *config, const char *config_path, const HdemRegistry *registry,
                      const HdemHost *host);
void hdem_sim_free(HdemSim *sim);

/* Evaluates forces at the current positions (neighbour update included). */
gboolean hdem_sim_forces(HdemSim *sim, GError **error);
/* One velocity-Verlet step with machine hooks. */
gboolean hdem_sim_step(HdemSim *sim, GError **error);
/* The critical time step: min over balls of sqrt(m/K) and sqrt(I/Kr) with
 * K, Kr the summed contact stiffnesses (or a probe contact for a ball that
 * touches nothing). HUGE_VAL when no ball has a stiffness. */
double hdem_sim_critical_timestep(HdemSim *sim, GError **error);
/* Sets sim->run.dt from the critical step when `timestep: auto`. */
gboolean hdem_sim_update_timestep(HdemSim *sim, GError **error);
/* Changes a material's value of `key` during a run: every model prepares its
 * pairs again before the next force evaluation. FALSE for an unknown material or key. */
gboolean hdem_sim_set_material(HdemSim *sim, int32_t material, const char *key, double value);
/* Starts a growth (generate.c): the material takes the growth's friction. */
void hdem_sim_add_growth(HdemSim *sim, HdemGrowth *growth);

/* Adds a ball (mass from the material's density unless init->mass > 0).
 * Returns its index or -1 with *error. */
gint64 hdem_sim_add_ball(HdemSim *sim, const HdemBallInit *init, GError **error);
/* Changes a ball's radius, scaling mass and inertia with the volume. */
void hdem_sim_set_radius(HdemSim *sim, gint64 index, double radius);
/* Index of the ball with stable id `id`, or -1 (the ball store's index). */
static inline gint64
hdem_sim_ball_index(const HdemSim *sim, gint64 id)
{
  return hdem_balls_index(&sim->balls, id);
}

/* The balls cut as the last force evaluation cut the rows of the pair list
 * (chunks_pairs: they depend on the list alone), so that every per-ball
 * phase of a step gives each thread the balls whose contacts it evaluates;
 * NULL, with *n = 0, when there is one range or they no longer cover the
 * balls (forces.c, the owner of the chunks). */
const gint64 *hdem_sim_ball_ranges(const HdemSim *sim, gint64 *n);
/* Balls over all ranks (sim->balls.n on one; domain.c). */
gint64 hdem_sim_ball_total(const HdemSim *sim);
/* The indices bonds may refer to: the own balls and, over ranks, the
 * ghosts after them (domain.c, domain.h). */
gint64 hdem_sim_store_len(const HdemSim *sim);
/* Cuts the rows of the pair list into chunks_pairs (forces.c). */
void hdem_sim_chunk_pairs(HdemSim *sim);

/* Bytes held by the ball store and by the neighbour lists with their
 * per-entry results (the engine's main arrays). */
void hdem_sim_memory(const HdemSim *sim, gint64 *ball_bytes, gint64 *list_bytes);

/* Quantities (quantities.c). */
void hdem_quantities_register_builtin(HdemSim *sim);
const HdemQuantity *hdem_quantity_find(const HdemMeasures *m, const char *name);
int hdem_quantity_add(HdemSim *sim, const char *name, const char *unit, int dims, guint32 flags,
                      HdemQuantityFn fn, void *data);

/* Monotonic wall-clock time (s), for the phase times. */
static inline double
hdem_clock(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

G_END_DECLS
