/* reduce.h — results defined in the experiment file: `results:` entries
 * reduce a recorded history to one number (mean, min, max, last, integral,
 * rms, first_crossing over a time window), reported beside the machine's
 * results in summary.json and results.h5, so sweeps and calibrate: can use
 * them for any machine. */
#pragma once

#include "config/schema.h"
#include "engine/sim.h"

G_BEGIN_DECLS

/* Checks the `results:` list against the histories set up (names, windows,
 * thresholds) with located errors. */
gboolean hdem_reductions_check(const HdemSim *sim, const HdemNode *list, GError **error);

/* Computes every entry of the (checked) list from the samples so far and
 * adds it to sim->measures.results; an entry whose window holds no sample, or a
 * crossing that never happens, is left out with a warning. */
void hdem_reductions_compute(HdemSim *sim, const HdemNode *list);

G_END_DECLS
