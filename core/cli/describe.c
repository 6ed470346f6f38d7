/* describe.c — what the plugins offer, for people. */
#include "cli/describe.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "config/materials.h"
#include "config/params.h"
#include "config/schema.h"
#include "engine/sim.h"
#include "run/host.h"
#include "run/run.h"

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
  const GPtrArray *searched = hdem_registry_searched(reg);
  printf("\nsearched, in order (--plugin-path and $HEMPDEM_PLUGIN_PATH add directories):\n");
  for (guint k = 0; k < searched->len; k++)
    printf("  %s\n", (const char *)g_ptr_array_index(searched, k));
  if (refused) {
    printf("\nnot loaded:\n");
    for (guint p = 0; p < plugins->len; p++) {
      const HdemPlugin *pl = g_ptr_array_index(plugins, p);
      if (pl->refused) printf("  %s\n", pl->refused);
    }
  }
  return HDEM_EXIT_OK;
}

/* The shortest %g text that reads back as v (2^53 -> 9007199254740992). */
static void
shortest(char *buf, gsize size, double v)
{
  for (int prec = 6; prec <= 17; prec++) {
    g_snprintf(buf, size, "%.*g", prec, v);
    if (g_ascii_strtod(buf, NULL) == v) return;
  }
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
    shortest(a, sizeof a, p->min);
  if (isinf(p->max))
    g_strlcpy(b, "inf", sizeof b);
  else
    shortest(b, sizeof b, p->max);
  return g_strdup_printf("%s%s, %s%s", lo, a, b, hi);
}

/* Text for a Markdown table cell: `|` escaped everywhere; `<`, `>` and `*`
 * escaped outside code spans. */
static char *
md_cell(const char *text)
{
  GString *out = g_string_new(NULL);
  gboolean code = FALSE;
  for (const char *c = text ? text : ""; *c; c++) {
    if (*c == '`') code = !code;
    if (*c == '|')
      g_string_append(out, "\\|");
    else if (!code && *c == '<')
      g_string_append(out, "&lt;");
    else if (!code && *c == '>')
      g_string_append(out, "&gt;");
    else if (!code && *c == '*')
      g_string_append(out, "\\*");
    else
      g_string_append_c(out, *c);
  }
  return g_string_free(out, FALSE);
}

static void
print_row(const HdemParam *p, gboolean markdown)
{
  char *type = p->type == HDEM_PARAM_NODE ? g_strdup("YAML value") : hdem_param_describe_type(p);
  char *range = range_text(p);
  const char *def = !p->def ? "required" : strcmp(p->def, HDEM_OPTIONAL) == 0 ? "optional" : p->def;
  if (markdown) {
    char *t = md_cell(type), *d = md_cell(p->doc);
    gboolean literal = p->def && strcmp(p->def, HDEM_OPTIONAL) != 0;
    char *dv = literal ? g_strdup_printf("`%s`", def) : g_strdup(def);
    char *dc = md_cell(dv);
    printf("| `%s` | %s | %s | %s | %s |\n", p->name, t, dc, range, d);
    g_free(t);
    g_free(d);
    g_free(dv);
    g_free(dc);
  } else {
    printf("  %-22s %-26s %-14s %-16s %s\n", p->name, type, def, range, p->doc ? p->doc : "");
  }
  g_free(type);
  g_free(range);
}

static void
print_rows(const HdemParam *table, gsize skip, gboolean markdown)
{
  for (const HdemParam *p = table + skip; p->name; p++) print_row(p, markdown);
}

static void
print_header(const char *title, gboolean markdown)
{
  if (markdown) {
    if (title) printf("\n%s\n", title);
    printf("\n| key | type | default | range | meaning |\n|---|---|---|---|---|\n");
  } else {
    printf("\n%s:\n", title ? title : "keys");
  }
}

static void
print_table(const char *title, const HdemParam *table, gboolean markdown)
{
  if (!table || !table->name) return;
  print_header(title, markdown);
  print_rows(table, 0, markdown);
}

