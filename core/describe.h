/* describe.h — `hempdem plugins` and `hempdem describe NAME`. */
#pragma once

#include "registry.h"

G_BEGIN_DECLS

/* Prints every plugin found (loaded and refused) to stdout; returns an exit code. */
int hdem_list_plugins(const HdemRegistry *reg);
/* Prints one class's parameters (as text, or Markdown for the config
 * reference); returns an exit code. */
int hdem_describe(const HdemRegistry *reg, const char *name, gboolean markdown);

G_END_DECLS
