/* wallspec.c — wall bodies from the `walls:` shape of DESIGN 3.2. */
#include "build/wallspec.h"

#include <math.h>
#include <string.h>

#include "build/screen.h"
#include "build/stl.h"
#include "config/params.h"
#include "config/schema.h"
#include "config/units.h"
#include "engine/messages.h"

typedef struct {
  const char *name;
  int type;
  int32_t material;
  double velocity[3];         /* m/s */
  double angular_velocity[3]; /* rad/s */
  double pivot[3];            /* m; NAN = the primitive's reference point */
  double point[3];            /* plane point, or centre/base (m) */
  double normal[3];           /* normal or axis */
  double u[3];                /* rectangle in-plane axis */
  const HdemNode *size;       /* rectangle [a, b] */
  double radius, height;      /* m */
  double radius_bottom;       /* cone: radius at `point` (m), 0 = pointed */
  double radius_top;          /* cone: radius at the other end (m), 0 = pointed */
  double inner_radius;        /* disc: radius of the hole (m), 0 = none */
  int side;                   /* cylinder, cone: 0 inner, 1 outer */
  double a[3], b[3];          /* segment ends (m) */
  const HdemNode *motion;     /* prescribed motion map, NULL = none */
  int shape;                  /* screen: 0 flat, 1 cylinder */
  double opening;             /* screen: clear gap between wires (m) */
  double wire_diameter;       /* screen (m) */
  int64_t ring_segments;      /* screen: wires per ring, 0 = automatic */
  int frame;                  /* flat screen: wires along the outline */
  const char *file;           /* mesh: STL file, relative to the experiment file's directory */
  double scale;               /* mesh: factor from the file's coordinates to metres */
} WallSpec;

static const char *const wall_types[] = {"plane",   "rectangle", "disc", "cylinder", "cone",
                                         "segment", "screen",    "mesh", NULL};
static const char *const screen_shapes[] = {"flat", "cylinder", NULL};
static const char *const sides[] = {"inner", "outer", NULL};

#define O(f) offsetof(WallSpec, f)
#define COMMON                                                                                     \
  {"name",                                                                                         \
   HDEM_PARAM_STRING,                                                                              \
   O(name),                                                                                        \
   NULL,                                                                                           \
   HDEM_OPTIONAL,                                                                                  \
   0,                                                                                              \
   0,                                                                                              \
   0,                                                                                              \
   "name that wall.* quantities refer to; consecutive entries with one name form one body"},       \
      {"type", HDEM_PARAM_CHOICE, O(type), NULL, NULL, 0, 0, 0, "primitive type", wall_types},     \
      {"material",                                                                                 \
       HDEM_PARAM_MATERIAL,                                                                        \
       O(material),                                                                                \
       NULL,                                                                                       \
       NULL,                                                                                       \
       0,                                                                                          \
       0,                                                                                          \
       0,                                                                                          \
       "material of the wall (its contact properties)"},                                           \
      {"velocity",                                                                                 \
       HDEM_PARAM_VEC3,                                                                            \
       O(velocity),                                                                                \
       "m/s",                                                                                      \
       "[0, 0, 0]",                                                                                \
       0,                                                                                          \
       0,                                                                                          \
       0,                                                                                          \
       "constant translational velocity"},                                                         \
      {"angular_velocity",                                                                         \
       HDEM_PARAM_VEC3,                                                                            \
       O(angular_velocity),                                                                        \
       "rad/s",                                                                                    \
       "[0, 0, 0]",                                                                                \
       0,                                                                                          \
       0,                                                                                          \
       0,                                                                                          \
       "constant angular velocity about pivot"},                                                   \
      {"pivot",                                                                                    \
       HDEM_PARAM_VEC3,                                                                            \
       O(pivot),                                                                                   \
       "m",                                                                                        \
       HDEM_OPTIONAL,                                                                              \
       0,                                                                                          \
       0,                                                                                          \
       0,                                                                                          \
       "centre of rotation and reference point for wall.torque (default: the primitive's point)"}, \
  {                                                                                                \
    "motion", HDEM_PARAM_NODE, O(motion), NULL, HDEM_OPTIONAL, 0, 0, 0,                            \
        "prescribed motion: {rotate: {axis, point, speed, ramp}, translate: {velocity, x, y, z}, " \
        "start}"                                                                                   \
  }
