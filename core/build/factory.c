/* factory.c — particle factories: balls inserted during a run (factory.h). */
#include "build/factory.h"

#include <math.h>
#include <string.h>

#include "build/sizedist.h"
#include "build/spheregrid.h"
#include "build/wallspec.h"
#include "config/schema.h"
#include "engine/messages.h"
#include "engine/region.h"
#include "engine/vec3.h"
#include "engine/wallindex.h"

/* A factory warns once when it owes more than this many balls and more than
 * LAG_FRACTION of what is due: its region is full or too small for its rate. */
#define LAG_BALLS    10.0
#define LAG_FRACTION 0.05

/* The stream of a factory: the experiment's seed and its name (FNV-1a), so
 * that adding, removing or reordering other factories leaves its balls. */
static uint64_t
factory_stream(const char *name)
{
  uint64_t h = 0xcbf29ce484222325ull ^ 0x46414354ull; /* "FACT" */
  for (const unsigned char *p = (const unsigned char *)name; *p; p++)
    h = (h ^ *p) * 0x100000001b3ull;
  return h;
}

typedef struct {
  HdemFactoryState s;         /* first: the checkpointed state (engine/factory.h) */
  char *name;                 /* names the factory.<name>.* histories */
  HdemRegion region;          /* where the balls are put (cylinder axis unit) */
  int32_t material;           /* material index */
  double density;             /* kg/m^3 of the material */
  HdemSizeDistribution dist;  /* radii (arrays owned by sim->owned) */
  HdemSizeSampler sizes;      /* ready to draw */
  gboolean by_mass;           /* mass_rate (else count_rate) */
  double rate;                /* kg/s or 1/s */
  double start, end;          /* s: insertion from start until end (INFINITY: no end) */
  double total;               /* kg or balls in all, INFINITY: no limit */
  double velocity[3];         /* m/s of every new ball */
  double angular_velocity[3]; /* rad/s of every new ball */
  gint64 max_attempts;        /* random positions tried per ball */
  char *particle_class;       /* label or NULL */
  double mean_mass;           /* kg: the distribution's mean ball mass */
} Factory;

static void
factory_free(gpointer p)
{
  Factory *f = p;
  hdem_size_clear(&f->sizes);
  g_free(f->name);
  g_free(f->particle_class);
  g_free(f);
}

/* ---------------- reading ---------------- */

typedef struct {
  const char *name;
  const HdemNode *region, *face;
  int32_t material;
  double radius, radius_max; /* m, NAN */
  const HdemNode *size;
  double mass_rate, count_rate; /* kg/s, 1/s, NAN */
  double start, end;            /* s, end NAN */
  double mass;                  /* kg, NAN */
  int64_t count;                /* INT64_MIN */
  double velocity[3], angular_velocity[3];
  int64_t max_attempts;
  const char *particle_class;
} FactorySpec;

