/* render.h — `hempdem render`: a shaded picture of the balls of one snapshot
 * with the walls outlined (PNG, SVG or PDF). */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* argv[0] is "hempdem render"; returns the exit status (0, or 2 for a bad
 * command line or unreadable results). */
int hdem_cmd_render(int argc, char **argv);

G_END_DECLS
