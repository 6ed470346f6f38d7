/* wallspec.c — wall bodies from the `walls:` shape of DESIGN 3.2. */
#include "wallspec.h"

#include <math.h>
#include <string.h>

#include "params.h"
#include "units.h"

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
  double inner_radius;        /* disc: radius of the hole (m), 0 = none */
  int side;                   /* cylinder: 0 inner, 1 outer */
  double a[3], b[3];          /* segment ends (m) */
} WallSpec;

static const char *const wall_types[] = {"plane", "rectangle", "disc", "cylinder", "segment", NULL};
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
  {                                                                                                \
    "pivot", HDEM_PARAM_VEC3, O(pivot), "m", HDEM_OPTIONAL, 0, 0, 0,                               \
        "centre of rotation and reference point for wall.torque (default: the primitive's point)"  \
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
static const HdemParam segment_table[] = {
    COMMON,
    {"a", HDEM_PARAM_VEC3, O(a), "m", NULL, 0, 0, 0, "first end"},
    {"b", HDEM_PARAM_VEC3, O(b), "m", NULL, 0, 0, 0, "second end"},
    {"radius", HDEM_PARAM_DOUBLE, O(radius), "m", NULL, POS, "wire radius"},
    {NULL}};
static const HdemParam *const tables[] = {plane_table, rectangle_table, disc_table, cylinder_table,
                                          segment_table};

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

gboolean
hdem_walls_from_node(HdemSim *sim, const HdemNode *seq, GError **error)
{
  if (!seq || seq->kind == HDEM_NODE_NULL) return TRUE;
  if (seq->kind != HDEM_NODE_SEQ) {
    hdem_node_set_error(error, seq, "expected a list of walls");
    return FALSE;
  }
  HdemParamContext ctx = hdem_sim_param_context(sim);
  static const HdemParam type_only[] = {
      {"type", HDEM_PARAM_CHOICE, O(type), NULL, NULL, 0, 0, 0, "primitive type", wall_types},
      {NULL}};
  const char *last_name = NULL;
  for (guint k = 0; k < seq->items->len; k++) {
    const HdemNode *item = g_ptr_array_index(seq->items, k);
    if (item->kind != HDEM_NODE_MAP) {
      hdem_node_set_error(error, item, "expected a wall: {type: ..., material: ..., ...}");
      return FALSE;
    }
    WallSpec s = {0};
    const HdemNode *type_node = hdem_node_lookup(item, "type");
    if (!type_node) {
      hdem_node_set_error(error, item,
                          "missing required key 'type' (one of: plane, rectangle, "
                          "disc, cylinder, segment)");
      return FALSE;
    }
    if (!hdem_param_parse(type_node, &type_only[0], &s.type, &ctx, error)) return FALSE;
    if (!hdem_params_read(item, tables[s.type], &s, &ctx, error)) return FALSE;

    HdemPrimitive p = {sizeof p};
    double size[2];
    switch (s.type) {
      case 0:
        p.type = HDEM_PRIM_PLANE;
        memcpy(p.p, s.point, sizeof p.p);
        memcpy(p.n, s.normal, sizeof p.n);
        break;
      case 1:
        if (!read_size(s.size, size, error)) goto fail;
        p.type = HDEM_PRIM_RECTANGLE;
        memcpy(p.p, s.point, sizeof p.p);
        memcpy(p.n, s.normal, sizeof p.n);
        memcpy(p.u, s.u, sizeof p.u);
        p.a = size[0];
        p.b = size[1];
        break;
      case 2:
        p.type = HDEM_PRIM_DISC;
        memcpy(p.p, s.point, sizeof p.p);
        memcpy(p.n, s.normal, sizeof p.n);
        p.a = s.radius;
        p.b = s.inner_radius;
        if (p.b >= p.a) {
          hdem_node_set_error(error, hdem_node_lookup(item, "inner_radius"),
                              "inner_radius must be smaller than radius");
          goto fail;
        }
        break;
      case 3:
        p.type = HDEM_PRIM_CYLINDER;
        memcpy(p.p, s.point, sizeof p.p);
        memcpy(p.n, s.normal, sizeof p.n);
        p.a = s.radius;
        p.b = s.height;
        p.side = s.side == 0 ? -1 : 1;
        break;
      case 4:
        p.type = HDEM_PRIM_SEGMENT;
        memcpy(p.p, s.a, sizeof p.p);
        memcpy(p.u, s.b, sizeof p.u);
        p.a = s.radius;
        break;
    }
    char *auto_name = s.name ? NULL : g_strdup_printf("wall%u", k);
    const char *name = s.name ? s.name : auto_name;
    gint32 body = hdem_walls_find(&sim->walls, name);
    gboolean motion = !isnan(s.pivot[0]);
    for (int a = 0; a < 3; a++) motion |= s.velocity[a] != 0.0 || s.angular_velocity[a] != 0.0;
    if (body >= 0) {
      if (g_strcmp0(last_name, name) != 0) {
        hdem_node_set_error(error, item, "entries of wall '%s' must be consecutive", name);
        g_free(auto_name);
        goto fail;
      }
      if (motion) {
        hdem_node_set_error(error, item,
                            "wall '%s': give velocity, angular_velocity and pivot "
                            "on its first entry only",
                            name);
        g_free(auto_name);
        goto fail;
      }
    } else {
      double pivot[3];
      memcpy(pivot, isnan(s.pivot[0]) ? p.p : s.pivot, sizeof pivot);
      body = hdem_walls_create(&sim->walls, name, s.material, pivot);
      HdemWall *w = hdem_walls_body(&sim->walls, body);
      memcpy(w->v, s.velocity, sizeof w->v);
      memcpy(w->w, s.angular_velocity, sizeof w->w);
      hdem_sim_use_material(sim, s.material, TRUE);
    }
    last_name = hdem_walls_body(&sim->walls, body)->name;
    g_free(auto_name);
    GError *e = NULL;
    if (!hdem_walls_add_primitive(&sim->walls, body, &p, &e)) {
      hdem_node_set_error(error, item, "%s", e->message);
      g_error_free(e);
      goto fail;
    }
    hdem_params_clear(tables[s.type], &s);
    continue;
  fail:
    hdem_params_clear(tables[s.type], &s);
    return FALSE;
  }
  return TRUE;
}
