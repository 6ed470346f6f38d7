/* help.h — the text every `hempdem ... --help` ends with: exit status, see
 * also, bugs (defined in optionhelp.c, with the rest of --help). A command's --help
 * appends it to its GOptionContext description, e.g.
 *   char *d = g_strconcat("Example:\n  hempdem plot ...\n\n", hdem_help_footer, NULL);
 *   g_option_context_set_description(ctx, d);
 * tests/test_reference.py checks that every command's --help has it. */
#pragma once

extern const char hdem_help_footer[];