static const char *
class_kind(const HdemClass *cls)
{
  return cls->kind == HDEM_CLASS_MACHINE         ? "machine"
         : (cls->model->flags & HDEM_MODEL_BOND) ? "bond model"
                                                 : "contact model";
}

/* ---------------- nested keys of machine parameters ---------------- */

static const HdemSchemaSection *section_list(gsize k);
static gsize n_section_lists(void);

/* A section's path without its variant and indices ("walls[i].motion" for
 * "walls[i].motion", "walls" for "walls[i] (type: cone)"): `full` keeps the
 * dotted rest, else only the first part. */
static char *
section_base(const char *path, gboolean full)
{
  char *b = g_strdup(path);
  char *paren = strstr(b, " (");
  if (paren) *paren = '\0';
  for (char *o; (o = strchr(b, '[')) != NULL;) {
    char *e = strchr(o, ']');
    if (!e) break;
    memmove(o, e + 1, strlen(e + 1) + 1);
  }
  if (!full) {
    char *dot = strchr(b, '.');
    if (dot) *dot = '\0';
  }
  return b;
}

/* Calls `fn` for each schema section whose keys sit inside the machine
 * parameter `p` (a YAML value): the sections named after the key itself
 * (walls: walls[i] (type: plane), ..., walls[i].motion) with `key` = the
 * parameter's name, and those named after a key its doc lists in braces
 * (generate: {region, ..., size} -> region (type: box), ..., size (...)) with
 * `key` = "generate[i].region". Returns how many. */
typedef void (*NestedFn)(const char *key, const HdemSchemaSection *sec,
                         const HdemSchemaSection *first, gpointer data);

static guint
nested_sections(const HdemParam *p, NestedFn fn, gpointer data)
{
  guint n = 0;
  if (p->type != HDEM_PARAM_NODE) return 0;
  gboolean list = p->doc && g_str_has_prefix(p->doc, "list");
  for (gsize k = 0; k < n_section_lists(); k++) {
    const HdemSchemaSection *first = section_list(k);
    for (const HdemSchemaSection *sec = first; sec && sec->path; sec++) {
      g_autofree char *head = section_base(sec->path, FALSE);
      if (strcmp(head, p->name) != 0) continue;
      fn(p->name, sec, first, data);
      n++;
    }
  }
  const char *open = p->doc ? strchr(p->doc, '{') : NULL;
  const char *close = open ? strchr(open, '}') : NULL;
  if (!close) return n;
  g_autofree char *inner = g_strndup(open + 1, (gsize)(close - open - 1));
  g_auto(GStrv) words = g_strsplit_set(inner, ",|: ", -1);
  for (char **w = words; *w; w++) {
    if (strlen(*w) < 2 || strcmp(*w, p->name) == 0) continue;
    gboolean again = FALSE; /* "count | mass" and "count" once */
    for (char **v = words; v < w && !again; v++) again = strcmp(*v, *w) == 0;
    if (again) continue;
    g_autofree char *key = g_strdup_printf("%s%s.%s", p->name, list ? "[i]" : "", *w);
    for (gsize k = 0; k < n_section_lists(); k++) {
      const HdemSchemaSection *first = section_list(k);
      for (const HdemSchemaSection *sec = first; sec && sec->path; sec++) {
        g_autofree char *base = section_base(sec->path, TRUE);
        if (strcmp(base, *w) != 0) continue;
        fn(key, sec, first, data);
        n++;
      }
    }
  }
  return n;
}

/* The text list "walls  walls[i] (type: plane), ..." of a machine's nested
 * keys, a row per key, wrapped under the key's column. */
typedef struct {
  const char *machine; /* the class name, for the heading */
  GString *line;       /* the row being built */
  char *key;           /* its key (owned), NULL before the first */
  gboolean printed;    /* the heading is out */
} NestedRows;