#define POS 0, HUGE_VAL, HDEM_PARAM_MIN_EXCLUSIVE

static const HdemParam plane_table[] = {
    COMMON,
    {"point", HDEM_PARAM_VEC3, O(point), "m", NULL, 0, 0, 0, "a point of the plane"},
    {"normal", HDEM_PARAM_VEC3, O(normal), "1", NULL, 0, 0, 0, "normal, towards the balls"},
    {NULL}};
static const HdemParam rectangle_table[] = {
    COMMON,
    {"center", HDEM_PARAM_VEC3, O(point), "m", NULL, 0, 0, 0, "centre"},
    {"normal", HDEM_PARAM_VEC3, O(normal), "1", NULL, 0, 0, 0, "normal"},
    {"u", HDEM_PARAM_VEC3, O(u), "1", NULL, 0, 0, 0, "in-plane direction of the first side"},
    {"size", HDEM_PARAM_NODE, O(size), NULL, NULL, 0, 0, 0,
     "[a, b]: side lengths along u and n x u"},
    {NULL}};
static const HdemParam disc_table[] = {
    COMMON,
    {"center", HDEM_PARAM_VEC3, O(point), "m", NULL, 0, 0, 0, "centre"},
    {"normal", HDEM_PARAM_VEC3, O(normal), "1", NULL, 0, 0, 0, "normal"},
    {"radius", HDEM_PARAM_DOUBLE, O(radius), "m", NULL, POS, "radius"},
    {"inner_radius", HDEM_PARAM_DOUBLE, O(inner_radius), "m", "0", 0, HUGE_VAL, 0,
     "radius of a central hole (an annulus, e.g. the rim of a ring)"},
    {NULL}};
static const HdemParam cylinder_table[] = {
    COMMON,
    {"base", HDEM_PARAM_VEC3, O(point), "m", NULL, 0, 0, 0, "centre of the base circle"},
    {"axis", HDEM_PARAM_VEC3, O(normal), "1", NULL, 0, 0, 0, "axis direction, base to top"},
    {"radius", HDEM_PARAM_DOUBLE, O(radius), "m", NULL, POS, "radius"},
    {"height", HDEM_PARAM_DOUBLE, O(height), "m", NULL, POS, "height along the axis"},
    {"side", HDEM_PARAM_CHOICE, O(side), NULL, "inner", 0, 0, 0,
     "inner: holds balls inside; outer: keeps them out", sides},
    {NULL}};
static const HdemParam cone_table[] = {
    COMMON,
    {"point", HDEM_PARAM_VEC3, O(point), "m", NULL, 0, 0, 0,
     "centre of the end circle of radius radius_bottom"},
    {"axis", HDEM_PARAM_VEC3, O(normal), "1", NULL, 0, 0, 0,
     "axis direction, from point to the other end (any length but 0)"},
    {"radius_bottom", HDEM_PARAM_DOUBLE, O(radius_bottom), "m", NULL, 0, HUGE_VAL, 0,
     "radius at point (0: pointed there)"},
    {"radius_top", HDEM_PARAM_DOUBLE, O(radius_top), "m", NULL, 0, HUGE_VAL, 0,
     "radius at the other end (0: pointed there); not both 0"},
    {"height", HDEM_PARAM_DOUBLE, O(height), "m", NULL, POS,
     "distance along the axis from point to the other end"},
    {"side", HDEM_PARAM_CHOICE, O(side), NULL, "inner", 0, 0, 0,
     "inner: holds balls inside (a hopper); outer: keeps them out", sides},
    {NULL}};
static const HdemParam segment_table[] = {
    COMMON,
    {"a", HDEM_PARAM_VEC3, O(a), "m", NULL, 0, 0, 0, "first end"},
    {"b", HDEM_PARAM_VEC3, O(b), "m", NULL, 0, 0, 0, "second end"},
    {"radius", HDEM_PARAM_DOUBLE, O(radius), "m", NULL, POS, "wire radius"},
    {NULL}};
