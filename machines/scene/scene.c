/* scene.c — the generic experiment: explicit balls, walls with constant
 * motion, and random fills of a box or cylinder; runs until
 * solver.duration. Quantities come from `histories:`. */
#include <hempdem-plugin.h>
#include <math.h>
#include <string.h>

static const HdemHost *host;

typedef struct {
  const HdemNode *balls;    /* list of explicit balls */
  const HdemNode *walls;    /* list of walls (DESIGN 3.2 shape) */
  const HdemNode *generate; /* list of random fills */
} SceneParams;

static const HdemParam scene_params[] = {
    {"balls", HDEM_PARAM_NODE, offsetof(SceneParams, balls), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "list of {position, radius, material, velocity, angular_velocity, fixed}"},
    {"walls", HDEM_PARAM_NODE, offsetof(SceneParams, walls), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "list of walls: {name, type, material, ..., velocity, angular_velocity, pivot}"},
    {"generate", HDEM_PARAM_NODE, offsetof(SceneParams, generate), NULL, HDEM_OPTIONAL, 0, 0, 0,
     "list of random fills: {region, count | porosity, radius, radius_max, material, velocity}"},
    {NULL}};

typedef struct {
  double position[3], velocity[3], angular_velocity[3]; /* m, m/s, rad/s */
  double radius;                                        /* m */
  int32_t material;
  int fixed; /* velocities prescribed */
} BallSpec;

#define B(f) offsetof(BallSpec, f)
static const HdemParam ball_table[] = {
    {"position", HDEM_PARAM_VEC3, B(position), "m", NULL, 0, 0, 0, "centre"},
    {"radius", HDEM_PARAM_DOUBLE, B(radius), "m", NULL, 0, HUGE_VAL, HDEM_PARAM_MIN_EXCLUSIVE,
     "radius"},
    {"material", HDEM_PARAM_MATERIAL, B(material), NULL, NULL, 0, 0, 0, "material"},
    {"velocity", HDEM_PARAM_VEC3, B(velocity), "m/s", "[0, 0, 0]", 0, 0, 0, "initial velocity"},
    {"angular_velocity", HDEM_PARAM_VEC3, B(angular_velocity), "rad/s", "[0, 0, 0]", 0, 0, 0,
     "initial angular velocity"},
    {"fixed", HDEM_PARAM_BOOL, B(fixed), NULL, "false", 0, 0, 0,
     "keep the given velocities whatever the forces"},
    {NULL}};

typedef struct {
  const HdemNode *region;
  int64_t count;
  double porosity;   /* target porosity, NAN = use count */
  double radius;     /* m (the smallest when radius_max is given) */
  double radius_max; /* m, NAN = all equal */
  int32_t material;
  double velocity[3];   /* m/s */
  double expand_time;   /* s: porosity fills grow to full size over this time */
  int64_t max_attempts; /* per ball */
} FillSpec;

#define F(f) offsetof(FillSpec, f)
static const HdemParam fill_table[] = {
    {"region", HDEM_PARAM_NODE, F(region), NULL, NULL, 0, 0, 0,
     "{type: box, lo, hi} or {type: cylinder, base, axis, radius, height}"},
    {"count", HDEM_PARAM_INT, F(count), NULL, HDEM_OPTIONAL, 1, 1e8, 0, "number of balls"},
    {"porosity", HDEM_PARAM_DOUBLE, F(porosity), "1", HDEM_OPTIONAL, 0, 1,
     HDEM_PARAM_MIN_EXCLUSIVE | HDEM_PARAM_MAX_EXCLUSIVE,
     "target porosity instead of a count (PFC radius expansion)"},
    {"radius", HDEM_PARAM_DOUBLE, F(radius), "m", NULL, 0, HUGE_VAL, HDEM_PARAM_MIN_EXCLUSIVE,
     "ball radius (the smallest, when radius_max is given)"},
    {"radius_max", HDEM_PARAM_DOUBLE, F(radius_max), "m", HDEM_OPTIONAL, 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE, "largest radius: radii uniform in [radius, radius_max]"},
    {"material", HDEM_PARAM_MATERIAL, F(material), NULL, NULL, 0, 0, 0, "material"},
    {"velocity", HDEM_PARAM_VEC3, F(velocity), "m/s", "[0, 0, 0]", 0, 0, 0, "initial velocity"},
    {"expand_time", HDEM_PARAM_DOUBLE, F(expand_time), "s", "0.01 s", 0, HUGE_VAL, 0,
     "porosity fills: time over which the radii grow to full size"},
    {"max_attempts", HDEM_PARAM_INT, F(max_attempts), NULL, "2000", 1, 1e9, 0,
     "placement attempts per ball before giving up"},
    {NULL}};