static void
nested_heading(NestedRows *r)
{
  if (r->printed) return;
  printf("\nkeys inside them (hempdem describe %s.KEY prints the sections):\n", r->machine);
  r->printed = TRUE;
}

static void
nested_flush(NestedRows *r)
{
  if (r->key) printf("%s\n", r->line->str);
  g_string_truncate(r->line, 0);
  g_clear_pointer(&r->key, g_free);
}

static void
nested_row(const char *key, const HdemSchemaSection *sec, const HdemSchemaSection *first,
           gpointer data)
{
  (void)first;
  NestedRows *r = data;
  nested_heading(r);
  if (!r->key || strcmp(r->key, key) != 0) {
    nested_flush(r);
    g_string_printf(r->line, "  %-22s %s", key, sec->path);
    r->key = g_strdup(key);
    return;
  }
  const char *last_nl = strrchr(r->line->str, '\n');
  gsize width = r->line->len - (last_nl ? (gsize)(last_nl + 1 - r->line->str) : 0);
  if (width + strlen(sec->path) + 2 > 100)
    g_string_append_printf(r->line, ",\n  %-22s %s", "", sec->path);
  else
    g_string_append_printf(r->line, ", %s", sec->path);
}

/* After a machine's table (text): the sections describing the keys inside
 * its YAML-valued parameters, and which maps have none (their keys are the
 * ones their doc lists). */
static void
print_nested(const HdemClass *cls)
{
  NestedRows r = {cls->name, g_string_new(NULL), NULL, FALSE};
  GString *none = g_string_new(NULL);
  for (const HdemParam *p = cls->machine->params; p && p->name; p++) {
    if (p->type != HDEM_PARAM_NODE) continue;
    guint n = nested_sections(p, nested_row, &r);
    nested_flush(&r);
    if (n == 0 && p->doc && strchr(p->doc, '{'))
      g_string_append_printf(none, "%s%s", none->len ? ", " : "", p->name);
  }
  if (none->len) {
    nested_heading(&r);
    printf("  %s: no section of their own (their keys are the ones listed above)\n", none->str);
  }
  g_string_free(none, TRUE);
  g_string_free(r.line, TRUE);
}

/* One class; `heading` is the Markdown heading prefix ("##", "###"). */
static void
describe_class(const HdemClass *cls, gboolean markdown, const char *heading)
{
  gboolean machine = cls->kind == HDEM_CLASS_MACHINE;
  const char *desc = machine ? cls->machine->description : cls->model->description;
  const char *kind = class_kind(cls);
  if (markdown)
    printf("%s `%s` (%s)\n\n%s\n\nPlugin `%s` %s.\n", heading, cls->name, kind, desc ? desc : "",
           cls->plugin->name, cls->plugin->version);
  else
    printf("%s (%s, plugin %s %s, %s)\n  %s\n", cls->name, kind, cls->plugin->name,
           cls->plugin->version, cls->plugin->path, desc ? desc : "");
  gboolean bond = !machine && (cls->model->flags & HDEM_MODEL_BOND);
  const char *params_title = machine ? (markdown ? "`machine.params`:" : "machine.params")
                             : bond  ? (markdown ? "`bonds.NAME.params`:" : "params")
                                     : (markdown ? "`contacts[i].params`:" : "params");
  print_table(params_title, machine ? cls->machine->params : cls->model->params, markdown);
  if (machine && !markdown) print_nested(cls);
  if (!machine) {
    print_table(markdown ? "Material keys it adds (`materials.NAME`):" : "material keys it adds",
                cls->model->material_keys, markdown);
    const HdemContactModelClass *mc = cls->model;
    if (mc->n_history) {
      printf(markdown ? "\nPer-contact history: " : "\nper-contact history: ");
      for (guint f = 0; f < mc->n_history; f++)
        printf(markdown ? "%s`%s` (%s)" : "%s%s (%s)", f ? ", " : "", mc->history[f].name,
               mc->history[f].unit);
      printf("\n");
    }
  }
}

