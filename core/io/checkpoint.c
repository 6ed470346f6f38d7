/* checkpoint.c — checkpoint.h5 (see checkpoint.h). */
#include "io/checkpoint.h"

#include <errno.h>
#include <fcntl.h>
#include <hdf5.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include <glib/gstdio.h>

#include "config/config.h"
#include "engine/messages.h"
#include "engine/motion.h"
#include "plugin/crash.h"

/* 2: the neighbour lists' balls by id (neighbor/built_id); 1 had neighbor/remap instead,
 * read as well (built_ids) */
#define CHECKPOINT_FORMAT 2

typedef enum { K_F64, K_I64, K_I32, K_U32, K_I16, K_U8 } Kind;

typedef struct {
  hid_t file;
  hid_t lcpl;
  gboolean load;
  const char *path;
  GError *error; /* the first failure */
} Ck;

static hid_t
kind_type(Kind k)
{
  switch (k) {
    case K_F64:
      return H5T_NATIVE_DOUBLE;
    case K_I64:
      return H5T_NATIVE_INT64;
    case K_I32:
      return H5T_NATIVE_INT32;
    case K_U32:
      return H5T_NATIVE_UINT32;
    case K_I16:
      return H5T_NATIVE_INT16;
    default:
      return H5T_NATIVE_UINT8;
  }
}

static gsize
kind_size(Kind k)
{
  static const gsize s[] = {8, 8, 4, 4, 2, 1};
  return s[k];
}

static void ck_fail(Ck *c, const char *fmt, ...) G_GNUC_PRINTF(2, 3);

static void
ck_fail(Ck *c, const char *fmt, ...)
{
  if (c->error) return;
  va_list ap;
  va_start(ap, fmt);
  char *msg = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  c->error = g_error_new(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID, "%s: %s", c->path, msg);
  g_free(msg);
}

/* Writes `bytes` bytes from p as dataset `name` of kind k. */
static void
put(Ck *c, const char *name, Kind k, const void *p, gsize bytes)
{
  if (c->error) return;
  hsize_t n = bytes / kind_size(k);
  hid_t space = H5Screate_simple(1, &n, NULL);
  hid_t d = H5Dcreate2(c->file, name, kind_type(k), space, c->lcpl, H5P_DEFAULT, H5P_DEFAULT);
  if (d < 0 || (n > 0 && H5Dwrite(d, kind_type(k), H5S_ALL, H5S_ALL, H5P_DEFAULT, p) < 0))
    ck_fail(c, "cannot write %s", name);
  if (d >= 0) H5Dclose(d);
  H5Sclose(space);
}

/* Elements stored under `name`, -1 if absent. */
static gint64
stored_len(Ck *c, const char *name)
{
  if (H5Lexists(c->file, name, H5P_DEFAULT) <= 0) return -1;
  hid_t d = H5Dopen2(c->file, name, H5P_DEFAULT);
  if (d < 0) return -1;
  hid_t s = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(s, &n, NULL);
  H5Sclose(s);
  H5Dclose(d);
  return (gint64)n;
}

/* Reads dataset `name` (kind k, exactly bytes / size elements) into p. */
static void
get(Ck *c, const char *name, Kind k, void *p, gsize bytes)
{
  if (c->error) return;
  gint64 n = stored_len(c, name);
  if (n < 0) {
    ck_fail(c, "%s is missing: not a checkpoint of this hempdem, or damaged", name);
    return;
  }
  if ((gsize)n * kind_size(k) != bytes) {
    ck_fail(c,
            "%s holds %" G_GINT64_FORMAT " values, this simulation needs %" G_GSIZE_FORMAT
            " (a checkpoint of another experiment or hempdem?)",
            name, n, bytes / kind_size(k));
    return;
  }
  if (n == 0) return;
  hid_t d = H5Dopen2(c->file, name, H5P_DEFAULT);
  if (d < 0 || H5Dread(d, kind_type(k), H5S_ALL, H5S_ALL, H5P_DEFAULT, p) < 0)
    ck_fail(c, "cannot read %s", name);
  if (d >= 0) H5Dclose(d);
}

/* A fixed-size item: written from, or read into, p. */
static void
fix(Ck *c, const char *name, Kind k, void *p, gsize bytes)
{
  if (c->load)
    get(c, name, k, p, bytes);
  else
    put(c, name, k, p, bytes);
}
#define FIX(c, name, k, var) fix((c), (name), (k), &(var), sizeof(var))

/* A count the resumed experiment rebuilds itself (`have`): saved, or on
 * load required to equal the stored one ("NAME: N stored, but WHOSE HAVE
 * WHY"). FALSE once the checkpoint has failed. */
static gboolean
same_count(Ck *c, const char *name, guint have, const char *whose, const char *why)
{
  guint n = have;
  FIX(c, name, K_U32, n);
  if (c->load && n != have) ck_fail(c, "%s: %u stored, but %s %u%s", name, n, whose, have, why);
  return !c->error;
}

/* A variable-length array of elements of `es` bytes: saves n of them from
 * *pp (nothing when *pp is NULL); loading reallocates *pp to
 * MAX(stored, min_alloc, 1) elements and returns the stored count. When
 * nothing was stored, *pp becomes min_alloc zeroed elements (so that a
 * capacity set from it holds), or NULL for min_alloc 0. */
static gint64
var(Ck *c, const char *name, Kind k, gsize es, void **pp, gint64 n, gint64 min_alloc)
{
  if (c->error) return 0;
  if (!c->load) {
    if (*pp) put(c, name, k, *pp, es * (gsize)n);
    return n;
  }
  gint64 len = stored_len(c, name);
  if (len < 0) {
    g_clear_pointer(pp, g_free);
    if (min_alloc > 0) *pp = g_malloc0(es * (gsize)min_alloc);
    return 0;
  }
  gint64 count = (gint64)((gsize)len * kind_size(k) / es);
  *pp = g_realloc(*pp, es * (gsize)MAX(MAX(count, min_alloc), 1));
  get(c, name, k, *pp, es * (gsize)count);
  return count;
}
#define VAR(c, name, k, ptr, n, min)                                                               \
  var((c), (name), (k), sizeof(*(ptr)), (void **)&(ptr), (n), (min))

