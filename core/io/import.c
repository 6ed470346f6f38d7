/* import.c — a new experiment starting from a saved state (see import.h). */
#include "io/import.h"

#include <hdf5.h>
#include <math.h>
#include <string.h>

#include "engine/messages.h"
#include "engine/outflow.h"
#include "io/checkpoint.h"

/* An error located at the entry's key `key` (the entry itself when absent). */
static void import_fail(GError **error, const HdemImport *spec, const char *key, const char *fmt,
                        ...) G_GNUC_PRINTF(4, 5);

static void
import_fail(GError **error, const HdemImport *spec, const char *key, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  char *msg = g_strdup_vprintf(fmt, ap);
  va_end(ap);
  const HdemNode *at = spec->node;
  if (at && key && hdem_node_lookup(at, key)) at = hdem_node_lookup(at, key);
  if (at)
    hdem_node_set_error(error, at, "%s", msg);
  else
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID, "import: %s", msg);
  g_free(msg);
}

/* The name a saved material has here (after `materials:` renames). */
static const char *
renamed(const HdemImport *spec, const char *name)
{
  for (size_t k = 0; k < spec->n_renames; k++)
    if (strcmp(spec->rename_from[k], name) == 0) return spec->rename_to[k];
  return name;
}

/* saved material index -> this experiment's, for the materials the balls use. */
static gint32 *
map_materials(HdemSim *sim, const HdemImport *spec, const char *path, GPtrArray *names,
              const int32_t *material, gint64 n, GError **error)
{
  gint32 *map = g_new(gint32, MAX(names->len, 1));
  for (guint k = 0; k < names->len; k++) map[k] = -2; /* unused */
  for (gint64 i = 0; i < n; i++) {
    gint32 m = material[i];
    if (m < 0 || (guint)m >= names->len) {
      import_fail(error, spec, "from",
                  "%s: ball %" G_GINT64_FORMAT " has material index %d, "
                  "but the file names %u materials (damaged?)",
                  path, i, m, names->len);
      g_free(map);
      return NULL;
    }
    if (map[m] != -2) continue;
    const char *saved = g_ptr_array_index(names, m), *here = renamed(spec, saved);
    map[m] = hdem_materials_find(&sim->materials, here);
    if (map[m] < 0) {
      if (here != saved)
        import_fail(error, spec, "materials",
                    "the saved material '%s' is mapped to '%s', which is not under this "
                    "experiment's materials: declare materials.%s or map '%s' to one of them",
                    saved, here, here, saved);
      else
        import_fail(error, spec, "from",
                    "the balls of %s have the material '%s', which is not under this "
                    "experiment's materials: declare materials.%s, or map it with "
                    "`materials: {%s: NAME}`",
                    path, saved, saved, saved);
      g_free(map);
      return NULL;
    }
  }
  for (size_t k = 0; k < spec->n_renames; k++) {
    gboolean known = FALSE;
    for (guint m = 0; m < names->len && !known; m++)
      known = strcmp(g_ptr_array_index(names, m), spec->rename_from[k]) == 0;
    if (!known) {
      import_fail(error, spec, "materials", "%s has no material '%s' to map", path,
                  spec->rename_from[k]);
      g_free(map);
      return NULL;
    }
  }
  return map;
}

/* The bond type of this experiment named `name`, -1 if none. */
static gint16
bond_type_here(HdemSim *sim, const char *name)
{
  for (guint k = sim->n_contact_models; name && k < sim->models->len; k++) {
    const HdemModel *m = g_ptr_array_index(sim->models, k);
    if (m->name && strcmp(m->name, name) == 0) return (gint16)k;
  }
  return -1;
}

/* Balls as saved: arrays of n (flags, pclass, class_names may be NULL). */
typedef struct {
  gint64 n;
  const int64_t *id;
  const double (*x)[3], (*v)[3], (*w)[3];
  const double *radius;
  const int32_t *material;
  const int64_t *cluster;
  const uint32_t *flags;
  const int32_t *pclass;
  GPtrArray *class_names;
  const gboolean *skip; /* balls not to import (marked for removal), or NULL */
} Saved;