#define SCREEN_COMMON                                                                              \
  COMMON,                                                                                          \
      {"shape", HDEM_PARAM_CHOICE, O(shape), NULL, NULL, 0, 0, 0, "screen shape", screen_shapes},  \
      {"opening",                                                                                  \
       HDEM_PARAM_DOUBLE,                                                                          \
       O(opening),                                                                                 \
       "m",                                                                                        \
       NULL,                                                                                       \
       POS,                                                                                        \
       "clear gap between neighbouring parallel wires"},                                           \
      {"wire_diameter", HDEM_PARAM_DOUBLE, O(wire_diameter), "m", NULL, POS, "wire diameter"},     \
      {"u",                                                                                        \
       HDEM_PARAM_VEC3,                                                                            \
       O(u),                                                                                       \
       "1",                                                                                        \
       "[0, 0, 0]",                                                                                \
       0,                                                                                          \
       0,                                                                                          \
       0,                                                                                          \
       "direction of the first wires (default: a fixed perpendicular)"},                           \
  {                                                                                                \
    "ring_segments", HDEM_PARAM_INT, O(ring_segments), NULL, "0", 0, 1e7, 0,                       \
        "straight wires per ring (0: chords within a quarter of the wire diameter)"                \
  }
static const HdemParam flat_screen_table[] = {
    SCREEN_COMMON,
    {"center", HDEM_PARAM_VEC3, O(point), "m", NULL, 0, 0, 0, "centre of the screen"},
    {"normal", HDEM_PARAM_VEC3, O(normal), "1", NULL, 0, 0, 0, "normal of its plane"},
    {"size", HDEM_PARAM_NODE, O(size), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "[a, b]: a rectangular screen's sides along u and normal x u"},
    {"radius", HDEM_PARAM_DOUBLE, O(radius), "m", HDEM_OPTIONAL, 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE, "a disc-shaped screen's radius (instead of size)"},
    {"frame", HDEM_PARAM_BOOL, O(frame), NULL, "true", 0, 0, 0, "wires along the outline too"},
    {NULL}};
static const HdemParam cylinder_screen_table[] = {
    SCREEN_COMMON,
    {"base", HDEM_PARAM_VEC3, O(point), "m", NULL, 0, 0, 0, "centre of the base circle"},
    {"axis", HDEM_PARAM_VEC3, O(normal), "1", NULL, 0, 0, 0, "axis direction, base to top"},
    {"radius", HDEM_PARAM_DOUBLE, O(radius), "m", NULL, POS, "radius of the wire centre lines"},
    {"height", HDEM_PARAM_DOUBLE, O(height), "m", NULL, POS, "length along the axis"},
    {NULL}};
static const HdemParam mesh_table[] = {
    COMMON,
    {"file", HDEM_PARAM_STRING, O(file), NULL, NULL, 0, 0, 0,
     "STL file (ASCII or binary), relative to the experiment file's directory"},
    {"scale", HDEM_PARAM_DOUBLE, O(scale), "1", "1", POS,
     "factor from the file's coordinates to metres (0.001: the part is drawn in mm)"},
    {NULL}};
/* indices into wall_types and tables */
enum {
  TYPE_PLANE,
  TYPE_RECTANGLE,
  TYPE_DISC,
  TYPE_CYLINDER,
  TYPE_CONE,
  TYPE_SEGMENT,
  TYPE_SCREEN,
  TYPE_MESH
};
static const HdemParam *const tables[] = {
    [TYPE_PLANE] = plane_table,        [TYPE_RECTANGLE] = rectangle_table,
    [TYPE_DISC] = disc_table,          [TYPE_CYLINDER] = cylinder_table,
    [TYPE_CONE] = cone_table,          [TYPE_SEGMENT] = segment_table,
    [TYPE_SCREEN] = flat_screen_table, [TYPE_MESH] = mesh_table};

/* ---------------- motion: ---------------- */

typedef struct {
  const HdemNode *rotate, *translate;
  double start; /* s */
} MotionSpec;
static const HdemParam motion_table[] = {
    {"rotate", HDEM_PARAM_NODE, offsetof(MotionSpec, rotate), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "{axis, point, speed, ramp}: rotation about an axis"},
    {"translate", HDEM_PARAM_NODE, offsetof(MotionSpec, translate), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "{velocity, x, y, z}: constant velocity plus lists of cosine terms per axis"},
    {"start", HDEM_PARAM_DOUBLE, offsetof(MotionSpec, start), "s", "0 s", 0, HUGE_VAL, 0,
     "simulated time at which the motion begins (at rest before)"},
    {NULL}};

