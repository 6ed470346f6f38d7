/* escape.c — balls that left the domain (escape.h). */
#include "engine/escape.h"

#include <math.h>

#include "engine/geometry.h"
#include "engine/sim.h"

void
hdem_escape_init(HdemEscape *e)
{
  *e = (HdemEscape){0};
  e->first_time = NAN;
}

void
hdem_escape_check(HdemSim *sim)
{
  HdemEscape *e = &sim->escape;
  const HdemBalls *B = &sim->balls;
  double rmax = 0.0;
  for (gint64 i = 0; i < B->n; i++) rmax = MAX(rmax, B->radius[i]);
  if (!e->have_start) {
    if (B->n == 0) return; /* nothing placed yet: the first check with balls sets the box */
    for (int k = 0; k < 3; k++) e->lo0[k] = INFINITY, e->hi0[k] = -INFINITY;
    for (gint64 i = 0; i < B->n; i++)
      for (int k = 0; k < 3; k++) {
        e->lo0[k] = MIN(e->lo0[k], B->x[i][k] - B->radius[i]);
        e->hi0[k] = MAX(e->hi0[k], B->x[i][k] + B->radius[i]);
      }
    e->have_start = TRUE;
  }
  double lo[3], hi[3];
  for (int k = 0; k < 3; k++) lo[k] = e->lo0[k], hi[k] = e->hi0[k];
  const GArray *prims = sim->walls.prims;
  for (guint p = 0; prims && p < prims->len; p++) {
    double plo[3], phi[3];
    if (!hdem_primitive_bounds(&g_array_index(prims, HdemPrimitive, p), plo, phi)) continue;
    for (int k = 0; k < 3; k++) {
      if (isfinite(plo[k])) lo[k] = MIN(lo[k], plo[k]);
      if (isfinite(phi[k])) hi[k] = MAX(hi[k], phi[k]);
    }
  }
  double edge = 0.0;
  for (int k = 0; k < 3; k++) edge = MAX(edge, hi[k] - lo[k]);
  double margin = MAX(edge, 10.0 * rmax);
  for (int k = 0; k < 3; k++) e->lo[k] = lo[k] - margin, e->hi[k] = hi[k] + margin;
  gint64 n = 0;
  for (gint64 i = 0; i < B->n; i++) {
    gboolean out = FALSE;
    for (int k = 0; k < 3 && !out; k++) {
      double x = B->x[i][k];
      out = !(x >= e->lo[k] && x <= e->hi[k]) || fabs(x) > HDEM_ESCAPE_FAR;
    }
    n += out;
  }
  e->now = n;
  if (n > 0 && isnan(e->first_time)) e->first_time = sim->run.time;
  e->max = MAX(e->max, n);
}

char *
hdem_escape_warning(const HdemSim *sim)
{
  const HdemEscape *e = &sim->escape;
  if (e->max == 0) return NULL;
  return g_strdup_printf(
      "%" G_GINT64_FORMAT " balls escaped the domain (at most at once; %" G_GINT64_FORMAT
      " at the end), the first at t = %g s: beyond the box [%g, %g] x [%g, %g] x [%g, %g] m "
      "around the walls and the initial balls; no outlet removed them, they fly on outside the "
      "experiment (add walls or an outlet, or check the time step)",
      e->max, e->now, e->first_time, e->lo[0], e->hi[0], e->lo[1], e->hi[1], e->lo[2], e->hi[2]);
}