typedef struct {
  int type;                /* 0 box, 1 cylinder */
  double lo[3], hi[3];     /* box corners (m) */
  double base[3], axis[3]; /* cylinder (m, unit) */
  double radius, height;   /* cylinder (m) */
} RegionSpec;

static const char *const region_types[] = {"box", "cylinder", NULL};
#define R(f) offsetof(RegionSpec, f)
static const HdemParam box_table[] = {
    {"type", HDEM_PARAM_CHOICE, R(type), NULL, NULL, 0, 0, 0, "region type", region_types},
    {"lo", HDEM_PARAM_VEC3, R(lo), "m", NULL, 0, 0, 0, "lower corner"},
    {"hi", HDEM_PARAM_VEC3, R(hi), "m", NULL, 0, 0, 0, "upper corner"},
    {NULL}};
static const HdemParam cylinder_table[] = {
    {"type", HDEM_PARAM_CHOICE, R(type), NULL, NULL, 0, 0, 0, "region type", region_types},
    {"base", HDEM_PARAM_VEC3, R(base), "m", NULL, 0, 0, 0, "centre of the base"},
    {"axis", HDEM_PARAM_VEC3, R(axis), "1", "[0, 0, 1]", 0, 0, 0, "axis direction"},
    {"radius", HDEM_PARAM_DOUBLE, R(radius), "m", NULL, 0, HUGE_VAL, HDEM_PARAM_MIN_EXCLUSIVE,
     "radius"},
    {"height", HDEM_PARAM_DOUBLE, R(height), "m", NULL, 0, HUGE_VAL, HDEM_PARAM_MIN_EXCLUSIVE,
     "height"},
    {NULL}};

/* A porosity fill still growing to full size. */
typedef struct {
  int64_t first_id, count; /* the fill's balls: ids first_id .. first_id + count - 1 */
  double factor;           /* placed at r / factor */
  double expand_time;      /* s */
  double *radius;          /* full radius of each ball (m) */
} Growth;

typedef struct {
  Growth *growth;
  size_t n_growth;
} Scene;

static int
read_region(HdemSim *sim, const HdemNode *node, HdemRegion *out)
{
  const HdemNode *type = host->node_get(node, "type");
  const char *t = host->node_text(type);
  if (!t) return host->node_error(sim, node, "a region needs `type: box` or `type: cylinder`");
  RegionSpec r = {0};
  int cyl = strcmp(t, "cylinder") == 0;
  if (host->node_read(sim, node, cyl ? cylinder_table : box_table, &r) != HDEM_OK)
    return HDEM_ERROR;
  memset(out, 0, sizeof *out);
  out->struct_size = sizeof *out;
  if (!cyl) {
    out->type = HDEM_REGION_BOX;
    for (int k = 0; k < 3; k++)
      if (!(r.hi[k] > r.lo[k])) return host->node_error(sim, node, "need hi > lo on every axis");
    memcpy(out->lo, r.lo, sizeof out->lo);
    memcpy(out->hi, r.hi, sizeof out->hi);
  } else {
    out->type = HDEM_REGION_CYLINDER;
    memcpy(out->base, r.base, sizeof out->base);
    memcpy(out->axis, r.axis, sizeof out->axis);
    out->radius = r.radius;
    out->height = r.height;
  }
  return HDEM_OK;
}

static int
scene_balls(HdemSim *sim, const HdemNode *list)
{
  if (!list) return HDEM_OK;
  if (host->node_kind(list) != HDEM_NODE_SEQ)
    return host->node_error(sim, list, "expected a list of balls");
  for (size_t k = 0; k < host->node_len(list); k++) {
    BallSpec s;
    if (host->node_read(sim, host->node_item(list, k), ball_table, &s) != HDEM_OK)
      return HDEM_ERROR;
    HdemBallInit b = {sizeof b};
    memcpy(b.position, s.position, sizeof b.position);
    memcpy(b.velocity, s.velocity, sizeof b.velocity);
    memcpy(b.angular_velocity, s.angular_velocity, sizeof b.angular_velocity);
    b.radius = s.radius;
    b.material = s.material;
    b.cluster = -1;
    b.flags = s.fixed ? HDEM_BALL_FIX_VELOCITY | HDEM_BALL_FIX_SPIN : 0;
    if (host->ball_add(sim, &b) < 0) return host->error_at(sim, host->node_item(list, k));
  }
  return HDEM_OK;
}

