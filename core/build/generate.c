/* generate.c — random non-overlapping placement of balls in a region (with
 * the count for a target porosity, PFC's radius expansion), and of copies
 * of particle templates as balls, clumps or bonded clusters. */
#include "build/generate.h"

#include "build/budget.h"
#include "build/cluster.h"
#include "build/sizedist.h"
#include "build/spheregrid.h"
#include "build/templates.h"
#include "engine/geometry.h"
#include "engine/region.h"

#include <math.h>
#include <string.h>

/* Solid fraction at which random sequential placement still succeeds
 * quickly; denser targets are placed smaller and grown by the caller. */
#define PLACEABLE_FRACTION 0.2

static double
region_volume(const HdemRegion *R)
{
  if (R->type == HDEM_REGION_BOX)
    return (R->hi[0] - R->lo[0]) * (R->hi[1] - R->lo[1]) * (R->hi[2] - R->lo[2]);
  return G_PI * R->radius * R->radius * R->height;
}

static void
basis(const double a[3], double e1[3], double e2[3])
{
  double t[3] = {1, 0, 0};
  if (fabs(a[0]) > 0.9) t[0] = 0, t[1] = 1;
  e1[0] = a[1] * t[2] - a[2] * t[1];
  e1[1] = a[2] * t[0] - a[0] * t[2];
  e1[2] = a[0] * t[1] - a[1] * t[0];
  double n = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (int k = 0; k < 3; k++) e1[k] /= n;
  e2[0] = a[1] * e1[2] - a[2] * e1[1];
  e2[1] = a[2] * e1[0] - a[0] * e1[2];
  e2[2] = a[0] * e1[1] - a[1] * e1[0];
}

/* A uniform random centre for a ball of radius r fully inside the region;
 * FALSE when the region is too small for it. */
static gboolean
sample(HdemSim *sim, const HdemRegion *R, double r, double x[3])
{
  if (R->type == HDEM_REGION_BOX) {
    for (int k = 0; k < 3; k++) {
      double lo = R->lo[k] + r, hi = R->hi[k] - r;
      if (hi < lo) return FALSE;
      x[k] = lo + (hi - lo) * hdem_rng_uniform(&sim->rng);
    }
    return TRUE;
  }
  double rr = R->radius - r, hh = R->height - 2 * r;
  if (rr < 0 || hh < 0) return FALSE;
  double e1[3], e2[3];
  basis(R->axis, e1, e2);
  double rho = rr * sqrt(hdem_rng_uniform(&sim->rng));
  double th = 2 * G_PI * hdem_rng_uniform(&sim->rng);
  double z = r + hh * hdem_rng_uniform(&sim->rng);
  for (int k = 0; k < 3; k++)
    x[k] = R->base[k] + rho * (cos(th) * e1[k] + sin(th) * e2[k]) + z * R->axis[k];
  return TRUE;
}

static gboolean fill(HdemSim *sim, HdemGenerate *g, const HdemSizeSampler *sizes, double volume,
                     GError **error);

gboolean
hdem_generate(HdemSim *sim, HdemGenerate *g, GError **error)
{
  HdemRegion *R = &g->region;
  if (R->type == HDEM_REGION_CYLINDER) {
    double n = sqrt(R->axis[0] * R->axis[0] + R->axis[1] * R->axis[1] + R->axis[2] * R->axis[2]);
    if (!(n > 0)) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID, "region axis is zero");
      return FALSE;
    }
    for (int k = 0; k < 3; k++) R->axis[k] /= n;
  }
  const HdemSizeDistribution *dist = HDEM_STRUCT_HAS(g, HdemGenerate, size) ? g->size : NULL;
  HdemSizeDistribution uniform = {sizeof uniform};
  double volume = region_volume(R);
  if (!dist) { /* radius_min, radius_max: uniform, as before distributions existed */
    double rmin = g->radius_min, rmax = g->radius_max > 0 ? g->radius_max : g->radius_min;
    if (!(rmin > 0) || rmax < rmin || !(volume > 0)) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                  "generate: needs 0 < radius_min <= radius_max and a region of positive volume");
      return FALSE;
    }
    uniform.kind = HDEM_SIZE_UNIFORM;
    uniform.radius_min = rmin;
    uniform.radius_max = rmax;
    dist = &uniform;
  } else if (!(volume > 0)) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "generate: the region has no volume");
    return FALSE;
  }
  HdemSizeSampler sizes;
  GError *e = NULL;
  if (!hdem_size_prepare(&sizes, dist, &e)) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID, "generate: size: %s",
                e->message);
    g_error_free(e);
    return FALSE;
  }
  gboolean ok = fill(sim, g, &sizes, volume, error);
  hdem_size_clear(&sizes);
  return ok;
}