/* A GArray's contents (element size es). */
static void
garray(Ck *c, const char *name, Kind k, GArray *a)
{
  gsize es = g_array_get_element_size(a);
  if (!c->load) {
    put(c, name, k, a->data, es * a->len);
    return;
  }
  gint64 len = stored_len(c, name);
  if (len < 0) {
    ck_fail(c, "%s is missing", name);
    return;
  }
  g_array_set_size(a, (guint)((gsize)len * kind_size(k) / es));
  get(c, name, k, a->data, es * a->len);
}

/* A list of strings as one blob of NUL-terminated strings. */
static void
strings(Ck *c, const char *name, GPtrArray *list)
{
  if (!c->load) {
    GString *s = g_string_new(NULL);
    for (guint k = 0; k < list->len; k++)
      g_string_append_len(s, g_ptr_array_index(list, k),
                          (gssize)strlen(g_ptr_array_index(list, k)) + 1);
    put(c, name, K_U8, s->str, s->len);
    g_string_free(s, TRUE);
    return;
  }
  gint64 len = stored_len(c, name);
  char *buf = g_malloc(MAX(len, 1));
  get(c, name, K_U8, buf, (gsize)MAX(len, 0));
  if (c->error) {
    g_free(buf);
    return;
  }
  g_ptr_array_set_size(list, 0);
  for (gint64 at = 0; at < len; at += (gint64)strlen(buf + at) + 1)
    g_ptr_array_add(list, g_strndup(buf + at, (gsize)(len - at)));
  g_free(buf);
}

/* ---------------- attributes ---------------- */

static void
attr_string(Ck *c, const char *name, const char *value)
{
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  hid_t s = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(c->file, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0 || H5Awrite(a, t, &value) < 0) ck_fail(c, "cannot write attribute %s", name);
  if (a >= 0) H5Aclose(a);
  H5Sclose(s);
  H5Tclose(t);
}

char *
hdem_h5_string_attribute(hid_t file, const char *obj, const char *name)
{
  gboolean root = strcmp(obj, ".") == 0 || strcmp(obj, "/") == 0;
  if ((!root && H5Lexists(file, obj, H5P_DEFAULT) <= 0) ||
      H5Aexists_by_name(file, obj, name, H5P_DEFAULT) <= 0)
    return NULL;
  hid_t a = H5Aopen_by_name(file, obj, name, H5P_DEFAULT, H5P_DEFAULT);
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  char *s = NULL, *out = NULL;
  if (a >= 0 && H5Aread(a, t, &s) >= 0 && s) {
    out = g_strdup(s);
    H5free_memory(s);
  }
  H5Tclose(t);
  if (a >= 0) H5Aclose(a);
  return out;
}

/* What the stored arrays' layout depends on, in checkpoint format `format`. */
static char *
layout_of_format(int format)
{
  return g_strdup_printf("hempdem %s format %d: ptr %zu, HdemWall %zu, HdemMotion %zu, "
                         "HdemMotionWave %zu, HdemPrimitive %zu, HdemBondBreak %zu, "
                         "HdemOutflowRecord %zu, HdemGrowth %zu, gboolean %zu",
                         HEMPDEM_VERSION, format, sizeof(void *), sizeof(HdemWall),
                         sizeof(HdemMotion), sizeof(HdemMotionWave), sizeof(HdemPrimitive),
                         sizeof(HdemBondBreak), sizeof(HdemOutflowRecord), sizeof(HdemGrowth),
                         sizeof(gboolean));
}

/* The layout this build writes. */
static char *
layout_fingerprint(void)
{
  return layout_of_format(CHECKPOINT_FORMAT);
}

/* The checkpoint's layout (`fp`, NULL if it has none) is this build's, or
 * that of format 1 (the same but neighbor/remap for neighbor/built_id) of a
 * build otherwise alike. Otherwise fails with "written by another hempdem
 * build ...: `what`". */
static void
check_layout(Ck *c, const char *fp, const char *what)
{
  char *want = layout_fingerprint(), *one = layout_of_format(1);
  if (!fp || (strcmp(fp, want) != 0 && strcmp(fp, one) != 0))
    ck_fail(c, "written by another hempdem build (%s; this one: %s): %s", fp ? fp : "no layout",
            want, what);
  g_free(one);
  g_free(want);
}

/* The ids of the balls at the last rebuild of the neighbour lists (n0 of
 * them in a serial run), which the next rebuild finds by id.
 * Saved as neighbor/built_id; a checkpoint of format 1 has instead
 * neighbor/remap, their old index -> present index or -1 (absent when no
 * ball left since): their ids are then read from the present balls `B`,
 * -1 for a ball removed since. Returns the count. */
static gint64
built_ids(Ck *c, const HdemBalls *B, gint64 n0, int64_t **ids, gint64 n_built)
{
  if (!c->load || stored_len(c, "neighbor/built_id") >= 0)
    return var(c, "neighbor/built_id", K_I64, sizeof(int64_t), (void **)ids, n_built, 0);
  gint64 *remap = NULL;
  gint64 n = VAR(c, "neighbor/remap", K_I64, remap, n0, 0);
  if (remap && n != n0)
    ck_fail(c, "neighbor/remap holds %" G_GINT64_FORMAT " values, neighbor/n0 is %" G_GINT64_FORMAT,
            n, n0);
  *ids = g_renew(int64_t, *ids, MAX(n0, 1));
  for (gint64 k = 0; k < n0 && !c->error; k++) {
    gint64 s = remap ? remap[k] : k; /* the present index of the ball k of the rebuild */
    (*ids)[k] = s >= 0 && s < B->n ? B->id[s] : -1;
  }
  g_free(remap);
  return n0;
}

/* ---------------- the state, both ways ---------------- */

