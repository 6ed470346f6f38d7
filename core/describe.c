/* describe.c — what the plugins offer, for people. */
#include "describe.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "materials.h"
#include "params.h"
#include "run.h"

int
hdem_list_plugins(const HdemRegistry *reg)
{
  const GPtrArray *plugins = hdem_registry_plugins(reg);
  const GPtrArray *classes = hdem_registry_classes(reg);
  printf("%-22s %-15s %-9s %-5s %s\n", "NAME", "KIND", "VERSION", "ABI", "PATH");
  guint refused = 0;
  for (guint p = 0; p < plugins->len; p++) {
    const HdemPlugin *pl = g_ptr_array_index(plugins, p);
    if (pl->refused) {
      refused++;
      continue;
    }
    for (guint c = 0; c < classes->len; c++) {
      const HdemClass *cls = g_ptr_array_index(classes, c);
      if (cls->plugin != pl) continue;
      char abi[16];
      g_snprintf(abi, sizeof abi, "%u.%u", pl->abi_major, pl->abi_minor);
      printf("%-22s %-15s %-9s %-5s %s\n", cls->name,
             cls->kind == HDEM_CLASS_MACHINE         ? "machine"
             : (cls->model->flags & HDEM_MODEL_BOND) ? "bond model"
                                                     : "contact model",
             pl->version, abi, pl->path);
    }
  }
  if (refused) {
    printf("\nnot loaded:\n");
    for (guint p = 0; p < plugins->len; p++) {
      const HdemPlugin *pl = g_ptr_array_index(plugins, p);
      if (pl->refused) printf("  %s\n", pl->refused);
    }
  }
  return HDEM_EXIT_OK;
}

static char *
range_text(const HdemParam *p)
{
  if (!(p->min < p->max)) return g_strdup("");
  const char *lo = (p->flags & HDEM_PARAM_MIN_EXCLUSIVE) || isinf(p->min) ? "(" : "[";
  const char *hi = (p->flags & HDEM_PARAM_MAX_EXCLUSIVE) || isinf(p->max) ? ")" : "]";
  char a[32], b[32];
  if (isinf(p->min))
    g_strlcpy(a, "-inf", sizeof a);
  else
    g_snprintf(a, sizeof a, "%g", p->min);
  if (isinf(p->max))
    g_strlcpy(b, "inf", sizeof b);
  else
    g_snprintf(b, sizeof b, "%g", p->max);
  return g_strdup_printf("%s%s, %s%s", lo, a, b, hi);
}

static void
print_table(const char *title, const HdemParam *table, gboolean markdown)
{
  if (!table || !table->name) return;
  if (markdown) {
    printf("\n%s\n\n| key | type | default | range | meaning |\n|---|---|---|---|---|\n", title);
  } else {
    printf("\n%s:\n", title);
  }
  for (const HdemParam *p = table; p->name; p++) {
    char *type = hdem_param_describe_type(p);
    char *range = range_text(p);
    const char *def = !p->def                              ? "required"
                      : strcmp(p->def, HDEM_OPTIONAL) == 0 ? "optional"
                                                           : p->def;
    if (markdown)
      printf("| `%s` | %s | %s | %s | %s |\n", p->name, type, def, range, p->doc ? p->doc : "");
    else
      printf("  %-22s %-26s %-14s %-16s %s\n", p->name, type, def, range, p->doc ? p->doc : "");
    g_free(type);
    g_free(range);
  }
}

int
hdem_describe(const HdemRegistry *reg, const char *name, gboolean markdown)
{
  const HdemClass *cls = NULL;
  const GPtrArray *classes = hdem_registry_classes(reg);
  for (guint c = 0; c < classes->len; c++) {
    const HdemClass *k = g_ptr_array_index(classes, c);
    if (strcmp(k->name, name) == 0) cls = k;
  }
  if (!cls) {
    GError *e = NULL;
    hdem_registry_find(reg, HDEM_CLASS_CONTACT_MODEL, name, &e);
    g_printerr("hempdem describe: %s\n", e ? e->message : "not found");
    g_clear_error(&e);
    return HDEM_EXIT_INPUT;
  }
  gboolean machine = cls->kind == HDEM_CLASS_MACHINE;
  const char *desc = machine ? cls->machine->description : cls->model->description;
  const char *kind = machine                                 ? "machine"
                     : (cls->model->flags & HDEM_MODEL_BOND) ? "bond model"
                                                             : "contact model";
  if (markdown)
    printf("## `%s` (%s)\n\n%s\n\nPlugin `%s` %s.\n", cls->name, kind, desc ? desc : "",
           cls->plugin->name, cls->plugin->version);
  else
    printf("%s (%s, plugin %s %s, %s)\n  %s\n", cls->name, kind, cls->plugin->name,
           cls->plugin->version, cls->plugin->path, desc ? desc : "");
  print_table(machine ? "machine.params" : "params",
              machine ? cls->machine->params : cls->model->params, markdown);
  if (!machine) {
    print_table("material keys it adds", cls->model->material_keys, markdown);
    const HdemContactModelClass *mc = cls->model;
    if (mc->n_history) {
      printf(markdown ? "\nPer-contact history: " : "\nper-contact history: ");
      for (guint f = 0; f < mc->n_history; f++)
        printf("%s%s (%s)", f ? ", " : "", mc->history[f].name, mc->history[f].unit);
      printf("\n");
    }
  }
  return HDEM_EXIT_OK;
}