/* What a fill asked for and made, for summary.json (sim->build.fills). */
static void
record_fill(HdemSim *sim, const HdemGenerate *g, const HdemSizeSampler *sizes, gint64 count,
            double *drawn)
{
  HdemFill f = {0};
  f.size = sizes->d;
  if (f.size.n > 0) {
    f.size.size = g_memdup2(sizes->d.size, f.size.n * sizeof(double));
    f.size.fraction = g_memdup2(sizes->d.fraction, f.size.n * sizeof(double));
  }
  f.count = count;
  f.porosity = g->count > 0 ? NAN : g->porosity;
  f.material = g->material;
  const char *label = HDEM_STRUCT_HAS(g, HdemGenerate, particle_class) ? g->particle_class : NULL;
  f.particle_class = g_strdup(label);
  f.placed = g->placed;
  hdem_size_expected(sizes, &f.expected);
  hdem_size_sample_stats(drawn, g->placed, &f.achieved);
  g_array_append_val(sim->build.fills, f);
}

static gboolean
fill(HdemSim *sim, HdemGenerate *g, const HdemSizeSampler *sizes, double volume, GError **error)
{
  HdemRegion *R = &g->region;
  double rmax = sizes->rmax;
  /* mean ball volume of the distribution */
  double mean_r3 = hdem_size_moment(sizes, 3);
  double ball_volume = 4.0 / 3.0 * G_PI * mean_r3;
  gint64 count = g->count;
  double factor = 1.0;
  if (count <= 0) {
    if (!(g->porosity > 0 && g->porosity < 1)) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                  "generate: give a count or a porosity in (0, 1)");
      return FALSE;
    }
    count = (gint64)llround((1 - g->porosity) * volume / ball_volume);
    double solid = (1 - g->porosity);
    if (solid > PLACEABLE_FRACTION) factor = cbrt(solid / PLACEABLE_FRACTION);
  }
  if (count > 100000000) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "generate: %" G_GINT64_FORMAT " balls is more than this build places (1e8)", count);
    return FALSE;
  }
  if (!hdem_budget_balls((double)(sim->balls.n + count), "generate", error)) return FALSE;
  double solid = count * ball_volume / volume / (factor * factor * factor);
  gint64 attempts = g->max_attempts > 0 ? g->max_attempts : 2000;
  const char *label = HDEM_STRUCT_HAS(g, HdemGenerate, particle_class) ? g->particle_class : NULL;
  if (label && hdem_particle_class_intern(sim, label, error) < 0) return FALSE;

  HdemSphereGrid grid;
  double lo[3], hi[3];
  hdem_region_bounds(R, lo, hi);
  double exist_rmax = 0;
  for (gint64 i = 0; i < sim->balls.n; i++) exist_rmax = MAX(exist_rmax, sim->balls.radius[i]);
  /* sparse: coarser cells */
  hdem_sphere_grid_init(&grid, lo, hi, 2 * MAX(rmax / factor, exist_rmax), 4 * count + 4096);
  for (gint64 i = 0; i < sim->balls.n; i++) {
    const double *x = sim->balls.x[i];
    gboolean inside = TRUE;
    for (int k = 0; k < 3; k++) inside &= x[k] >= lo[k] - grid.h && x[k] <= hi[k] + grid.h;
    if (inside) hdem_sphere_grid_add(&grid, x, sim->balls.radius[i]);
  }

  g->first = sim->balls.n;
  g->placed = 0;
  g->expand_factor = factor;
  gboolean ok = TRUE;
  double *drawn = g_new(double, MAX(count, 1)); /* full-size radii (m) */
  for (gint64 b = 0; b < count && ok; b++) {
    double r = hdem_size_draw(sizes, &sim->rng);
    double rp = r / factor, x[3];
    drawn[b] = r;
    gboolean placed = FALSE;
    for (gint64 a = 0; a < attempts && !placed; a++) {
      if (!sample(sim, R, rp, x)) break;
      placed = hdem_sphere_grid_free_at(&grid, x, rp);
    }
    if (!placed) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                  "generate: placed only %" G_GINT64_FORMAT " of %" G_GINT64_FORMAT
                  " balls without overlap (solid fraction %.2f of the region; random placement "
                  "jams near 0.3): enlarge the region, place fewer balls, or give a porosity",
                  g->placed, count, solid);
      ok = FALSE;
      break;
    }
    hdem_sphere_grid_add(&grid, x, rp);
    HdemBallInit init = {sizeof init};
    memcpy(init.position, x, sizeof init.position);
    memcpy(init.velocity, g->velocity, sizeof init.velocity);
    init.radius = rp;
    init.material = g->material;
    init.cluster = g->cluster;
    init.particle_class = label;
    if (hdem_sim_add_ball(sim, &init, error) < 0)
      ok = FALSE;
    else
      g->placed++;
  }
  hdem_sphere_grid_clear(&grid);
  if (ok && factor > 1.0 && g->placed > 0) {
    /* the balls were placed small: back to full size, at once or over expand_time */
    HdemGrowth gr = {sim->balls.id[g->first],
                     g->placed,
                     factor,
                     sim->run.time,
                     g->expand_time,
                     g_new(double, g->placed),
                     g->material,
                     NAN,
                     NAN};
    if (HDEM_STRUCT_HAS(g, HdemGenerate, growth_friction)) gr.friction = g->growth_friction;
    for (gint64 b = 0; b < g->placed; b++) gr.radius[b] = sim->balls.radius[g->first + b] * factor;
    if (g->expand_time > 0) {
      hdem_sim_add_growth(sim, &gr);
    } else {
      for (gint64 b = 0; b < g->placed; b++) hdem_sim_set_radius(sim, g->first + b, gr.radius[b]);
      g_free(gr.radius);
    }
  }
  if (ok) record_fill(sim, g, sizes, count, drawn);
  g_free(drawn);
  return ok;
}