static const HdemParam factory_table[] = {
    HDEM_P_STRING(FactorySpec, name, HDEM_OPTIONAL,
                  "names the factory.<name>.mass and .count histories: letters, digits, '_', '-' "
                  "(default factory<index>)"),
    HDEM_P_NODE(FactorySpec, region, HDEM_OPTIONAL,
                "where balls are inserted: {type: box, lo, hi} or {type: cylinder, base, axis, "
                "radius, height}; each ball lies wholly inside (or give `face:`)"),
    HDEM_P_NODE(FactorySpec, face, HDEM_OPTIONAL,
                "a disc {center, normal, radius} the balls enter through instead of a region: "
                "they appear in the slab one largest diameter deep behind it and move along "
                "its normal (velocity: its component along the normal must be > 0)"),
    HDEM_P_MATERIAL(FactorySpec, material, NULL, "material of the balls (needs a density)"),
    HDEM_P_DOUBLE(FactorySpec, radius, "m", HDEM_OPTIONAL, HDEM_POSITIVE,
                  "ball radius (the smallest, with radius_max); or give `size:`"),
    HDEM_P_DOUBLE(FactorySpec, radius_max, "m", HDEM_OPTIONAL, HDEM_POSITIVE,
                  "largest radius: radii uniform in [radius, radius_max]"),
    HDEM_P_NODE(FactorySpec, size, HDEM_OPTIONAL,
                "radius distribution instead of radius / radius_max (as a fill's `size:`)"),
    HDEM_P_DOUBLE(FactorySpec, mass_rate, "kg/s", HDEM_OPTIONAL, HDEM_POSITIVE,
                  "mass inserted per second (give this or count_rate)"),
    HDEM_P_DOUBLE(FactorySpec, count_rate, "1/s", HDEM_OPTIONAL, HDEM_POSITIVE,
                  "balls inserted per second (give this or mass_rate)"),
    HDEM_P_DOUBLE(FactorySpec, start, "s", "0 s", HDEM_NONNEGATIVE, "insertion starts"),
    HDEM_P_DOUBLE(FactorySpec, end, "s", HDEM_OPTIONAL, HDEM_NONNEGATIVE,
                  "insertion ends (default: never)"),
    HDEM_P_DOUBLE(FactorySpec, mass, "kg", HDEM_OPTIONAL, HDEM_POSITIVE,
                  "mass_rate: stop after this mass in all"),
    HDEM_P_INT(FactorySpec, count, HDEM_OPTIONAL, HDEM_RANGE(1, 1e9),
               "count_rate: stop after this many balls in all"),
    HDEM_P_VEC3(FactorySpec, velocity, "m/s", "[0, 0, 0]", "velocity of every new ball"),
    HDEM_P_VEC3(FactorySpec, angular_velocity, "rad/s", "[0, 0, 0]",
                "angular velocity of every new ball"),
    HDEM_P_INT(FactorySpec, max_attempts, "200", HDEM_RANGE(1, 1e9),
               "random positions tried per ball in a step before the rest waits for the next"),
    HDEM_P_STRING(FactorySpec, particle_class, HDEM_OPTIONAL,
                  "particle class label, recorded when they leave through an outlet"),
    HDEM_PARAMS_END,
};

/* A factory's `face:`, a disc the balls come through. */
typedef struct {
  double center[3]; /* m */
  double normal[3]; /* the direction the balls cross it in (any length but 0) */
  double radius;    /* m */
} FaceSpec;

static const HdemParam face_table[] = {
    HDEM_P_VEC3(FaceSpec, center, "m", NULL, "centre of the disc"),
    HDEM_P_VEC3(FaceSpec, normal, "1", NULL,
                "the direction balls cross it in (any length but 0); they appear behind it"),
    HDEM_P_DOUBLE(FaceSpec, radius, "m", NULL, HDEM_POSITIVE, "radius of the disc"),
    HDEM_PARAMS_END,
};

/* The slab of depth 2 rmax behind the face (against its normal) as a
 * cylinder region: a ball there lies wholly behind the disc, within its rim. */
static gboolean
face_region(const HdemNode *node, double rmax, const double velocity[3], HdemRegion *out,
            GError **error)
{
  FaceSpec f;
  if (!hdem_params_read(node, face_table, &f, NULL, error)) return FALSE;
  double len =
      sqrt(f.normal[0] * f.normal[0] + f.normal[1] * f.normal[1] + f.normal[2] * f.normal[2]);
  if (!(len > 0)) {
    hdem_node_set_error(error, hdem_node_lookup(node, "normal"),
                        "the normal must not be zero: give the direction balls cross the disc in");
    return FALSE;
  }
  double n[3] = {f.normal[0] / len, f.normal[1] / len, f.normal[2] / len};
  if (!(velocity[0] * n[0] + velocity[1] * n[1] + velocity[2] * n[2] > 0)) {
    hdem_node_set_error(error, node,
                        "the balls would not come through the face: give the factory a velocity "
                        "with a component along the face's normal [%g, %g, %g] > 0",
                        n[0], n[1], n[2]);
    return FALSE;
  }
  if (!(f.radius > rmax)) {
    hdem_node_set_error(error, hdem_node_lookup(node, "radius"),
                        "the disc (radius %g m) is too small for the largest ball (radius %g "
                        "m): enlarge it or give smaller balls",
                        f.radius, rmax);
    return FALSE;
  }
  *out = (HdemRegion){sizeof *out, HDEM_REGION_CYLINDER};
  for (int a = 0; a < 3; a++) {
    out->base[a] = f.center[a] - 2 * rmax * n[a];
    out->axis[a] = n[a];
  }
  out->radius = f.radius;
  out->height = 2 * rmax;
  return TRUE;
}

