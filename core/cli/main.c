/* main.c — the hempdem command (DESIGN 3.1). */
#include <stdio.h>
#include <string.h>

#include "cli/describe.h"
#include "cli/help.h"
#include "cli/optionhelp.h"
#include "cli/plot.h"
#include "cli/render.h"
#include "parallel/ranks.h"
#include "parallel/threads.h"
#include "plugin/crash.h"
#include "run/host.h"
#include "run/run.h"

/* The help texts. `hempdem --help` is usage_text; each command's --help is
 * GLib's option listing with its summary and help_footer. tools/gen-manpage.py
 * turns all of them into hempdem.1 at build time, so a new command needs one
 * line under "Commands:" here (and its own --help). */
static const char *usage_text =
    "Usage: hempdem COMMAND [OPTION]... [ARGUMENT]...\n"
    "  or:  hempdem --help | --version\n"
    "Simulate hemp in laboratory tests and processing machines with the discrete\n"
    "element method: contact models and machines are plugins, an experiment is a\n"
    "YAML file, results go to HDF5 and JSON.\n"
    "\n"
    "Commands:\n"
    "  run CONFIG.yaml     run the experiment, its sweep or its calibration\n"
    "  check CONFIG.yaml   validate the experiment and its plugins without running\n"
    "  plugins             list the plugins found: name, kind, version, ABI, path\n"
    "  describe NAME       print a contact model's or machine's parameters\n"
    "  describe --all      print the configuration reference (--markdown: as Markdown)\n"
    "  plot RESULTS... NAME... -o FILE  draw histories against time (PNG, SVG, PDF)\n"
    "  render RESULTS -o FILE  draw the balls of a snapshot, walls outlined\n"
    "\n"
    "Options:\n"
    "  -h, --help          display this help and exit\n"
    "      --version       output version information and exit\n"
    "\n"
    "Options of run and check:\n"
    "      --set PATH=VALUE    override a config value (repeatable), e.g.\n"
    "                          --set machine.params.normal_stress=\"67.8 kPa\"\n"
    "      --out DIR           output directory (overrides output.dir)\n"
    "      --plugin-path DIRS  extra plugin directories (colon-separated)\n"
    "  -t, --threads N         threads (default $HEMPDEM_THREADS, else all cores);\n"
    "                          results do not depend on it\n"
    "  -j, --jobs N            sweep members run at once, each its own process with\n"
    "                          threads / N threads (default: as many as cores)\n"
    "  -q, --quiet             no progress or status messages (warnings and errors\n"
    "                          are printed all the same)\n"
    "  -v, --verbose           also the plugins' information messages (a machine's stages)\n"
    "\n"
    "Options of run only:\n"
    "      --resume DIR        continue the stopped run in DIR from its checkpoint (with\n"
    "                          --set solver.duration=...: a completed one, to a new end)\n"
    "      --stop-at-step N    stop after step N as on Ctrl-C (checkpoint, exit 130)\n"
    "      --overwrite         replace a stopped run in the output directory (refused\n"
    "                          without it: --resume continues it)\n"
    "\n"
    "'hempdem COMMAND --help' describes one command.\n"
    "\n"
    "Environment:\n"
    "  HEMPDEM_THREADS      default number of threads (default: all cores)\n"
    "  HEMPDEM_PLUGIN_PATH  extra plugin directories (colon-separated), searched\n"
    "                       after --plugin-path\n"
    "  HEMPDEM_PROGRESS_EVERY  seconds between the progress lines a run prints\n"
    "                       when stderr is not a terminal (default 30)\n"
    "\n"
    "Files:\n"
    "  OUT/summary.json and OUT/results.h5, OUT = output.dir or --out; a sweep\n"
    "  writes one sub-directory per member, a calibration one per trial.\n"
    "  OUT/checkpoint.h5 (output.checkpoint_every, and at every stop) is what\n"
    "  'hempdem run --resume OUT' continues from.\n"
    "\n";

/* A command's options: its summary, -h/--help and the footer (help.h). */
static void
setup_command_help(GOptionContext *ctx, const char *summary, GOptionEntry *entries, gboolean *help)
{
  g_option_context_set_summary(ctx, summary);
  g_option_context_set_description(ctx, hdem_help_footer);
  hdem_option_help_add(ctx, help);
  g_option_context_add_main_entries(ctx, entries, NULL);
}

