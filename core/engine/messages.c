/* messages.c — a simulation's warnings and errors (messages.h). */
#include "engine/messages.h"

#include "engine/sim.h"

#include <stdarg.h>
#include <string.h>

void
hdem_sim_warn(HdemSim *sim, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  char *msg = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  for (guint i = 0; i < sim->measures.warnings->len; i++)
    if (strcmp(g_ptr_array_index(sim->measures.warnings, i), msg) == 0) {
      g_free(msg);
      return;
    }
  g_ptr_array_add(sim->measures.warnings, msg);
}

GError *
hdem_sim_take_error(HdemSim *sim, const char *what)
{
  GError *e = sim->run.error;
  sim->run.error = NULL;
  if (!e) e = g_error_new(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID, "%s failed", what);
  return e;
}

void
hdem_propagate_prefixed(GError **dest, GError *src, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  char *prefix = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  const char *mark = strstr(src->message, ": error: ");
  gboolean located = FALSE;
  if (mark) { /* FILE:LINE:COL before the mark? */
    const char *p = mark;
    int colons = 0;
    while (p > src->message && colons < 2) {
      p--;
      if (*p == ':')
        colons++;
      else if (!g_ascii_isdigit(*p))
        break;
    }
    located = colons == 2 && *p == ':';
  }
  if (located) {
    gsize head = (gsize)(mark - src->message) + strlen(": error: ");
    char *msg = g_strdup_printf("%.*s%s%s", (int)head, src->message, prefix, src->message + head);
    g_free(src->message);
    src->message = msg;
    g_propagate_error(dest, src);
  } else {
    g_propagate_prefixed_error(dest, src, "%s", prefix);
  }
  g_free(prefix);
}