/* Adds the balls; `index` (length n) receives each one's new index, -1 if skipped. */
static gboolean
add_balls(HdemSim *sim, HdemImport *spec, const Saved *s, const gint32 *mat, gint64 *index,
          GError **error)
{
  GHashTable *clusters = g_hash_table_new_full(g_int64_hash, g_int64_equal, g_free, g_free);
  spec->first_ball = sim->balls.n;
  gboolean ok = TRUE;
  for (gint64 i = 0; i < s->n && ok; i++) {
    index[i] = -1;
    if (s->skip && s->skip[i]) continue;
    HdemBallInit b = {sizeof b};
    for (int a = 0; a < 3; a++) {
      b.position[a] = s->x[i][a] + spec->offset[a];
      b.velocity[a] = s->v[i][a];
      b.angular_velocity[a] = s->w[i][a];
    }
    b.radius = s->radius[i];
    b.material = mat[s->material[i]];
    b.cluster = -1;
    if (s->cluster[i] >= 0) { /* a fresh id per saved cluster */
      gint64 *c = g_hash_table_lookup(clusters, &s->cluster[i]);
      if (!c) {
        c = g_new(gint64, 1);
        *c = sim->build.next_cluster++;
        g_hash_table_insert(clusters, g_memdup2(&s->cluster[i], sizeof(gint64)), c);
      }
      b.cluster = *c;
    }
    b.flags = s->flags ? s->flags[i] : 0;
    if (s->pclass && s->pclass[i] >= 0 && (guint)s->pclass[i] < s->class_names->len)
      b.particle_class = g_ptr_array_index(s->class_names, s->pclass[i]);
    index[i] = hdem_sim_add_ball(sim, &b, error);
    ok = index[i] >= 0;
    if (!ok) {
      GError *e = *error;
      *error = NULL;
      import_fail(error, spec, "from", "saved ball id %" G_GINT64_FORMAT ": %s", s->id[i],
                  e->message);
      g_error_free(e);
    }
  }
  spec->n_balls = sim->balls.n - spec->first_ball;
  g_hash_table_destroy(clusters);
  return ok;
}

/* Installs bond (a, b) (new indices) of type `type`; returns its index or -1. */
static gint64
add_bond(HdemSim *sim, gint16 type, gint64 a, gint64 b)
{
  if (a < 0 || b < 0 || a == b) return -1;
  hdem_bonds_index(&sim->bonds, hdem_sim_store_len(sim));
  if (hdem_bonds_has(&sim->bonds, a, b)) return -1;
  sim->run.dt_stale = TRUE; /* bond stiffness enters the time step */
  return hdem_bonds_add(&sim->bonds, a, b, type);
}

/* ---------------- results.h5 ---------------- */

static gboolean
read_dataset(hid_t f, const char *path, const char *name, hid_t type, gsize count, void *buf,
             const char *file, GError **error)
{
  char full[128];
  g_snprintf(full, sizeof full, "%s/%s", path, name);
  hid_t d = H5Lexists(f, full, H5P_DEFAULT) > 0 ? H5Dopen2(f, full, H5P_DEFAULT) : -1;
  gboolean ok = d >= 0;
  if (ok) {
    hid_t sp = H5Dget_space(d);
    ok = (gsize)H5Sget_simple_extent_npoints(sp) == count;
    H5Sclose(sp);
  }
  ok = ok && (count == 0 || H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0);
  if (d >= 0) H5Dclose(d);
  if (!ok)
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "%s: cannot read %s (%" G_GSIZE_FORMAT " values expected)", file, full, count);
  return ok;
}

/* Rows of a 1-D or 2-D dataset, -1 if absent. */
static gint64
dataset_rows(hid_t f, const char *full)
{
  if (H5Lexists(f, full, H5P_DEFAULT) <= 0) return -1;
  hid_t d = H5Dopen2(f, full, H5P_DEFAULT);
  if (d < 0) return -1;
  hid_t sp = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(sp, dims, NULL);
  H5Sclose(sp);
  H5Dclose(d);
  return (gint64)dims[0];
}

