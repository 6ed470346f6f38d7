/* reduce.c — `results:` entries: one number from a recorded history. */
#include "io/reduce.h"

#include "config/units.h"
#include "engine/messages.h"

#include <math.h>
#include <string.h>

typedef enum { R_MEAN, R_MIN, R_MAX, R_LAST, R_INTEGRAL, R_RMS, R_FIRST_CROSSING } Reduce;

static const char *const reduce_names[] = {
    "mean", "min", "max", "last", "integral", "rms", "first_crossing", NULL};

typedef struct {
  const char *name;          /* the result's name in summary.json */
  const char *history;       /* the series it reduces (/histories/<history>) */
  int reduce;                /* Reduce */
  double from, to;           /* s: the window, NAN = the start / the end of the run */
  const HdemNode *threshold; /* first_crossing: a value in the history's unit */
} Entry;

static const HdemParam entry_table[] = {
    {"name", HDEM_PARAM_STRING, offsetof(Entry, name), NULL, NULL, 0, 0, 0,
     "name of the result in summary.json and /summary"},
    {"history", HDEM_PARAM_STRING, offsetof(Entry, history), NULL, NULL, 0, 0, 0,
     "a recorded series: a `histories:` name (a vector's as <name>.x), or one a machine records"},
    {"reduce", HDEM_PARAM_CHOICE, offsetof(Entry, reduce), NULL, NULL, 0, 0, 0,
     "mean and rms: time averages (trapezoids) over the window; min, max, last: of its "
     "samples; integral: of the history over time; first_crossing: the first time it "
     "reaches `threshold` (interpolated between samples)",
     reduce_names},
    {"from", HDEM_PARAM_DOUBLE, offsetof(Entry, from), "s", HDEM_OPTIONAL, 0, HUGE_VAL, 0,
     "start of the window (default: the start of the run)"},
    {"to", HDEM_PARAM_DOUBLE, offsetof(Entry, to), "s", HDEM_OPTIONAL, 0, HUGE_VAL, 0,
     "end of the window (default: the end of the run)"},
    {"threshold", HDEM_PARAM_NODE, offsetof(Entry, threshold), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "first_crossing: the value to reach, in the history's unit or with a unit (\"10 N\")"},
    {NULL}};

static const HdemHistory *
find_history(const HdemSim *sim, const char *name)
{
  for (guint k = 0; k < sim->measures.histories->len; k++) {
    const HdemHistory *h = g_ptr_array_index(sim->measures.histories, k);
    if (strcmp(h->name, name) == 0) return h;
  }
  return NULL;
}

static gboolean entry_checks(const HdemSim *sim, const HdemNode *item, Entry *e,
                             const HdemHistory **h, double *threshold, GError **error);

/* One entry read and checked; *h its history, *threshold in the history's
 * unit. On failure nothing is left allocated in *e. */
static gboolean
read_entry(const HdemSim *sim, const HdemNode *item, Entry *e, const HdemHistory **h,
           double *threshold, GError **error)
{
  memset(e, 0, sizeof *e);
  if (!hdem_params_read(item, entry_table, e, NULL, error)) return FALSE;
  if (entry_checks(sim, item, e, h, threshold, error)) return TRUE;
  hdem_params_clear(entry_table, e);
  return FALSE;
}

static gboolean
entry_checks(const HdemSim *sim, const HdemNode *item, Entry *e, const HdemHistory **h,
             double *threshold, GError **error)
{
  *h = find_history(sim, e->history);
  if (!*h) {
    const char **names = g_new(const char *, MAX(sim->measures.histories->len, 1));
    GString *known = g_string_new(NULL);
    for (guint k = 0; k < sim->measures.histories->len; k++) {
      names[k] = ((const HdemHistory *)g_ptr_array_index(sim->measures.histories, k))->name;
      g_string_append_printf(known, "%s%s", k ? ", " : "", names[k]);
    }
    const char *close = hdem_did_you_mean(e->history, names, sim->measures.histories->len);
    hdem_node_set_error(error, hdem_node_lookup(item, "history"),
                        "no history named '%s'%s%s%s (recorded: %s; add it under `histories:`)",
                        e->history, close ? ": did you mean '" : "", close ? close : "",
                        close ? "'?" : "", known->len ? known->str : "none");
    g_string_free(known, TRUE);
    g_free(names);
    return FALSE;
  }
  if (!isnan(e->from) && !isnan(e->to) && !(e->to > e->from)) {
    hdem_node_set_error(error, hdem_node_lookup(item, "to"), "to (%g s) must be after from (%g s)",
                        e->to, e->from);
    return FALSE;
  }
  const HdemNode *tn = hdem_node_lookup(item, "threshold");
  if ((e->reduce == R_FIRST_CROSSING) != (tn != NULL)) {
    hdem_node_set_error(error, tn ? tn : item,
                        e->reduce == R_FIRST_CROSSING
                            ? "reduce: first_crossing needs `threshold:` (the value to reach)"
                            : "threshold: is only for reduce: first_crossing");
    return FALSE;
  }
  *threshold = NAN;
  if (tn) {
    GError *qe = NULL;
    if (tn->kind != HDEM_NODE_SCALAR ||
        !hdem_quantity_parse(tn->text, (*h)->unit, threshold, &qe)) {
      hdem_node_set_error(error, tn, "threshold: %s (history '%s' is in %s)",
                          qe ? qe->message : "expected a number", e->history, (*h)->unit);
      g_clear_error(&qe);
      return FALSE;
    }
  }
  return TRUE;
}