static gboolean
valid_name(const char *s)
{
  if (!s || !*s) return FALSE;
  for (; *s; s++)
    if (!g_ascii_isalnum(*s) && *s != '_' && *s != '-') return FALSE;
  return TRUE;
}

/* Whether a ball of radius r fits wholly into the region. */
static gboolean
region_holds(const HdemRegion *R, double r)
{
  if (R->type == HDEM_REGION_BOX) {
    for (int k = 0; k < 3; k++)
      if (R->hi[k] - R->lo[k] < 2 * r) return FALSE;
    return TRUE;
  }
  return R->radius >= r && R->height >= 2 * r;
}

static int
mass_fn(void *data, HdemSim *sim, int64_t select, double *out)
{
  (void)sim, (void)select;
  *out = ((const Factory *)data)->s.mass;
  return HDEM_OK;
}

static int
count_fn(void *data, HdemSim *sim, int64_t select, double *out)
{
  (void)sim, (void)select;
  *out = (double)((const Factory *)data)->s.count;
  return HDEM_OK;
}

static gboolean factories_step(HdemSim *sim, GError **error);

/* The domain a ball escapes from (escape.h) holds the balls made so far and
 * the factory's region, where balls will be. */
static void
escape_box_add(HdemSim *sim, const HdemRegion *R)
{
  HdemEscape *e = &sim->escape;
  const HdemBalls *B = &sim->balls;
  if (!e->have_start) {
    for (int k = 0; k < 3; k++) e->lo0[k] = INFINITY, e->hi0[k] = -INFINITY;
    for (gint64 i = 0; i < B->n; i++)
      for (int k = 0; k < 3; k++) {
        e->lo0[k] = MIN(e->lo0[k], B->x[i][k] - B->radius[i]);
        e->hi0[k] = MAX(e->hi0[k], B->x[i][k] + B->radius[i]);
      }
    e->have_start = TRUE;
  }
  double lo[3], hi[3];
  hdem_region_bounds(R, lo, hi);
  for (int k = 0; k < 3; k++) e->lo0[k] = MIN(e->lo0[k], lo[k]), e->hi0[k] = MAX(e->hi0[k], hi[k]);
}