static void
pairlist(Ck *c, const char *prefix, HdemPairList *l, gboolean symmetric)
{
  char name[64];
#define NAME(s) (g_snprintf(name, sizeof name, "%s/%s", prefix, s), name)
  FIX(c, NAME("n_rows"), K_I64, l->n_rows);
  FIX(c, NAME("n"), K_I64, l->n);
  same_count(c, NAME("n_hist"), l->n_hist, "the contact models have history fields:", "");
  VAR(c, NAME("start"), K_I64, l->start, l->n_rows + 1, 1);
  VAR(c, NAME("j"), K_I32, l->j, l->n, 1);
  VAR(c, NAME("i"), K_I32, l->i, l->n, 1);
  var(c, NAME("hist"), K_F64, sizeof(double), (void **)&l->hist, l->n * (gint64)l->n_hist, 1);
  VAR(c, NAME("touching"), K_U8, l->touching, l->n, 1);
  if (symmetric) {
    VAR(c, NAME("cstart"), K_I64, l->cstart, l->n_rows + 1, 1);
    VAR(c, NAME("col"), K_I64, l->col, l->n, 1);
  }
  if (c->load) l->cap = MAX(l->n, 1);
#undef NAME
}

static void
balls(Ck *c, HdemBalls *B)
{
  FIX(c, "balls/n", K_I64, B->n);
  FIX(c, "balls/next_id", K_I64, B->next_id);
  FIX(c, "balls/n_doomed", K_I64, B->n_doomed);
  gint64 n = B->n, cap = MAX(n, 1);
  VAR(c, "balls/id", K_I64, B->id, n, cap);
  VAR(c, "balls/x", K_F64, B->x, n, cap);
  VAR(c, "balls/v", K_F64, B->v, n, cap);
  VAR(c, "balls/w", K_F64, B->w, n, cap);
  VAR(c, "balls/f", K_F64, B->f, n, cap);
  VAR(c, "balls/t", K_F64, B->t, n, cap);
  VAR(c, "balls/radius", K_F64, B->radius, n, cap);
  VAR(c, "balls/mass", K_F64, B->mass, n, cap);
  VAR(c, "balls/inertia", K_F64, B->inertia, n, cap);
  VAR(c, "balls/inv_mass", K_F64, B->inv_mass, n, cap);
  VAR(c, "balls/inv_inertia", K_F64, B->inv_inertia, n, cap);
  VAR(c, "balls/material", K_I32, B->material, n, cap);
  VAR(c, "balls/cluster", K_I64, B->cluster, n, cap);
  VAR(c, "balls/clump", K_I64, B->clump, n, cap);
  VAR(c, "balls/rel", K_F64, B->rel, n, cap);
  VAR(c, "balls/flags", K_U32, B->flags, n, cap);
  VAR(c, "balls/pclass", K_I32, B->pclass, n, cap);
  G_STATIC_ASSERT(sizeof(gboolean) == 4);
  VAR(c, "balls/doomed", K_I32, B->doomed, n, cap);
  VAR(c, "balls/index_of", K_I64, B->index_of, B->next_id, MAX(B->next_id, 64));
  if (c->load) {
    B->cap = cap;
    B->index_cap = MAX(B->next_id, 64);
  }
}

static void
bonds(Ck *c, HdemBonds *Bd)
{
  FIX(c, "bonds/n", K_I64, Bd->n);
  FIX(c, "bonds/installed", K_I64, Bd->installed);
  same_count(c, "bonds/n_hist", Bd->n_hist, "the bond models have history fields:", "");
  gint64 n = Bd->n, cap = MAX(n, 1);
  VAR(c, "bonds/i", K_I32, Bd->i, n, cap);
  VAR(c, "bonds/j", K_I32, Bd->j, n, cap);
  VAR(c, "bonds/type", K_I16, Bd->type, n, cap);
  var(c, "bonds/hist", K_F64, sizeof(double), (void **)&Bd->hist, n * (gint64)Bd->n_hist,
      cap * (gint64)MAX(Bd->n_hist, 1));
  var(c, "bonds/slots", K_F64, sizeof(double), (void **)&Bd->slots, 9 * n, 9 * cap);
  VAR(c, "bonds/status", K_I32, Bd->status, n, cap);
  garray(c, "bonds/breaks", K_U8, Bd->breaks);
  garray(c, "bonds/break_hist", K_F64, Bd->break_hist);
  if (c->load) {
    Bd->cap = cap;
    Bd->dirty = TRUE; /* the per-ball adjacency follows from the list */
  }
}

static void
clumps(Ck *c, HdemClumps *C)
{
  FIX(c, "clumps/n", K_I64, C->n);
  gint64 n = C->n, cap = MAX(n, 1);
  VAR(c, "clumps/x", K_F64, C->x, n, cap);
  VAR(c, "clumps/v", K_F64, C->v, n, cap);
  VAR(c, "clumps/L", K_F64, C->L, n, cap);
  VAR(c, "clumps/w", K_F64, C->w, n, cap);
  VAR(c, "clumps/q", K_F64, C->q, n, cap);
  VAR(c, "clumps/I", K_F64, C->I, n, cap);
  VAR(c, "clumps/mass", K_F64, C->mass, n, cap);
  VAR(c, "clumps/f", K_F64, C->f, n, cap);
  VAR(c, "clumps/t", K_F64, C->t, n, cap);
  VAR(c, "clumps/cluster", K_I64, C->cluster, n, cap);
  VAR(c, "clumps/start", K_I64, C->start, n + 1, cap + 1);
  VAR(c, "clumps/released", K_I32, C->released, n, cap);
  garray(c, "clumps/member", K_I64, C->member);
  if (c->load) C->cap = cap;
}