static int
scene_fills(Scene *self, HdemSim *sim, const HdemNode *list)
{
  if (!list) return HDEM_OK;
  if (host->node_kind(list) != HDEM_NODE_SEQ)
    return host->node_error(sim, list, "expected a list of fills");
  size_t n = host->node_len(list);
  self->growth = host->alloc(n * sizeof *self->growth);
  for (size_t k = 0; k < n; k++) {
    const HdemNode *item = host->node_item(list, k);
    FillSpec s;
    if (host->node_read(sim, item, fill_table, &s) != HDEM_OK) return HDEM_ERROR;
    int by_count = s.count != INT64_MIN, by_porosity = !isnan(s.porosity);
    if (by_count == by_porosity)
      return host->node_error(sim, item, "give either count or porosity");
    if (!isnan(s.radius_max) && s.radius_max < s.radius)
      return host->node_error(sim, item, "radius_max must be >= radius");
    HdemGenerate g = {sizeof g};
    if (read_region(sim, s.region, &g.region) != HDEM_OK) return HDEM_ERROR;
    g.count = by_count ? s.count : 0;
    g.porosity = by_porosity ? s.porosity : 0;
    g.radius_min = s.radius;
    g.radius_max = isnan(s.radius_max) ? s.radius : s.radius_max;
    g.material = s.material;
    g.cluster = -1;
    memcpy(g.velocity, s.velocity, sizeof g.velocity);
    g.max_attempts = s.max_attempts;
    if (host->generate(sim, &g) != HDEM_OK) return host->error_at(sim, item);
    if (g.expand_factor > 1.0) {
      HdemBallView v = {sizeof v};
      host->ball_view(sim, &v);
      Growth *gr = &self->growth[self->n_growth++];
      gr->first_id = v.id[g.first];
      gr->count = g.placed;
      gr->factor = g.expand_factor;
      gr->expand_time = s.expand_time;
      gr->radius = host->alloc((size_t)g.placed * sizeof(double));
      for (int64_t b = 0; b < g.placed; b++)
        gr->radius[b] = v.radius[g.first + b] * g.expand_factor;
      if (s.expand_time == 0.0)
        for (int64_t b = 0; b < g.placed; b++)
          host->ball_set_radius(sim, g.first + b, gr->radius[b]);
    }
  }
  return HDEM_OK;
}

static void scene_destroy(void *data);

static void *
scene_create(HdemSim *sim, const void *params)
{
  const SceneParams *p = params;
  Scene *self = host->alloc(sizeof *self);
  if (host->walls_from_node(sim, p->walls) != HDEM_OK || scene_balls(sim, p->balls) != HDEM_OK ||
      scene_fills(self, sim, p->generate) != HDEM_OK) {
    scene_destroy(self);
    return NULL;
  }
  return self;
}

/* Porosity fills: radii grow linearly from r / factor to r over expand_time. */
static int
scene_pre_step(void *data, HdemSim *sim)
{
  Scene *self = data;
  double t = host->time(sim) + host->timestep(sim);
  for (size_t k = 0; k < self->n_growth; k++) {
    Growth *g = &self->growth[k];
    if (g->expand_time <= 0.0) continue;
    double s = t >= g->expand_time ? 1.0 : t / g->expand_time;
    double scale = 1.0 / g->factor + (1.0 - 1.0 / g->factor) * s;
    for (int64_t b = 0; b < g->count; b++) {
      int64_t i = host->ball_index(sim, g->first_id + b);
      if (i >= 0) host->ball_set_radius(sim, i, g->radius[b] * scale);
    }
    if (s >= 1.0) g->expand_time = 0.0; /* done */
  }
  return HDEM_OK;
}

static void
scene_destroy(void *data)
{
  Scene *self = data;
  for (size_t k = 0; k < self->n_growth; k++) host->free(self->growth[k].radius);
  host->free(self->growth);
  host->free(self);
}

static const HdemMachineClass scene_class = {
    .struct_size = sizeof(HdemMachineClass),
    .name = "scene",
    .description = "generic experiment: explicit balls, walls with constant motion, random fills; "
                   "runs until solver.duration",
    .params = scene_params,
    .params_size = sizeof(SceneParams),
    .create = scene_create,
    .pre_step = scene_pre_step,
    .destroy = scene_destroy,
};

static int
scene_init(const HdemHost *h, HdemRegistrar *reg)
{
  host = h;
  return h->register_machine(reg, &scene_class);
}

HDEM_PLUGIN_DEFINE("scene", "0.1.0", "generic scene machine", scene_init)