static gboolean
factory_entry(HdemSim *sim, const HdemNode *item, guint index, gboolean build, GError **error)
{
  if (item->kind != HDEM_NODE_MAP) {
    hdem_node_set_error(error, item,
                        "expected a factory: {name, region, material, radius | size, mass_rate | "
                        "count_rate, ...}");
    return FALSE;
  }
  FactorySpec s = {0};
  HdemParamContext ctx = hdem_sim_param_context(sim);
  if (!hdem_params_read(item, factory_table, &s, &ctx, error)) return FALSE;
  Factory *f = g_new0(Factory, 1);
  gboolean ok = TRUE;
#define FAIL_AT(node, ...)                                                                         \
  do {                                                                                             \
    hdem_node_set_error(error, (node) ? (node) : item, __VA_ARGS__);                               \
    ok = FALSE;                                                                                    \
    goto done;                                                                                     \
  } while (0)
  f->name = s.name ? g_strdup(s.name) : g_strdup_printf("factory%u", index);
  if (!valid_name(f->name))
    FAIL_AT(hdem_node_lookup(item, "name"),
            "factory name '%s': use letters, digits, '_' and '-' (it names the "
            "factory.<name>.mass history)",
            f->name);
  for (guint k = 0; sim->build.factories && k < sim->build.factories->len; k++)
    if (strcmp(((Factory *)g_ptr_array_index(sim->build.factories, k))->name, f->name) == 0)
      FAIL_AT(hdem_node_lookup(item, "name"), "a factory named '%s' exists already: rename one",
              f->name);
  gboolean has_mass = !isnan(s.mass_rate), has_count = !isnan(s.count_rate);
  if (has_mass == has_count)
    FAIL_AT(hdem_node_lookup(item, has_mass ? "count_rate" : "mass_rate"),
            "%s: give one of mass_rate (kg/s) or count_rate (balls per second)",
            has_mass ? "both mass_rate and count_rate are given" : "no rate");
  f->by_mass = has_mass;
  f->rate = has_mass ? s.mass_rate : s.count_rate;
  if (has_mass && s.count != INT64_MIN)
    FAIL_AT(hdem_node_lookup(item, "count"),
            "count limits a count_rate factory; with mass_rate limit the total by `mass:`");
  if (has_count && !isnan(s.mass))
    FAIL_AT(hdem_node_lookup(item, "mass"),
            "mass limits a mass_rate factory; with count_rate limit the total by `count:`");
  f->total = has_mass ? (isnan(s.mass) ? INFINITY : s.mass)
                      : (s.count == INT64_MIN ? INFINITY : (double)s.count);
  f->start = s.start;
  f->end = isnan(s.end) ? INFINITY : s.end;
  if (!(f->end > f->start))
    FAIL_AT(hdem_node_lookup(item, "end"),
            "end (%g s) must be after start (%g s): give a later end or omit it", f->end, f->start);
  if (!s.region == !s.face)
    FAIL_AT(item, "a factory inserts into a `region:` or through a `face:`: give one of them");
  if (s.region && !hdem_region_from_node(s.region, &f->region, error)) {
    ok = FALSE;
    goto done;
  }
  f->material = s.material;
  if (!hdem_materials_get(&sim->materials, f->material, "density", &f->density) ||
      !(f->density > 0))
    FAIL_AT(hdem_node_lookup(item, "material"),
            "material '%s' has no density, which balls need: set materials.%s.density",
            sim->materials.names[f->material], sim->materials.names[f->material]);
  if (s.size) {
    if (!isnan(s.radius) || !isnan(s.radius_max))
      FAIL_AT(hdem_node_lookup(item, isnan(s.radius) ? "radius_max" : "radius"),
              "give either `radius:` (with `radius_max:`) or `size:`, not both");
    if (!hdem_size_from_node(s.size, &f->dist, sim->owned, error)) {
      ok = FALSE;
      goto done;
    }
  } else {
    if (isnan(s.radius))
      FAIL_AT(item, "a factory needs `radius:` (with `radius_max:` for radii uniform in "
                    "[radius, radius_max]) or a `size:` distribution");
    if (!isnan(s.radius_max) && s.radius_max < s.radius)
      FAIL_AT(hdem_node_lookup(item, "radius_max"), "radius_max must be >= radius");
    f->dist = (HdemSizeDistribution){sizeof f->dist};
    f->dist.kind = HDEM_SIZE_UNIFORM;
    f->dist.radius_min = s.radius;
    f->dist.radius_max = isnan(s.radius_max) ? s.radius : s.radius_max;
  }
  GError *e = NULL;
  if (!hdem_size_prepare(&f->sizes, &f->dist, &e)) {
    hdem_node_set_error(error, s.size ? s.size : item, "%s", e->message);
    g_error_free(e);
    ok = FALSE;
    goto done;
  }
  if (s.face && !face_region(s.face, f->sizes.rmax, s.velocity, &f->region, error)) {
    ok = FALSE;
    goto done;
  }
  if (!region_holds(&f->region, f->sizes.rmax))
    FAIL_AT(s.region ? s.region : s.face,
            "the region is too small for the largest ball (radius %g m): enlarge it or give "
            "smaller balls",
            f->sizes.rmax);
  f->mean_mass = f->density * 4.0 / 3.0 * G_PI * hdem_size_moment(&f->sizes, 3);
  memcpy(f->velocity, s.velocity, sizeof f->velocity);
  memcpy(f->angular_velocity, s.angular_velocity, sizeof f->angular_velocity);
  f->max_attempts = s.max_attempts;
  f->particle_class = g_strdup(s.particle_class);
  if (f->particle_class && hdem_particle_class_intern(sim, f->particle_class, &e) < 0) {
    hdem_node_set_error(error, hdem_node_lookup(item, "particle_class"), "%s", e->message);
    g_error_free(e);
    ok = FALSE;
    goto done;
  }
  if (build) {
    hdem_rng_seed(&f->s.rng, sim->seed, factory_stream(f->name));
    f->s.next_radius = hdem_size_draw(&f->sizes, &f->s.rng);
    hdem_models_use_material(sim, f->material, FALSE);
    escape_box_add(sim, &f->region);
    HdemDtProbe p = {f->sizes.rmin, f->density * 4.0 / 3.0 * G_PI * pow(f->sizes.rmin, 3),
                     f->material};
    g_array_append_val(sim->run.dt_probes, p);
    char *q = g_strdup_printf("factory.%s.mass", f->name);
    hdem_quantity_add(sim, q, "kg", 1, HDEM_QUANTITY_RECORD, mass_fn, f);
    g_free(q);
    q = g_strdup_printf("factory.%s.count", f->name);
    hdem_quantity_add(sim, q, "1", 1, 0, count_fn, f);
    g_free(q);
  }
#undef FAIL_AT
done:
  hdem_params_clear(factory_table, &s);
  if (!ok) {
    factory_free(f);
    return FALSE;
  }
  if (!sim->build.factories) sim->build.factories = g_ptr_array_new_with_free_func(factory_free);
  g_ptr_array_add(sim->build.factories, f);
  sim->build.factories_step = factories_step;
  return TRUE;
}