static void
walls(Ck *c, HdemWalls *W)
{
  if (!same_count(c, "walls/bodies", W->bodies->len, "the machine built",
                  " (walls added during a run cannot be resumed)") ||
      !same_count(c, "walls/primitives", W->prims->len, "the machine built", ""))
    return;
  garray(c, "walls/prims", K_U8, W->prims);
  for (guint b = 0; b < W->bodies->len && !c->error; b++) {
    HdemWall *body = hdem_walls_body(W, (gint32)b);
    char name[64];
    HdemWall s = *body;
    g_snprintf(name, sizeof name, "walls/%u/body", b);
    fix(c, name, K_U8, &s, sizeof s);
    if (c->load && !c->error) { /* the state, not the pointers or the geometry */
      memcpy(body->d, s.d, sizeof s.d);
      memcpy(body->q, s.q, sizeof s.q);
      memcpy(body->v, s.v, sizeof s.v);
      memcpy(body->w, s.w, sizeof s.w);
      memcpy(body->force, s.force, sizeof s.force);
      memcpy(body->torque, s.torque, sizeof s.torque);
      body->power = s.power;
      body->power_prev = s.power_prev;
      body->work = s.work;
      body->contacts = s.contacts;
      body->moving = s.moving;
      body->moved = s.moved;
      body->motion_angle = s.motion_angle;
    }
    int has_motion = body->motion != NULL;
    g_snprintf(name, sizeof name, "walls/%u/has_motion", b);
    FIX(c, name, K_I32, has_motion);
    if (c->load && body->motion) {
      hdem_motion_free(body->motion);
      body->motion = NULL;
    }
    if (!has_motion || c->error) continue;
    HdemMotion m = {0};
    if (!c->load) m = *body->motion;
    g_snprintf(name, sizeof name, "walls/%u/motion", b);
    fix(c, name, K_U8, &m, sizeof m);
    HdemMotionWave *waves = c->load ? NULL : body->motion->waves;
    g_snprintf(name, sizeof name, "walls/%u/waves", b);
    VAR(c, name, K_U8, waves, (gint64)m.n_waves, 1);
    if (c->load && !c->error) {
      body->motion = g_new(HdemMotion, 1);
      *body->motion = m;
      body->motion->waves = g_new(HdemMotionWave, MAX(m.n_waves, 1));
      if (waves) memcpy(body->motion->waves, waves, sizeof(HdemMotionWave) * m.n_waves);
      g_free(waves);
    } else if (c->load) {
      g_free(waves);
    }
  }
}

static void
growths(Ck *c, HdemSim *sim)
{
  GArray *g = sim->build.growths;
  guint n = g->len;
  FIX(c, "growths/count", K_U32, n);
  if (c->load) {
    for (guint k = 0; k < g->len; k++) g_free(g_array_index(g, HdemGrowth, k).radius);
    g_array_set_size(g, n);
  }
  for (guint k = 0; k < n && !c->error; k++) {
    HdemGrowth *gr = &g_array_index(g, HdemGrowth, k);
    char name[64];
    g_snprintf(name, sizeof name, "growths/%u/growth", k);
    fix(c, name, K_U8, gr, sizeof *gr);
    if (c->load) gr->radius = NULL;
    g_snprintf(name, sizeof name, "growths/%u/radius", k);
    VAR(c, name, K_F64, gr->radius, gr->count, 1);
  }
}

static void
outflow(Ck *c, HdemSim *sim)
{
  guint n = sim->outflow.outlets->len;
  if (!same_count(c, "outflow/outlets", n, "the experiment has",
                  " (outlets added during a run cannot be resumed)"))
    return;
  for (guint k = 0; k < n && !c->error; k++) {
    HdemOutletState *o = &g_array_index(sim->outflow.outlets, HdemOutletState, k);
    char name[64];
    g_snprintf(name, sizeof name, "outflow/%u/mass", k);
    FIX(c, name, K_F64, o->mass);
    g_snprintf(name, sizeof name, "outflow/%u/count", k);
    FIX(c, name, K_I64, o->count);
    g_snprintf(name, sizeof name, "outflow/%u/class_mass", k);
    garray(c, name, K_F64, o->class_mass);
  }
  garray(c, "outflow/records", K_U8, sim->outflow.records);
  strings(c, "outflow/classes", sim->classes);
  FIX(c, "outflow/energy", K_F64, sim->energy.outflow);
  FIX(c, "outflow/stamp", K_U32, sim->outflow.stamp);
  sim->outflow.mark_cap =
      VAR(c, "outflow/mark", K_U32, sim->outflow.mark, sim->outflow.mark_cap, 0);
}

/* Particle factories (engine/factory.h): written only when the experiment has
 * some, so checkpoints of runs without factories are as before. */
static void
factories(Ck *c, HdemSim *sim)
{
  if (!sim->build.factories) return;
  guint n = sim->build.factories->len;
  if (!same_count(c, "factories/count", n, "the experiment has", "")) return;
  for (guint k = 0; k < n && !c->error; k++) {
    HdemFactoryState *f = g_ptr_array_index(sim->build.factories, k);
    char name[64];
    g_snprintf(name, sizeof name, "factories/%u/state", k);
    fix(c, name, K_U8, f, sizeof *f);
  }
  FIX(c, "factories/energy", K_F64, sim->energy.inflow);
}

static void
histories(Ck *c, HdemSim *sim)
{
  guint n = sim->measures.histories->len;
  if (!same_count(c, "histories/count", n, "the experiment records", "")) return;
  GPtrArray *names = g_ptr_array_new_with_free_func(g_free);
  for (guint k = 0; k < n; k++)
    g_ptr_array_add(names,
                    g_strdup(((HdemHistory *)g_ptr_array_index(sim->measures.histories, k))->name));
  GPtrArray *stored = g_ptr_array_new_with_free_func(g_free);
  for (guint k = 0; !c->load && k < n; k++)
    g_ptr_array_add(stored, g_strdup(g_ptr_array_index(names, k)));
  strings(c, "histories/names", stored);
  for (guint k = 0; c->load && !c->error && k < n; k++)
    if (k >= stored->len || strcmp(g_ptr_array_index(stored, k), g_ptr_array_index(names, k)))
      ck_fail(c, "history %u is '%s' in the checkpoint, '%s' in the experiment", k,
              k < stored->len ? (char *)g_ptr_array_index(stored, k) : "?",
              (char *)g_ptr_array_index(names, k));
  g_ptr_array_free(stored, TRUE);
  g_ptr_array_free(names, TRUE);
  for (guint k = 0; k < n && !c->error; k++) {
    HdemHistory *h = g_ptr_array_index(sim->measures.histories, k);
    char name[64];
    g_snprintf(name, sizeof name, "histories/%u/t", k);
    garray(c, name, K_F64, h->t);
    g_snprintf(name, sizeof name, "histories/%u/v", k);
    garray(c, name, K_F64, h->v);
    double mml[3] = {h->min, h->max, h->last};
    g_snprintf(name, sizeof name, "histories/%u/min_max_last", k);
    FIX(c, name, K_F64, mml);
    g_snprintf(name, sizeof name, "histories/%u/flushed", k);
    FIX(c, name, K_U32, h->flushed);
    if (c->load) h->min = mml[0], h->max = mml[1], h->last = mml[2];
  }
}