/* ---------------- the config reference (describe --all) ---------------- */

/* The core sections in the order of the reference; a new schema list (a new
 * file with a parser) goes here (schema.h). */
typedef const HdemSchemaSection *(*SchemaFn)(void);
static const struct {
  const char *title; /* a group heading, or NULL to continue the previous group */
  SchemaFn fn;
  gboolean nested; /* sections of maps inside machine parameters (walls, region, size) */
} schemas[] = {
    {"Experiment file", hdem_experiment_schema, FALSE},
    {NULL, hdem_outlets_schema, FALSE},
    {NULL, hdem_factories_schema, FALSE},
    {NULL, hdem_histories_schema, FALSE},
    {NULL, hdem_reductions_schema, FALSE},
    {NULL, hdem_calibration_schema, FALSE},
    {"Shapes inside machine parameters", hdem_walls_schema, TRUE},
    {NULL, hdem_region_schema, TRUE},
    {NULL, hdem_size_schema, TRUE},
};

/* List k of those inside machine parameters, or NULL. */
static const HdemSchemaSection *
section_list(gsize k)
{
  return schemas[k].nested ? schemas[k].fn() : NULL;
}

static gsize
n_section_lists(void)
{
  return G_N_ELEMENTS(schemas);
}

/* How many leading rows `table` shares with `first` (same key, same meaning). */
static gsize
common_rows(const HdemParam *table, const HdemParam *first)
{
  gsize k = 0;
  while (table && first && table[k].name && first[k].name &&
         strcmp(table[k].name, first[k].name) == 0 && g_strcmp0(table[k].doc, first[k].doc) == 0)
    k++;
  return k;
}

#define TOP_LEVEL "(top level)"

/* One section; `first` is the first section of its list: rows they share
 * are named, not repeated. The top level also gets the top-level rows of
 * every other list (keys read before the top-level table, as calibrate:). */
static void
print_section(const HdemSchemaSection *s, const HdemSchemaSection *first, gboolean markdown)
{
  gsize skip = s != first ? common_rows(s->table, first->table) : 0;
  if (skip < 2) skip = 0;
  printf(markdown ? "\n### `%s`\n" : "\n%s\n", s->path);
  if (s->doc) printf(markdown ? "\n%s\n" : "  %s\n", s->doc);
  if (!s->table || !s->table->name) return;
  if (skip) {
    printf(markdown ? "\nThe keys " : "  the keys ");
    for (gsize k = 0; k < skip; k++)
      printf(markdown ? "%s`%s`" : "%s%s",
             k == 0         ? ""
             : k + 1 < skip ? ", "
                            : " and ",
             s->table[k].name);
    printf(markdown ? " of `%s`, and:\n" : " of %s, and:\n", first->path);
  }
  print_header(markdown ? NULL : "keys", markdown);
  print_rows(s->table, skip, markdown);
  if (strcmp(s->path, TOP_LEVEL) != 0) return;
  for (gsize k = 0; k < G_N_ELEMENTS(schemas); k++)
    for (const HdemSchemaSection *t = schemas[k].fn(); t->path; t++)
      if (t != s && strcmp(t->path, TOP_LEVEL) == 0) print_rows(t->table, 0, markdown);
}

static gint
quantity_cmp(gconstpointer a, gconstpointer b)
{
  const HdemQuantity *qa = *(HdemQuantity *const *)a, *qb = *(HdemQuantity *const *)b;
  return strcmp(qa->name, qb->name);
}