gboolean
hdem_factories_from_node(HdemSim *sim, const HdemNode *seq, gboolean build, GError **error)
{
  if (!seq || seq->kind == HDEM_NODE_NULL) return TRUE;
  if (seq->kind != HDEM_NODE_SEQ) {
    hdem_node_set_error(error, seq, "expected a list of factories: [{name, region, ...}]");
    return FALSE;
  }
  for (guint k = 0; k < seq->items->len; k++)
    if (!factory_entry(sim, g_ptr_array_index(seq->items, k), k, build, error)) return FALSE;
  return TRUE;
}

/* ---------------- inserting ---------------- */

/* A uniform random centre for a ball of radius r wholly inside the region
 * (region_holds(R, r) is checked at setup). */
static void
sample(const HdemRegion *R, double r, HdemRng *rng, double x[3])
{
  if (R->type == HDEM_REGION_BOX) {
    for (int k = 0; k < 3; k++) {
      double lo = R->lo[k] + r, hi = R->hi[k] - r;
      x[k] = lo + (hi - lo) * hdem_rng_uniform(rng);
    }
    return;
  }
  double rr = R->radius - r, hh = R->height - 2 * r;
  double e1[3], e2[3], t[3] = {1, 0, 0};
  const double *a = R->axis;
  if (fabs(a[0]) > 0.9) t[0] = 0, t[1] = 1;
  hdem_cross3(a, t, e1);
  double n = hdem_norm3(e1);
  for (int k = 0; k < 3; k++) e1[k] /= n;
  hdem_cross3(a, e1, e2);
  double rho = rr * sqrt(hdem_rng_uniform(rng));
  double th = 2 * G_PI * hdem_rng_uniform(rng);
  double z = r + hh * hdem_rng_uniform(rng);
  for (int k = 0; k < 3; k++)
    x[k] = R->base[k] + rho * (cos(th) * e1[k] + sin(th) * e2[k]) + z * a[k];
}