static void
state(Ck *c, HdemSim *sim, HdemRunState *rs)
{
  FIX(c, "sim/time", K_F64, sim->run.time);
  FIX(c, "sim/step", K_I64, sim->run.step);
  FIX(c, "sim/dt", K_F64, sim->run.dt);
  FIX(c, "sim/dt_stale", K_I32, sim->run.dt_stale);
  FIX(c, "sim/rng", K_U8, sim->rng);
  HdemEnergyLedger *en = &sim->energy; /* its outflow term is saved with the outlets */
  double e[] = {en->damping,
                en->contact_dissipation,
                en->bond_broken,
                en->boundary,
                en->strain,
                en->bond,
                sim->stats.max_overlap_ratio,
                sim->stats.worst_overlap_ratio,
                sim->stats.worst_overlap_time,
                sim->stats.mean_overlap_ratio};
  FIX(c, "sim/energies", K_F64, e);
  if (c->load) {
    en->damping = e[0], en->contact_dissipation = e[1], en->bond_broken = e[2];
    en->boundary = e[3], en->strain = e[4], en->bond = e[5];
    sim->stats.max_overlap_ratio = e[6], sim->stats.worst_overlap_ratio = e[7],
    sim->stats.worst_overlap_time = e[8];
    sim->stats.mean_overlap_ratio = e[9];
  }
  gint64 counts[] = {sim->stats.contacts, sim->stats.pair_contacts, sim->stats.overlap_warnings,
                     sim->build.next_cluster, sim->stats.warned_unmodelled};
  FIX(c, "sim/counts", K_I64, counts);
  if (c->load) {
    sim->stats.contacts = counts[0], sim->stats.pair_contacts = counts[1],
    sim->stats.overlap_warnings = counts[2];
    sim->build.next_cluster = counts[3], sim->stats.warned_unmodelled = (gboolean)counts[4];
  }
  strings(c, "sim/warnings", sim->measures.warnings);
  /* a stop a machine requested in the step of the checkpoint */
  FIX(c, "sim/stop_requested", K_I32, sim->run.stop_requested);
  GPtrArray *reason = g_ptr_array_new_with_free_func(g_free);
  if (!c->load && sim->run.stop_reason) g_ptr_array_add(reason, g_strdup(sim->run.stop_reason));
  strings(c, "sim/stop_reason", reason);
  if (c->load && !c->error) {
    g_free(sim->run.stop_reason);
    sim->run.stop_reason = reason->len ? g_strdup(g_ptr_array_index(reason, 0)) : NULL;
  }
  g_ptr_array_free(reason, TRUE);
  gint64 nmat = (gint64)sim->materials.n;
  HdemModelTables *mt = &sim->model_tables; /* which materials balls and walls have */
  VAR(c, "sim/ball_material", K_I32, mt->ball_material, mt->ball_material ? nmat : 0, 1);
  VAR(c, "sim/wall_material", K_I32, mt->wall_material, mt->wall_material ? nmat : 0, 1);
  /* the microproperties as the run had them (a growth or a machine may change them) */
  fix(c, "sim/material_values", K_F64, sim->materials.values,
      sim->materials.n * sim->materials.keys->len * sizeof(double));
  if (c->load) hdem_models_reprepare(sim); /* for the materials that appeared or changed */

  balls(c, &sim->balls);
  FIX(c, "neighbor/skin", K_F64, sim->nb.skin);
  FIX(c, "neighbor/n0", K_I64, sim->nb.n0);
  FIX(c, "neighbor/builds", K_I64, sim->nb.builds);
  FIX(c, "neighbor/wall_builds", K_I64, sim->nb.wall_builds);
  VAR(c, "neighbor/x0", K_F64, sim->nb.x0, sim->nb.n0, 1);
  VAR(c, "neighbor/xw", K_F64, sim->nb.xw, sim->nb.n0, 1);
  VAR(c, "neighbor/r0", K_F64, sim->nb.r0, sim->nb.n0, 1);
  sim->nb.n_built = built_ids(c, &sim->balls, sim->nb.n0, &sim->nb.built_id, sim->nb.n_built);
  pairlist(c, "neighbor/pairs", &sim->nb.pairs, TRUE);
  if (c->load && !c->error) { /* derived from the list: derive again, as the run had them */
    sim->work.chunks_builds = sim->work.chunks_wall_builds = -1;
    hdem_sim_chunk_pairs(sim);
  }
  pairlist(c, "neighbor/walls", &sim->nb.walls, FALSE);
  bonds(c, &sim->bonds);
  clumps(c, &sim->clumps);
  walls(c, &sim->walls);
  growths(c, sim);
  outflow(c, sim);
  factories(c, sim);
  histories(c, sim);

  double sched[] = {rs->hist_next, rs->snap_next, rs->ck_next};
  FIX(c, "run/schedules", K_F64, sched);
  gint64 counters[] = {rs->snapshots, rs->snapshot_at, rs->sampled_at};
  FIX(c, "run/counters", K_I64, counters);
  if (c->load) {
    rs->hist_next = sched[0], rs->snap_next = sched[1], rs->ck_next = sched[2];
    rs->snapshots = counters[0], rs->snapshot_at = counters[1], rs->sampled_at = counters[2];
  }
  garray(c, "run/snapshot_time", K_F64, rs->snap_time);
  garray(c, "run/snapshot_balls", K_I64, rs->snap_balls);
}

