/* factory.h — particle factories (`factories:`, issue 18): balls inserted
 * during a run at a mass or count rate into a region, at random places
 * that overlap no ball and no wall, as LIGGGHTS's fix insert, EDEM's
 * factories and Yade's generators do.
 *
 * At the end of every step (after outlets and removals, HdemSim.build.factories_step)
 * each active factory computes what is due since its start, rate x elapsed
 * time (capped by its total), and inserts what it owes: count_rate: the
 * whole balls due; mass_rate: balls while the inserted mass falls short of
 * the due mass by at least half the next ball's mass (so the inserted mass
 * stays within half a ball of rate x time). A ball that finds no free place
 * in max_attempts tries ends the factory's insertion for that step: the rest
 * is carried over. Each factory draws from its own random stream, seeded
 * from the experiment's seed and its name, so another factory (added,
 * removed, reordered) does not change its balls. */
#pragma once

#include "engine/sim.h"

G_BEGIN_DECLS

/* Reads `factories:` (NULL or null: none), validated with located errors.
 * With `build`, makes the factories (their first radii drawn), publishes
 * factory.<name>.mass and .count (recorded) and registers their smallest
 * balls for the automatic time step. */
gboolean hdem_factories_from_node(HdemSim *sim, const HdemNode *seq, gboolean build,
                                  GError **error);

/* Per factory in `results`: factory.<name>.mass, .count, .due_mass, .owed_mass,
 * .failures. */
void hdem_factories_summarize(HdemSim *sim);

G_END_DECLS