/* What is due by time t: kg (mass_rate) or whole balls (count_rate). */
static double
due_at(const Factory *f, double t)
{
  if (t < f->start) return 0.0;
  double d = f->rate * (MIN(t, f->end) - f->start);
  if (!f->by_mass) d = floor(d * (1 + 1e-12)); /* whole balls; rate x t exact at the step */
  return MIN(d, f->total);
}

static gboolean
wants_ball(const Factory *f, double due)
{
  if (!f->by_mass) return (double)f->s.count < due;
  double m = f->density * 4.0 / 3.0 * G_PI * pow(f->s.next_radius, 3);
  return f->s.mass + 0.5 * m <= due;
}

static void
grid_for(HdemSphereGrid *g, const HdemSim *sim, const Factory *f)
{
  const HdemBalls *B = &sim->balls;
  double lo[3], hi[3], rmax = 0;
  hdem_region_bounds(&f->region, lo, hi);
  for (gint64 i = 0; i < B->n; i++) rmax = MAX(rmax, B->radius[i]);
  double reach = rmax + f->sizes.rmax; /* a centre farther out touches no new ball */
  hdem_sphere_grid_init(g, lo, hi, 2 * MAX(rmax, f->sizes.rmax), 4 * B->n + 4096);
  for (gint64 i = 0; i < B->n; i++) {
    const double *x = B->x[i];
    gboolean near = TRUE;
    for (int k = 0; k < 3 && near; k++) near = x[k] >= lo[k] - reach && x[k] <= hi[k] + reach;
    if (near) hdem_sphere_grid_add(g, x, B->radius[i]);
  }
}

static gboolean
factory_insert(HdemSim *sim, Factory *f, GArray *cands, GArray *scratch, GError **error)
{
  double due = due_at(f, sim->run.time);
  if (!wants_ball(f, due)) {
    f->s.owed = due - (f->by_mass ? f->s.mass : (double)f->s.count);
    return TRUE;
  }
  HdemSphereGrid grid;
  grid_for(&grid, sim, f);
  hdem_walls_index_update(&sim->walls);
  gboolean ok = TRUE;
  while (ok && wants_ball(f, due)) {
    double r = f->s.next_radius, x[3];
    gboolean found = FALSE;
    for (gint64 a = 0; a < f->max_attempts && !found; a++) {
      sample(&f->region, r, &f->s.rng, x);
      if (!hdem_sphere_grid_free_at(&grid, x, r)) continue;
      g_array_set_size(cands, 0);
      hdem_walls_candidates(&sim->walls, x, r, 0.0, cands, scratch);
      found = cands->len == 0;
    }
    if (!found) { /* full for now: the rest waits for the next step */
      f->s.failures++;
      break;
    }
    HdemBallInit init = {sizeof init};
    memcpy(init.position, x, sizeof init.position);
    memcpy(init.velocity, f->velocity, sizeof init.velocity);
    memcpy(init.angular_velocity, f->angular_velocity, sizeof init.angular_velocity);
    init.radius = r;
    init.material = f->material;
    init.cluster = -1;
    init.particle_class = f->particle_class;
    gint64 i = hdem_sim_add_ball(sim, &init, error);
    if (i < 0) {
      ok = FALSE;
      break;
    }
    HdemBalls *B = &sim->balls;
    double m = B->mass[i], v2 = hdem_dot3(B->v[i], B->v[i]), w2 = hdem_dot3(B->w[i], B->w[i]);
    /* it touches nothing: gravity is its whole force until the next evaluation */
    for (int k = 0; k < 3; k++) B->f[i][k] = m * sim->solver.gravity[k];
    sim->energy.inflow +=
        0.5 * m * v2 + 0.5 * B->inertia[i] * w2 - m * hdem_dot3(sim->solver.gravity, x);
    hdem_sphere_grid_add(&grid, x, r);
    f->s.count++;
    f->s.mass += m;
    f->s.next_radius = hdem_size_draw(&f->sizes, &f->s.rng);
  }
  hdem_sphere_grid_clear(&grid);
  f->s.owed = due - (f->by_mass ? f->s.mass : (double)f->s.count);
  f->s.max_owed = MAX(f->s.max_owed, f->s.owed);
  double owed_balls = f->by_mass ? f->s.owed / f->mean_mass : f->s.owed;
  double due_balls = f->by_mass ? due / f->mean_mass : due;
  if (!f->s.warned && owed_balls > LAG_BALLS && owed_balls > LAG_FRACTION * due_balls) {
    f->s.warned = TRUE;
    hdem_sim_warn(sim,
                  "factory '%s' falls behind at t = %g s: %.4g balls (%.4g kg) due are not in, "
                  "its region has no room for them (see factory.%s.owed_mass in the results); "
                  "enlarge the region, lower the rate or let the balls leave it faster",
                  f->name, sim->run.time, owed_balls, owed_balls * f->mean_mass, f->name);
  }
  return ok;
}

