/* test-sizes.c — particle size distributions of fills (core/build/sizedist.c):
 * sample moments against the analytic truncated normal and lognormal ones,
 * discrete mass fractions, a sieve table reproduced, the moments the
 * porosity count uses, fills through the scene machine reproducible from the
 * seed and the old radius / radius_max draws unchanged. */
#include <string.h>

#include "build/sizedist.h"
#include "testutil.h"

#define N_DRAW  20000
#define N_SIEVE 200000

/* A distribution from the text of a `size:` map. */
static HdemSizeDistribution
read_size(const char *yaml, GPtrArray *owned)
{
  GError *e = NULL;
  HdemNode *root = hdem_config_load_string(yaml, "size.yaml", &e);
  g_assert_no_error(e);
  HdemSizeDistribution d;
  gboolean ok = hdem_size_from_node(root, &d, owned, &e);
  g_assert_no_error(e);
  g_assert_true(ok);
  hdem_node_free(root);
  return d;
}

/* The error a `size:` map gives (NULL when it reads). */
static char *
size_error(const char *yaml)
{
  GError *e = NULL;
  HdemNode *root = hdem_config_load_string(yaml, "size.yaml", &e);
  g_assert_no_error(e);
  GPtrArray *owned = g_ptr_array_new_with_free_func(g_free);
  HdemSizeDistribution d;
  gboolean ok = hdem_size_from_node(root, &d, owned, &e);
  g_assert_true(ok == (e == NULL));
  char *msg = e ? g_strdup(e->message) : NULL;
  g_clear_error(&e);
  g_ptr_array_free(owned, TRUE);
  hdem_node_free(root);
  return msg;
}

static double *
draw(const HdemSizeDistribution *d, guint64 seed, int n)
{
  HdemSizeSampler s;
  GError *e = NULL;
  g_assert_true(hdem_size_prepare(&s, d, &e));
  g_assert_no_error(e);
  HdemRng rng;
  hdem_rng_seed(&rng, seed, 0);
  double *r = g_new(double, n);
  for (int i = 0; i < n; i++) r[i] = hdem_size_draw(&s, &rng);
  hdem_size_clear(&s);
  return r;
}

/* Sample mean, variance and their standard errors (the variance's from the
 * sample's fourth central moment). */
typedef struct {
  double mean, var, se_mean, se_var, min, max;
} Moments;

static Moments
moments(const double *r, int n)
{
  Moments m = {0, 0, 0, 0, HUGE_VAL, -HUGE_VAL};
  for (int i = 0; i < n; i++) {
    m.mean += r[i] / n;
    m.min = MIN(m.min, r[i]);
    m.max = MAX(m.max, r[i]);
  }
  double m2 = 0, m4 = 0;
  for (int i = 0; i < n; i++) {
    double x = r[i] - m.mean;
    m2 += x * x / n;
    m4 += x * x * x * x / n;
  }
  m.var = m2 * n / (n - 1);
  m.se_mean = sqrt(m.var / n);
  m.se_var = sqrt((m4 - m2 * m2) / n);
  return m;
}

static double
Phi(double x)
{
  return 0.5 * erfc(-x / G_SQRT2);
}

static double
pdf(double x)
{
  return exp(-0.5 * x * x) / sqrt(2 * G_PI);
}

/* The sample's mean and variance within 3 standard errors of the analytic
 * ones; the library's own moments equal the analytic ones to 1e-9. */
