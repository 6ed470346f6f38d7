/* main.c — the hempdem command (DESIGN 3.1). */
#include <stdio.h>
#include <string.h>

#include "describe.h"
#include "host.h"
#include "run.h"
#include "threads.h"

static const char *usage_text =
    "Usage: hempdem COMMAND [OPTION...]\n"
    "\n"
    "Discrete element simulations of hemp processing, from YAML experiment files.\n"
    "\n"
    "Commands:\n"
    "  run CONFIG.yaml     run the experiment (or each member of its sweep)\n"
    "  check CONFIG.yaml   validate the experiment and its plugins without running\n"
    "  plugins             list the plugins found: name, kind, version, ABI, path\n"
    "  describe NAME       print a contact model's or machine's parameters\n"
    "\n"
    "Options of run and check:\n"
    "  --set PATH=VALUE    override a config value (repeatable), e.g.\n"
    "                      --set machine.params.normal_stress=\"67.8 kPa\"\n"
    "  --out DIR           output directory (overrides output.dir)\n"
    "  --plugin-path DIRS  extra plugin directories (colon-separated)\n"
    "  --threads N         threads (default $HEMPDEM_THREADS, else all cores);\n"
    "                      results do not depend on it\n"
    "  --jobs N            sweep members run at once, each its own process with\n"
    "                      threads / N threads (default: as many as cores)\n"
    "  --quiet             no progress bar or messages\n"
    "\n"
    "  hempdem --version   print the version and plugin ABI\n"
    "  hempdem COMMAND --help   options of one command\n"
    "\n"
    "Exit status: 0 success, 1 the simulation failed, 2 bad command line or input.\n"
    "Results: OUT/summary.json and OUT/results.h5 (see docs/user-guide.md).\n";

static int
parse_run_options(int *argc, char ***argv, const char *command, HdemRunOptions *opt,
                  char **plugin_path_out, char **out_out, char ***sets_out)
{
  gboolean quiet = FALSE;
  int threads = 0;
  GOptionEntry entries[] = {
      {"threads", 't', 0, G_OPTION_ARG_INT, &threads, "threads (default: all cores)", "N"},
    {"jobs", 'j', 0, G_OPTION_ARG_INT, &opt->jobs,
     "sweep members run at once as separate processes (default: as many as cores)", "N"},
      {"set", 0, 0, G_OPTION_ARG_STRING_ARRAY, sets_out, "override a config value", "PATH=VALUE"},
      {"out", 0, 0, G_OPTION_ARG_FILENAME, out_out, "output directory", "DIR"},
      {"plugin-path", 0, 0, G_OPTION_ARG_STRING, plugin_path_out, "extra plugin directories",
       "DIRS"},
      {"quiet", 'q', 0, G_OPTION_ARG_NONE, &quiet, "no progress bar or messages", NULL},
      {NULL}};
  GOptionContext *ctx = g_option_context_new("CONFIG.yaml");
  g_option_context_set_summary(ctx, strcmp(command, "run") == 0
                                        ? "Run an experiment (or its sweep)."
                                        : "Validate an experiment without running it.");
  g_option_context_add_main_entries(ctx, entries, NULL);
  GError *e = NULL;
  gboolean ok = g_option_context_parse(ctx, argc, argv, &e);
  g_option_context_free(ctx);
  if (!ok) {
    g_printerr("hempdem %s: %s\n", command, e->message);
    g_error_free(e);
    return HDEM_EXIT_INPUT;
  }
  if (*argc != 2) {
    g_printerr("hempdem %s: give exactly one experiment file (see hempdem %s --help)\n", command,
               command);
    return HDEM_EXIT_INPUT;
  }
  opt->config_path = (*argv)[1];
  opt->sets = *sets_out;
  opt->out_dir = *out_out;
  opt->plugin_path = *plugin_path_out;
  opt->quiet = quiet;
  if (threads < 0) {
    g_printerr("hempdem %s: --threads must be >= 1\n", command);
    return HDEM_EXIT_INPUT;
  }
  if (threads > 0) hdem_set_default_threads(threads);
  return HDEM_EXIT_OK;
}

