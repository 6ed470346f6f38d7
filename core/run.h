/* run.h — `hempdem run` and `hempdem check`: an experiment file (or its
 * sweep) from parsing to summary.json. */
#pragma once

#include <glib.h>
#include "registry.h"

G_BEGIN_DECLS

typedef struct {
  const char *config_path; /* the experiment file */
  char **sets;             /* --set PATH=VALUE assignments (NULL-terminated or NULL) */
  const char *out_dir;     /* --out, or NULL */
  const char *plugin_path; /* --plugin-path, or NULL */  gboolean quiet;           /* no progress bar */
  int jobs;                 /* sweep members run at once (processes); 0 = as many as cores */
} HdemRunOptions;

/* Exit codes of the hempdem command. */
enum {
  HDEM_EXIT_OK = 0,
  HDEM_EXIT_FAILED = 1, /* the simulation failed (summary.json says why) */
  HDEM_EXIT_INPUT = 2   /* the command line or the experiment file is wrong */
};

int hdem_cmd_run(const HdemRunOptions *opt);
int hdem_cmd_check(const HdemRunOptions *opt);

/* A registry loaded from the search path for an experiment (root may be
 * NULL): `plugins:` of the file, --plugin-path, HEMPDEM_PLUGIN_PATH, the
 * build tree, the install directory. */
HdemRegistry *hdem_registry_for(const HdemNode *root, const char *path, const char *plugin_path,
                                GError **error);

G_END_DECLS