static void
check_moments(const char *what, const HdemSizeDistribution *d, double mean, double var)
{
  double *r = draw(d, 42, N_DRAW);
  Moments m = moments(r, N_DRAW);
  HdemSizeSampler s;
  g_assert_true(hdem_size_prepare(&s, d, NULL));
  double m1 = hdem_size_moment(&s, 1), m2 = hdem_size_moment(&s, 2);
  g_test_message("%s: sample mean %.6g mm (analytic %.6g, %+.2f SE), variance %.6g mm^2 "
                 "(analytic %.6g, %+.2f SE); range [%.4g, %.4g] mm",
                 what, 1e3 * m.mean, 1e3 * mean, (m.mean - mean) / m.se_mean, 1e6 * m.var,
                 1e6 * var, (m.var - var) / m.se_var, 1e3 * m.min, 1e3 * m.max);
  g_assert_cmpfloat(fabs(m.mean - mean), <, 3 * m.se_mean);
  g_assert_cmpfloat(fabs(m.var - var), <, 3 * m.se_var);
  g_assert_cmpfloat(m.min, >=, s.rmin);
  g_assert_cmpfloat(m.max, <=, s.rmax);
  g_assert_cmpfloat(rel(m1, mean), <, 1e-9);
  g_assert_cmpfloat(rel(m2 - m1 * m1, var), <, 1e-7);
  hdem_size_clear(&s);
  g_free(r);
}

/* A normal radius truncated asymmetrically: the truncation moves the mean by
 * about 90 standard errors, so a sampler that ignored it would fail. */
static void
test_normal(void)
{
  GPtrArray *owned = g_ptr_array_new_with_free_func(g_free);
  HdemSizeDistribution d = read_size("{distribution: normal, mean_radius: 1 mm, sd_radius: 0.3 mm,"
                                     " radius_min: 0.8 mm, radius_max: 2 mm}",
                                     owned);
  double mu = 1e-3, sg = 0.3e-3, a = (0.8e-3 - mu) / sg, b = (2e-3 - mu) / sg;
  double Z = Phi(b) - Phi(a), k1 = (pdf(a) - pdf(b)) / Z;
  double mean = mu + sg * k1, var = sg * sg * (1 + (a * pdf(a) - b * pdf(b)) / Z - k1 * k1);
  check_moments("normal 1 +- 0.3 mm in [0.8, 2] mm", &d, mean, var);
  g_assert_cmpfloat(mean - mu, >, 0.1e-3); /* the truncation matters */
  g_ptr_array_free(owned, TRUE);
}

/* Truncated lognormal, by median and by mean; E[r^k] = exp(k mu + k^2 s^2 / 2)
 * (Phi(bk) - Phi(ak)) / Z with ak = (ln a - mu - k s^2) / s. */
static void
test_lognormal(void)
{
  GPtrArray *owned = g_ptr_array_new_with_free_func(g_free);
  const char *texts[2] = {"{distribution: lognormal, median_radius: 1 mm, sigma: 0.4,"
                          " radius_min: 0.5 mm, radius_max: 1.8 mm}",
                          "{distribution: lognormal, mean_radius: 1.0832870677 mm, sigma: 0.4,"
                          " radius_min: 0.5 mm, radius_max: 1.8 mm}"};
  for (int t = 0; t < 2; t++) {
    HdemSizeDistribution d = read_size(texts[t], owned);
    /* the mean form: mean = median exp(sigma^2 / 2) = 1 mm * 1.0832870677 */
    g_assert_cmpfloat(rel(d.median, 1e-3), <, 1e-10);
    double mu = log(d.median), s = 0.4, la = log(0.5e-3), lb = log(1.8e-3);
    double Z = Phi((lb - mu) / s) - Phi((la - mu) / s), E[3];
    for (int k = 1; k <= 2; k++)
      E[k] = exp(k * mu + 0.5 * k * k * s * s) *
             (Phi((lb - mu - k * s * s) / s) - Phi((la - mu - k * s * s) / s)) / Z;
    check_moments(t ? "lognormal by mean" : "lognormal median 1 mm, sigma 0.4, [0.5, 1.8] mm", &d,
                  E[1], E[2] - E[1] * E[1]);
  }
  g_ptr_array_free(owned, TRUE);
}

/* Discrete by mass: the mass fractions of 20000 draws within 3 standard
 * errors of those asked for (ratio estimator), and the number fractions
 * follow m_k / r_k^3. */