/* A 1-D dataset of variable-length strings, NULL if absent. */
static GPtrArray *
read_strings(hid_t f, const char *full)
{
  gint64 n = dataset_rows(f, full);
  if (n < 0) return NULL;
  hid_t d = H5Dopen2(f, full, H5P_DEFAULT);
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  char **buf = g_new0(char *, MAX(n, 1));
  GPtrArray *out = NULL;
  if (n == 0 || H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0) {
    out = g_ptr_array_new_with_free_func(g_free);
    for (gint64 k = 0; k < n; k++) g_ptr_array_add(out, g_strdup(buf[k] ? buf[k] : ""));
    for (gint64 k = 0; k < n; k++) H5free_memory(buf[k]);
  }
  g_free(buf);
  H5Tclose(t);
  H5Dclose(d);
  return out;
}

/* The keys of the map `key` of the run's experiment (/config yaml). */
static GPtrArray *
config_keys(hid_t f, const char *key)
{
  char *yaml = hdem_h5_string_attribute(f, "/config", "yaml");
  HdemNode *root = yaml ? hdem_config_load_string(yaml, "/config", NULL) : NULL;
  g_free(yaml);
  if (!root) return NULL;
  GPtrArray *out = g_ptr_array_new_with_free_func(g_free);
  HdemNode *map = hdem_node_lookup(root, key);
  if (map && map->kind == HDEM_NODE_MAP)
    for (guint k = 0; k < map->keys->len; k++)
      g_ptr_array_add(out, g_strdup(((HdemNode *)g_ptr_array_index(map->keys, k))->text));
  hdem_node_free(root);
  return out;
}