/* ---------------- template copies ---------------- */

static gboolean
region_contains(const HdemRegion *R, const double x[3], double r)
{
  if (R->type == HDEM_REGION_BOX) {
    for (int k = 0; k < 3; k++)
      if (x[k] - r < R->lo[k] || x[k] + r > R->hi[k]) return FALSE;
    return TRUE;
  }
  double d[3] = {x[0] - R->base[0], x[1] - R->base[1], x[2] - R->base[2]};
  double z = d[0] * R->axis[0] + d[1] * R->axis[1] + d[2] * R->axis[2];
  double rho2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - z * z;
  return z - r >= 0 && z + r <= R->height && sqrt(MAX(rho2, 0.0)) + r <= R->radius;
}

/* A rotation uniformly distributed over SO(3) (Shoemake). */
static void
random_quaternion(HdemRng *rng, double q[4])
{
  double u1 = hdem_rng_uniform(rng), u2 = hdem_rng_uniform(rng), u3 = hdem_rng_uniform(rng);
  double a = sqrt(1 - u1), b = sqrt(u1);
  q[0] = a * sin(2 * G_PI * u2);
  q[1] = a * cos(2 * G_PI * u2);
  q[2] = b * sin(2 * G_PI * u3);
  q[3] = b * cos(2 * G_PI * u3);
}

static gboolean
build_shape(const HdemPlace *p, HdemShape *s, GError **error)
{
  switch (p->type) {
    case HDEM_TEMPLATE_FIBRE:
      return hdem_shape_fibre(s, p->size[0], p->size[1], error);
    case HDEM_TEMPLATE_CORE_BLOCK:
      return hdem_shape_core_block(s, p->size[0], p->size[1], p->size[2], error);
    case HDEM_TEMPLATE_STEM:
      return hdem_shape_stem(s, p->size[0], p->size[1], p->size[2], error);
    case HDEM_TEMPLATE_SPHERES: {
      if (!p->spheres || p->n_spheres == 0) break;
      double(*x)[3] = g_malloc_n(p->n_spheres, sizeof(double[3]));
      double *r = g_new(double, p->n_spheres);
      for (gsize k = 0; k < p->n_spheres; k++) {
        memcpy(x[k], p->spheres[k], sizeof x[k]);
        r[k] = p->spheres[k][3];
      }
      gboolean ok = hdem_shape_spheres(s, p->n_spheres, (const double(*)[3])x, r, error);
      g_free(x);
      g_free(r);
      return ok;
    }
  }
  g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
              "place: unknown template type %d or no spheres", p->type);
  return FALSE;
}