typedef struct {
  double axis[3], point[3]; /* 1, m */
  double speed;             /* rad/s */
  double ramp;              /* s */
} RotateSpec;
static const HdemParam rotate_table[] = {
    {"axis", HDEM_PARAM_VEC3, offsetof(RotateSpec, axis), "1", NULL, 0, 0, 0,
     "axis direction (right-handed rotation about it)"},
    {"point", HDEM_PARAM_VEC3, offsetof(RotateSpec, point), "m", HDEM_OPTIONAL, 0, 0, 0,
     "a point of the axis (default: the wall's pivot)"},
    {"speed", HDEM_PARAM_DOUBLE, offsetof(RotateSpec, speed), "rad/s", NULL, 0, 0, 0,
     "angular speed (1000 rpm, 104.7 rad/s)"},
    {"ramp", HDEM_PARAM_DOUBLE, offsetof(RotateSpec, ramp), "s", "0 s", 0, HUGE_VAL, 0,
     "spin-up time: the speed grows linearly from 0 over it"},
    {NULL}};

typedef struct {
  double velocity[3]; /* m/s */
  const HdemNode *axes[3];
} TranslateSpec;
static const HdemParam translate_table[] = {
    {"velocity", HDEM_PARAM_VEC3, offsetof(TranslateSpec, velocity), "m/s", "[0, 0, 0]", 0, 0, 0,
     "constant part of the velocity"},
    {"x", HDEM_PARAM_NODE, offsetof(TranslateSpec, axes[0]), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "list of {amplitude | velocity_amplitude, angular_frequency | frequency, phase} along x"},
    {"y", HDEM_PARAM_NODE, offsetof(TranslateSpec, axes[1]), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "the same along y"},
    {"z", HDEM_PARAM_NODE, offsetof(TranslateSpec, axes[2]), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "the same along z"},
    {NULL}};

typedef struct {
  double amplitude, velocity_amplitude; /* m, m/s */
  double angular_frequency, frequency;  /* rad/s, 1/s */
  double phase;                         /* rad */
} TermSpec;
#define TS(f) offsetof(TermSpec, f)
static const HdemParam term_table[] = {
    {"amplitude", HDEM_PARAM_DOUBLE, TS(amplitude), "m", HDEM_OPTIONAL, 0, 0, 0,
     "displacement amplitude A: the velocity is A w cos(w t + phase)"},
    {"velocity_amplitude", HDEM_PARAM_DOUBLE, TS(velocity_amplitude), "m/s", HDEM_OPTIONAL, 0, 0, 0,
     "velocity amplitude V: the velocity is V cos(w t + phase)"},
    {"angular_frequency", HDEM_PARAM_DOUBLE, TS(angular_frequency), "rad/s", HDEM_OPTIONAL, 0,
     HUGE_VAL, HDEM_PARAM_MIN_EXCLUSIVE, "w (1200 rpm, 125.7 rad/s)"},
    {"frequency", HDEM_PARAM_DOUBLE, TS(frequency), "1/s", HDEM_OPTIONAL, 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE, "f in Hz (w = 2 pi f), instead of angular_frequency"},
    {"phase", HDEM_PARAM_DOUBLE, TS(phase), "rad", "0", 0, 0, 0, "phase at the start (35 deg)"},
    {NULL}};

/* The terms of one axis: a list of term maps. */
static gboolean
read_terms(const HdemNode *list, int axis, GArray *terms, GError **error)
{
  if (!list || list->kind == HDEM_NODE_NULL) return TRUE;
  if (list->kind != HDEM_NODE_SEQ) {
    hdem_node_set_error(error, list,
                        "expected a list of terms [{amplitude, angular_frequency, phase}, ...]");
    return FALSE;
  }
  for (guint k = 0; k < list->items->len; k++) {
    const HdemNode *item = g_ptr_array_index(list->items, k);
    TermSpec t;
    if (!hdem_params_read(item, term_table, &t, NULL, error)) return FALSE;
    if (isnan(t.amplitude) == isnan(t.velocity_amplitude)) {
      hdem_node_set_error(error, item,
                          "give either amplitude (of the displacement, m) or velocity_amplitude "
                          "(m/s)");
      return FALSE;
    }
    if (isnan(t.angular_frequency) == isnan(t.frequency)) {
      hdem_node_set_error(error, item,
                          "give either angular_frequency (rad/s, rpm) or frequency (Hz)");
      return FALSE;
    }
    HdemMotionTerm m = {sizeof m};
    m.direction[axis] = 1.0;
    m.omega = isnan(t.frequency) ? t.angular_frequency : 2 * G_PI * t.frequency;
    m.amplitude = isnan(t.amplitude) ? t.velocity_amplitude : t.amplitude * m.omega;
    m.phase = t.phase;
    g_array_append_val(terms, m);
  }
  return TRUE;
}

