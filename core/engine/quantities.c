/* quantities.c — the published quantities histories can sample: the
 * engine's own (energies, contacts, ball and wall state) and the ones
 * machines add through host->quantity_add. */
#include "engine/sim.h"

#include "parallel/ranks.h"
#include "plugin/crash.h"

#include <math.h>
#include <string.h>

int
hdem_quantity_add(HdemSim *sim, const char *name, const char *unit, int dims, guint32 flags,
                  HdemQuantityFn fn, void *data)
{
  if (!name || !*name || !fn || (dims != 1 && dims != 3))
    return sim->host->error(sim, "quantity_add: needs a name, a function and dims 1 or 3");
  if (hdem_quantity_find(&sim->measures, name))
    return sim->host->error(sim, "quantity '%s' is published twice", name);
  HdemQuantity *q = g_new0(HdemQuantity, 1);
  q->name = g_strdup(name);
  q->unit = g_strdup(unit ? unit : "1");
  q->dims = dims;
  q->flags = flags;
  q->fn = fn;
  q->data = data;
  q->plugin = hdem_crash_frame.plugin; /* a machine publishes from its create() */
  g_ptr_array_add(sim->measures.quantities, q);
  return HDEM_OK;
}

const HdemQuantity *
hdem_quantity_find(const HdemMeasures *m, const char *name)
{
  for (guint i = 0; i < m->quantities->len; i++) {
    const HdemQuantity *q = g_ptr_array_index(m->quantities, i);
    if (strcmp(q->name, name) == 0) return q;
  }
  return NULL;
}

/* scalar engine quantities, selected by a tag */
typedef enum {
  Q_TIME,
  Q_TIMESTEP,
  Q_KINETIC,
  Q_STRAIN,
  Q_BOND,
  Q_POTENTIAL,
  Q_DAMPING,
  Q_DISSIPATION,
  Q_BOND_BROKEN,
  Q_BOUNDARY,
  Q_TOTAL,
  Q_BALANCE,
  Q_CONTACTS,
  Q_PAIR_CONTACTS,
  Q_COORDINATION,
  Q_MAX_OVERLAP,
  Q_MEAN_OVERLAP,
  Q_BALLS,
  Q_BONDS,
  Q_BROKEN,
  Q_FRAGMENTS,
  Q_CLUMPS
} ScalarTag;

static int
scalar_fn(void *data, HdemSim *sim, gint64 select, double *out)
{
  (void)select;
  switch ((ScalarTag)GPOINTER_TO_INT(data)) {
    case Q_TIME:
      *out = sim->run.time;
      break;
    case Q_TIMESTEP:
      *out = sim->run.dt;
      break;
    case Q_KINETIC:
      *out = hdem_sim_kinetic_energy(sim);
      break;
    case Q_STRAIN:
      *out = sim->energy.strain + sim->energy.bond;
      break;
    case Q_BOND:
      *out = sim->energy.bond;
      break;
    case Q_POTENTIAL:
      *out = hdem_sim_potential_energy(sim);
      break;
    case Q_DAMPING:
      *out = sim->energy.damping;
      break;
    case Q_DISSIPATION:
      *out = sim->energy.contact_dissipation;
      break;
    case Q_BOND_BROKEN:
      *out = sim->energy.bond_broken;
      break;
    case Q_BOUNDARY:
      *out = sim->energy.boundary;
      break;
    case Q_TOTAL:
      *out = hdem_sim_kinetic_energy(sim) + sim->energy.strain + sim->energy.bond +
             hdem_sim_potential_energy(sim);
      break;
    case Q_BALANCE: {
      /* mechanical energy + dissipated + carried out through outlets - work put in -
       * brought in by factories: constant when the books balance */
      const HdemEnergyLedger *e = &sim->energy;
      double outflow = e->outflow; /* each rank's pieces: summed over the ranks */
      if (sim->domain) hdem_mpi_reduce(&outflow, 1, HDEM_MPI_SUM);
      *out = hdem_sim_kinetic_energy(sim) + e->strain + e->bond + hdem_sim_potential_energy(sim) +
             e->damping + e->contact_dissipation + e->bond_broken + outflow - e->boundary -
             e->inflow;
      break;
    }
    case Q_CONTACTS:
      *out = (double)sim->stats.contacts;
      break;
    case Q_PAIR_CONTACTS:
      *out = (double)sim->stats.pair_contacts;
      break;
    case Q_COORDINATION:
      *out = sim->host->coordination(sim);
      break;
    case Q_MAX_OVERLAP:
      *out = sim->stats.max_overlap_ratio;
      break;
    case Q_MEAN_OVERLAP:
      *out = sim->stats.mean_overlap_ratio;
      break;
    case Q_BALLS:
      *out = (double)hdem_sim_ball_total(sim);
      break;
    case Q_BONDS:
      *out = (double)sim->host->bond_count(sim);
      break;
    case Q_BROKEN:
      *out = (double)sim->host->bonds_broken(sim);
      break;
    case Q_FRAGMENTS:
      *out = (double)sim->host->fragment_count(sim);
      break;
    case Q_CLUMPS:
      *out = (double)sim->host->clump_count(sim);
      break;
  }
  return HDEM_OK;
}

typedef enum { B_POSITION, B_VELOCITY, B_SPIN, B_FORCE } BallTag;