/* The names the stored indices refer to, for host->import_state (write only:
 * a resumed run rebuilds them from the experiment). */
static void
names(Ck *c, HdemSim *sim)
{
  GPtrArray *list = g_ptr_array_new();
  for (gsize k = 0; k < sim->materials.n; k++) g_ptr_array_add(list, sim->materials.names[k]);
  strings(c, "names/materials", list);
  g_ptr_array_set_size(list, 0);
  for (guint k = sim->n_contact_models; k < sim->models->len; k++)
    g_ptr_array_add(list, ((HdemModel *)g_ptr_array_index(sim->models, k))->name);
  strings(c, "names/bond_types", list);
  g_ptr_array_set_size(list, 0);
  for (guint k = sim->n_contact_models; k < sim->models->len; k++)
    g_ptr_array_add(list, (char *)((HdemModel *)g_ptr_array_index(sim->models, k))->cls->name);
  strings(c, "names/bond_models", list);
  g_ptr_array_set_size(list, 0);
  for (guint k = 0; k < sim->classes->len; k++)
    g_ptr_array_add(list, g_ptr_array_index(sim->classes, k));
  strings(c, "names/classes", list);
  g_ptr_array_free(list, TRUE);
  gint64 n_contact = sim->n_contact_models;
  FIX(c, "names/n_contact_models", K_I64, n_contact);
}

/* ---------------- files ---------------- */

static hid_t
lcpl_new(void)
{
  hid_t l = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(l, 1);
  H5Pset_char_encoding(l, H5T_CSET_UTF8);
  return l;
}

static gboolean
fsync_path(const char *path, GError **error)
{
  int fd = open(path, O_RDONLY);
  if (fd < 0 || fsync(fd) != 0) {
    int err = errno;
    if (fd >= 0) close(fd);
    g_set_error(error, G_FILE_ERROR, g_file_error_from_errno(err), "%s: cannot fsync: %s", path,
                g_strerror(err));
    return FALSE;
  }
  close(fd);
  return TRUE;
}

/* The machine's save / restore hook (NULL when the class is too old to have it). */
typedef int (*MachineHook)(void *, HdemSim *);

static MachineHook
machine_hook(const HdemMachineClass *mc, gboolean restore)
{
  if (!HDEM_STRUCT_HAS(mc, HdemMachineClass, restore)) return NULL;
  return restore ? mc->restore : mc->save;
}

static gboolean
machine_stateless(const HdemMachineClass *mc)
{
  return HDEM_STRUCT_HAS(mc, HdemMachineClass, flags) && (mc->flags & HDEM_MACHINE_STATELESS);
}

/* Bytes of the machine's struct the host checkpoints itself (ABI 1.6
 * state_size; the loader refuses it beside save / restore), 0 for none. */
static gsize
machine_state_size(const HdemMachineClass *mc)
{
  if (!HDEM_STRUCT_HAS(mc, HdemMachineClass, state_size) || machine_hook(mc, FALSE) ||
      machine_hook(mc, TRUE))
    return 0;
  return mc->state_size;
}

#define MACHINE_STATE "machine/state" /* where state_size's bytes go, as save's "state" would */

/* Copies the state_size bytes stored under MACHINE_STATE back over the
 * machine's struct, all or nothing. */
static void
machine_state_restore(Ck *c, HdemSim *sim, gsize size)
{
  const char *name = sim->machine_cls->name;
  gint64 n = H5Lexists(c->file, "machine", H5P_DEFAULT) > 0 ? stored_len(c, MACHINE_STATE) : -1;
  if (n < 0) {
    ck_fail(c,
            "machine %s: no " MACHINE_STATE " (its state_size bytes): not written by a build of "
            "the machine with state_size",
            name);
    return;
  }
  if ((gsize)n != size) {
    ck_fail(c,
            "machine %s: " MACHINE_STATE " holds %" G_GINT64_FORMAT " bytes, the machine's "
            "state_size is %" G_GSIZE_FORMAT ": written by another build of the machine (its "
            "struct changed); resume with the build that wrote it",
            name, n, size);
    return;
  }
  void *buf = g_malloc(size);
  get(c, MACHINE_STATE, K_U8, buf, size);
  if (!c->error) memcpy(sim->machine, buf, size);
  g_free(buf);
}