gboolean
hdem_reductions_check(const HdemSim *sim, const HdemNode *list, GError **error)
{
  if (!list || list->kind == HDEM_NODE_NULL) return TRUE;
  if (list->kind != HDEM_NODE_SEQ) {
    hdem_node_set_error(error, list, "expected a list of {name, history, reduce, ...}");
    return FALSE;
  }
  GHashTable *names = g_hash_table_new_full(g_str_hash, g_str_equal, g_free, NULL);
  gboolean ok = TRUE;
  for (guint k = 0; ok && k < list->items->len; k++) {
    const HdemNode *item = g_ptr_array_index(list->items, k);
    Entry e;
    const HdemHistory *h;
    double threshold;
    if (!read_entry(sim, item, &e, &h, &threshold, error)) {
      ok = FALSE;
      break;
    }
    if (!g_hash_table_add(names, g_strdup(e.name))) {
      hdem_node_set_error(error, hdem_node_lookup(item, "name"),
                          "a result named '%s' exists already in results:", e.name);
      ok = FALSE;
    }
    hdem_params_clear(entry_table, &e);
  }
  g_hash_table_destroy(names);
  return ok;
}

/* The samples of h inside [from, to] as a trapezoid rule: the integral, and
 * the first crossing of `threshold`. Returns the number of samples. */
static guint
reduce_history(const HdemHistory *h, const Entry *e, double threshold, double *out)
{
  const double *t = (const double *)h->t->data, *v = (const double *)h->v->data;
  double lo = isnan(e->from) ? -HUGE_VAL : e->from, hi = isnan(e->to) ? HUGE_VAL : e->to;
  guint n = 0;
  double first_t = NAN, last_t = NAN, prev_t = NAN, prev_v = NAN;
  double integral = 0, square = 0, mn = HUGE_VAL, mx = -HUGE_VAL, last = NAN, crossing = NAN;
  for (guint k = 0; k < h->t->len; k++) {
    if (t[k] < lo || t[k] > hi) continue;
    if (n > 0) {
      double dt = t[k] - prev_t;
      integral += 0.5 * dt * (v[k] + prev_v);
      square += 0.5 * dt * (v[k] * v[k] + prev_v * prev_v);
      if (isnan(crossing) && (prev_v - threshold) * (v[k] - threshold) <= 0 && prev_v != threshold)
        crossing = prev_t + (threshold - prev_v) / (v[k] - prev_v) * dt;
    } else {
      first_t = t[k];
      if (v[k] == threshold) crossing = t[k];
    }
    mn = fmin(mn, v[k]);
    mx = fmax(mx, v[k]);
    last = v[k];
    prev_t = last_t = t[k];
    prev_v = v[k];
    n++;
  }
  double span = last_t - first_t;
  switch ((Reduce)e->reduce) {
    case R_MEAN:
      *out = span > 0 ? integral / span : last;
      break;
    case R_RMS:
      *out = span > 0 ? sqrt(square / span) : fabs(last);
      break;
    case R_MIN:
      *out = mn;
      break;
    case R_MAX:
      *out = mx;
      break;
    case R_LAST:
      *out = last;
      break;
    case R_INTEGRAL:
      *out = integral;
      break;
    case R_FIRST_CROSSING:
      *out = crossing;
      break;
  }
  return n;
}

void
hdem_reductions_compute(HdemSim *sim, const HdemNode *list)
{
  if (!list || list->kind != HDEM_NODE_SEQ) return;
  for (guint k = 0; k < list->items->len; k++) {
    Entry e;
    const HdemHistory *h;
    double threshold, value = NAN;
    if (!read_entry(sim, g_ptr_array_index(list->items, k), &e, &h, &threshold, NULL)) continue;
    guint n = reduce_history(h, &e, threshold, &value);
    if (n == 0 || isnan(value)) {
      hdem_sim_warn(sim, "results: '%s' is left out: %s", e.name,
                    n == 0 ? "no sample of its history lies in its window"
                           : "the history never reaches the threshold in its window");
    } else {
      gboolean taken = FALSE;
      for (guint r = 0; r < sim->measures.results->len; r++)
        taken |= strcmp(g_array_index(sim->measures.results, HdemResult, r).name, e.name) == 0;
      if (taken) {
        hdem_sim_warn(sim, "results: '%s' is also a result of the machine, which is kept", e.name);
      } else {
        const char *unit = e.reduce == R_FIRST_CROSSING ? "s" : h->unit;
        char *u = e.reduce == R_INTEGRAL ? g_strdup_printf("%s s", h->unit) : g_strdup(unit);
        if (e.reduce == R_INTEGRAL && strcmp(h->unit, "1") == 0) {
          g_free(u);
          u = g_strdup("s");
        }
        HdemResult r = {g_strdup(e.name), u, value};
        g_array_append_val(sim->measures.results, r);
      }
    }
    hdem_params_clear(entry_table, &e);
  }
}

const HdemSchemaSection *
hdem_reductions_schema(void)
{
  static const HdemSchemaSection list[] = {
      {"results[i]",
       "Each entry reduces one recorded history to a number, reported in summary.json's "
       "`results` and results.h5's `/summary` beside the machine's (mean and rms in the "
       "history's unit, integral in unit times s, first_crossing in s), so a sweep lists it "
       "per member and `calibrate:` can target it (`target: {result: NAME, value: V}`).",
       entry_table},
      {NULL}};
  return list;
}