static int
parse_run_options(int *argc, char ***argv, const char *command, HdemRunOptions *opt,
                  char **plugin_path_out, char **out_out, char ***sets_out)
{
  gboolean quiet = FALSE, verbose = FALSE, help = FALSE;
  int threads = G_MININT; /* not given */
  gint64 stop_at = 0;
  char *resume = NULL; /* --resume DIR, owned by opt->resume_dir */
  gboolean is_run = strcmp(command, "run") == 0;
  GOptionEntry run_entries[] = {
      {"resume", 0, 0, G_OPTION_ARG_FILENAME, &resume,
       "continue the stopped run in DIR from DIR/checkpoint.h5 (no CONFIG.yaml); --set "
       "solver.duration=... continues a completed one to a new end",
       "DIR"},
      {"stop-at-step", 0, 0, G_OPTION_ARG_INT64, &stop_at,
       "stop after step N as on Ctrl-C: checkpoint, summary.json \"stopped\", exit 130", "N"},
      {"overwrite", 0, 0, G_OPTION_ARG_NONE, &opt->overwrite,
       "run into a directory that holds a stopped run, replacing it (else refused)", NULL},
      {NULL}};
  GOptionEntry entries[] = {
      {"set", 0, 0, G_OPTION_ARG_STRING_ARRAY, sets_out,
       "override a config value by its dotted path; VALUE is YAML (repeatable)", "PATH=VALUE"},
      {"out", 0, 0, G_OPTION_ARG_FILENAME, out_out, "output directory (overrides output.dir)",
       "DIR"},
      {"plugin-path", 0, 0, G_OPTION_ARG_STRING, plugin_path_out,
       "extra plugin directories (colon-separated)", "DIRS"},
      {"threads", 't', 0, G_OPTION_ARG_INT, &threads,
       "threads (default: $HEMPDEM_THREADS, else all cores); results do not depend on it", "N"},
      {"jobs", 'j', 0, G_OPTION_ARG_INT, &opt->jobs,
       "sweep members run at once as separate processes (default: as many as cores)", "N"},
      {"quiet", 'q', 0, G_OPTION_ARG_NONE, &quiet,
       "no progress or status messages (warnings and errors are printed all the same)", NULL},
      {"verbose", 'v', 0, G_OPTION_ARG_NONE, &verbose,
       "also the plugins' information messages (host->log at HDEM_LOG_INFO)", NULL},
      {NULL}};
  GOptionContext *ctx = g_option_context_new(is_run ? "CONFIG.yaml | --resume DIR" : "CONFIG.yaml");
  setup_command_help(
      ctx,
      strcmp(command, "run") == 0
          ? "Run an experiment: one simulation, or one per member of its sweep: (in\n"
            "parallel processes), or the trials of its calibrate: search. Writes\n"
            "summary.json and results.h5 into the output directory."
          : "Validate an experiment without running it: the file, every --set, every sweep\n"
            "member, the plugins and their parameters, and the machine's scene (walls,\n"
            "balls) and first time step. Problems are reported as FILE:LINE:COL: error: ...",
      entries, &help);
  if (is_run) g_option_context_add_main_entries(ctx, run_entries, NULL);
  GError *e = NULL;
  gboolean ok = g_option_context_parse(ctx, argc, argv, &e);
  if (ok && help) {
    hdem_option_help_print(ctx);
    g_option_context_free(ctx);
    return -1; /* done: exit 0 */
  }
  g_option_context_free(ctx);
  if (!ok) {
    g_printerr("hempdem %s: %s (see hempdem %s --help)\n", command, e->message, command);
    g_error_free(e);
    return HDEM_EXIT_INPUT;
  }
  opt->resume_dir = resume;
  if (opt->resume_dir && *argc != 1) {
    g_printerr("hempdem run: --resume DIR takes no experiment file: the experiment is the one "
               "stored in DIR/checkpoint.h5 (--set may change its length and output "
               "intervals; see hempdem run --help)\n");
    return HDEM_EXIT_INPUT;
  }
  if (stop_at < 0) {
    g_printerr("hempdem run: --stop-at-step must be >= 1\n");
    return HDEM_EXIT_INPUT;
  }
  opt->stop_at_step = stop_at;
  if (*argc != 2 && !opt->resume_dir) {
    g_printerr("hempdem %s: give exactly one experiment file (see hempdem %s --help)\n", command,
               command);
    return HDEM_EXIT_INPUT;
  }
  opt->config_path = opt->resume_dir ? opt->resume_dir : (*argv)[1];
  opt->sets = *sets_out;
  opt->out_dir = *out_out;
  opt->plugin_path = *plugin_path_out;
  opt->quiet = quiet;
  if (verbose) hdem_host_set_log_level(HDEM_LOG_INFO);
  if (threads != G_MININT && threads < 1) {
    g_printerr("hempdem %s: --threads must be >= 1 (%d given; leave it out for "
               "$HEMPDEM_THREADS, else all cores)\n",
               command, threads);
    return HDEM_EXIT_INPUT;
  }
  if (opt->jobs < 0 || opt->jobs > HDEM_MAX_JOBS) {
    g_printerr("hempdem %s: --jobs must be 1 to %d (members kept running at once)\n", command,
               HDEM_MAX_JOBS);
    return HDEM_EXIT_INPUT;
  }
  if (threads != G_MININT) hdem_set_default_threads(threads);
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
  if (code < 0) code = HDEM_EXIT_OK; /* --help */
  g_free((char *)opt.resume_dir);
  g_free(plugin_path);
  g_free(out);
  g_strfreev(sets);
  return code;
}

