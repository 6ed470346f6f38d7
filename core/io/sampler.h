/* sampler.h — histories (time series of quantities) and particle
 * snapshots, written to results.h5 as the run goes. */
#pragma once

#include "engine/sim.h"
#include "io/results.h"

G_BEGIN_DECLS

/* Builds the recorded series: every quantity a machine published with
 * HDEM_QUANTITY_RECORD, then the `histories:` entries
 * {name, quantity, id | wall, component}. A vector without `component`
 * becomes <name>.x, <name>.y, <name>.z. */
gboolean hdem_histories_setup(HdemSim *sim, const HdemNode *list, GError **error);

/* Appends the current value of every series. */
gboolean hdem_histories_sample(HdemSim *sim, GError **error);

/* Writes the samples not yet in the file (creating the datasets first). */
gboolean hdem_histories_flush(HdemMeasures *m, HdemResults *res, GError **error);

/* Writes /snapshots/<index> (with `fragment` and the walls' pose in walls/<name>)
 * and /bonds/<index> of the current state. */
gboolean hdem_snapshot_write(HdemSim *sim, HdemResults *res, int index, GError **error);

/* Writes /bonds/breaks (every break: time, ids, mode, history at failure)
 * and /fragments (balls and mass of each piece at the end). */
gboolean hdem_breakage_write(HdemSim *sim, HdemResults *res, GError **error);

/* Writes /walls/<name> for every wall body at its current pose. */
gboolean hdem_walls_write(HdemSim *sim, HdemResults *res, GError **error);

/* /outflow/records (the table of every record), /outflow/outlets and
 * /outflow/classes (names by index); nothing without outlets. */
gboolean hdem_outflow_write(HdemSim *sim, HdemResults *res, GError **error);

G_END_DECLS