static void
test_discrete_mass(void)
{
  GPtrArray *owned = g_ptr_array_new_with_free_func(g_free);
  HdemSizeDistribution d = read_size("{distribution: discrete, radii: [2 mm, 0.5 mm, 1 mm],"
                                     " fractions: [5, 2, 3], by: mass}",
                                     owned);
  const double radius[3] = {2e-3, 0.5e-3, 1e-3}, want[3] = {0.5, 0.2, 0.3};
  double *r = draw(&d, 7, N_DRAW);
  double mass[3] = {0}, total = 0, count[3] = {0};
  for (int i = 0; i < N_DRAW; i++) {
    int c = -1;
    for (int k = 0; k < 3; k++)
      if (r[i] == radius[k]) c = k;
    g_assert_cmpint(c, >=, 0);
    double w = r[i] * r[i] * r[i];
    mass[c] += w;
    count[c]++;
    total += w;
  }
  double wsum = 0;
  for (int k = 0; k < 3; k++) wsum += want[k] / pow(radius[k], 3);
  for (int k = 0; k < 3; k++) {
    double f = mass[k] / total, var = 0, mean_w = total / N_DRAW;
    for (int i = 0; i < N_DRAW; i++) {
      double w = r[i] * r[i] * r[i], y = (r[i] == radius[k]) * w - f * w;
      var += y * y / N_DRAW;
    }
    double se = sqrt(var / N_DRAW) / mean_w, nf = want[k] / pow(radius[k], 3) / wsum;
    g_test_message("discrete by mass: r = %g mm: mass fraction %.4f (asked %.2f, %+.2f SE), "
                   "number fraction %.4f (expected %.4f)",
                   1e3 * radius[k], f, want[k], (f - want[k]) / se, count[k] / N_DRAW, nf);
    g_assert_cmpfloat(fabs(f - want[k]), <, 3 * se);
    g_assert_cmpfloat(fabs(count[k] / N_DRAW - nf), <, 3 * sqrt(nf * (1 - nf) / N_DRAW));
  }
  /* by number: the same list gives those fractions of the balls */
  HdemSizeDistribution dn = read_size("{distribution: discrete, radii: [2 mm, 0.5 mm, 1 mm],"
                                      " fractions: [5, 2, 3], by: number}",
                                      owned);
  double *rn = draw(&dn, 7, N_DRAW);
  int big = 0;
  for (int i = 0; i < N_DRAW; i++) big += rn[i] == 2e-3;
  g_assert_cmpfloat(fabs(big / (double)N_DRAW - 0.5), <, 3 * sqrt(0.25 / N_DRAW));
  /* the moment the porosity count uses */
  HdemSizeSampler s;
  g_assert_true(hdem_size_prepare(&s, &d, NULL));
  double m3 = 0;
  for (int k = 0; k < 3; k++) m3 += want[k] / pow(radius[k], 3) / wsum * pow(radius[k], 3);
  g_assert_cmpfloat(rel(hdem_size_moment(&s, 3), m3), <, 1e-12);
  HdemSizeStats st;
  hdem_size_expected(&s, &st);
  /* by mass: 20 % at 0.5 mm, 30 % at 1 mm, 50 % at 2 mm -> d10 1 mm, d50 2 mm, d90 4 mm */
  g_assert_cmpfloat(st.d_mass[0], ==, 1e-3);
  g_assert_cmpfloat(st.d_mass[1], ==, 2e-3);
  g_assert_cmpfloat(st.d_mass[2], ==, 4e-3);
  hdem_size_clear(&s);
  g_free(r);
  g_free(rn);
  g_ptr_array_free(owned, TRUE);
}

/* A sieve table by mass reproduced: the mass fraction of N_SIEVE draws
 * passing each sieve (diameter 2 r <= the aperture) within 2 % of the table
 * (by mass the few coarse balls carry the top fraction: at 20000 draws the
 * standard error at 3 mm is 1.5 %, at 200000 it is 0.5 %), and the
 * expected d50 by mass where the table's linear interpolation puts it. The
 * same table by number: the number fraction passing. */
