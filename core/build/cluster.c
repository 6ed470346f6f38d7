/* cluster.c — bond installation, clumps and their release. */
#include "build/cluster.h"

#include <math.h>
#include <string.h>

#include "engine/geometry.h"

gint16
hdem_sim_bond_type(const HdemSim *sim, const char *name)
{
  for (guint m = sim->n_contact_models; m < sim->models->len; m++) {
    const HdemModel *model = g_ptr_array_index(sim->models, m);
    if (g_strcmp0(model->name, name) == 0) return (gint16)m;
  }
  return -1;
}

/* Candidate pairs among a set of balls: a cell grid over the set. */
gint64
hdem_sim_bond_touching(HdemSim *sim, gint16 type, const gint64 *balls, gint64 n, double gap)
{
  HdemBalls *B = &sim->balls;
  if (n < 2) return 0;
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL},
         rmax = 0;
  for (gint64 a = 0; a < n; a++) {
    gint64 i = balls[a];
    for (int k = 0; k < 3; k++) lo[k] = MIN(lo[k], B->x[i][k]), hi[k] = MAX(hi[k], B->x[i][k]);
    rmax = MAX(rmax, B->radius[i]);
  }
  double h = 2 * rmax + gap;
  gint64 dims[3], cells = 1;
  for (;;) {
    cells = 1;
    for (int k = 0; k < 3; k++) cells *= (dims[k] = (gint64)floor((hi[k] - lo[k]) / h) + 1);
    if (cells <= 8 * n + 64) break;
    h *= 1.26;
  }
  gint64 *head = g_new(gint64, cells), *next = g_new(gint64, n), *cell = g_new(gint64, n);
  for (gint64 c = 0; c < cells; c++) head[c] = -1;
  for (gint64 a = n - 1; a >= 0; a--) {
    gint64 i = balls[a], c[3];
    for (int k = 0; k < 3; k++) c[k] = MIN((gint64)((B->x[i][k] - lo[k]) / h), dims[k] - 1);
    cell[a] = (c[2] * dims[1] + c[1]) * dims[0] + c[0];
    next[a] = head[cell[a]];
    head[cell[a]] = a;
  }
  hdem_bonds_index(&sim->bonds, hdem_sim_store_len(sim));
  gint64 installed = 0;
  for (gint64 a = 0; a < n; a++) {
    gint64 i = balls[a], ca = cell[a];
    gint64 cx = ca % dims[0], cy = ca / dims[0] % dims[1], cz = ca / (dims[0] * dims[1]);
    for (gint64 z = MAX(cz - 1, 0); z <= MIN(cz + 1, dims[2] - 1); z++)
      for (gint64 y = MAX(cy - 1, 0); y <= MIN(cy + 1, dims[1] - 1); y++)
        for (gint64 x = MAX(cx - 1, 0); x <= MIN(cx + 1, dims[0] - 1); x++)
          for (gint64 b = head[(z * dims[1] + y) * dims[0] + x]; b >= 0; b = next[b]) {
            gint64 j = balls[b];
            if (j <= i || B->cluster[i] != B->cluster[j]) continue;
            double d2 = 0;
            for (int k = 0; k < 3; k++) d2 += (B->x[j][k] - B->x[i][k]) * (B->x[j][k] - B->x[i][k]);
            double reach = B->radius[i] + B->radius[j] + gap;
            if (d2 > reach * reach || hdem_bonds_has(&sim->bonds, i, j)) continue;
            hdem_bonds_add(&sim->bonds, i, j, type);
            installed++;
          }
  }
  g_free(head);
  g_free(next);
  g_free(cell);
  if (installed) sim->run.dt_stale = TRUE; /* bond stiffness enters the time step */
  return installed;
}

void
hdem_quat_from_matrix(const double m[3][3], double q[4])
{
  /* Shepperd's method: pick the largest of w, x, y, z for accuracy */
  double t = m[0][0] + m[1][1] + m[2][2];
  if (t > 0) {
    double s = 2 * sqrt(1 + t);
    q[0] = 0.25 * s;
    q[1] = (m[2][1] - m[1][2]) / s;
    q[2] = (m[0][2] - m[2][0]) / s;
    q[3] = (m[1][0] - m[0][1]) / s;
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    double s = 2 * sqrt(1 + m[0][0] - m[1][1] - m[2][2]);
    q[0] = (m[2][1] - m[1][2]) / s;
    q[1] = 0.25 * s;
    q[2] = (m[0][1] + m[1][0]) / s;
    q[3] = (m[0][2] + m[2][0]) / s;
  } else if (m[1][1] > m[2][2]) {
    double s = 2 * sqrt(1 + m[1][1] - m[0][0] - m[2][2]);
    q[0] = (m[0][2] - m[2][0]) / s;
    q[1] = (m[0][1] + m[1][0]) / s;
    q[2] = 0.25 * s;
    q[3] = (m[1][2] + m[2][1]) / s;
  } else {
    double s = 2 * sqrt(1 + m[2][2] - m[0][0] - m[1][1]);
    q[0] = (m[1][0] - m[0][1]) / s;
    q[1] = (m[0][2] + m[2][0]) / s;
    q[2] = (m[1][2] + m[2][1]) / s;
    q[3] = 0.25 * s;
  }
  double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int k = 0; k < 4; k++) q[k] /= n;
}