static gboolean
factories_step(HdemSim *sim, GError **error)
{
  if (sim->domain) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "factories: inserting balls over MPI ranks is not supported yet: run this "
                "experiment without mpirun");
    return FALSE;
  }
  GArray *cands = g_array_new(FALSE, FALSE, sizeof(int32_t));
  GArray *scratch = g_array_new(FALSE, FALSE, sizeof(int32_t));
  gboolean ok = TRUE;
  for (guint k = 0; ok && k < sim->build.factories->len; k++)
    ok = factory_insert(sim, g_ptr_array_index(sim->build.factories, k), cands, scratch, error);
  g_array_free(cands, TRUE);
  g_array_free(scratch, TRUE);
  return ok;
}

/* ---------------- results ---------------- */

void
hdem_factories_summarize(HdemSim *sim)
{
  if (!sim->build.factories) return;
  for (guint k = 0; k < sim->build.factories->len; k++) {
    const Factory *f = g_ptr_array_index(sim->build.factories, k);
    double due = due_at(f, sim->run.time);
    double due_mass = f->by_mass ? due : due * f->mean_mass;
    double owed_mass = f->by_mass ? f->s.owed : f->s.owed * f->mean_mass;
    struct {
      const char *key, *unit;
      double value;
    } r[] = {{"mass", "kg", f->s.mass},
             {"count", "1", (double)f->s.count},
             {"due_mass", "kg", due_mass},
             {"owed_mass", "kg", owed_mass},
             {"failures", "1", (double)f->s.failures}};
    for (gsize j = 0; j < G_N_ELEMENTS(r); j++) {
      char *name = g_strdup_printf("factory.%s.%s", f->name, r[j].key);
      sim->host->result(sim, name, r[j].unit, r[j].value);
      g_free(name);
    }
  }
}

/* For the config reference (schema.h). */
const HdemSchemaSection *
hdem_factories_schema(void)
{
  static const HdemSchemaSection list[] = {
      {"factories[i]",
       "A particle factory inserts balls during the run at a mass or count rate into a region "
       "(or through a face), "
       "at random places that overlap no ball and no wall; what finds no room waits for the "
       "next step. Histories `factory.<name>.mass` (kg, recorded) and `factory.<name>.count`; "
       "results `factory.<name>.mass`, `.count`, `.due_mass`, `.owed_mass`, `.failures`.",
       factory_table},
      {"factories[i].face",
       "A disc the factory's balls come through instead of a region: they appear in the slab "
       "one largest diameter deep behind it (against the normal), within its rim.",
       face_table},
      {NULL}};
  return list;
}