/* The host's quantities, from a simulation that has nothing in it. */
static void
print_quantities(const HdemRegistry *reg, gboolean markdown)
{
  HdemSim *sim = hdem_sim_new(NULL, "", reg, hdem_host());
  hdem_quantities_register_builtin(sim);
  hdem_outflow_publish(sim);
  GPtrArray *qs = g_ptr_array_new();
  for (guint k = 0; k < sim->measures.quantities->len; k++)
    g_ptr_array_add(qs, g_ptr_array_index(sim->measures.quantities, k));
  g_ptr_array_sort(qs, quantity_cmp);
  if (markdown)
    printf("\n## Quantities\n\nWhat `histories[i].quantity` may name. The host publishes these "
           "in every run; with outlets also `outflow.<outlet>.mass` (kg), "
           "`outflow.<outlet>.count` (1) and `outflow.<outlet>.class.<label>.mass` (kg), "
           "recorded by themselves. Machines publish their own when they build the scene "
           "(recorded by themselves, see [machines.md](machines.md)); `hempdem check` lists "
           "the known ones when a name is wrong. A vector without `component:` gives "
           "`<name>.x`, `.y`, `.z`.\n\n"
           "| quantity | unit | components | needs |\n|---|---|---|---|\n");
  else
    printf("\nquantities (histories[i].quantity):\n");
  for (guint k = 0; k < qs->len; k++) {
    const HdemQuantity *q = g_ptr_array_index(qs, k);
    const char *needs = (q->flags & HDEM_QUANTITY_BY_BALL)   ? "id"
                        : (q->flags & HDEM_QUANTITY_BY_WALL) ? "wall"
                                                             : "";
    if (markdown)
      printf("| `%s` | %s | %d | %s%s%s |\n", q->name, q->unit, q->dims, *needs ? "`" : "", needs,
             *needs ? "`" : "");
    else
      printf("  %-28s %-6s %d %s\n", q->name, q->unit, q->dims, needs);
  }
  g_ptr_array_free(qs, TRUE);
  hdem_sim_free(sim);
}

static gint
class_cmp(gconstpointer a, gconstpointer b)
{
  const HdemClass *ca = *(HdemClass *const *)a, *cb = *(HdemClass *const *)b;
  return strcmp(ca->name, cb->name);
}

/* The classes of one kind ("contact model", "bond model", "machine"), by name. */
static void
print_classes(const HdemRegistry *reg, const char *kind, const char *title, gboolean markdown)
{
  const GPtrArray *classes = hdem_registry_classes(reg);
  GPtrArray *list = g_ptr_array_new();
  for (guint c = 0; c < classes->len; c++) {
    const HdemClass *cls = g_ptr_array_index(classes, c);
    if (strcmp(class_kind(cls), kind) == 0) g_ptr_array_add(list, (gpointer)cls);
  }
  g_ptr_array_sort(list, class_cmp);
  printf(markdown ? "\n## %s\n" : "\n%s\n", title);
  for (guint c = 0; c < list->len; c++) {
    printf("\n");
    describe_class(g_ptr_array_index(list, c), markdown, "###");
  }
  g_ptr_array_free(list, TRUE);
}

/* Whether the schema section at `path` is what `name` names: its path
 * ("solver.damping", "walls[i] (type: cylinder)"), that without the
 * indices and the type ("walls"), its last part ("damping", "motion") or
 * its type ("cylinder"). */
static gboolean
section_named(const char *path, const char *name)
{
  g_autofree char *stem = g_strdup(path);
  char *paren = strstr(stem, " (");
  if (paren) *paren = '\0';
  g_autofree char *bare = g_strdup(stem); /* without "[i]" / "[j]" */
  for (char *b; (b = strchr(bare, '[')) != NULL;) {
    char *e = strchr(b, ']');
    if (!e) break;
    memmove(b, e + 1, strlen(e + 1) + 1);
  }
  char *placeholder = strstr(bare, ".NAME"); /* "bonds.NAME" answers to "bonds" */
  if (placeholder && (placeholder[5] == '\0' || placeholder[5] == '.')) *placeholder = '\0';
  const char *last = strrchr(bare, '.') ? strrchr(bare, '.') + 1 : bare;
  g_autofree char *type = g_strdup_printf("type: %s", name);
  g_autofree char *shape = g_strdup_printf("shape: %s", name);
  const char *t = strstr(path, type);
  return strcmp(path, name) == 0 || strcmp(stem, name) == 0 || strcmp(bare, name) == 0 ||
         strcmp(last, name) == 0 || (t && (t[strlen(type)] == ')' || t[strlen(type)] == ',')) ||
         strstr(path, shape);
}

