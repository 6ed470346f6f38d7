/* optionhelp.h — a command's --help in plain ASCII, for `hempdem plot` and
 * `hempdem render` (the layout of main.c's commands: GLib's option listing
 * with "..." for GLib's ellipsis, which the C locale would print as '?'). */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* Adds -h/--help (setting *help) to `ctx` and turns GLib's own help off. */
void hdem_option_help_add(GOptionContext *ctx, gboolean *help);
/* A command's option context: its arguments, summary, examples (followed by
 * the shared exit-status footer), its entries and -h/--help. */
GOptionContext *hdem_option_context_new(const char *arguments, const char *summary,
                                        const char *examples, const GOptionEntry *entries,
                                        gboolean *help);
/* Prints the help of `ctx` on stdout. */
void hdem_option_help_print(GOptionContext *ctx);

G_END_DECLS