static int
cmd_run_or_check(int argc, char **argv, gboolean run)
{
  HdemRunOptions opt = {0};
  char *plugin_path = NULL, *out = NULL, **sets = NULL;
  int code =
      parse_run_options(&argc, &argv, run ? "run" : "check", &opt, &plugin_path, &out, &sets);
  if (code == HDEM_EXIT_OK) code = run ? hdem_cmd_run(&opt) : hdem_cmd_check(&opt);
  g_free(plugin_path);
  g_free(out);
  g_strfreev(sets);
  return code;
}

static int
cmd_list_or_describe(int argc, char **argv, gboolean describe)
{
  char *plugin_path = NULL;
  gboolean markdown = FALSE;
  GOptionEntry entries[] = {
      {"plugin-path", 0, 0, G_OPTION_ARG_STRING, &plugin_path, "extra plugin directories", "DIRS"},
      {"markdown", 0, 0, G_OPTION_ARG_NONE, &markdown, "print Markdown (describe)", NULL},
      {NULL}};
  GOptionContext *ctx = g_option_context_new(describe ? "NAME" : "");
  g_option_context_set_summary(ctx, describe ? "Print the parameters of a contact model or machine."
                                             : "List the plugins found on the search path.");
  g_option_context_add_main_entries(ctx, entries, NULL);
  GError *e = NULL;
  gboolean ok = g_option_context_parse(ctx, &argc, &argv, &e);
  g_option_context_free(ctx);
  if (!ok) {
    g_printerr("hempdem %s: %s\n", describe ? "describe" : "plugins", e->message);
    g_error_free(e);
    g_free(plugin_path);
    return HDEM_EXIT_INPUT;
  }
  if (describe && argc != 2) {
    g_printerr("hempdem describe: give one class name (hempdem plugins lists them)\n");
    g_free(plugin_path);
    return HDEM_EXIT_INPUT;
  }
  HdemRegistry *reg = hdem_registry_for(NULL, ".", plugin_path, NULL);
  int code = describe ? hdem_describe(reg, argv[1], markdown) : hdem_list_plugins(reg);
  hdem_registry_free(reg);
  g_free(plugin_path);
  return code;
}

int
main(int argc, char **argv)
{
  if (argc < 2) {
    fputs(usage_text, stderr);
    return HDEM_EXIT_INPUT;
  }
  const char *cmd = argv[1];
  if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
    fputs(usage_text, stdout);
    return HDEM_EXIT_OK;
  }
  if (strcmp(cmd, "--version") == 0) {
    printf("hempdem %s (plugin ABI %d.%d)\n", HEMPDEM_VERSION, HDEM_ABI_MAJOR, HDEM_ABI_MINOR);
    return HDEM_EXIT_OK;
  }
  /* the subcommand's own argv: argv[0] = "hempdem CMD" */
  char *prog = g_strdup_printf("hempdem %s", cmd);
  argv[1] = prog;
  int code;
  if (strcmp(cmd, "run") == 0)
    code = cmd_run_or_check(argc - 1, argv + 1, TRUE);
  else if (strcmp(cmd, "check") == 0)
    code = cmd_run_or_check(argc - 1, argv + 1, FALSE);
  else if (strcmp(cmd, "plugins") == 0)
    code = cmd_list_or_describe(argc - 1, argv + 1, FALSE);
  else if (strcmp(cmd, "describe") == 0)
    code = cmd_list_or_describe(argc - 1, argv + 1, TRUE);
  else {
    g_printerr("hempdem: unknown command '%s' (commands: run, check, plugins, describe; see "
               "hempdem --help)\n",
               cmd);
    code = HDEM_EXIT_INPUT;
  }
  g_free(prog);
  return code;
}
