/* sweep.c — sweep members for analyze() and the sweep summary. */
#include "run/sweep.h"

#include <stdlib.h>
#include <string.h>

#include "config/units.h"
#include "io/summary.h"

static void
result_clear(gpointer data)
{
  HdemResult *r = data;
  g_free(r->name);
  g_free(r->unit);
}

static GArray *
results_new(void)
{
  GArray *a = g_array_new(FALSE, TRUE, sizeof(HdemResult));
  g_array_set_clear_func(a, result_clear);
  return a;
}

static void
entry_free(gpointer data)
{
  HdemSweepEntry *e = data;
  g_free(e->dir);
  g_free(e->status);
  g_free(e->error);
  g_array_free(e->results, TRUE);
  g_free(e);
}

HdemSweep *
hdem_sweep_new(void)
{
  HdemSweep *s = g_new0(HdemSweep, 1);
  s->members = g_ptr_array_new_with_free_func(entry_free);
  s->analysis = results_new();
  return s;
}

void
hdem_sweep_free(HdemSweep *sweep)
{
  if (!sweep) return;
  g_ptr_array_free(sweep->members, TRUE);
  g_array_free(sweep->analysis, TRUE);
  g_free(sweep);
}

void
hdem_sweep_add(HdemSweep *sweep, const HdemSweepMember *member, const char *dir, const char *status,
               const char *error, const HdemSim *sim)
{
  HdemSweepEntry *e = g_new0(HdemSweepEntry, 1);
  e->member = member;
  e->dir = g_strdup(dir);
  e->status = g_strdup(status);
  e->error = g_strdup(error);
  e->rank = -1;
  e->results = results_new();
  for (guint k = 0; sim && k < sim->measures.results->len; k++) {
    const HdemResult *r = &g_array_index(sim->measures.results, HdemResult, k);
    HdemResult c = {g_strdup(r->name), g_strdup(r->unit), r->value};
    g_array_append_val(e->results, c);
  }
  g_ptr_array_add(sweep->members, e);
}

void
hdem_sweep_add_results(HdemSweep *sweep, const HdemSweepMember *member, const char *dir,
                       const char *status, const char *error, const GArray *results)
{
  hdem_sweep_add(sweep, member, dir, status, error, NULL);
  HdemSweepEntry *e = g_ptr_array_index(sweep->members, sweep->members->len - 1);
  for (guint k = 0; k < results->len; k++) {
    const HdemResult *r = &g_array_index(results, HdemResult, k);
    HdemResult c = {g_strdup(r->name), g_strdup(r->unit), r->value};
    g_array_append_val(e->results, c);
  }
}

size_t
hdem_sweep_size(const HdemSweep *sweep)
{
  return sweep->members->len;
}

/* "44.3 kPa" -> 44300; "3" -> 3. */
static gboolean
to_si(const char *text, double *value)
{
  return hdem_quantity_parse_si(text, value, NULL, NULL);
}

int
hdem_sweep_param(const HdemSweep *sweep, size_t member, const char *path, double *value)
{
  if (member >= sweep->members->len) return HDEM_ERROR;
  const HdemSweepEntry *e = g_ptr_array_index(sweep->members, member);
  for (guint k = 0; k < e->member->paths->len; k++) {
    if (strcmp(g_ptr_array_index(e->member->paths, k), path) != 0) continue;
    const HdemNode *v = g_ptr_array_index(e->member->values, k);
    return v->kind == HDEM_NODE_SCALAR && to_si(v->text, value) ? HDEM_OK : HDEM_ERROR;
  }
  return HDEM_ERROR;
}

int
hdem_sweep_result(const HdemSweep *sweep, size_t member, const char *name, double *value)
{
  if (member >= sweep->members->len) return HDEM_ERROR;
  const HdemSweepEntry *e = g_ptr_array_index(sweep->members, member);
  if (strcmp(e->status, "completed") != 0) return HDEM_ERROR;
  for (guint k = 0; k < e->results->len; k++) {
    const HdemResult *r = &g_array_index(e->results, HdemResult, k);
    if (strcmp(r->name, name) == 0) {
      *value = r->value;
      return HDEM_OK;
    }
  }
  return HDEM_ERROR;
}