gboolean
hdem_checkpoint_write(HdemSim *sim, const HdemRunState *rs, const char *dir, GError **error)
{
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  char *path = g_build_filename(dir, "checkpoint.h5", NULL);
  char *tmp = g_strconcat(path, ".tmp", NULL);
  Ck c = {-1, lcpl_new(), FALSE, tmp, NULL};
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_V110);
  c.file = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (c.file < 0) ck_fail(&c, "cannot create the file");
  if (!c.error) {
    char *yaml = hdem_node_to_yaml(sim->config);
    char *fp = layout_fingerprint();
    attr_string(&c, "yaml", yaml);
    attr_string(&c, "config_path", sim->config_path ? sim->config_path : "");
    attr_string(&c, "name", sim->name ? sim->name : "");
    attr_string(&c, "machine", sim->machine_cls->name);
    attr_string(&c, "layout", fp);
    g_free(fp);
    g_free(yaml);
    HdemRunState copy = *rs;
    state(&c, sim, &copy);
    names(&c, sim);
    int threads = sim->run.threads;
    FIX(&c, "run/threads", K_I32, threads);
    const HdemMachineClass *mc = sim->machine_cls;
    MachineHook save = machine_hook(mc, FALSE);
    const char *resumable = "";
    if (save) {
      sim->checkpoint = &c;
      HdemCrashFrame frame = hdem_crash_enter(sim->machine_plugin, "save");
      int r = save(sim->machine, sim);
      hdem_crash_leave(frame);
      sim->checkpoint = NULL;
      if (r != HDEM_OK && !c.error) {
        GError *e = hdem_sim_take_error(sim, "save");
        ck_fail(&c, "machine %s, save: %s", mc->name, e->message);
        g_error_free(e);
      }
    } else if (machine_state_size(mc) > 0) {
      put(&c, MACHINE_STATE, K_U8, sim->machine, machine_state_size(mc));
    } else if (!machine_stateless(mc)) {
      resumable = "the machine has no save/restore hooks (ABI 1.2) nor state_size (ABI 1.6) and "
                  "is not marked stateless";
    }
    attr_string(&c, "not_resumable", resumable);
  }
  if (c.file >= 0 && H5Fclose(c.file) < 0) ck_fail(&c, "cannot close the file");
  H5Pclose(c.lcpl);
  gboolean ok = c.error == NULL;
  if (!ok) g_propagate_error(error, c.error);
  ok = ok && fsync_path(tmp, error);
  if (ok && g_rename(tmp, path) != 0) {
    g_set_error(error, G_FILE_ERROR, g_file_error_from_errno(errno), "cannot rename %s to %s: %s",
                tmp, path, g_strerror(errno));
    ok = FALSE;
  }
  ok = ok && fsync_path(dir, error);
  if (!ok) g_remove(tmp);
  g_free(tmp);
  g_free(path);
  return ok;
}

static hid_t
open_ro(const char *path, GError **error)
{
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0)
    g_set_error(error, G_FILE_ERROR, G_FILE_ERROR_NOENT,
                "%s: cannot open the checkpoint (no checkpoint was written, or it is damaged)",
                path);
  return f;
}

gboolean
hdem_checkpoint_info(const char *path, char **yaml, char **config_path, gint64 *step, double *time,
                     GError **error)
{
  hid_t f = open_ro(path, error);
  if (f < 0) return FALSE;
  Ck c = {f, -1, TRUE, path, NULL};
  char *fp = hdem_h5_string_attribute(f, ".", "layout");
  check_layout(&c, fp, "resume with the hempdem that wrote it");
  g_free(fp);
  char *not_resumable = hdem_h5_string_attribute(f, ".", "not_resumable");
  char *machine = hdem_h5_string_attribute(f, ".", "machine");
  if (not_resumable && *not_resumable)
    ck_fail(&c, "cannot resume: machine %s: %s", machine ? machine : "?", not_resumable);
  g_free(not_resumable);
  g_free(machine);
  FIX(&c, "sim/step", K_I64, *step);
  FIX(&c, "sim/time", K_F64, *time);
  *yaml = hdem_h5_string_attribute(f, ".", "yaml");
  *config_path = hdem_h5_string_attribute(f, ".", "config_path");
  if (!*yaml) ck_fail(&c, "no experiment stored");
  H5Fclose(f);
  if (c.error) {
    g_propagate_error(error, c.error);
    g_clear_pointer(yaml, g_free);
    g_clear_pointer(config_path, g_free);
    return FALSE;
  }
  return TRUE;
}

gboolean
hdem_checkpoint_restore(HdemSim *sim, HdemRunState *rs, const char *path, GError **error)
{
  const HdemMachineClass *mc = sim->machine_cls;
  MachineHook restore = machine_hook(mc, TRUE);
  gsize state_size = machine_state_size(mc);
  if (!restore && !state_size && !machine_stateless(mc)) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "%s: cannot resume: machine %s has no restore hook (ABI 1.2) nor state_size (ABI "
                "1.6) and is not marked stateless",
                path, mc->name);
    return FALSE;
  }
  hid_t f = open_ro(path, error);
  if (f < 0) return FALSE;
  Ck c = {f, -1, TRUE, path, NULL};
  state(&c, sim, rs);
  int threads = 0;
  FIX(&c, "run/threads", K_I32, threads);
  if (!c.error && threads != sim->run.threads)
    g_printerr("hempdem: note: %s was written by a run on %d threads, this one has %d: the "
               "results are bit-identical to an uninterrupted run on the same thread count\n",
               path, threads, sim->run.threads);
  if (!c.error && restore) {
    sim->checkpoint = &c;
    HdemCrashFrame frame = hdem_crash_enter(sim->machine_plugin, "restore");
    int r = restore(sim->machine, sim);
    hdem_crash_leave(frame);
    sim->checkpoint = NULL;
    if (r != HDEM_OK && !c.error) {
      GError *e = hdem_sim_take_error(sim, "restore");
      ck_fail(&c, "machine %s, restore: %s", mc->name, e->message);
      g_error_free(e);
    }
  } else if (!c.error && state_size > 0) {
    machine_state_restore(&c, sim, state_size);
  }
  H5Fclose(f);
  if (c.error) {
    g_propagate_error(error, c.error);
    return FALSE;
  }
  return TRUE;
}

/* ---------------- the host functions ---------------- */

static gboolean
machine_name_ok(HdemSim *sim, const char *name, const char *fn)
{
  if (!sim->checkpoint) {
    g_clear_error(&sim->run.error);
    sim->run.error = g_error_new(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                                 "%s: only inside the machine's save or restore hook", fn);
    return FALSE;
  }
  gboolean ok = name && *name && strlen(name) < 200;
  for (const char *s = name; ok && *s; s++)
    ok = g_ascii_isalnum(*s) || *s == '_' || *s == '-' || *s == '.';
  if (!ok) {
    g_clear_error(&sim->run.error);
    sim->run.error = g_error_new(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                                 "%s: invalid name '%s' (letters, digits, '_', '-', '.')", fn,
                                 name ? name : "(null)");
  }
  return ok;
}

static Kind
type_kind(int type)
{
  return type == HDEM_CHECKPOINT_DOUBLE ? K_F64 : type == HDEM_CHECKPOINT_INT64 ? K_I64 : K_U8;
}