static gboolean
import_results(HdemSim *sim, HdemImport *spec, const char *path, hid_t f, GError **error)
{
  if (spec->contacts) {
    import_fail(error, spec, "contacts",
                "%s holds no contact history: `contacts: true` needs a checkpoint.h5 (run the "
                "source with output.checkpoint_every and import DIR/checkpoint.h5), or drop it",
                path);
    return FALSE;
  }
  /* the snapshots, by index */
  gint64 last = -1, count = 0;
  hid_t g =
      H5Lexists(f, "/snapshots", H5P_DEFAULT) > 0 ? H5Gopen2(f, "/snapshots", H5P_DEFAULT) : -1;
  if (g >= 0) {
    H5G_info_t info;
    H5Gget_info(g, &info);
    for (hsize_t k = 0; k < info.nlinks; k++) {
      char name[64];
      H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
      gint64 v = g_ascii_strtoll(name, NULL, 10);
      last = MAX(last, v);
      count++;
    }
    H5Gclose(g);
  }
  if (count == 0) {
    import_fail(error, spec, "from",
                "%s has no snapshots to import (was output.snapshot_every "
                "set in the run that wrote it?)",
                path);
    return FALSE;
  }
  gint64 want = spec->snapshot < 0 ? last : spec->snapshot;
  char snap[64];
  g_snprintf(snap, sizeof snap, "/snapshots/%06" G_GINT64_FORMAT, want);
  if (want > last || H5Lexists(f, snap, H5P_DEFAULT) <= 0) {
    import_fail(error, spec, "snapshot",
                "%s has no snapshot %" G_GINT64_FORMAT ": it holds %" G_GINT64_FORMAT
                " snapshots, 0 .. %" G_GINT64_FORMAT " (give one of them, or `last`)",
                path, want, count, last);
    return FALSE;
  }
  char idpath[96];
  g_snprintf(idpath, sizeof idpath, "%s/id", snap);
  gint64 n = dataset_rows(f, idpath);
  if (n < 0) {
    import_fail(error, spec, "from", "%s: %s has no balls (no id dataset)", path, snap);
    return FALSE;
  }
  gsize N = (gsize)n, M = MAX(N, 1);
  int64_t *id = g_new(int64_t, M), *cluster = g_new(int64_t, M);
  double(*x)[3] = g_malloc_n(M, sizeof *x), (*v)[3] = g_malloc_n(M, sizeof *v),
  (*w)[3] = g_malloc_n(M, sizeof *w);
  double *radius = g_new(double, M);
  int32_t *material = g_new(int32_t, M);
  gint64 *index = g_new(gint64, M);
  gint32 *mat = NULL;
  GError *e = NULL;
  gboolean ok = read_dataset(f, snap, "id", H5T_NATIVE_INT64, N, id, path, &e) &&
                read_dataset(f, snap, "position", H5T_NATIVE_DOUBLE, 3 * N, x, path, &e) &&
                read_dataset(f, snap, "velocity", H5T_NATIVE_DOUBLE, 3 * N, v, path, &e) &&
                read_dataset(f, snap, "angular_velocity", H5T_NATIVE_DOUBLE, 3 * N, w, path, &e) &&
                read_dataset(f, snap, "radius", H5T_NATIVE_DOUBLE, N, radius, path, &e) &&
                read_dataset(f, snap, "material", H5T_NATIVE_INT32, N, material, path, &e) &&
                read_dataset(f, snap, "cluster", H5T_NATIVE_INT64, N, cluster, path, &e);
  if (!ok) {
    import_fail(error, spec, "from", "%s", e->message);
    g_error_free(e);
  }
  GPtrArray *names = ok ? read_strings(f, "/materials") : NULL;
  if (ok && !names) names = config_keys(f, "materials");
  if (ok && !names) {
    import_fail(error, spec, "from", "%s names no materials (no /materials, no /config)", path);
    ok = FALSE;
  }
  ok = ok && (mat = map_materials(sim, spec, path, names, material, n, error)) != NULL;
  if (ok) {
    hid_t sg = H5Gopen2(f, snap, H5P_DEFAULT);
    double t = NAN;
    if (sg >= 0 && H5Aexists(sg, "time") > 0) {
      hid_t a = H5Aopen(sg, "time", H5P_DEFAULT);
      H5Aread(a, H5T_NATIVE_DOUBLE, &t);
      H5Aclose(a);
    }
    if (sg >= 0) H5Gclose(sg);
    spec->time = t;
    Saved s = {n,
               id,
               (const double(*)[3])x,
               (const double(*)[3])v,
               (const double(*)[3])w,
               radius,
               material,
               cluster,
               NULL,
               NULL,
               NULL,
               NULL};
    ok = add_balls(sim, spec, &s, mat, index, error);
  }
  /* the intact bonds of that snapshot */
  char bpath[64];
  g_snprintf(bpath, sizeof bpath, "/bonds/%06" G_GINT64_FORMAT, want);
  char bi_path[96];
  g_snprintf(bi_path, sizeof bi_path, "%s/i", bpath);
  gint64 nb = ok ? dataset_rows(f, bi_path) : -1;
  if (nb > 0) {
    gsize B = (gsize)nb;
    int64_t *bi = g_new(int64_t, B), *bj = g_new(int64_t, B);
    int32_t *state = g_new(int32_t, B);
    ok = read_dataset(f, bpath, "i", H5T_NATIVE_INT64, B, bi, path, &e) &&
         read_dataset(f, bpath, "j", H5T_NATIVE_INT64, B, bj, path, &e) &&
         read_dataset(f, bpath, "state", H5T_NATIVE_INT32, B, state, path, &e);
    if (!ok) {
      import_fail(error, spec, "from", "%s", e->message);
      g_error_free(e);
    }
    /* /bonds/ does not record the type: the run's one bond type */
    GPtrArray *types = ok ? config_keys(f, "bonds") : NULL;
    gint64 intact = 0;
    for (gsize k = 0; k < B; k++) intact += state[k] == 0;
    gint16 type = -1;
    if (ok && intact > 0) {
      if (!types || types->len != 1)
        hdem_sim_warn(sim,
                      "import: %s records its %" G_GINT64_FORMAT " intact bonds without their "
                      "type and the run declared %u bond types: not re-installed (import its "
                      "checkpoint.h5, which keeps the types)",
                      path, intact, types ? types->len : 0);
      else if ((type = bond_type_here(sim, g_ptr_array_index(types, 0))) < 0)
        hdem_sim_warn(sim,
                      "import: %" G_GINT64_FORMAT " intact bonds of type '%s' not re-installed: "
                      "declare bonds.%s in this experiment to keep them",
                      intact, (char *)g_ptr_array_index(types, 0),
                      (char *)g_ptr_array_index(types, 0));
    }
    if (type >= 0) {
      GHashTable *by_id = g_hash_table_new(g_int64_hash, g_int64_equal);
      for (gsize k = 0; k < N; k++) g_hash_table_insert(by_id, &id[k], &index[k]);
      for (gsize k = 0; k < B; k++) {
        if (state[k] != 0) continue;
        gint64 *a = g_hash_table_lookup(by_id, &bi[k]), *b = g_hash_table_lookup(by_id, &bj[k]);
        if (a && b && add_bond(sim, type, *a, *b) >= 0) spec->n_bonds++;
      }
      g_hash_table_destroy(by_id);
    }
    if (types) g_ptr_array_free(types, TRUE);
    g_free(bi), g_free(bj), g_free(state);
  }
  if (names) g_ptr_array_free(names, TRUE);
  g_free(id), g_free(cluster), g_free(x), g_free(v), g_free(w), g_free(radius), g_free(material);
  g_free(index), g_free(mat);
  return ok;
}