void
hdem_sweep_analysis(const HdemSweep *sweep, const char *name, const char *unit, double value)
{
  HdemResult r = {g_strdup(name), g_strdup(unit ? unit : "1"), value};
  g_array_append_val(sweep->analysis, r);
}

void
hdem_sweep_write(HdemJson *j, const HdemSweep *sweep, const char *name, const char *machine,
                 const char *status)
{
  hdem_json_begin_object(j);
  hdem_json_key(j, "hempdem");
  hdem_json_string(j, HEMPDEM_VERSION);
  hdem_json_key(j, "name");
  hdem_json_string(j, name);
  hdem_json_key(j, "machine");
  hdem_json_string(j, machine);
  hdem_json_key(j, "status");
  hdem_json_string(j, status);
  hdem_json_key(j, "members");
  hdem_json_begin_array(j);
  for (guint m = 0; m < sweep->members->len; m++) {
    const HdemSweepEntry *e = g_ptr_array_index(sweep->members, m);
    hdem_json_begin_object(j);
    hdem_json_key(j, "dir");
    hdem_json_string(j, e->dir);
    hdem_json_key(j, "status");
    hdem_json_string(j, e->status);
    if (e->rank >= 0) {
      hdem_json_key(j, "rank");
      hdem_json_int(j, e->rank);
    }
    if (e->error) {
      hdem_json_key(j, "error");
      hdem_json_string(j, e->error);
    }
    hdem_json_key(j, "params");
    hdem_json_begin_object(j);
    for (guint k = 0; k < e->member->paths->len; k++) {
      const HdemNode *v = g_ptr_array_index(e->member->values, k);
      hdem_json_key(j, g_ptr_array_index(e->member->paths, k));
      char *text = v->kind == HDEM_NODE_SCALAR ? g_strdup(v->text) : hdem_node_to_yaml(v);
      g_strchomp(text);
      hdem_json_string(j, text);
      g_free(text);
    }
    hdem_json_end_object(j);
    /* the same values in SI: {"value": 44300.0, "unit": "Pa"}; a word or a list
     * (not one quantity) as written, with unit null */
    hdem_json_key(j, "param_values");
    hdem_json_begin_object(j);
    for (guint k = 0; k < e->member->paths->len; k++) {
      const HdemNode *v = g_ptr_array_index(e->member->values, k);
      hdem_json_key(j, g_ptr_array_index(e->member->paths, k));
      hdem_json_begin_object(j);
      double x;
      HdemDim dim;
      const char *key_unit =
          e->member->units && k < e->member->units->len ? e->member->units->pdata[k] : NULL;
      if (v->kind == HDEM_NODE_SCALAR && hdem_quantity_parse_si(v->text, &x, &dim, NULL)) {
        /* the parameter's own unit when its table is known: a bare number is in it;
         * else the written unit's dimension, and none for a bare number (its unit is
         * the key's, which only the machine reads: a list entry inside its params) */
        gboolean bare = TRUE;
        for (int d = 0; d < HDEM_DIM_COUNT; d++) bare = bare && dim.e[d] == 0;
        char *unit = key_unit ? g_strdup(key_unit) : bare ? NULL : hdem_dim_si_unit(&dim);
        hdem_json_key(j, "value");
        hdem_json_number(j, x);
        hdem_json_key(j, "unit");
        if (unit)
          hdem_json_string(j, unit);
        else
          hdem_json_null(j);
        g_free(unit);
      } else {
        char *text = v->kind == HDEM_NODE_SCALAR ? g_strdup(v->text) : hdem_node_to_yaml(v);
        g_strchomp(text);
        hdem_json_key(j, "value");
        hdem_json_string(j, text);
        hdem_json_key(j, "unit");
        hdem_json_null(j);
        g_free(text);
      }
      hdem_json_end_object(j);
    }
    hdem_json_end_object(j);
    hdem_json_key(j, "results");
    hdem_summary_results(j, e->results);
    hdem_json_end_object(j);
  }
  hdem_json_end_array(j);
  hdem_json_key(j, "analysis");
  hdem_summary_results(j, sweep->analysis);
  hdem_json_end_object(j);
}