static void
test_sieve(void)
{
  GPtrArray *owned = g_ptr_array_new_with_free_func(g_free);
  const double dia[5] = {0.5e-3, 1e-3, 2e-3, 3e-3, 4e-3}, pass[5] = {0, 0.1, 0.3, 0.7, 1};
  for (int by_mass = 1; by_mass >= 0; by_mass--) {
    char *yaml = g_strdup_printf("{distribution: sieve, by: %s, sieve: [[0.5 mm, 0], [1 mm, 10 %%],"
                                 " [2 mm, 0.3], [3 mm, 0.7], [4 mm, 1]]}",
                                 by_mass ? "mass" : "number");
    HdemSizeDistribution d = read_size(yaml, owned);
    g_free(yaml);
    double *r = draw(&d, 3, N_SIEVE), total = 0;
    for (int i = 0; i < N_SIEVE; i++) total += by_mass ? pow(r[i], 3) : 1;
    for (int k = 0; k < 5; k++) {
      double below = 0, var = 0;
      for (int i = 0; i < N_SIEVE; i++)
        if (2 * r[i] <= dia[k]) below += by_mass ? pow(r[i], 3) : 1;
      double f = below / total;
      for (int i = 0; i < N_SIEVE; i++) { /* ratio estimator, as for the discrete fractions */
        double w = by_mass ? pow(r[i], 3) : 1, y = (2 * r[i] <= dia[k]) * w - f * w;
        var += y * y / N_SIEVE;
      }
      double se = sqrt(var / N_SIEVE) / (total / N_SIEVE);
      g_test_message("sieve by %s: %g mm passes %.4f (table %.2f, %+.2f SE of %.4f)",
                     by_mass ? "mass" : "number", 1e3 * dia[k], f, pass[k],
                     se > 0 ? (f - pass[k]) / se : 0.0, se);
      g_assert_cmpfloat(fabs(f - pass[k]), <=, 0.02);
    }
    HdemSizeSampler s;
    g_assert_true(hdem_size_prepare(&s, &d, NULL));
    HdemSizeStats st;
    hdem_size_expected(&s, &st);
    double *dq = by_mass ? st.d_mass : st.d_number;
    g_assert_cmpfloat(rel(dq[1], 2.5e-3), <, 1e-9); /* 0.5 between 0.3 at 2 mm and 0.7 at 3 mm */
    g_assert_cmpfloat(rel(dq[0], 1e-3), <, 1e-9);
    g_assert_cmpfloat(rel(dq[2], (3 + 2.0 / 3) * 1e-3), <, 1e-9); /* 0.9: 3 + (0.2 / 0.3) mm */
    for (int k = 1; k < 5; k++)
      g_assert_cmpfloat(fabs(hdem_size_cdf(&s, dia[k] / 2, by_mass) - pass[k]), <, 1e-12);
    hdem_size_clear(&s);
    g_free(r);
  }
  g_ptr_array_free(owned, TRUE);
}

/* Bad input: each refused with a message that names the key and the fix,
 * located at the offending node (size.yaml:LINE:COL). */