/* ---------------- checkpoint.h5 ---------------- */

/* The primitive of this experiment equal to saved primitive p (type, side and
 * geometry to 1e-12 of its size), -1 if none. */
static gint32
same_primitive(const HdemWalls *W, const HdemPrimitive *p)
{
  for (guint k = 0; k < W->prims->len; k++) {
    const HdemPrimitive *q = &g_array_index(W->prims, HdemPrimitive, k);
    if (q->type != p->type || q->side != p->side) continue;
    double scale = 1e-300, diff = 0;
    const double *a[] = {p->p, p->n, p->u, p->q}, *b[] = {q->p, q->n, q->u, q->q};
    for (int v = 0; v < 4; v++)
      for (int d = 0; d < 3; d++) {
        scale = MAX(scale, fabs(a[v][d]));
        diff = MAX(diff, fabs(a[v][d] - b[v][d]));
      }
    scale = MAX(scale, MAX(fabs(p->a), fabs(p->b)));
    diff = MAX(diff, MAX(fabs(p->a - q->a), fabs(p->b - q->b)));
    if (diff <= 1e-12 * scale) return (gint32)k;
  }
  return -1;
}

static gboolean
import_checkpoint(HdemSim *sim, HdemImport *spec, const char *path, GError **error)
{
  if (spec->snapshot >= 0) {
    import_fail(error, spec, "snapshot",
                "%s is a checkpoint: it holds one state, the run's last; `snapshot:` selects "
                "a snapshot of a results.h5",
                path);
    return FALSE;
  }
  HdemSaved S;
  GError *e = NULL;
  if (!hdem_checkpoint_read_saved(path, &S, &e)) {
    import_fail(error, spec, "from", "%s", e->message);
    g_error_free(e);
    return FALSE;
  }
  spec->time = S.time;
  HdemBalls *B = &S.balls;
  gint64 n = B->n, *index = g_new(gint64, MAX(n, 1));
  gboolean ok = TRUE;
  guint nh = 0; /* what the lists will carry (experiment.c sets them up after create) */
  for (guint m = 0; m < sim->n_contact_models; m++)
    nh = MAX(nh, ((HdemModel *)g_ptr_array_index(sim->models, m))->n_history);
  if (spec->contacts && S.pairs.n_hist != nh) {
    import_fail(error, spec, "contacts",
                "%s: its contacts carry %u history fields, this experiment's contact models "
                "%u: the contact history needs the same contact models (or drop `contacts:`)",
                path, S.pairs.n_hist, nh);
    ok = FALSE;
  }
  gint32 *mat = ok ? map_materials(sim, spec, path, S.names[0], B->material, n, error) : NULL;
  ok = ok && mat;
  if (ok) {
    Saved s = {n,
               B->id,
               (const double(*)[3])B->x,
               (const double(*)[3])B->v,
               (const double(*)[3])B->w,
               B->radius,
               B->material,
               B->cluster,
               B->flags,
               B->pclass,
               S.names[3],
               B->doomed};
    ok = add_balls(sim, spec, &s, mat, index, error);
  }
  /* saved id -> new index */
  GHashTable *by_id = g_hash_table_new(g_int64_hash, g_int64_equal);
  for (gint64 i = 0; ok && i < n; i++) g_hash_table_insert(by_id, &B->id[i], &index[i]);
  /* clumps: the rigid bodies as they were */
  HdemClumps *C = &S.clumps, *Cn = &sim->clumps;
  for (gint64 c = 0; ok && c < C->n; c++) {
    if (C->released[c]) continue;
    double x[3];
    for (int a = 0; a < 3; a++) x[a] = C->x[c][a] + spec->offset[a];
    gint64 cluster = -1, nc = -1;
    for (gint64 m = C->start[c]; m < C->start[c + 1]; m++) {
      gint64 *i = g_hash_table_lookup(by_id, &g_array_index(C->member, int64_t, m));
      if (!i || *i < 0) continue;
      if (nc < 0) {
        cluster = sim->balls.cluster[*i];
        nc = hdem_clumps_add(Cn, x, C->q[c], C->I[c], C->mass[c], cluster);
        memcpy(Cn->v[nc], C->v[c], sizeof Cn->v[nc]);
        memcpy(Cn->L[nc], C->L[c], sizeof Cn->L[nc]);
        hdem_clumps_update_spin(Cn, nc);
        spec->n_clumps++;
      }
      gint64 src = (gint64)(i - index); /* the saved member: its body-frame position */
      memcpy(sim->balls.rel[*i], B->rel[src], sizeof sim->balls.rel[*i]);
      sim->balls.clump[*i] = nc;
      hdem_clumps_add_member(Cn, nc, sim->balls.id[*i]);
    }
  }
  /* bonds, by type name */
  GHashTable *missing = g_hash_table_new(g_str_hash, g_str_equal);
  HdemBonds *Bd = &S.bonds;
  for (gint64 k = 0; ok && k < Bd->n; k++) {
    if (Bd->status[k] != 0) continue;
    gint64 t = Bd->type[k] - S.n_contact_models;
    const char *name =
        t >= 0 && (guint)t < S.names[1]->len ? g_ptr_array_index(S.names[1], t) : NULL;
    gint16 type = bond_type_here(sim, name);
    if (type < 0) {
      if (name) g_hash_table_add(missing, (char *)name);
      continue;
    }
    gint64 a = index[Bd->i[k]], b = index[Bd->j[k]];
    gint64 nk = add_bond(sim, type, a, b);
    if (nk < 0) continue;
    spec->n_bonds++;
    const HdemModel *m = g_ptr_array_index(sim->models, type);
    if (spec->contacts && Bd->n_hist == sim->bonds.n_hist &&
        strcmp(m->cls->name, g_ptr_array_index(S.names[2], t)) == 0)
      memcpy(&sim->bonds.hist[nk * sim->bonds.n_hist], &Bd->hist[k * Bd->n_hist],
             Bd->n_hist * sizeof(double));
  }
  GHashTableIter it;
  gpointer key;
  g_hash_table_iter_init(&it, missing);
  while (g_hash_table_iter_next(&it, &key, NULL))
    hdem_sim_warn(sim,
                  "import: the intact bonds of type '%s' in %s were not re-installed: declare "
                  "bonds.%s in this experiment to keep them",
                  (char *)key, path, (char *)key);
  g_hash_table_destroy(missing);
  /* the contact history of touching pairs, installed by the first neighbour build */
  if (ok && spec->contacts) {
    HdemPendingHistory *p = sim->build.pending_history;
    if (!p) {
      p = g_new0(HdemPendingHistory, 1);
      p->n_pair = S.pairs.n_hist;
      p->n_wall = S.walls.n_hist;
      p->pair_ids = g_array_new(FALSE, FALSE, sizeof(gint64));
      p->pair_hist = g_array_new(FALSE, FALSE, sizeof(double));
      p->wall_ids = g_array_new(FALSE, FALSE, sizeof(gint64));
      p->wall_hist = g_array_new(FALSE, FALSE, sizeof(double));
      sim->build.pending_history = p;
    }
    /* list index (at the last rebuild) -> saved ball -> new ball id */
#define NEW_ID(k)                                                                                  \
  ({                                                                                               \
    gint64 s_ = (k) < S.n_built ? hdem_balls_index(&S.balls, S.built_id[(k)]) : (k);               \
    (s_ >= 0 && s_ < n && index[s_] >= 0) ? sim->balls.id[index[s_]] : (gint64)-1;                 \
  })
    for (gint64 k = 0; k < S.pairs.n; k++) {
      if (!S.pairs.touching[k]) continue;
      gint64 ids[2] = {NEW_ID((gint64)S.pairs.i[k]), NEW_ID((gint64)S.pairs.j[k])};
      if (ids[0] < 0 || ids[1] < 0) continue;
      g_array_append_vals(p->pair_ids, ids, 2);
      g_array_append_vals(p->pair_hist, &S.pairs.hist[k * S.pairs.n_hist], S.pairs.n_hist);
      spec->n_contacts++;
    }
    gint32 *prim = g_new(gint32, MAX(S.prims->len, 1));
    for (guint k = 0; k < S.prims->len; k++)
      prim[k] = same_primitive(&sim->walls, &g_array_index(S.prims, HdemPrimitive, k));
    gint64 dropped = 0;
    for (gint64 k = 0; k < S.walls.n; k++) {
      if (!S.walls.touching[k]) continue;
      gint64 ids[2] = {NEW_ID((gint64)S.walls.i[k]), -1};
      gint32 pk = S.walls.j[k];
      ids[1] = pk >= 0 && (guint)pk < S.prims->len ? prim[pk] : -1;
      if (ids[0] < 0) continue;
      if (ids[1] < 0 || spec->offset[0] != 0 || spec->offset[1] != 0 || spec->offset[2] != 0) {
        dropped++;
        continue;
      }
      g_array_append_vals(p->wall_ids, ids, 2);
      g_array_append_vals(p->wall_hist, &S.walls.hist[k * S.walls.n_hist], S.walls.n_hist);
      spec->n_contacts++;
    }
#undef NEW_ID
    g_free(prim);
    if (dropped > 0)
      hdem_sim_warn(
          sim,
          "import: %" G_GINT64_FORMAT " ball-wall contacts of %s start without their "
          "history: this experiment has no wall surface where they touched%s",
          dropped, path,
          spec->offset[0] || spec->offset[1] || spec->offset[2] ? " (the balls are offset)" : "");
  }
  g_hash_table_destroy(by_id);
  g_free(index);
  g_free(mat);
  hdem_saved_clear(&S);
  return ok;
}

