/* plot.h — `hempdem plot`: histories of one or more runs drawn as curves
 * against time or against another history (PNG, SVG or PDF). */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* argv[0] is "hempdem plot"; returns the exit status (0, or 2 for a bad
 * command line or unreadable results). */
int hdem_cmd_plot(int argc, char **argv);

G_END_DECLS
