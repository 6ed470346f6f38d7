/* optionhelp.c — a command's --help in plain ASCII (see optionhelp.h). */
#include "cli/optionhelp.h"

#include <stdio.h>

#include "cli/help.h"

/* The end of every --help: exit status, see also, bugs (help.h). */
const char hdem_help_footer[] =
    "Exit status:\n"
    "  0  success (run: every simulation completed, a calibration converged;\n"
    "     check: the experiment is valid)\n"
    "  1  the simulation failed (summary.json says why), a sweep member failed, or\n"
    "     a calibration did not converge\n"
    "  2  bad command line, experiment file, plugin or results file; nothing was\n"
    "     run\n"
    "  130  run: stopped by SIGINT (Ctrl-C) or --stop-at-step; checkpoint.h5 and\n"
    "     summary.json (\"stopped\") written, 'hempdem run --resume DIR' continues\n"
    "  143  run: stopped by SIGTERM, as for 130\n"
    "\n"
    "See also: docs/user-guide.md (writing an experiment), docs/config-reference.md\n"
    "(every key, or 'hempdem describe --all'), the hempdem(1) manual page.\n"
    "Report bugs to the hempdem issue tracker.\n";

void
hdem_option_help_add(GOptionContext *ctx, gboolean *help)
{
  GOptionEntry own[] = {
      {"help", 'h', 0, G_OPTION_ARG_NONE, help, "display this help and exit", NULL}, {NULL}};
  g_option_context_set_help_enabled(ctx, FALSE);
  g_option_context_add_main_entries(ctx, own, NULL);
}

GOptionContext *
hdem_option_context_new(const char *arguments, const char *summary, const char *examples,
                        const GOptionEntry *entries, gboolean *help)
{
  GOptionContext *ctx = g_option_context_new(arguments);
  g_option_context_set_summary(ctx, summary);
  char *description = g_strconcat("Examples:\n", examples, "\n", hdem_help_footer, NULL);
  g_option_context_set_description(ctx, description);
  g_free(description);
  hdem_option_help_add(ctx, help);
  g_option_context_add_main_entries(ctx, entries, NULL);
  return ctx;
}

void
hdem_option_help_print(GOptionContext *ctx)
{
  char *text = g_option_context_get_help(ctx, TRUE, NULL);
  char **parts = g_strsplit(text, "\xe2\x80\xa6", -1); /* U+2026 */
  char *ascii = g_strjoinv("...", parts);
  fputs(ascii, stdout);
  g_free(ascii);
  g_strfreev(parts);
  g_free(text);
}