gboolean
hdem_import_state(HdemSim *sim, HdemImport *spec, GError **error)
{
  spec->first_ball = sim->balls.n;
  spec->n_balls = spec->n_clumps = spec->n_bonds = spec->n_contacts = 0;
  spec->time = NAN;
  if (sim->domain) {
    import_fail(error, spec, "from",
                "importing a saved state into a run over MPI ranks is not supported yet: run "
                "this experiment without mpirun");
    return FALSE;
  }
  if (!spec->from || !*spec->from) {
    import_fail(error, spec, "from",
                "give `from:`, a results.h5, a checkpoint.h5 or a run "
                "directory");
    return FALSE;
  }
  char *path = g_file_test(spec->from, G_FILE_TEST_IS_DIR)
                   ? g_build_filename(spec->from, "results.h5", NULL)
                   : g_strdup(spec->from);
  if (!g_file_test(path, G_FILE_TEST_IS_REGULAR)) {
    import_fail(error, spec, "from",
                "no file %s: give a run's results.h5, its checkpoint.h5 or its directory%s", path,
                g_file_test(spec->from, G_FILE_TEST_IS_DIR) ? " (this directory holds no "
                                                              "results.h5)"
                                                            : "");
    g_free(path);
    return FALSE;
  }
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  gboolean ok = FALSE;
  if (f < 0) {
    import_fail(error, spec, "from",
                "%s is not an HDF5 file (give a results.h5 or a "
                "checkpoint.h5)",
                path);
  } else if (H5Aexists(f, "layout") > 0) { /* a checkpoint */
    H5Fclose(f);
    f = -1;
    ok = import_checkpoint(sim, spec, path, error);
  } else if (H5Lexists(f, "/snapshots", H5P_DEFAULT) > 0) {
    ok = import_results(sim, spec, path, f, error);
  } else {
    import_fail(error, spec, "from",
                "%s is neither a results.h5 (no /snapshots) nor a "
                "checkpoint.h5",
                path);
  }
  if (f >= 0) H5Fclose(f);
  g_free(path);
  return ok;
}