/* `motion:` of a wall entry as an HdemMotion (NULL with *error). */
static HdemMotion *
read_motion(const HdemNode *node, GError **error)
{
  MotionSpec ms;
  if (!hdem_params_read(node, motion_table, &ms, NULL, error)) return NULL;
  HdemWallMotion wm = {sizeof wm};
  wm.start = ms.start;
  for (int a = 0; a < 3; a++) wm.point[a] = NAN;
  GArray *terms = g_array_new(FALSE, TRUE, sizeof(HdemMotionTerm));
  gboolean ok = TRUE;
  if (ms.rotate) {
    RotateSpec r;
    ok = hdem_params_read(ms.rotate, rotate_table, &r, NULL, error);
    if (ok && r.axis[0] == 0 && r.axis[1] == 0 && r.axis[2] == 0) {
      hdem_node_set_error(error, hdem_node_lookup(ms.rotate, "axis"), "the axis must not be zero");
      ok = FALSE;
    }
    if (ok) {
      memcpy(wm.axis, r.axis, sizeof wm.axis);
      memcpy(wm.point, r.point, sizeof wm.point);
      wm.angular_speed = r.speed;
      wm.ramp = r.ramp;
    }
  }
  if (ok && ms.translate) {
    TranslateSpec t;
    ok = hdem_params_read(ms.translate, translate_table, &t, NULL, error);
    if (ok) memcpy(wm.velocity, t.velocity, sizeof wm.velocity);
    for (int a = 0; ok && a < 3; a++) ok = read_terms(t.axes[a], a, terms, error);
  }
  if (ok && !ms.rotate && !ms.translate) {
    hdem_node_set_error(error, node, "a motion needs rotate: or translate: (or both)");
    ok = FALSE;
  }
  HdemMotion *m = NULL;
  if (ok) {
    wm.n_terms = terms->len;
    wm.terms = (const HdemMotionTerm *)terms->data;
    GError *e = NULL;
    m = hdem_motion_new(&wm, &e);
    if (!m) {
      hdem_node_set_error(error, node, "%s", e->message);
      g_error_free(e);
    }
  }
  g_array_free(terms, TRUE);
  return m;
}

static int
resolve_material(void *data, const char *name)
{
  return hdem_materials_find(data, name);
}

HdemParamContext
hdem_sim_param_context(HdemSim *sim)
{
  HdemParamContext ctx = {resolve_material, &sim->materials,
                          (const char *const *)sim->materials.names, sim->materials.n};
  return ctx;
}

static gboolean
read_size(const HdemNode *node, double out[2], GError **error)
{
  if (node->kind != HDEM_NODE_SEQ || node->items->len != 2) {
    hdem_node_set_error(error, node, "expected [a, b]: two lengths");
    return FALSE;
  }
  for (int k = 0; k < 2; k++) {
    const HdemNode *item = g_ptr_array_index(node->items, k);
    GError *e = NULL;
    if (item->kind != HDEM_NODE_SCALAR || !hdem_quantity_parse(item->text, "m", &out[k], &e) ||
        !(out[k] > 0)) {
      hdem_node_set_error(error, item, "expected a positive length%s%s", e ? ": " : "",
                          e ? e->message : "");
      g_clear_error(&e);
      return FALSE;
    }
  }
  return TRUE;
}

/* The table of a wall entry: by type, and for a screen by shape. */
static const HdemParam *
entry_table(const HdemNode *item, WallSpec *s, const HdemParamContext *ctx, GError **error)
{
  static const HdemParam type_only[] = {
      {"type", HDEM_PARAM_CHOICE, O(type), NULL, NULL, 0, 0, 0, "primitive type", wall_types},
      {NULL}};
  static const HdemParam shape_only[] = {
      {"shape", HDEM_PARAM_CHOICE, O(shape), NULL, NULL, 0, 0, 0, "screen shape", screen_shapes},
      {NULL}};
  if (!hdem_param_choose(item, &type_only[0], &s->type, ctx,
                         "missing required key 'type' (one of: plane, rectangle, disc, cylinder, "
                         "cone, segment, screen, mesh)",
                         error))
    return NULL;
  if (s->type != TYPE_SCREEN) return tables[s->type];
  if (!hdem_param_choose(item, &shape_only[0], &s->shape, ctx,
                         "a screen needs `shape: flat` or `shape: cylinder`", error))
    return NULL;
  return s->shape == 0 ? flat_screen_table : cylinder_screen_table;
}

