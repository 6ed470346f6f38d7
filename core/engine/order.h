/* order.h — keeping balls that are close in space close in memory. */
#pragma once

#include "engine/sim.h"

G_BEGIN_DECLS

/* Reorders the balls along a Morton (Z-order) curve through the cells of a
 * grid of the neighbour-list cell size, so that contact loops touch memory
 * in order. Bonds follow (the neighbour lists find their balls by id at
 * the next rebuild, rebuild.h). Returns FALSE when the order did not
 * change. Deterministic: ties keep the old order. */
gboolean hdem_sim_sort_balls(HdemSim *sim);

G_END_DECLS
