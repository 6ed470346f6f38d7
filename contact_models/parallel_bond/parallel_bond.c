/* parallel_bond.c — Potyondy & Cundall's (2004) parallel bond, as in PFC 4.
 *
 * A bond is a disc of elastic springs of radius Rb = lambda min(Ri, Rj)
 * between two balls, acting beside their contact. Its force and moment are
 * carried incrementally from the relative motion at the contact point:
 *   dFn = -kn A dUn (n),   dFs = -ks A dUs,   dMn = -ks J dThn,   dMs = -kn I dThs
 * with A = pi Rb^2, I = pi Rb^4 / 4, J = pi Rb^4 / 2; the shear and bending
 * vectors are rotated into the current contact plane every step. The bond
 * breaks in tension when sigma = Fn/A + beta |Ms| Rb / I >= sigma_c (tension
 * positive) and otherwise in shear when tau = |Fs|/A + beta |Mn| Rb / J >=
 * tau_c (beta = moment_contribution, 1 in PFC 4). */
#include <hempdem-plugin.h>
#include <math.h>
#include <string.h>

HDEM_PLUGIN_HOST;

typedef struct {
  double kn, ks;         /* normal and shear stiffness per area (Pa/m) */
  double sigma_c, tau_c; /* tensile and shear strength (Pa) */
  double lambda;         /* bond radius / smaller ball radius */
  double beta;           /* moment contribution to the rim stresses */
} BondParams;

static const HdemParam bond_params[] = {
    HDEM_P_DOUBLE(BondParams, kn, "Pa/m", NULL, HDEM_POSITIVE,
                  "normal stiffness per unit area (kn_bar)"),
    HDEM_P_DOUBLE(BondParams, ks, "Pa/m", NULL, HDEM_POSITIVE,
                  "shear stiffness per unit area (ks_bar)"),
    {"tensile_strength", HDEM_PARAM_DOUBLE, offsetof(BondParams, sigma_c), "Pa", NULL, 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE, "normal (tensile) strength sigma_c"},
    {"shear_strength", HDEM_PARAM_DOUBLE, offsetof(BondParams, tau_c), "Pa", NULL, 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE, "shear strength tau_c"},
    {"radius_multiplier", HDEM_PARAM_DOUBLE, offsetof(BondParams, lambda), "1", "1", 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE, "lambda: bond radius = lambda min(Ri, Rj)"},
    {"moment_contribution", HDEM_PARAM_DOUBLE, offsetof(BondParams, beta), "1", "1", 0, 1, 0,
     "share of the moments in the rim stresses (1 = PFC 4)"},
    HDEM_PARAMS_END,
};

enum { H_FN, H_FSX, H_FSY, H_FSZ, H_MN, H_MSX, H_MSY, H_MSZ, H_SIGMA, H_TAU, N_HIST };
static const HdemHistoryField bond_history[N_HIST] = {
    {"fn", "N", 0},     {"fs_x", "N", 1},   {"fs_y", "N", 1},   {"fs_z", "N", 1},
    {"mn", "N m", 0},   {"ms_x", "N m", 1}, {"ms_y", "N m", 1}, {"ms_z", "N m", 1},
    {"sigma", "Pa", 0}, {"tau", "Pa", 0}};
static const char *const break_modes[] = {"tension", "shear", NULL};

static void *
bond_create(HdemSim *sim, const void *params)
{
  (void)sim;
  BondParams *self = host->alloc(sizeof *self);
  memcpy(self, params, sizeof *self);
  return self;
}

static void
bond_destroy(void *self)
{
  host->free(self);
}

/* Removes the normal component of (x, y, z) and restores its length: the
 * vector turns with the contact plane. */
static inline void
turn_into_plane(double *x, double *y, double *z, double nx, double ny, double nz)
{
  double old2 = *x * *x + *y * *y + *z * *z;
  double d = *x * nx + *y * ny + *z * nz;
  *x -= d * nx, *y -= d * ny, *z -= d * nz;
  double new2 = *x * *x + *y * *y + *z * *z;
  /* selects, not a branch, so that the batch loop vectorises (x 1.0 changes no bit) */
  double q = old2 / (new2 > 0.0 ? new2 : 1.0);
  double r = new2 > 0.0 ? sqrt(q) : 1.0;
  *x *= r, *y *= r, *z *= r;
}

/* One batch; `energy` is a constant where it is inlined, so each of the two
 * loops (with and without the stored energy) is one loop of selects without
 * branches, which GCC vectorises. */
