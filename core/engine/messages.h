/* messages.h — what a simulation reports besides its results: the
 * warnings of the run (sim->measures.warnings, each kept once, written to
 * summary.json and the terminal) and its errors (the error a plugin
 * reported with host->error(), sim->run.error, and located messages given a
 * prefix). Every part of the engine and the layers above report through
 * these; they call nothing else of the engine. */
#pragma once

#include <glib.h>
#include "hempdem-plugin.h"

G_BEGIN_DECLS

/* Keeps a warning of the run (printf-style); a message already kept is not
 * added again. */
void hdem_sim_warn(HdemSim *sim, const char *fmt, ...) G_GNUC_PRINTF(2, 3);
/* Takes the error a plugin set with host->error(), or makes a generic one
 * ("WHAT failed"); the caller owns it. */
GError *hdem_sim_take_error(HdemSim *sim, const char *what);
/* Moves `src` into `dest` with a prefix; a located message
 * ("FILE:LINE:COL: error: ...") keeps its location first and gets the
 * prefix after it. */
void hdem_propagate_prefixed(GError **dest, GError *src, const char *fmt, ...) G_GNUC_PRINTF(3, 4);

G_END_DECLS
