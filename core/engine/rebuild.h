/* rebuild.h — one full rebuild of the neighbour lists, serial and decomposed
 * runs alike (DESIGN 4, "Neighbours").
 *
 * The lists index the balls as they were at the last rebuild, and the
 * neighbour state keeps their ids then (`nb.built_id`). Whatever happened
 * to the store since (removals swept, a Morton sort, balls that migrated
 * or arrived as ghosts), the old -> new index map is the present index of
 * each of those ids, so the contact history of a touching pair goes with
 * its two balls. When to rebuild stays each mode's own rule (forces.c for
 * a serial run, domain.c over MPI ranks). */
#pragma once

#include "engine/sim.h"

G_BEGIN_DECLS

/* The present index of the ball `id` in the store, -1 when it is not there:
 * hdem_sim_ball_index, or over ranks an own ball or a ghost. */
typedef gint64 (*HdemIdIndexFn)(const HdemSim *sim, gint64 id);

/* Rebuilds both neighbour lists over the balls in the store now, carrying
 * the history of touching entries from the last rebuild by the balls' ids
 * (found with `index_of`), then installs the contact history of an
 * imported state (sim->build.pending_history) if one waits. */
void hdem_sim_rebuild_lists(HdemSim *sim, HdemIdIndexFn index_of);

G_END_DECLS