static void
test_bad(void)
{
  static const struct {
    const char *yaml, *expect, *at;
  } cases[] = {
      {"{distribution: discrete, radii: [1 mm, 2 mm], fractions: [0, 0], by: number}",
       "fractions: the fractions sum to 0: give at least one positive fraction", ":1:58:"},
      {"{distribution: discrete, radii: [1 mm, 2 mm], fractions: [1], by: mass}",
       "fractions: 1 fractions for 2 radii: give one fraction per radius", ":1:58:"},
      {"{distribution: normal, mean_radius: 1 mm, sd_radius: -0.1 mm, radius_min: 0.5 mm,"
       " radius_max: 2 mm}",
       "sd_radius: must be > 0 (got -0.0001 m)", ":1:54:"},
      {"{distribution: lognormal, median_radius: 1 mm, sigma: -1, radius_min: 0.5 mm,"
       " radius_max: 2 mm}",
       "sigma: must be > 0 (got -1)", ":1:55:"},
      {"{distribution: normal, mean_radius: 1 mm, sd_radius: 0.1 mm, radius_min: 2 mm,"
       " radius_max: 1 mm}",
       "radius_max: radius_max (0.001 m) is below radius_min (0.002 m): give radius_min <= "
       "radius_max",
       ":1:92:"},
      {"{distribution: uniform, radius_min: 2 mm, radius_max: 1 mm}", "is below radius_min", ":1:"},
      {"{distribution: sieve, by: mass, sieve: [[1 mm, 0], [3 mm, 0.5], [2 mm, 1]]}",
       "sieve[2]: the sieve diameters must increase down the table (0.002 m follows 0.003 m)",
       ":1:65:"},
      {"{distribution: sieve, by: mass, sieve: [[1 mm, 0], [2 mm, 0.6], [3 mm, 0.4], [4 mm, 1]]}",
       "sieve[2]: the fraction passing falls from 0.6 to 0.4", ":1:65:"},
      {"{distribution: sieve, by: mass, sieve: [[1 mm, 0.2], [2 mm, 1]]}",
       "sieve[0]: the first row passes 0.2, not 0", ":1:41:"},
      {"{distribution: sieve, by: mass, sieve: [[1 mm, 0], [2 mm, 0.9]]}",
       "sieve[1]: the last row passes 0.9, not 1: the table must end at the largest particle; add "
       "a row [largest diameter, 1]",
       ":1:52:"},
      {"{distribution: normal, mean_radius: 1 mm, sd_radius: 0.1 mm, radius_min: 1.5 mm,"
       " radius_max: 2 mm}",
       "holds only", ":1:1:"},
      {"{distribution: lognormal, sigma: 0.3, radius_min: 0.5 mm, radius_max: 2 mm}",
       "give either `median_radius:` or `mean_radius:`", ":1:1:"},
      {"{distribution: gamma}", "distribution: expected one of: uniform, normal, lognormal",
       ":1:16:"},
      {"{distribution: discrete, radii: [1 mm], fractions: [1]}", "missing required key 'by'",
       ":1:1:"},
  };
  for (gsize k = 0; k < G_N_ELEMENTS(cases); k++) {
    char *msg = size_error(cases[k].yaml);
    g_test_message("%s\n  -> %s", cases[k].yaml, msg ? msg : "(accepted)");
    g_assert_nonnull(msg);
    g_assert_nonnull(strstr(msg, cases[k].expect));
    g_assert_true(g_str_has_prefix(msg, "size.yaml:"));
    g_assert_nonnull(strstr(msg, cases[k].at));
    g_free(msg);
  }
}

static const char *scene_text =
    "hempdem: 1\n"
    "seed: %d\n"
    "materials: {f: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}}\n"
    "contacts: [{between: [f, f], model: linear}]\n"
    "solver: {duration: 1 s}\n"
    "machine: {plugin: scene, params: {generate: [\n"
    "  {region: {type: box, lo: [0, 0, 0], hi: [60 mm, 60 mm, 60 mm]}, %s, material: f}]}}\n";

static HdemSim *
fill_sim(int seed, const char *size)
{
  char *yaml = g_strdup_printf(scene_text, seed, size);
  HdemSim *sim = test_sim(yaml);
  g_free(yaml);
  return sim;
}

/* Fills through the scene machine: `size: {distribution: uniform}` draws the
 * radii and positions of `radius` / `radius_max` bit for bit; a distribution
 * is reproducible from the seed and changes with it; a porosity fill's count
 * follows the distribution's mean r^3; sim->build.fills (summary.json) holds what
 * was asked and what was drawn. */