static void
ball_value(HdemSim *sim, int tag, gint64 i, double *out)
{
  const HdemBalls *B = &sim->balls;
  const double *src = NULL;
  switch ((BallTag)tag) {
    case B_POSITION:
      src = B->x[i];
      break;
    case B_VELOCITY:
      src = B->v[i];
      break;
    case B_SPIN:
      src = B->w[i];
      break;
    case B_FORCE:
      src = B->f[i];
      break;
  }
  memcpy(out, src, 3 * sizeof(double));
}

static int
ball_fn(void *data, HdemSim *sim, gint64 id, double *out)
{
  gint64 i = sim->host->ball_index(sim, id);
  if (sim->domain) { /* from the rank that owns it */
    double v[4] = {0, 0, 0, 0};
    if (i >= 0) {
      ball_value(sim, GPOINTER_TO_INT(data), i, v);
      v[3] = 1.0;
    }
    hdem_mpi_reduce(v, 4, HDEM_MPI_SUM);
    for (int k = 0; k < 3; k++) out[k] = v[3] > 0 ? v[k] : NAN;
    return HDEM_OK;
  }
  if (i < 0) {
    out[0] = out[1] = out[2] = NAN; /* the ball has left: NaN marks the gap */
    return HDEM_OK;
  }
  ball_value(sim, GPOINTER_TO_INT(data), i, out);
  return HDEM_OK;
}

typedef enum { W_FORCE, W_TORQUE, W_POWER, W_WORK, W_POSITION, W_VELOCITY } WallTag;

static int
wall_fn(void *data, HdemSim *sim, gint64 wall, double *out)
{
  const HdemWall *b = hdem_walls_body(&sim->walls, (gint32)wall);
  switch ((WallTag)GPOINTER_TO_INT(data)) {
    case W_FORCE:
      memcpy(out, b->force, sizeof b->force);
      break;
    case W_TORQUE:
      memcpy(out, b->torque, sizeof b->torque);
      break;
    case W_POWER:
      *out = b->power;
      break;
    case W_WORK:
      *out = b->work;
      break;
    case W_POSITION:
      memcpy(out, b->d, sizeof b->d);
      break;
    case W_VELOCITY:
      memcpy(out, b->v, sizeof b->v);
      break;
  }
  return HDEM_OK;
}

void
hdem_quantities_register_builtin(HdemSim *sim)
{
  static const struct {
    const char *name, *unit;
    ScalarTag tag;
  } scalars[] = {
      {"time", "s", Q_TIME},
      {"timestep", "s", Q_TIMESTEP},
      {"energy.kinetic", "J", Q_KINETIC},
      {"energy.strain", "J", Q_STRAIN},
      {"energy.bond", "J", Q_BOND},
      {"energy.potential", "J", Q_POTENTIAL},
      {"energy.damping", "J", Q_DAMPING},
      {"energy.contact_dissipation", "J", Q_DISSIPATION},
      {"energy.bond_broken", "J", Q_BOND_BROKEN},
      {"energy.boundary", "J", Q_BOUNDARY},
      {"energy.total", "J", Q_TOTAL},
      {"energy.balance", "J", Q_BALANCE},
      {"contacts.count", "1", Q_CONTACTS},
      {"contacts.pairs", "1", Q_PAIR_CONTACTS},
      {"contacts.coordination", "1", Q_COORDINATION},
      {"contacts.max_overlap_ratio", "1", Q_MAX_OVERLAP},
      {"contacts.mean_overlap_ratio", "1", Q_MEAN_OVERLAP},
      {"balls.count", "1", Q_BALLS},
      {"bonds.count", "1", Q_BONDS},
      {"bonds.broken", "1", Q_BROKEN},
      {"fragments.count", "1", Q_FRAGMENTS},
      {"clumps.count", "1", Q_CLUMPS},
  };
  for (gsize k = 0; k < G_N_ELEMENTS(scalars); k++)
    hdem_quantity_add(sim, scalars[k].name, scalars[k].unit, 1, 0, scalar_fn,
                      GINT_TO_POINTER(scalars[k].tag));
  static const struct {
    const char *name, *unit;
    BallTag tag;
  } balls[] = {
      {"ball.position", "m", B_POSITION},
      {"ball.velocity", "m/s", B_VELOCITY},
      {"ball.angular_velocity", "rad/s", B_SPIN},
      {"ball.force", "N", B_FORCE},
  };
  for (gsize k = 0; k < G_N_ELEMENTS(balls); k++)
    hdem_quantity_add(sim, balls[k].name, balls[k].unit, 3, HDEM_QUANTITY_BY_BALL, ball_fn,
                      GINT_TO_POINTER(balls[k].tag));
  static const struct {
    const char *name, *unit;
    int dims;
    WallTag tag;
  } walls[] = {
      {"wall.force", "N", 3, W_FORCE},       {"wall.torque", "N m", 3, W_TORQUE},
      {"wall.power", "W", 1, W_POWER},       {"wall.work", "J", 1, W_WORK},
      {"wall.position", "m", 3, W_POSITION}, {"wall.velocity", "m/s", 3, W_VELOCITY},
  };
  for (gsize k = 0; k < G_N_ELEMENTS(walls); k++)
    hdem_quantity_add(sim, walls[k].name, walls[k].unit, walls[k].dims, HDEM_QUANTITY_BY_WALL,
                      wall_fn, GINT_TO_POINTER(walls[k].tag));
}