static int
cmd_list_or_describe(int argc, char **argv, gboolean describe)
{
  char *plugin_path = NULL;
  gboolean markdown = FALSE, all = FALSE, help = FALSE;
  GOptionEntry list_entries[] = {{"plugin-path", 0, 0, G_OPTION_ARG_STRING, &plugin_path,
                                  "extra plugin directories (colon-separated)", "DIRS"},
                                 {NULL}};
  GOptionEntry describe_entries[] = {
      {"all", 'a', 0, G_OPTION_ARG_NONE, &all,
       "every core section of the experiment file, the quantities and every plugin class found",
       NULL},
      {"markdown", 0, 0, G_OPTION_ARG_NONE, &markdown,
       "print Markdown (--all --markdown is docs/config-reference.md)", NULL},
      list_entries[0],
      {NULL}};
  GOptionContext *ctx = g_option_context_new(describe ? "NAME | --all" : "");
  setup_command_help(ctx,
                     describe ? "Print the parameters of a contact model, bond model or machine "
                                "(hempdem plugins\nlists them): key, type and unit, default, "
                                "range, meaning; with --all the\nconfiguration reference."
                              : "List the plugins found on the search path: the experiment's "
                                "plugins:, --plugin-path,\n$HEMPDEM_PLUGIN_PATH, the build "
                                "tree (when run from it), the install directory.",
                     describe ? describe_entries : list_entries, &help);
  GError *e = NULL;
  gboolean ok = g_option_context_parse(ctx, &argc, &argv, &e);
  if (ok && help) {
    hdem_option_help_print(ctx);
    g_option_context_free(ctx);
    g_free(plugin_path);
    return HDEM_EXIT_OK;
  }
  g_option_context_free(ctx);
  if (!ok) {
    g_printerr("hempdem %s: %s\n", describe ? "describe" : "plugins", e->message);
    g_error_free(e);
    g_free(plugin_path);
    return HDEM_EXIT_INPUT;
  }
  if (describe && argc != (all ? 1 : 2)) {
    g_printerr(all ? "hempdem describe: --all takes no NAME\n"
                   : "hempdem describe: give one class name (hempdem plugins lists them) or "
                     "--all\n");
    g_free(plugin_path);
    return HDEM_EXIT_INPUT;
  }
  HdemRegistry *reg = hdem_registry_for(NULL, ".", plugin_path, NULL);
  int code = !describe ? hdem_list_plugins(reg)
             : all     ? hdem_describe_all(reg, markdown)
                       : hdem_describe(reg, argv[1], markdown);
  hdem_registry_free(reg);
  g_free(plugin_path);
  return code;
}

int
main(int argc, char **argv)
{
  hdem_crash_install(); /* a crash names the plugin and hook that ran (crash.h) */
  if (argc < 2) {
    fputs("Usage: hempdem COMMAND [OPTION]... [ARGUMENT]...\n"
          "Try 'hempdem --help' for more information.\n",
          stderr);
    return HDEM_EXIT_INPUT;
  }
  const char *cmd = argv[1];
  if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
    fputs(usage_text, stdout);
    fputs(hdem_help_footer, stdout);
    return HDEM_EXIT_OK;
  }
  if (strcmp(cmd, "--version") == 0) {
    printf("hempdem %s (plugin ABI %d.%d)\n", HEMPDEM_VERSION, HDEM_ABI_MAJOR, HDEM_ABI_MINOR);
    if (hdem_mpi_built()) printf("built with MPI: sweeps run over the ranks of mpirun\n");
    return HDEM_EXIT_OK;
  }
  /* the subcommand's own argv: argv[0] = "hempdem CMD" */
  char *prog = g_strdup_printf("hempdem %s", cmd);
  argv[1] = prog;
  int code;
  if (strcmp(cmd, "run") == 0) {
    GError *e = NULL;
    if (!hdem_mpi_init(&argc, &argv, &e)) {
      g_printerr("hempdem run: %s\n", e->message);
      g_error_free(e);
      g_free(prog);
      return HDEM_EXIT_INPUT;
    }
    /* ranks sharing a node share its cores, unless HEMPDEM_THREADS or --threads says */
    if (hdem_mpi_local_size() > 1 && !g_getenv("HEMPDEM_THREADS"))
      hdem_set_default_threads(MAX(1, hdem_threads_available() / hdem_mpi_local_size()));
    code = cmd_run_or_check(argc - 1, argv + 1, TRUE);
    hdem_mpi_finalize();
  } else if (strcmp(cmd, "check") == 0)
    code = cmd_run_or_check(argc - 1, argv + 1, FALSE);
  else if (strcmp(cmd, "plugins") == 0)
    code = cmd_list_or_describe(argc - 1, argv + 1, FALSE);
  else if (strcmp(cmd, "describe") == 0)
    code = cmd_list_or_describe(argc - 1, argv + 1, TRUE);
  else if (strcmp(cmd, "plot") == 0)
    code = hdem_cmd_plot(argc - 1, argv + 1);
  else if (strcmp(cmd, "render") == 0)
    code = hdem_cmd_render(argc - 1, argv + 1);
  else {
    g_printerr("hempdem: unknown command '%s' (commands: run, check, plugins, describe, plot, "
               "render; see "
               "hempdem --help)\n",
               cmd);
    code = HDEM_EXIT_INPUT;
  }
  g_free(prog);
  return code;
}