static void
test_scene_fills(void)
{
  HdemSim *a = fill_sim(5, "count: 500, radius: 1 mm, radius_max: 1.5 mm");
  HdemSim *b = fill_sim(
      5, "count: 500, size: {distribution: uniform, radius_min: 1 mm, radius_max: 1.5 mm}");
  g_assert_cmpint(a->balls.n, ==, 500);
  g_assert_cmpint(b->balls.n, ==, 500);
  g_assert_cmpmem(a->balls.radius, 500 * sizeof(double), b->balls.radius, 500 * sizeof(double));
  g_assert_cmpmem(a->balls.x, 500 * sizeof(double[3]), b->balls.x, 500 * sizeof(double[3]));
  hdem_sim_free(a);
  hdem_sim_free(b);

  const char *lognormal = "count: 800, size: {distribution: lognormal, median_radius: 1 mm, "
                          "sigma: 0.3, radius_min: 0.6 mm, radius_max: 2 mm}";
  a = fill_sim(5, lognormal);
  b = fill_sim(5, lognormal);
  HdemSim *c = fill_sim(6, lognormal);
  g_assert_cmpmem(a->balls.radius, 800 * sizeof(double), b->balls.radius, 800 * sizeof(double));
  g_assert_true(memcmp(a->balls.radius, c->balls.radius, 800 * sizeof(double)) != 0);
  g_assert_cmpint(a->build.fills->len, ==, 1);
  const HdemFill *f = &g_array_index(a->build.fills, HdemFill, 0);
  g_assert_cmpint(f->size.kind, ==, HDEM_SIZE_LOGNORMAL);
  g_assert_cmpint(f->placed, ==, 800);
  double sum = 0;
  for (gint64 i = 0; i < a->balls.n; i++) {
    sum += a->balls.radius[i];
    g_assert_cmpfloat(a->balls.radius[i], >=, 0.6e-3);
    g_assert_cmpfloat(a->balls.radius[i], <=, 2e-3);
  }
  g_assert_cmpfloat(rel(f->achieved.mean, sum / 800), <, 1e-12);
  g_assert_cmpfloat(fabs(f->achieved.mean - f->expected.mean), <, 3 * f->expected.sd / sqrt(800));
  g_test_message("lognormal fill: mean radius %.5g mm (expected %.5g), d50 by number %.4g mm "
                 "(%.4g), by mass %.4g mm (%.4g)",
                 1e3 * f->achieved.mean, 1e3 * f->expected.mean, 1e3 * f->achieved.d_number[1],
                 1e3 * f->expected.d_number[1], 1e3 * f->achieved.d_mass[1],
                 1e3 * f->expected.d_mass[1]);
  hdem_sim_free(a);
  hdem_sim_free(b);
  hdem_sim_free(c);

  /* porosity 0.9 of a 60 mm box in discrete balls: count = 0.1 V / (4/3 pi E[r^3]) */
  a = fill_sim(5, "porosity: 0.9, size: {distribution: discrete, radii: [1 mm, 2 mm],"
                  " fractions: [1, 1], by: mass}");
  double er3 = (1.0 / 1e-9 * 1e-9 + 1.0 / 8e-9 * 8e-9) / (1.0 / 1e-9 + 1.0 / 8e-9);
  gint64 want = llround(0.1 * 0.06 * 0.06 * 0.06 / (4.0 / 3.0 * G_PI * er3));
  f = &g_array_index(a->build.fills, HdemFill, 0);
  g_test_message("porosity fill: %" G_GINT64_FORMAT " balls (formula %" G_GINT64_FORMAT ")",
                 f->placed, want);
  g_assert_cmpint(f->count, ==, want);
  g_assert_cmpint(a->balls.n, ==, want);
  hdem_sim_free(a);
}

int
main(int argc, char **argv)
{
  g_test_init(&argc, &argv, NULL);
  g_test_add_func("/sizes/normal", test_normal);
  g_test_add_func("/sizes/lognormal", test_lognormal);
  g_test_add_func("/sizes/discrete-mass", test_discrete_mass);
  g_test_add_func("/sizes/sieve", test_sieve);
  g_test_add_func("/sizes/bad", test_bad);
  g_test_add_func("/sizes/scene-fills", test_scene_fills);
  return g_test_run();
}