__attribute__((always_inline)) static inline void
bond_batch(const BondParams *p, const HdemContactBatch *b, int energy)
{
  const double kn = p->kn, ks = p->ks, beta = p->beta, lambda = p->lambda;
  const double sigma_c = p->sigma_c, tau_c = p->tau_c, dt = b->dt;
  const double *restrict bnx = b->nx, *restrict bny = b->ny, *restrict bnz = b->nz;
  const double *restrict bvx = b->vx, *restrict bvy = b->vy, *restrict bvz = b->vz;
  const double *restrict bwx = b->wx, *restrict bwy = b->wy, *restrict bwz = b->wz;
  const double *restrict bri = b->ri, *restrict brj = b->rj;
  double *restrict hfn = b->history[H_FN], *restrict hsx = b->history[H_FSX],
                   *restrict hsy = b->history[H_FSY], *restrict hsz = b->history[H_FSZ];
  double *restrict hmn = b->history[H_MN], *restrict hmx = b->history[H_MSX],
                   *restrict hmy = b->history[H_MSY], *restrict hmz = b->history[H_MSZ];
  double *restrict hsig = b->history[H_SIGMA], *restrict htau = b->history[H_TAU];
  double *restrict fx = b->fx, *restrict fy = b->fy, *restrict fz = b->fz;
  double *restrict mix = b->mix, *restrict miy = b->miy, *restrict miz = b->miz;
  double *restrict mjx = b->mjx, *restrict mjy = b->mjy, *restrict mjz = b->mjz;
  double *restrict diss = b->dissipation, *restrict en = b->energy;
  int32_t *restrict status = b->status;
  const size_t n = b->n;
#pragma GCC ivdep
  for (size_t c = 0; c < n; c++) {
    double nx = bnx[c], ny = bny[c], nz = bnz[c];
    double rb = lambda * (bri[c] < brj[c] ? bri[c] : brj[c]); /* fmin branches (NaNs) */
    double A = HDEM_PI * rb * rb, I = 0.25 * HDEM_PI * rb * rb * rb * rb, J = 2.0 * I;
    double vn = bvx[c] * nx + bvy[c] * ny + bvz[c] * nz;
    double tx = bvx[c] - vn * nx, ty = bvy[c] - vn * ny, tz = bvz[c] - vn * nz;
    double wn = bwx[c] * nx + bwy[c] * ny + bwz[c] * nz;
    double bx = bwx[c] - wn * nx, by = bwy[c] - wn * ny, bz = bwz[c] - wn * nz;

    double fn = hfn[c] - kn * A * vn * dt; /* > 0: tension, pulls i towards j */
    double sx = hsx[c], sy = hsy[c], sz = hsz[c];
    turn_into_plane(&sx, &sy, &sz, nx, ny, nz);
    sx -= ks * A * tx * dt, sy -= ks * A * ty * dt, sz -= ks * A * tz * dt;
    double mn = hmn[c] - ks * J * wn * dt;
    double mx = hmx[c], my = hmy[c], mz = hmz[c];
    turn_into_plane(&mx, &my, &mz, nx, ny, nz);
    mx -= kn * I * bx * dt, my -= kn * I * by * dt, mz -= kn * I * bz * dt;

    double fs = sqrt(sx * sx + sy * sy + sz * sz), ms = sqrt(mx * mx + my * my + mz * mz);
    double sigma = fn / A + beta * ms * rb / I;
    double tau = fs / A + beta * fabs(mn) * rb / J;
    hfn[c] = fn, hsx[c] = sx, hsy[c] = sy, hsz[c] = sz;
    hmn[c] = mn, hmx[c] = mx, hmy[c] = my, hmz[c] = mz;
    hsig[c] = sigma, htau[c] = tau;
    double stored = 0.5 * (fn * fn / (kn * A) + fs * fs / (ks * A) + mn * mn / (ks * J) +
                           ms * ms / (kn * I)); /* J */
    /* broken (status > 0): no force from now on; the history keeps the state at
     * failure, and the energy it held is released (the host books it as
     * energy.bond_broken) */
    int32_t mode = sigma >= sigma_c ? 1 : tau >= tau_c ? 2 : 0;
    int broken = mode != 0;
    status[c] = mode;
    diss[c] = broken ? stored : 0.0;
    double Mx = mn * nx + mx, My = mn * ny + my, Mz = mn * nz + mz;
    fx[c] = broken ? 0.0 : fn * nx + sx;
    fy[c] = broken ? 0.0 : fn * ny + sy;
    fz[c] = broken ? 0.0 : fn * nz + sz;
    mix[c] = broken ? 0.0 : Mx, miy[c] = broken ? 0.0 : My, miz[c] = broken ? 0.0 : Mz;
    mjx[c] = broken ? 0.0 : -Mx, mjy[c] = broken ? 0.0 : -My, mjz[c] = broken ? 0.0 : -Mz;
    if (energy) en[c] = broken ? 0.0 : stored;
  }
}

HDEM_HOT static void
bond_compute(void *data, const HdemContactBatch *b)
{
  if (b->energy)
    bond_batch(data, b, 1);
  else
    bond_batch(data, b, 0);
}

static void
bond_stiffness(void *data, const HdemContactBatch *b, double *kn, double *ks, double *kr)
{
  const BondParams *p = data;
  for (size_t c = 0; c < b->n; c++) {
    double rb = p->lambda * fmin(b->ri[c], b->rj[c]);
    double A = HDEM_PI * rb * rb, I = 0.25 * HDEM_PI * rb * rb * rb * rb;
    kn[c] = fmax(p->kn, p->ks) * A;
    ks[c] = p->ks * A;
    kr[c] = fmax(p->kn * I, p->ks * 2.0 * I);
  }
}

static const HdemContactModelClass bond_class = {
    .struct_size = sizeof(HdemContactModelClass),
    .name = "parallel_bond",
    .description = "Potyondy & Cundall parallel bond (PFC 4): incremental force and moment on a "
                   "disc of springs, breaks in tension or shear at the rim stress",
    .flags = HDEM_MODEL_BOND | HDEM_MODEL_MOMENTS,
    .params = bond_params,
    .params_size = sizeof(BondParams),
    .history = bond_history,
    .n_history = N_HIST,
    .break_modes = break_modes,
    .create = bond_create,
    .compute = bond_compute,
    .stiffness = bond_stiffness,
    .destroy = bond_destroy,
};

HDEM_CONTACT_MODEL_PLUGIN("parallel_bond", "0.1.0", "parallel bond model", bond_class)