/* For `hempdem describe scene.generate`: each nested key's sections in full,
 * under the key. */
typedef struct {
  gboolean markdown;
  char *key; /* the key whose sections are being printed (owned) */
} NestedFull;

static void
nested_full(const char *key, const HdemSchemaSection *sec, const HdemSchemaSection *first,
            gpointer data)
{
  NestedFull *f = data;
  if (!f->key || strcmp(f->key, key) != 0) {
    printf(f->markdown ? "\n## `%s`\n" : "\n%s:\n", key);
    g_free(f->key);
    f->key = g_strdup(key);
  }
  print_section(sec, first, f->markdown);
}

/* A machine parameter: "CLASS.KEY" ("scene.walls"), "machine.params.KEY" or
 * "KEY" (every machine that has it): its row, then the sections of the keys
 * inside it. FALSE when no machine has it. */
static gboolean
describe_machine_key(const HdemRegistry *reg, const char *name, gboolean markdown)
{
  const GPtrArray *classes = hdem_registry_classes(reg);
  const char *dot = strchr(name, '.');
  const char *key = g_str_has_prefix(name, "machine.params.") ? name + strlen("machine.params.")
                    : dot                                     ? dot + 1
                                                              : name;
  gboolean any_class = key == name || g_str_has_prefix(name, "machine.params.");
  gboolean found = FALSE;
  for (guint c = 0; c < classes->len; c++) {
    const HdemClass *cls = g_ptr_array_index(classes, c);
    if (cls->kind != HDEM_CLASS_MACHINE) continue;
    if (!any_class && (strlen(cls->name) != (gsize)(dot - name) ||
                       strncmp(cls->name, name, (gsize)(dot - name)) != 0))
      continue;
    for (const HdemParam *p = cls->machine->params; p && p->name; p++) {
      if (strcmp(p->name, key) != 0) continue;
      g_autofree char *title = g_strdup_printf(
          markdown ? "`machine.params` of `%s`:" : "machine.params of %s", cls->name);
      print_header(title, markdown);
      print_row(p, markdown);
      NestedFull f = {markdown, NULL};
      if (nested_sections(p, nested_full, &f) == 0 && p->doc && strchr(p->doc, '{'))
        printf(markdown ? "\nNo section of its own: its keys are the ones listed above.\n"
                        : "  no section of its own: its keys are the ones listed above\n");
      g_free(f.key);
      found = TRUE;
    }
  }
  return found;
}

/* Adds `word` to `words` unless it is there. */
static void
add_word(GPtrArray *words, const char *word)
{
  for (guint k = 0; k < words->len; k++)
    if (strcmp(g_ptr_array_index(words, k), word) == 0) return;
  g_ptr_array_add(words, g_strdup(word));
}