gint64
hdem_sim_clump_make(HdemSim *sim, const gint64 *balls, gint64 n, HdemMassRule rule, gint64 cluster,
                    const double v[3], const double w[3], GError **error)
{
  HdemBalls *B = &sim->balls;
  if (n < 1) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID, "a clump needs balls");
    return -1;
  }
  gint32 mat = B->material[balls[0]];
  double rho;
  if (!hdem_materials_get(&sim->materials, mat, "density", &rho)) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "material '%s' has no density, which clumps need", sim->materials.names[mat]);
    return -1;
  }
  /* mass properties in a frame at the first member, axes as the world's */
  HdemShape shape = {(gsize)n, g_malloc_n((gsize)n, sizeof(double[3])), g_new(double, n)};
  for (gint64 a = 0; a < n; a++) {
    for (int k = 0; k < 3; k++) shape.x[a][k] = B->x[balls[a]][k] - B->x[balls[0]][k];
    shape.r[a] = B->radius[balls[a]];
  }
  HdemMassProps mp;
  hdem_mass_props(&shape, rho, rule, &mp);
  hdem_shape_clear(&shape);
  double moments[3], axes[3][3], q[4], X[3];
  hdem_principal_axes(mp.inertia, moments, axes);
  hdem_quat_from_matrix(axes, q);
  for (int k = 0; k < 3; k++) X[k] = B->x[balls[0]][k] + mp.com[k];
  gint64 c = hdem_clumps_add(&sim->clumps, X, q, moments, mp.mass, cluster);
  double qi[4] = {q[0], -q[1], -q[2], -q[3]};
  for (gint64 a = 0; a < n; a++) {
    gint64 i = balls[a];
    double r[3] = {B->x[i][0] - X[0], B->x[i][1] - X[1], B->x[i][2] - X[2]};
    hdem_quat_rotate(qi, r, B->rel[i]);
    B->clump[i] = c;
    hdem_clumps_add_member(&sim->clumps, c, B->id[i]);
  }
  HdemClumps *C = &sim->clumps;
  memcpy(C->v[c], v, sizeof C->v[c]);
  /* L = R I R^T w */
  double wb[3];
  hdem_quat_rotate(qi, w, wb);
  for (int k = 0; k < 3; k++) wb[k] *= moments[k];
  hdem_quat_rotate(q, wb, C->L[c]);
  hdem_clumps_update_spin(C, c);
  for (gint64 a = 0; a < n; a++) {
    gint64 i = balls[a];
    double r[3] = {B->x[i][0] - X[0], B->x[i][1] - X[1], B->x[i][2] - X[2]};
    const double *W = C->w[c];
    B->v[i][0] = v[0] + W[1] * r[2] - W[2] * r[1];
    B->v[i][1] = v[1] + W[2] * r[0] - W[0] * r[2];
    B->v[i][2] = v[2] + W[0] * r[1] - W[1] * r[0];
    memcpy(B->w[i], W, sizeof B->w[i]);
  }
  return c;
}

gboolean
hdem_sim_clump_release(HdemSim *sim, gint64 c, gint16 bond_type, double gap, GError **error)
{
  HdemClumps *C = &sim->clumps;
  if (c < 0 || c >= C->n || C->released[c]) {
    g_set_error(error, HDEM_CONFIG_ERROR, HDEM_CONFIG_ERROR_INVALID,
                "clump %" G_GINT64_FORMAT " does not exist or was released", c);
    return FALSE;
  }
  HdemBalls *B = &sim->balls;
  gint64 n = C->start[c + 1] - C->start[c], k = 0;
  gint64 *members = g_new(gint64, MAX(n, 1));
  for (gint64 m = C->start[c]; m < C->start[c + 1]; m++) {
    gint64 i = hdem_sim_ball_index(sim, g_array_index(C->member, int64_t, m));
    if (i < 0) continue;
    B->clump[i] = -1;
    B->cluster[i] = C->cluster[c];
    members[k++] = i;
  }
  C->released[c] = TRUE;
  if (bond_type >= 0) hdem_sim_bond_touching(sim, bond_type, members, k, gap);
  g_free(members);
  return TRUE;
}
