/* vtk.c — VTK XML PolyData (.vtp) and ParaView collections (.pvd), see vtk.h. */
#include "io/vtk.h"

#include <errno.h>
#include <math.h>
#include <glib/gstdio.h>
#include <string.h>

#include "engine/geometry.h"
#include "engine/vec3.h"

#define CIRCLE_SEGMENTS 48

typedef struct {
  int index;
  double time;
  gboolean bonds, walls;
} Entry;

struct HdemVtk {
  char *dir;       /* the run's output directory */
  GArray *entries; /* Entry, one per snapshot written */
};

/* One .vtp being built: the XML text and the appended raw data. */
typedef struct {
  GString *xml;
  GByteArray *data;
} Vtp;

static void
vtp_begin(Vtp *v)
{
  v->xml = g_string_new("<?xml version=\"1.0\"?>\n");
  v->data = g_byte_array_new();
  g_string_append_printf(v->xml,
                         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"%s\" "
                         "header_type=\"UInt64\">\n<PolyData>\n",
                         G_BYTE_ORDER == G_LITTLE_ENDIAN ? "LittleEndian" : "BigEndian");
}

/* A DataArray referring to the next block of appended data (a UInt64 byte
 * count, then the values). */
static void
vtp_array(Vtp *v, const char *type, const char *name, int components, const void *values,
          gsize bytes)
{
  g_string_append_printf(v->xml,
                         "<DataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\" "
                         "format=\"appended\" offset=\"%u\"/>\n",
                         type, name, components, v->data->len);
  guint64 n = bytes;
  g_byte_array_append(v->data, (const guint8 *)&n, sizeof n);
  if (bytes > 0) g_byte_array_append(v->data, values, (guint)bytes);
}

/* A cell section (Verts, Lines, Polys) from its connectivity and offsets. */
static void
vtp_cells(Vtp *v, const char *section, const GArray *conn, const GArray *offsets)
{
  g_string_append_printf(v->xml, "<%s>\n", section);
  vtp_array(v, "Int64", "connectivity", 1, conn->data, conn->len * sizeof(gint64));
  vtp_array(v, "Int64", "offsets", 1, offsets->data, offsets->len * sizeof(gint64));
  g_string_append_printf(v->xml, "</%s>\n", section);
}

/* Closes the XML, appends the data and writes the file atomically. */
static gboolean
vtp_finish(Vtp *v, const char *path, GError **error)
{
  g_string_append(v->xml, "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_");
  g_string_append_len(v->xml, (const char *)v->data->data, v->data->len);
  g_string_append(v->xml, "\n</AppendedData>\n</VTKFile>\n");
  GError *local = NULL;
  gboolean ok = g_file_set_contents_full(path, v->xml->str, (gssize)v->xml->len,
                                         G_FILE_SET_CONTENTS_CONSISTENT, 0666, &local);
  if (!ok) g_propagate_prefixed_error(error, local, "%s: cannot write: ", path);
  g_string_free(v->xml, TRUE);
  g_byte_array_free(v->data, TRUE);
  return ok;
}

static void
append_cell(GArray *conn, GArray *offsets, const gint64 *points, int n)
{
  g_array_append_vals(conn, points, n);
  gint64 end = conn->len;
  g_array_append_val(offsets, end);
}

static char *
file_path(HdemVtk *vtk, const char *kind, int index)
{
  char name[64];
  g_snprintf(name, sizeof name, "%s_%06d.vtp", kind, index);
  return g_build_filename(vtk->dir, "vtk", name, NULL);
}

/* An XML-safe string array (VTK: the bytes of each string as integers, each ended by 0). */
static void
append_string_array(GString *xml, const char *name, const char *const *strings, guint n)
{
  g_string_append_printf(xml,
                         "<FieldData>\n<Array type=\"String\" Name=\"%s\" NumberOfTuples=\"%u\" "
                         "format=\"ascii\">\n",
                         name, n);
  for (guint k = 0; k < n; k++) {
    for (const guchar *c = (const guchar *)strings[k]; *c; c++)
      g_string_append_printf(xml, "%u ", *c);
    g_string_append(xml, "0\n");
  }
  g_string_append(xml, "</Array>\n</FieldData>\n");
}