static gboolean
type_ok(HdemSim *sim, int type, const char *fn)
{
  if (type == HDEM_CHECKPOINT_DOUBLE || type == HDEM_CHECKPOINT_INT64 ||
      type == HDEM_CHECKPOINT_BYTES)
    return TRUE;
  g_clear_error(&sim->run.error);
  sim->run.error =
      g_error_new(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID, "%s: unknown type %d", fn, type);
  return FALSE;
}

int
hdem_checkpoint_put(HdemSim *sim, const char *name, HdemCheckpointType type, size_t count,
                    const void *data)
{
  if (!machine_name_ok(sim, name, "checkpoint_put") || !type_ok(sim, type, "checkpoint_put"))
    return HDEM_ERROR;
  Ck *c = sim->checkpoint;
  if (c->load) {
    sim->run.error = g_error_new(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                                 "checkpoint_put: called from restore");
    return HDEM_ERROR;
  }
  char *full = g_strconcat("machine/", name, NULL);
  Kind k = type_kind(type);
  if (H5Lexists(c->file, "machine", H5P_DEFAULT) > 0 && H5Lexists(c->file, full, H5P_DEFAULT) > 0) {
    sim->run.error = g_error_new(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                                 "checkpoint_put: '%s' written twice", name);
    g_free(full);
    return HDEM_ERROR;
  }
  put(c, full, k, data, count * kind_size(k));
  g_free(full);
  return c->error ? HDEM_ERROR : HDEM_OK;
}

int64_t
hdem_checkpoint_count(HdemSim *sim, const char *name)
{
  if (!machine_name_ok(sim, name, "checkpoint_count")) return -1;
  Ck *c = sim->checkpoint;
  if (H5Lexists(c->file, "machine", H5P_DEFAULT) <= 0) return -1;
  char *full = g_strconcat("machine/", name, NULL);
  gint64 n = stored_len(c, full);
  g_free(full);
  return n;
}

int
hdem_checkpoint_get(HdemSim *sim, const char *name, HdemCheckpointType type, size_t count,
                    void *data)
{
  if (!machine_name_ok(sim, name, "checkpoint_get") || !type_ok(sim, type, "checkpoint_get"))
    return HDEM_ERROR;
  Ck *c = sim->checkpoint;
  gint64 n = hdem_checkpoint_count(sim, name);
  if (n < 0 || (size_t)n != count) {
    g_clear_error(&sim->run.error);
    if (n < 0)
      sim->run.error = g_error_new(HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                                   "checkpoint_get: '%s' is not in the checkpoint", name);
    else
      sim->run.error = g_error_new(
          HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
          "checkpoint_get: '%s' holds %" G_GINT64_FORMAT " values, %zu asked for", name, n, count);
    return HDEM_ERROR;
  }
  char *full = g_strconcat("machine/", name, NULL);
  Kind k = type_kind(type);
  get(c, full, k, data, count * kind_size(k));
  g_free(full);
  return c->error ? HDEM_ERROR : HDEM_OK;
}

/* ---------------- reading a saved state (host->import_state) ---------------- */

static void
pairlist_free(HdemPairList *l)
{
  g_free(l->start), g_free(l->j), g_free(l->i), g_free(l->hist), g_free(l->touching);
  g_free(l->cstart), g_free(l->col);
  memset(l, 0, sizeof *l);
}

void
hdem_saved_clear(HdemSaved *s)
{
  hdem_balls_clear(&s->balls);
  hdem_bonds_clear(&s->bonds);
  hdem_clumps_clear(&s->clumps);
  pairlist_free(&s->pairs);
  pairlist_free(&s->walls);
  g_free(s->built_id);
  if (s->prims) g_array_free(s->prims, TRUE);
  for (int k = 0; k < 4; k++)
    if (s->names[k]) g_ptr_array_free(s->names[k], TRUE);
  memset(s, 0, sizeof *s);
}

gboolean
hdem_checkpoint_read_saved(const char *path, HdemSaved *s, GError **error)
{
  memset(s, 0, sizeof *s);
  hid_t f = open_ro(path, error);
  if (f < 0) return FALSE;
  Ck c = {f, -1, TRUE, path, NULL};
  char *fp = hdem_h5_string_attribute(f, ".", "layout");
  check_layout(&c, fp,
               "import it with the hempdem that wrote it, or import its results.h5 (without the "
               "contact history)");
  g_free(fp);
  FIX(&c, "sim/time", K_F64, s->time);
  hdem_balls_init(&s->balls);
  balls(&c, &s->balls);
  guint nh = 0;
  FIX(&c, "neighbor/pairs/n_hist", K_U32, nh);
  s->pairs.n_hist = nh;
  pairlist(&c, "neighbor/pairs", &s->pairs, TRUE);
  nh = 0;
  FIX(&c, "neighbor/walls/n_hist", K_U32, nh);
  s->walls.n_hist = nh;
  pairlist(&c, "neighbor/walls", &s->walls, FALSE);
  FIX(&c, "neighbor/n0", K_I64, s->n0);
  s->n_built = built_ids(&c, &s->balls, s->n0, &s->built_id, 0);
  nh = 0;
  FIX(&c, "bonds/n_hist", K_U32, nh);
  hdem_bonds_init(&s->bonds, nh);
  bonds(&c, &s->bonds);
  hdem_clumps_init(&s->clumps);
  clumps(&c, &s->clumps);
  s->prims = g_array_new(FALSE, TRUE, sizeof(HdemPrimitive));
  garray(&c, "walls/prims", K_U8, s->prims);
  static const char *const lists[4] = {"names/materials", "names/bond_types", "names/bond_models",
                                       "names/classes"};
  for (int k = 0; k < 4; k++) {
    s->names[k] = g_ptr_array_new_with_free_func(g_free);
    strings(&c, lists[k], s->names[k]);
  }
  FIX(&c, "names/n_contact_models", K_I64, s->n_contact_models);
  H5Fclose(f);
  if (c.error) {
    g_propagate_error(error, c.error);
    hdem_saved_clear(s);
    return FALSE;
  }
  return TRUE;
}