int
hdem_describe(const HdemRegistry *reg, const char *name, gboolean markdown)
{
  const GPtrArray *classes = hdem_registry_classes(reg);
  for (guint c = 0; c < classes->len; c++) {
    const HdemClass *k = g_ptr_array_index(classes, c);
    if (strcmp(k->name, name) == 0) {
      describe_class(k, markdown, "##");
      return HDEM_EXIT_OK;
    }
  }
  /* a section of the experiment file: "solver", "walls", "cylinder", "motion" */
  gboolean found = FALSE;
  GPtrArray *words = g_ptr_array_new_with_free_func(g_free);
  for (guint c = 0; c < classes->len; c++) {
    const HdemClass *cls = g_ptr_array_index(classes, c);
    add_word(words, cls->name);
    for (const HdemParam *p = cls->kind == HDEM_CLASS_MACHINE ? cls->machine->params : NULL;
         p && p->name; p++) {
      g_autofree char *dotted = g_strdup_printf("%s.%s", cls->name, p->name);
      add_word(words, p->name);
      add_word(words, dotted);
    }
  }
  for (gsize k = 0; k < G_N_ELEMENTS(schemas); k++) {
    const HdemSchemaSection *first = schemas[k].fn();
    for (const HdemSchemaSection *sec = first; sec->path; sec++) {
      if (section_named(sec->path, name)) {
        print_section(sec, first, markdown);
        found = TRUE;
      }
      g_auto(GStrv) parts = g_strsplit_set(sec->path, ".[]() :,", -1);
      for (char **w = parts; *w; w++)
        if (strlen(*w) > 2 && strcmp(*w, "type") != 0 && strcmp(*w, "shape") != 0 &&
            strcmp(*w, "NAME") != 0)
          add_word(words, *w);
    }
  }
  /* a machine's parameter: "scene.walls", "generate", "machine.params.import" */
  if (!found) found = describe_machine_key(reg, name, markdown);
  if (!found) { /* up to three suggestions, closest first */
    GString *hint = g_string_new(NULL);
    for (int n = 0; n < 3; n++) {
      const char *best = hdem_did_you_mean(name, (const char *const *)words->pdata, words->len);
      if (!best) break;
      g_string_append_printf(hint, "%s'%s'", n == 0 ? ": did you mean " : " or ", best);
      for (guint k = 0; k < words->len; k++) /* not again */
        if (g_ptr_array_index(words, k) == best) words->pdata[k] = NULL;
      g_free((char *)best);
    }
    if (hint->len) g_string_append_c(hint, '?');
    g_printerr("hempdem describe: '%s' is neither a plugin class, a section of the experiment "
               "file nor a machine parameter%s (hempdem plugins lists the classes, hempdem "
               "describe --all every key)\n",
               name, hint->str);
    g_string_free(hint, TRUE);
  }
  g_ptr_array_free(words, TRUE);
  return found ? HDEM_EXIT_OK : HDEM_EXIT_INPUT;
}

int
hdem_describe_all(const HdemRegistry *reg, gboolean markdown)
{
  if (markdown)
    printf("# hempdem configuration reference\n\n"
           "<!-- Generated by `hempdem describe --all --markdown` from the parameter tables the "
           "parsers use; do not edit. Regenerate: `ninja -C build config-reference`. -->\n\n"
           "Every key of an experiment file (version 1, `hempdem: 1`) and of the plugins built "
           "with hempdem, printed from the tables that validate them. The "
           "[user guide](user-guide.md) explains how they fit together. A quantity may carry a "
           "unit (`2 mm`, `44.3 kPa`, `1000 rpm`); its dimension must match the one shown. "
           "*required* keys must be given; *optional* ones without a default are off when "
           "absent. Ranges: `[` `]` inclusive, `(` `)` exclusive.\n");
  for (gsize k = 0; k < G_N_ELEMENTS(schemas); k++) {
    if (schemas[k].title) printf(markdown ? "\n## %s\n" : "\n%s\n", schemas[k].title);
    const HdemSchemaSection *list = schemas[k].fn(), *first = list;
    if (k > 0 && first->path && strcmp(first->path, TOP_LEVEL) == 0) first++;
    for (const HdemSchemaSection *s = first; s->path; s++)
      if ((k == 0 && s == list) || strcmp(s->path, TOP_LEVEL) != 0)
        print_section(s, first, markdown);
  }
  print_quantities(reg, markdown);
  print_classes(reg, "contact model", "Contact models", markdown);
  print_classes(reg, "bond model", "Bond models", markdown);
  print_classes(reg, "machine", "Machines", markdown);
  return HDEM_EXIT_OK;
}