/* The screen of a `type: screen` entry. */
static gboolean
screen_spec(const HdemNode *item, const WallSpec *s, HdemScreen *out, GError **error)
{
  HdemScreen sc = {sizeof sc};
  sc.shape = s->shape == 0 ? HDEM_SCREEN_FLAT : HDEM_SCREEN_CYLINDER;
  memcpy(sc.center, s->point, sizeof sc.center);
  memcpy(sc.normal, s->normal, sizeof sc.normal);
  memcpy(sc.u, s->u, sizeof sc.u);
  sc.opening = s->opening;
  sc.wire_diameter = s->wire_diameter;
  sc.ring_segments = s->ring_segments;
  if (sc.shape == HDEM_SCREEN_CYLINDER) {
    sc.radius = s->radius;
    sc.height = s->height;
  } else {
    if ((s->size != NULL) == !isnan(s->radius)) {
      hdem_node_set_error(error, item,
                          "a flat screen needs either size: [a, b] (a rectangle) or radius: (a "
                          "disc)");
      return FALSE;
    }
    if (s->size && !read_size(s->size, sc.size, error)) return FALSE;
    sc.radius = isnan(s->radius) ? 0.0 : s->radius;
    sc.frame = s->frame;
  }
  *out = sc;
  return TRUE;
}

/* The triangles of a `type: mesh` entry, read from its file; `centre` is
 * the centre of their bounding box (m). */
static gboolean
mesh_spec(HdemSim *sim, const HdemNode *item, const WallSpec *s, HdemStlMesh *out, double centre[3],
          GError **error)
{
  const HdemNode *fnode = hdem_node_lookup(item, "file");
  char *path = NULL;
  if (g_path_is_absolute(s->file)) {
    path = g_strdup(s->file);
  } else {
    const char *base = sim->config_path ? sim->config_path : fnode->file;
    char *dir = g_path_get_dirname(base);
    path = g_build_filename(dir, s->file, NULL);
    g_free(dir);
  }
  GError *e = NULL;
  gboolean ok = hdem_stl_read(path, s->scale, out, &e);
  if (!ok) {
    hdem_node_set_error(error, fnode, "mesh %s: %s", path, e->message);
    g_error_free(e);
  } else {
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (guint k = 0; k < out->verts->len; k++) {
      const double *v = ((const double(*)[3])out->verts->data)[k];
      for (int a = 0; a < 3; a++) {
        lo[a] = fmin(lo[a], v[a]);
        hi[a] = fmax(hi[a], v[a]);
      }
    }
    for (int a = 0; a < 3; a++) centre[a] = 0.5 * (lo[a] + hi[a]);
    if (out->n_degenerate > 0)
      hdem_sim_warn(sim,
                    "%s:%d:%d: mesh %s: dropped %" G_GINT64_FORMAT " of its %" G_GINT64_FORMAT
                    " triangles: zero area",
                    fnode->file, fnode->line, fnode->col, path, out->n_degenerate, out->n_facets);
  }
  g_free(path);
  return ok;
}