static gboolean
write_particles(HdemVtk *vtk, HdemSim *sim, int index, GError **error)
{
  const HdemBalls *B = &sim->balls;
  gsize n = (gsize)B->n;
  gint64 *frag = g_new(gint64, MAX(n, 1));
  hdem_bonds_fragments(&sim->bonds, B->n, B->cluster, frag);
  GArray *conn = g_array_sized_new(FALSE, FALSE, sizeof(gint64), (guint)n);
  GArray *offsets = g_array_sized_new(FALSE, FALSE, sizeof(gint64), (guint)n);
  for (gint64 i = 0; i < B->n; i++) append_cell(conn, offsets, &i, 1);
  Vtp v;
  vtp_begin(&v);
  /* `material` indexes these */
  append_string_array(v.xml, "material_names", (const char *const *)sim->materials.names,
                      (guint)sim->materials.n);
  g_string_append_printf(v.xml,
                         "<Piece NumberOfPoints=\"%" G_GSIZE_FORMAT
                         "\" NumberOfVerts=\"%" G_GSIZE_FORMAT
                         "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                         n, n);
  g_string_append(v.xml, "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n");
  vtp_array(&v, "Float64", "radius", 1, B->radius, n * sizeof(double));
  vtp_array(&v, "Float64", "velocity", 3, B->v, n * sizeof(double[3]));
  vtp_array(&v, "Float64", "angular_velocity", 3, B->w, n * sizeof(double[3]));
  vtp_array(&v, "Int64", "id", 1, B->id, n * sizeof(int64_t));
  vtp_array(&v, "Int32", "material", 1, B->material, n * sizeof(int32_t));
  vtp_array(&v, "Int64", "cluster", 1, B->cluster, n * sizeof(int64_t));
  vtp_array(&v, "Int64", "fragment", 1, frag, n * sizeof(gint64));
  g_string_append(v.xml, "</PointData>\n<Points>\n");
  vtp_array(&v, "Float64", "Points", 3, B->x, n * sizeof(double[3]));
  g_string_append(v.xml, "</Points>\n");
  vtp_cells(&v, "Verts", conn, offsets);
  char *path = file_path(vtk, "particles", index);
  gboolean ok = vtp_finish(&v, path, error);
  g_free(path);
  g_free(frag);
  g_array_free(conn, TRUE);
  g_array_free(offsets, TRUE);
  return ok;
}

/* Every bond installed so far, as in /bonds/<index>: intact ones, then the
 * breaks in order; a bond whose balls left the run is skipped. */
static gboolean
write_bonds(HdemVtk *vtk, HdemSim *sim, int index, GError **error)
{
  const HdemBalls *B = &sim->balls;
  const HdemBonds *Bd = &sim->bonds;
  GArray *conn = g_array_new(FALSE, FALSE, sizeof(gint64));
  GArray *offsets = g_array_new(FALSE, FALSE, sizeof(gint64));
  GArray *state = g_array_new(FALSE, FALSE, sizeof(int32_t));
  for (gint64 k = 0; k < Bd->n; k++) {
    gint64 ends[2] = {Bd->i[k], Bd->j[k]};
    int32_t s = 0;
    append_cell(conn, offsets, ends, 2);
    g_array_append_val(state, s);
  }
  for (guint k = 0; k < Bd->breaks->len; k++) {
    const HdemBondBreak *br = &g_array_index(Bd->breaks, HdemBondBreak, k);
    gint64 ends[2] = {hdem_sim_ball_index(sim, br->id_i), hdem_sim_ball_index(sim, br->id_j)};
    if (ends[0] < 0 || ends[1] < 0) continue;
    append_cell(conn, offsets, ends, 2);
    g_array_append_val(state, br->mode);
  }
  gsize n = (gsize)B->n;
  Vtp v;
  vtp_begin(&v);
  g_string_append_printf(v.xml,
                         "<Piece NumberOfPoints=\"%" G_GSIZE_FORMAT "\" NumberOfVerts=\"0\" "
                         "NumberOfLines=\"%u\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                         n, state->len);
  g_string_append(v.xml, "<CellData Scalars=\"state\">\n");
  vtp_array(&v, "Int32", "state", 1, state->data, state->len * sizeof(int32_t));
  g_string_append(v.xml, "</CellData>\n<Points>\n");
  vtp_array(&v, "Float64", "Points", 3, B->x, n * sizeof(double[3]));
  g_string_append(v.xml, "</Points>\n");
  vtp_cells(&v, "Lines", conn, offsets);
  char *path = file_path(vtk, "bonds", index);
  gboolean ok = vtp_finish(&v, path, error);
  g_free(path);
  g_array_free(conn, TRUE);
  g_array_free(offsets, TRUE);
  g_array_free(state, TRUE);
  return ok;
}

/* The cells of the walls file: lines first, then polygons (VTK's cell order). */
typedef struct {
  GArray *points;                /* double[3] */
  GArray *line_conn, *line_off;  /* gint64 */
  GArray *poly_conn, *poly_off;  /* gint64 */
  GArray *line_wall, *line_type; /* int32_t per line */
  GArray *poly_wall, *poly_type; /* int32_t per polygon */
  int32_t wall, type;            /* of the primitive being added */
} Surface;

static gint64
add_point(Surface *s, const double x[3])
{
  g_array_append_vals(s->points, x, 1);
  return (gint64)s->points->len - 1;
}

static void
add_poly(Surface *s, const gint64 *pts, int n)
{
  append_cell(s->poly_conn, s->poly_off, pts, n);
  g_array_append_val(s->poly_wall, s->wall);
  g_array_append_val(s->poly_type, s->type);
}

/* Unit vectors e1, e2 with (e1, e2, n) right-handed and orthonormal. */
static void
plane_basis(const double n[3], double e1[3], double e2[3])
{
  double ref[3] = {0, 0, 0};
  int k = fabs(n[0]) <= fabs(n[1]) && fabs(n[0]) <= fabs(n[2]) ? 0
          : fabs(n[1]) <= fabs(n[2])                           ? 1
                                                               : 2;
  ref[k] = 1;
  hdem_cross3(n, ref, e1);
  double l = hdem_norm3(e1);
  for (int c = 0; c < 3; c++) e1[c] /= l;
  hdem_cross3(n, e1, e2);
}

/* c + x e1 + y e2 + z n */
static gint64
add_local(Surface *s, const double c[3], const double e1[3], const double e2[3], const double n[3],
          double x, double y, double z)
{
  double p[3];
  for (int k = 0; k < 3; k++) p[k] = c[k] + x * e1[k] + y * e2[k] + z * n[k];
  return add_point(s, p);
}

/* Quads between two circles: radii r0, r1 at heights z0, z1 (an annulus or a tube). */
static void
add_band(Surface *s, const double c[3], const double n[3], double r0, double z0, double r1,
         double z1)
{
  double e1[3], e2[3];
  plane_basis(n, e1, e2);
  gint64 first = (gint64)s->points->len;
  for (int k = 0; k < CIRCLE_SEGMENTS; k++) {
    double t = 2 * G_PI * k / CIRCLE_SEGMENTS, ct = cos(t), st = sin(t);
    add_local(s, c, e1, e2, n, r0 * ct, r0 * st, z0);
    add_local(s, c, e1, e2, n, r1 * ct, r1 * st, z1);
  }
  for (int k = 0; k < CIRCLE_SEGMENTS; k++) {
    int m = (k + 1) % CIRCLE_SEGMENTS;
    gint64 q[4] = {first + 2 * k, first + 2 * m, first + 2 * m + 1, first + 2 * k + 1};
    add_poly(s, q, 4);
  }
}

static void
add_primitive(Surface *s, const HdemPrimitive *p, const double box_c[3], double box_h)
{
  double e1[3], e2[3];
  switch (p->type) {
    case HDEM_PRIM_PLANE: {
      /* a square around the balls' box, centred on its centre's projection */
      double r[3] = {box_c[0] - p->p[0], box_c[1] - p->p[1], box_c[2] - p->p[2]};
      double d = hdem_dot3(r, p->n);
      double c[3] = {box_c[0] - d * p->n[0], box_c[1] - d * p->n[1], box_c[2] - d * p->n[2]};
      plane_basis(p->n, e1, e2);
      gint64 q[4] = {add_local(s, c, e1, e2, p->n, -box_h, -box_h, 0),
                     add_local(s, c, e1, e2, p->n, box_h, -box_h, 0),
                     add_local(s, c, e1, e2, p->n, box_h, box_h, 0),
                     add_local(s, c, e1, e2, p->n, -box_h, box_h, 0)};
      add_poly(s, q, 4);
      break;
    }
    case HDEM_PRIM_RECTANGLE: {
      hdem_cross3(p->n, p->u, e2);
      double ha = p->a / 2, hb = p->b / 2;
      gint64 q[4] = {add_local(s, p->p, p->u, e2, p->n, -ha, -hb, 0),
                     add_local(s, p->p, p->u, e2, p->n, ha, -hb, 0),
                     add_local(s, p->p, p->u, e2, p->n, ha, hb, 0),
                     add_local(s, p->p, p->u, e2, p->n, -ha, hb, 0)};
      add_poly(s, q, 4);
      break;
    }
    case HDEM_PRIM_DISC:
      if (p->b > 0) {
        add_band(s, p->p, p->n, p->b, 0, p->a, 0);
      } else {
        plane_basis(p->n, e1, e2);
        gint64 c = add_point(s, p->p), first = (gint64)s->points->len;
        for (int k = 0; k < CIRCLE_SEGMENTS; k++) {
          double t = 2 * G_PI * k / CIRCLE_SEGMENTS;
          add_local(s, p->p, e1, e2, p->n, p->a * cos(t), p->a * sin(t), 0);
        }
        for (int k = 0; k < CIRCLE_SEGMENTS; k++) {
          gint64 t[3] = {c, first + k, first + (k + 1) % CIRCLE_SEGMENTS};
          add_poly(s, t, 3);
        }
      }
      break;
    case HDEM_PRIM_CYLINDER:
      add_band(s, p->p, p->n, p->a, 0, p->a, p->b);
      break;
    case HDEM_PRIM_CONE: {
      double ax[3] = {p->u[0] - p->p[0], p->u[1] - p->p[1], p->u[2] - p->p[2]};
      add_band(s, p->p, p->n, p->a, 0, p->b, hdem_dot3(ax, p->n));
      break;
    }
    case HDEM_PRIM_SEGMENT: {
      gint64 l[2] = {add_point(s, p->p), add_point(s, p->u)};
      append_cell(s->line_conn, s->line_off, l, 2);
      g_array_append_val(s->line_wall, s->wall);
      g_array_append_val(s->line_type, s->type);
      break;
    }
    case HDEM_PRIM_TRIANGLE: {
      gint64 t[3] = {add_point(s, p->p), add_point(s, p->u), add_point(s, p->q)};
      add_poly(s, t, 3);
      break;
    }
  }
}

/* Centre and half size of the square that stands for a plane: the balls'
 * box (with their radii) and the bounded primitives', half its diagonal. */
static void
plane_patch(HdemSim *sim, double c[3], double *h)
{
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  const HdemBalls *B = &sim->balls;
  for (gint64 i = 0; i < B->n; i++)
    for (int k = 0; k < 3; k++) {
      lo[k] = MIN(lo[k], B->x[i][k] - B->radius[i]);
      hi[k] = MAX(hi[k], B->x[i][k] + B->radius[i]);
    }
  const GArray *prims = sim->walls.prims;
  for (guint k = 0; k < prims->len; k++) {
    double plo[3], phi[3];
    if (!hdem_primitive_bounds(&g_array_index(prims, HdemPrimitive, k), plo, phi)) continue;
    for (int m = 0; m < 3; m++) lo[m] = MIN(lo[m], plo[m]), hi[m] = MAX(hi[m], phi[m]);
  }
  if (!(lo[0] <= hi[0])) {
    c[0] = c[1] = c[2] = 0;
    *h = 0.1;
    return;
  }
  double d2 = 0;
  for (int k = 0; k < 3; k++) {
    c[k] = (lo[k] + hi[k]) / 2;
    d2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
  }
  *h = MAX(sqrt(d2) / 2, 1e-3);
}

static gboolean
write_walls(HdemVtk *vtk, HdemSim *sim, int index, GError **error)
{
  const HdemWalls *W = &sim->walls;
  Surface s = {g_array_new(FALSE, FALSE, sizeof(double[3]))};
  GArray **ints[] = {&s.line_conn, &s.line_off, &s.poly_conn, &s.poly_off};
  for (gsize k = 0; k < G_N_ELEMENTS(ints); k++)
    *ints[k] = g_array_new(FALSE, FALSE, sizeof(gint64));
  GArray **tags[] = {&s.line_wall, &s.line_type, &s.poly_wall, &s.poly_type};
  for (gsize k = 0; k < G_N_ELEMENTS(tags); k++)
    *tags[k] = g_array_new(FALSE, FALSE, sizeof(int32_t));
  double box_c[3], box_h;
  plane_patch(sim, box_c, &box_h);
  for (guint b = 0; b < W->bodies->len; b++) {
    const HdemWall *body = hdem_walls_body(W, (gint32)b);
    for (guint k = 0; k < body->n_prims; k++) {
      const HdemPrimitive *p = &g_array_index(W->prims, HdemPrimitive, body->first_prim + k);
      s.wall = (int32_t)b;
      s.type = p->type;
      add_primitive(&s, p, box_c, box_h);
    }
  }
  /* cell data: the lines' values, then the polygons' */
  g_array_append_vals(s.line_wall, s.poly_wall->data, s.poly_wall->len);
  g_array_append_vals(s.line_type, s.poly_type->data, s.poly_type->len);
  Vtp v;
  vtp_begin(&v);
  const char **names = g_new(const char *, MAX(W->bodies->len, 1));
  for (guint b = 0; b < W->bodies->len; b++) names[b] = hdem_walls_body(W, (gint32)b)->name;
  append_string_array(v.xml, "wall_names", names, W->bodies->len);
  g_free(names);
  g_string_append_printf(v.xml,
                         "<Piece NumberOfPoints=\"%u\" NumberOfVerts=\"0\" NumberOfLines=\"%u\" "
                         "NumberOfStrips=\"0\" NumberOfPolys=\"%u\">\n",
                         s.points->len, s.line_off->len, s.poly_off->len);
  g_string_append(v.xml, "<CellData Scalars=\"wall\">\n");
  vtp_array(&v, "Int32", "wall", 1, s.line_wall->data, s.line_wall->len * sizeof(int32_t));
  vtp_array(&v, "Int32", "type", 1, s.line_type->data, s.line_type->len * sizeof(int32_t));
  g_string_append(v.xml, "</CellData>\n<Points>\n");
  vtp_array(&v, "Float64", "Points", 3, s.points->data, s.points->len * sizeof(double[3]));
  g_string_append(v.xml, "</Points>\n");
  vtp_cells(&v, "Lines", s.line_conn, s.line_off);
  vtp_cells(&v, "Polys", s.poly_conn, s.poly_off);
  char *path = file_path(vtk, "walls", index);
  gboolean ok = vtp_finish(&v, path, error);
  g_free(path);
  g_array_free(s.points, TRUE);
  for (gsize k = 0; k < G_N_ELEMENTS(ints); k++) g_array_free(*ints[k], TRUE);
  for (gsize k = 0; k < G_N_ELEMENTS(tags); k++) g_array_free(*tags[k], TRUE);
  return ok;
}

/* Rewrites <kind>.pvd with the entries that have that kind of file. */
static gboolean
write_collection(HdemVtk *vtk, const char *kind, gsize member, GError **error)
{
  GString *xml = g_string_new("<?xml version=\"1.0\"?>\n"
                              "<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n");
  for (guint k = 0; k < vtk->entries->len; k++) {
    const Entry *e = &g_array_index(vtk->entries, Entry, k);
    if (member && !G_STRUCT_MEMBER(gboolean, e, member)) continue;
    char t[G_ASCII_DTOSTR_BUF_SIZE];
    g_ascii_formatd(t, sizeof t, "%.17g", e->time);
    g_string_append_printf(xml,
                           "<DataSet timestep=\"%s\" group=\"\" part=\"0\" "
                           "file=\"vtk/%s_%06d.vtp\"/>\n",
                           t, kind, e->index);
  }
  g_string_append(xml, "</Collection>\n</VTKFile>\n");
  char *name = g_strconcat(kind, ".pvd", NULL);
  char *path = g_build_filename(vtk->dir, name, NULL);
  GError *local = NULL;
  gboolean ok = g_file_set_contents_full(path, xml->str, (gssize)xml->len,
                                         G_FILE_SET_CONTENTS_CONSISTENT, 0666, &local);
  if (!ok) g_propagate_prefixed_error(error, local, "%s: cannot write: ", path);
  g_free(path);
  g_free(name);
  g_string_free(xml, TRUE);
  return ok;
}

void
hdem_vtk_clear(const char *dir)
{
  const char *kinds[] = {"particles", "bonds", "walls"};
  for (gsize k = 0; k < G_N_ELEMENTS(kinds); k++) {
    char *name = g_strconcat(kinds[k], ".pvd", NULL), *path = g_build_filename(dir, name, NULL);
    g_unlink(path);
    g_free(path), g_free(name);
  }
  char *xdmf = g_build_filename(dir, "results.xdmf", NULL);
  g_unlink(xdmf);
  g_free(xdmf);
  char *sub = g_build_filename(dir, "vtk", NULL);
  GDir *d = g_dir_open(sub, 0, NULL);
  for (const char *f; d && (f = g_dir_read_name(d));) {
    gboolean ours = FALSE;
    for (gsize k = 0; k < G_N_ELEMENTS(kinds) && !ours; k++) {
      gsize n = strlen(kinds[k]);
      ours = strncmp(f, kinds[k], n) == 0 && f[n] == '_' && strlen(f + n) == 11 &&
             g_str_has_suffix(f, ".vtp"); /* _NNNNNN.vtp */
    }
    if (!ours) continue;
    char *path = g_build_filename(sub, f, NULL);
    g_unlink(path);
    g_free(path);
  }
  if (d) g_dir_close(d);
  g_rmdir(sub); /* only if nothing else is in it */
  g_free(sub);
}

HdemVtk *
hdem_vtk_new(const char *dir, GError **error)
{
  char *sub = g_build_filename(dir, "vtk", NULL);
  if (g_mkdir_with_parents(sub, 0755) != 0) {
    int err = errno;
    g_set_error(error, G_FILE_ERROR, g_file_error_from_errno(err), "cannot create %s: %s", sub,
                g_strerror(err));
    g_free(sub);
    return NULL;
  }
  g_free(sub);
  HdemVtk *vtk = g_new0(HdemVtk, 1);
  vtk->dir = g_strdup(dir);
  vtk->entries = g_array_new(FALSE, FALSE, sizeof(Entry));
  return vtk;
}

gboolean
hdem_vtk_write(HdemVtk *vtk, HdemSim *sim, int index, GError **error)
{
  Entry e = {index, sim->run.time, sim->bonds.installed > 0, sim->walls.bodies->len > 0};
  if (!write_particles(vtk, sim, index, error)) return FALSE;
  if (e.bonds && !write_bonds(vtk, sim, index, error)) return FALSE;
  if (e.walls && !write_walls(vtk, sim, index, error)) return FALSE;
  g_array_append_val(vtk->entries, e);
  gboolean any_bonds = FALSE;
  for (guint k = 0; k < vtk->entries->len; k++)
    any_bonds = any_bonds || g_array_index(vtk->entries, Entry, k).bonds;
  return write_collection(vtk, "particles", 0, error) &&
         (!any_bonds || write_collection(vtk, "bonds", G_STRUCT_OFFSET(Entry, bonds), error)) &&
         (!e.walls || write_collection(vtk, "walls", G_STRUCT_OFFSET(Entry, walls), error));
}

void
hdem_vtk_add_existing(HdemVtk *vtk, int index, double time)
{
  Entry e = {index, time, FALSE, FALSE};
  char *path = file_path(vtk, "bonds", index);
  e.bonds = g_file_test(path, G_FILE_TEST_EXISTS);
  g_free(path);
  path = file_path(vtk, "walls", index);
  e.walls = g_file_test(path, G_FILE_TEST_EXISTS);
  g_free(path);
  g_array_append_val(vtk->entries, e);
}

void
hdem_vtk_free(HdemVtk *vtk)
{
  if (!vtk) return;
  g_free(vtk->dir);
  g_array_free(vtk->entries, TRUE);
  g_free(vtk);
}