gboolean
hdem_place(HdemSim *sim, HdemPlace *p, GError **error)
{
  const char *label = HDEM_STRUCT_HAS(p, HdemPlace, particle_class) ? p->particle_class : NULL;
  if (label && hdem_particle_class_intern(sim, label, error) < 0) return FALSE;
  HdemShape shape = {0};
  if (!build_shape(p, &shape, error)) return FALSE;
  double rho;
  if (!hdem_materials_get(&sim->materials, p->material, "density", &rho)) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "material '%s' has no density, which particles need",
                p->material >= 0 && (gsize)p->material < sim->materials.n
                    ? sim->materials.names[p->material]
                    : "?");
    hdem_shape_clear(&shape);
    return FALSE;
  }
  HdemMassRule rule = p->as == HDEM_AS_CLUMP && p->mass_rule == 0 ? HDEM_MASS_UNION : HDEM_MASS_SUM;
  HdemMassProps mp;
  hdem_mass_props(&shape, rho, rule, &mp);
  gint64 count = p->count > 0 ? p->count : (gint64)ceil(p->mass / mp.mass - 1e-9);
  if (count <= 0 || count > 10000000) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "place: %" G_GINT64_FORMAT " copies (give count >= 1 or a positive mass)", count);
    hdem_shape_clear(&shape);
    return FALSE;
  }
  if (!hdem_budget_balls((double)sim->balls.n + (double)count * (double)shape.n, "place", error)) {
    hdem_shape_clear(&shape);
    return FALSE;
  }
  if (p->random && p->region.type == HDEM_REGION_CYLINDER) {
    double *a = p->region.axis, n = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (int k = 0; k < 3; k++) a[k] /= n;
  }
  /* existing balls and the new ones, for the overlap test */
  HdemSphereGrid grid;
  double lo[3], hi[3], rmax = 0;
  if (p->random)
    hdem_region_bounds(&p->region, lo, hi);
  else
    for (int k = 0; k < 3; k++) {
      lo[k] = p->position[k] - hdem_shape_radius(&shape);
      hi[k] = p->position[k] + hdem_shape_radius(&shape);
    }
  for (gsize k = 0; k < shape.n; k++) rmax = MAX(rmax, shape.r[k]);
  for (gint64 i = 0; i < sim->balls.n; i++) rmax = MAX(rmax, sim->balls.radius[i]);
  hdem_sphere_grid_init(&grid, lo, hi, 2 * rmax,
                        4 * (count * (gint64)shape.n + sim->balls.n) + 4096);
  for (gint64 i = 0; i < sim->balls.n; i++)
    hdem_sphere_grid_add(&grid, sim->balls.x[i], sim->balls.radius[i]);

  p->first_ball = sim->balls.n;
  p->first_clump = sim->clumps.n;
  p->placed = 0;
  p->n_balls = 0;
  p->placed_mass = 0;
  p->balls_per_copy = (int64_t)shape.n;
  gint64 attempts = p->max_attempts > 0 ? p->max_attempts : 5000;
  double(*x)[3] = g_malloc_n(shape.n, sizeof(double[3]));
  gint64 *members = g_new(gint64, shape.n);
  gboolean ok = TRUE;
  for (gint64 copy = 0; copy < count && ok; copy++) {
    gboolean found = FALSE;
    for (gint64 a = 0; a < (p->random ? attempts : 1) && !found; a++) {
      double q[4], c[3];
      if (p->random) {
        random_quaternion(&sim->rng, q);
        if (!sample(sim, &p->region, 0.0, c)) break;
      } else {
        memcpy(q, p->orientation, sizeof q);
        memcpy(c, p->position, sizeof c);
      }
      found = TRUE;
      for (gsize k = 0; k < shape.n && found; k++) {
        hdem_quat_rotate(q, shape.x[k], x[k]);
        for (int d = 0; d < 3; d++) x[k][d] += c[d];
        found = (!p->random || region_contains(&p->region, x[k], shape.r[k])) &&
                hdem_sphere_grid_free_at(&grid, x[k], shape.r[k]);
      }
    }
    if (!found) {
      g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                  "place: placed %" G_GINT64_FORMAT " of %" G_GINT64_FORMAT
                  " copies without overlap%s: enlarge the region or place fewer",
                  p->placed, count, p->random ? "" : " (the given position overlaps a ball)");
      ok = FALSE;
      break;
    }
    gint64 cluster = p->as == HDEM_AS_BALLS ? -1 : sim->build.next_cluster++;
    for (gsize k = 0; k < shape.n && ok; k++) {
      HdemBallInit init = {sizeof init};
      memcpy(init.position, x[k], sizeof init.position);
      memcpy(init.velocity, p->velocity, sizeof init.velocity);
      init.radius = shape.r[k];
      init.material = p->material;
      init.cluster = cluster;
      init.particle_class = label;
      members[k] = hdem_sim_add_ball(sim, &init, error);
      ok = members[k] >= 0;
      if (ok) hdem_sphere_grid_add(&grid, x[k], shape.r[k]);
    }
    static const double still[3] = {0, 0, 0};
    if (ok && p->as == HDEM_AS_CLUMP)
      ok = hdem_sim_clump_make(sim, members, (gint64)shape.n, rule, cluster, p->velocity, still,
                               error) >= 0;
    if (ok && p->as == HDEM_AS_CLUSTER && p->bond_type >= 0)
      hdem_sim_bond_touching(sim, (gint16)p->bond_type, members, (gint64)shape.n, p->bond_gap);
    if (ok) {
      p->placed++;
      p->n_balls += (int64_t)shape.n;
      p->placed_mass += mp.mass;
    }
  }
  g_free(x);
  g_free(members);
  hdem_sphere_grid_clear(&grid);
  hdem_shape_clear(&shape);
  return ok;
}