/* The single primitive of a non-screen entry. */
static gboolean
primitive_spec(const HdemNode *item, const WallSpec *s, HdemPrimitive *out, GError **error)
{
  HdemPrimitive p = {sizeof p};
  double size[2];
  switch (s->type) {
    case TYPE_PLANE:
      p.type = HDEM_PRIM_PLANE;
      memcpy(p.p, s->point, sizeof p.p);
      memcpy(p.n, s->normal, sizeof p.n);
      break;
    case TYPE_RECTANGLE:
      if (!read_size(s->size, size, error)) return FALSE;
      p.type = HDEM_PRIM_RECTANGLE;
      memcpy(p.p, s->point, sizeof p.p);
      memcpy(p.n, s->normal, sizeof p.n);
      memcpy(p.u, s->u, sizeof p.u);
      p.a = size[0];
      p.b = size[1];
      break;
    case TYPE_DISC:
      p.type = HDEM_PRIM_DISC;
      memcpy(p.p, s->point, sizeof p.p);
      memcpy(p.n, s->normal, sizeof p.n);
      p.a = s->radius;
      p.b = s->inner_radius;
      if (p.b >= p.a) {
        hdem_node_set_error(error, hdem_node_lookup(item, "inner_radius"),
                            "inner_radius must be smaller than radius");
        return FALSE;
      }
      break;
    case TYPE_CYLINDER:
      p.type = HDEM_PRIM_CYLINDER;
      memcpy(p.p, s->point, sizeof p.p);
      memcpy(p.n, s->normal, sizeof p.n);
      p.a = s->radius;
      p.b = s->height;
      p.side = s->side == 0 ? -1 : 1;
      break;
    case TYPE_SEGMENT:
      p.type = HDEM_PRIM_SEGMENT;
      memcpy(p.p, s->a, sizeof p.p);
      memcpy(p.u, s->b, sizeof p.u);
      p.a = s->radius;
      break;
    case TYPE_CONE: {
      /* the axis scaled by its largest component first: no overflow, no underflow */
      double m = fmax(fabs(s->normal[0]), fmax(fabs(s->normal[1]), fabs(s->normal[2])));
      if (!(m > 0.0) || !isfinite(m)) {
        hdem_node_set_error(error, hdem_node_lookup(item, "axis"),
                            "the axis must be a finite, non-zero direction (from point to the "
                            "other end, e.g. [0, 0, 1])");
        return FALSE;
      }
      if (!(s->radius_bottom > 0.0 || s->radius_top > 0.0)) {
        hdem_node_set_error(error, hdem_node_lookup(item, "radius_top"),
                            "radius_bottom and radius_top are both 0: give one end a radius > 0 "
                            "(a radius of 0 makes that end pointed)");
        return FALSE;
      }
      double ax[3] = {s->normal[0] / m, s->normal[1] / m, s->normal[2] / m};
      double l = sqrt(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]);
      p.type = HDEM_PRIM_CONE;
      memcpy(p.p, s->point, sizeof p.p);
      for (int i = 0; i < 3; i++) {
        p.n[i] = ax[i] / l;
        p.u[i] = s->point[i] + s->height * p.n[i];
      }
      p.a = s->radius_bottom;
      p.b = s->radius_top;
      p.side = s->side == 0 ? -1 : 1;
      break;
    }
  }
  *out = p;
  return TRUE;
}

/* One entry: a new body (with its motion) or more of the last one. */
static gboolean
wall_entry(HdemSim *sim, const HdemNode *item, guint k, const char **last_name, GError **error)
{
  HdemParamContext ctx = hdem_sim_param_context(sim);
  WallSpec s = {0};
  const HdemParam *table = entry_table(item, &s, &ctx, error);
  if (!table || !hdem_params_read(item, table, &s, &ctx, error)) return FALSE;
  gboolean ok = TRUE;
  HdemPrimitive p = {sizeof p};
  HdemScreen sc = {sizeof sc};
  HdemStlMesh mesh = {0};
  if (s.type == TYPE_SCREEN)
    ok = screen_spec(item, &s, &sc, error);
  else if (s.type == TYPE_MESH)
    ok = mesh_spec(sim, item, &s, &mesh, p.p, error);
  else
    ok = primitive_spec(item, &s, &p, error);
  char *auto_name = s.name ? NULL : g_strdup_printf("wall%u", k);
  const char *name = s.name ? s.name : auto_name;
  gint32 body = ok ? hdem_walls_find(&sim->walls, name) : -1;
  gboolean constant = FALSE;
  for (int a = 0; a < 3; a++) constant |= s.velocity[a] != 0.0 || s.angular_velocity[a] != 0.0;
  gboolean motion_keys = constant || !isnan(s.pivot[0]) || s.motion;
  if (ok && constant && s.motion) {
    hdem_node_set_error(error, s.motion,
                        "give either motion: or the constant velocity and angular_velocity");
    ok = FALSE;
  }
  if (ok && body >= 0) {
    if (g_strcmp0(*last_name, name) != 0) {
      hdem_node_set_error(error, item, "entries of wall '%s' must be consecutive", name);
      ok = FALSE;
    } else if (motion_keys) {
      hdem_node_set_error(error, item,
                          "wall '%s': give velocity, angular_velocity, pivot and motion on its "
                          "first entry only",
                          name);
      ok = FALSE;
    }
  } else if (ok) {
    HdemMotion *m = s.motion ? read_motion(s.motion, error) : NULL;
    ok = !s.motion || m;
    if (ok) {
      double pivot[3];
      memcpy(pivot, isnan(s.pivot[0]) ? (s.type == TYPE_SCREEN ? sc.center : p.p) : s.pivot,
             sizeof pivot);
      body = hdem_walls_create(&sim->walls, name, s.material, pivot);
      HdemWall *w = hdem_walls_body(&sim->walls, body);
      memcpy(w->v, s.velocity, sizeof w->v);
      memcpy(w->w, s.angular_velocity, sizeof w->w);
      if (m) hdem_walls_set_motion(&sim->walls, body, m, sim->run.time);
      hdem_models_use_material(sim, s.material, TRUE);
    }
  }
  if (ok) {
    *last_name = hdem_walls_body(&sim->walls, body)->name;
    GError *e = NULL;
    if (s.type == TYPE_SCREEN)
      ok = hdem_walls_add_screen(&sim->walls, body, &sc, &e);
    else if (s.type == TYPE_MESH)
      ok = hdem_walls_add_mesh(&sim->walls, body, (const double(*)[3])mesh.verts->data,
                               mesh.verts->len, (const int32_t(*)[3])mesh.tris->data,
                               mesh.tris->len, &e);
    else
      ok = hdem_walls_add_primitive(&sim->walls, body, &p, &e);
    if (!ok) {
      hdem_node_set_error(error, item, "%s", e->message);
      g_error_free(e);
    }
  }
  g_free(auto_name);
  hdem_stl_mesh_clear(&mesh);
  hdem_params_clear(table, &s);
  return ok;
}

gboolean
hdem_walls_from_node(HdemSim *sim, const HdemNode *seq, GError **error)
{
  if (!seq || seq->kind == HDEM_NODE_NULL) return TRUE;
  if (seq->kind != HDEM_NODE_SEQ) {
    hdem_node_set_error(error, seq, "expected a list of walls");
    return FALSE;
  }
  const char *last_name = NULL;
  for (guint k = 0; k < seq->items->len; k++) {
    const HdemNode *item = g_ptr_array_index(seq->items, k);
    if (item->kind != HDEM_NODE_MAP) {
      hdem_node_set_error(error, item, "expected a wall: {type: ..., material: ..., ...}");
      return FALSE;
    }
    if (!wall_entry(sim, item, k, &last_name, error)) return FALSE;
  }
  return TRUE;
}

/* For the config reference (schema.h). */
const HdemSchemaSection *
hdem_walls_schema(void)
{
  static const HdemSchemaSection list[] = {
      {"walls[i] (type: plane)",
       "Walls wherever a machine takes them from YAML (the scene's `walls:`). Consecutive "
       "entries with the same `name` form one rigid body.",
       plane_table},
      {"walls[i] (type: rectangle)", NULL, rectangle_table},
      {"walls[i] (type: disc)", NULL, disc_table},
      {"walls[i] (type: cylinder)", NULL, cylinder_table},
      {"walls[i] (type: cone)",
       "A frustum's lateral surface (no caps; close it with a disc or leave it open, a "
       "hopper's outlet): radius_bottom at point, radius_top at height along the axis.",
       cone_table},
      {"walls[i] (type: segment)", NULL, segment_table},
      {"walls[i] (type: screen, shape: flat)", NULL, flat_screen_table},
      {"walls[i] (type: screen, shape: cylinder)", NULL, cylinder_screen_table},
      {"walls[i] (type: mesh)",
       "Triangles from an STL file, one rigid body (pivot default: the centre of their "
       "bounding box).",
       mesh_table},
      {"walls[i].motion", "A prescribed rigid motion, integrated in closed form.", motion_table},
      {"walls[i].motion.rotate", NULL, rotate_table},
      {"walls[i].motion.translate", NULL, translate_table},
      {"walls[i].motion.translate.x[j] (also y, z)", "One cosine term; the terms of an axis add.",
       term_table},
      {NULL}};
  return list;
}
