/* hammermill.c — the virtual hammermill of thesis ch. 5 (after Baker 2009):
 * a drum on a rotor, six hammers made of three flat plates crossing at the
 * axis, a cylindrical screen of wire rings and axial wires around them, end
 * plates and a box housing. Feed: hollow-stem segments placed as rigid
 * clumps between the drum and the screen above the rotor and released into
 * bonded clusters. Pieces whose centre of mass passes beyond the screen
 * leave through an outlet and are recorded.
 *
 * Frame: the rotor axis is y, from y = 0 to y = hammer_width; gravity is
 * expected along -z. The hammers lie at angles k * 60 deg (k = 0..5) from +x
 * towards +z at the start, so the feed goes into the 60 deg gap between the
 * hammers at 60 and 120 deg, straight above the rotor. The rotor turns right
 * handed about +y.
 *
 * Measures the power of each hammer (the power its wall body delivers to
 * the balls, from all forces and moments on it), the drive torque, the
 * particles' kinetic and strain energy, broken bonds, mass inside and
 * passed; reports maxima, means, specific energies, the energy balance and
 * the passed-piece size distribution. */
#include <hempdem-plugin.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static const HdemHost *host;

#define HM_HAMMERS 6
#define HM_BINS    10
#define HM_PI      3.14159265358979323846

typedef struct {
  int32_t material;         /* material index of the feed's balls */
  const char *bond;         /* bond type under `bonds:` for the released clusters */
  double bond_gap;          /* m: members closer than this are bonded; NAN = 5 % of t / 2 */
  int32_t wall_material;    /* material index of drum, hammers, screen, housing */
  double drum_diameter;     /* m: diameter of the central drum */
  double hammer_reach;      /* m: radial length of a hammer beyond the drum */
  double hammer_width;      /* m: axial length of the hammers, drum, screen (the mill's width) */
  double hammer_thickness;  /* m: 0 = thin plates (thesis); > 0 = rows of axial rods this thick */
  double screen_clearance;  /* m: radial gap between the hammer tips and the screen's wires */
  double opening;           /* m: clear gap between neighbouring screen wires */
  double wire_diameter;     /* m: screen wire diameter */
  double housing_clearance; /* m: from the screen radius to the housing box's sides */
  double outlet_margin;     /* m: a piece leaves when its centre is this far beyond the wires */
  double speed;             /* rad/s: full rotor speed */
  double ramp;              /* s: linear spin-up time from rest */
  double spin_time;         /* s: the machine finishes at this simulated time */
  double feed_mass;         /* kg: target mass of feed (ignored when segments is given) */
  int64_t segments;         /* number of stem segments; INT64_MIN = from feed_mass */
  double segment_length;    /* m: stem segment length */
  double outer_diameter;    /* m: stem outer diameter */
  double wall_thickness;    /* m: stem wall thickness (two radial ball layers t / 2) */
  double feed_velocity[3];  /* m/s: initial velocity of every segment */
  double release;           /* s: time at which the clumps become bonded clusters */
  double size_bin;          /* m: width of the bins of the passed-piece length histogram */
} HammermillParams;

#define P(f) offsetof(HammermillParams, f)
#define LENGTH(name, field, def, doc)                                                              \
  {                                                                                                \
    name, HDEM_PARAM_DOUBLE, P(field), "m", def, 0, HUGE_VAL, HDEM_PARAM_MIN_EXCLUSIVE, doc        \
  }
static const HdemParam hammermill_params[] = {
    {"material", HDEM_PARAM_MATERIAL, P(material), NULL, NULL, 0, 0, 0, "material of the feed"},
    {"bond", HDEM_PARAM_STRING, P(bond), NULL, NULL, 0, 0, 0,
     "bond type (a name under bonds:) of the released stem clusters"},
    {"bond_gap", HDEM_PARAM_DOUBLE, P(bond_gap), "m", HDEM_OPTIONAL, 0, HUGE_VAL, 0,
     "members closer than this are bonded (default 5 % of the ball diameter t / 2)"},
    {"wall_material", HDEM_PARAM_MATERIAL, P(wall_material), NULL, NULL, 0, 0, 0,
     "material of the drum, hammers, screen and housing"},
    LENGTH("drum_diameter", drum_diameter, "560 mm", "diameter of the central drum (thesis)"),
    LENGTH("hammer_reach", hammer_reach, "175 mm", "hammer length beyond the drum (thesis)"),
    LENGTH("hammer_width", hammer_width, "100 mm",
           "axial length of hammers, drum and screen (assumption: the thesis does not give it)"),
    {"hammer_thickness", HDEM_PARAM_DOUBLE, P(hammer_thickness), "m", "0 mm", 0, HUGE_VAL, 0,
     "0: each hammer a thin two-sided plate (thesis); > 0: a row of touching one-sided rods "
     "of this diameter along the axis (a ball is pushed back until its centre passes an axis)",
     NULL},
    LENGTH("screen_clearance", screen_clearance, "10 mm",
           "gap between hammer tips and the screen wires (assumption)"),
    LENGTH("opening", opening, "20 mm", "screen opening (thesis)"),
    LENGTH("wire_diameter", wire_diameter, "2 mm", "screen wire diameter (assumption)"),
    LENGTH("housing_clearance", housing_clearance, "30 mm",
           "from the screen radius to the sides of the box housing (assumption)"),
    LENGTH("outlet_margin", outlet_margin, "5 mm",
           "a piece leaves when its centre of mass is this far outside the screen wires"),
    {"speed", HDEM_PARAM_DOUBLE, P(speed), "rad/s", "2000 rpm", 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE, "rotor speed (thesis: 1000, 2000, 3000 rpm)"},
    {"ramp", HDEM_PARAM_DOUBLE, P(ramp), "s", "0.01 s", 0, HUGE_VAL, 0,
     "linear spin-up time from rest (assumption; 0 = full speed at once)"},
    {"spin_time", HDEM_PARAM_DOUBLE, P(spin_time), "s", "0.2 s", 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE, "the machine finishes at this simulated time"},
    {"feed_mass", HDEM_PARAM_DOUBLE, P(feed_mass), "kg", "80 g", 0, HUGE_VAL,
     HDEM_PARAM_MIN_EXCLUSIVE, "mass of stem segments fed (thesis: 80, 130, 260 g)"},
    {"segments", HDEM_PARAM_INT, P(segments), NULL, HDEM_OPTIONAL, 1, 1e6, 0,
     "number of segments instead of feed_mass"},
    LENGTH("segment_length", segment_length, "40 mm", "stem segment length (thesis)"),
    LENGTH("outer_diameter", outer_diameter, "10 mm", "stem outer diameter (ch. 5 stem)"),
    LENGTH("wall_thickness", wall_thickness, "4 mm",
           "stem wall thickness: two radial layers of balls t / 2 (ch. 5 stem)"),
    {"feed_velocity", HDEM_PARAM_VEC3, P(feed_velocity), "m/s", "[0, 0, 0]", 0, 0, 0,
     "initial velocity of the segments (0: dropped)"},
    {"release", HDEM_PARAM_DOUBLE, P(release), "s", "0 s", 0, HUGE_VAL, 0,
     "time at which the clumps are released into bonded clusters"},
    LENGTH("size_bin", size_bin, "5 mm", "bin width of the passed-piece length histogram"),
    {NULL}};

typedef struct Hammermill Hammermill;

/* What one published quantity reads: the machine and which value. */
typedef struct {
  Hammermill *mill; /* the machine */
  int tag;          /* QuantityTag; Q_POWER + k (k = 1..6) is hammer k */
} QuantityRef;

#define HM_QUANTITIES 20 /* quantities published (the list in hammermill_quantities) */

struct Hammermill {
  HammermillParams p;         /* the parameters as given */
  double r_drum;              /* m: drum radius */
  double r_screen;            /* m: radius of the screen wires' centre lines */
  double r_outlet;            /* m: pieces whose centre is beyond this radius leave */
  double half_housing;        /* m: half side of the housing box (x and z) */
  double axis_point[3];       /* m: a point of the rotor axis (the pivot of the rotor bodies) */
  int32_t hammer[HM_HAMMERS]; /* wall indices of the six hammers */
  int32_t drum;               /* wall index of the drum */
  int32_t screen;             /* wall index of the screen */
  int32_t housing;            /* wall index of end plates and housing box */
  int32_t outlet;             /* index of the screen outlet; -1: no host outlets (fallback) */
  int32_t outlet_end[2];      /* indices of the end outlets (planes beyond the end plates) */
  int64_t n_rods;             /* rods per hammer (hammer_thickness > 0), else 0 */
  int64_t screen_wires;       /* wires the screen was made of */
  double made_opening[2];     /* m: openings made: between rings, between axial wires */
  int64_t first_clump;        /* index of the first feed clump */
  int64_t n_clumps;           /* feed clumps placed */
  int64_t balls_per_segment;  /* balls in one segment */
  int64_t n_balls;            /* balls fed */
  int32_t bond_type;          /* bond type of the released clusters */
  double bond_gap;            /* m: bond gap used */
  int released;               /* 1 once the clumps were released */
  double feed_mass;           /* kg: mass placed */
  double region_lo[3], region_hi[3]; /* m: the feed box */
  /* measured in the last step */
  double p_hammer[HM_HAMMERS]; /* W: power of each hammer */
  double p_drum;               /* W: power of the drum */
  double torque;               /* N m: drive torque on the rotor about +y (hammers + drum) */
  double omega;                /* rad/s: rotor angular speed now */
  double rotor_work;           /* J: sum of the rotor bodies' wall work */
  double mass_passed;          /* kg: mass that left through the screen outlet */
  double mass_lost;            /* kg: mass that left through the ends (through an end plate) */
  double max_overlap_hammer;   /* 1: largest overlap / radius of a ball on a hammer, last step */
  double max_overlap_drum;     /* 1: largest overlap / radius of a ball on the drum, last step */
  /* over the run */
  double t_last;                   /* s: time of the last measurement */
  double torque_last;              /* N m: drive torque at t_last */
  double omega_last;               /* rad/s: rotor speed at t_last */
  double torque_work;              /* J: trapezoidal integral of torque * omega */
  double p_total_max;              /* W: largest total power of the six hammers */
  double p_total_max_time;         /* s: when */
  double p_total_int;              /* J: integral of the six hammers' total power (for the mean) */
  double p_hammer_max[HM_HAMMERS]; /* W: largest power of each hammer */
  double p_rotor_max;              /* W: largest power of the rotor (hammers + drum) */
  double ke_max;                   /* J: largest kinetic energy of the particles */
  double ke_max_time;              /* s: when */
  double strain_max;               /* J: largest strain energy (contacts + bonds) seen */
  double bond_strain_max;          /* J: largest bond strain energy seen */
  double overlap_hammer_max;       /* 1: largest ball-hammer overlap ratio of the run */
  double overlap_drum_max;         /* 1: largest ball-drum overlap ratio of the run */
  double overlap_max_time;         /* s: when the largest ball-hammer ratio was seen */
  double e0_kinetic;               /* J: energies at the first measurement */
  double e0_strain;                /* J */
  double e0_potential;             /* J */
  double e0_damping;               /* J */
  double e0_dissipation;           /* J */
  double e0_bond_broken;           /* J: energy.bond_broken at the start of the measurement */
  int measured;                    /* 1 after the first measurement */
  double ke_last;       /* J: kinetic energy at the last end_of_step (before the outflow) */
  double pe_last;       /* J: potential energy then */
  double out_kinetic;   /* J: kinetic energy of the balls the outflow removed so far */
  double out_potential; /* J: potential energy of the balls the outflow removed so far */
  int beyond;           /* 1: some ball centre was beyond the outlet radius at end_of_step */
  int64_t out_seen;     /* pieces that had left at the last end_of_step */
  /* fallback outflow (no host outlets): balls removed by the machine itself */
  int64_t fb_count;                /* pieces (balls) removed */
  double fb_kinetic;               /* J: kinetic energy carried out */
  double fb_longest;               /* m: largest ball diameter removed */
  double fb_length_sum;            /* m: sum of the removed balls' diameters */
  double fb_bin_mass[HM_BINS];     /* kg per length bin */
  int64_t fb_bin_count[HM_BINS];   /* pieces per length bin */
  QuantityRef refs[HM_QUANTITIES]; /* what each published quantity reads */
};

static int
has_fn(size_t offset)
{
  return host->struct_size > offset;
}
#define HOST_HAS(fn) (has_fn(offsetof(HdemHost, fn)) && host->fn)

/* ---------------- quantities ---------------- */

typedef enum {
  Q_POWER = 0,
  Q_POWER_DRUM = Q_POWER + 1 + HM_HAMMERS,
  Q_POWER_ROTOR,
  Q_TORQUE,
  Q_OMEGA,
  Q_ROTOR_WORK,
  Q_KINETIC,
  Q_STRAIN_CONTACTS,
  Q_STRAIN_BONDS,
  Q_BROKEN,
  Q_MASS_INSIDE,
  Q_MASS_PASSED,
  Q_MASS_LOST,
  Q_OVERLAP_HAMMER,
  Q_N
} QuantityTag;

static double
hammers_power(const Hammermill *self)
{
  double s = 0;
  for (int k = 0; k < HM_HAMMERS; k++) s += self->p_hammer[k];
  return s;
}

static double
mass_inside(Hammermill *self, HdemSim *sim)
{
  if (HOST_HAS(domain_mass) && self->outlet >= 0) return host->domain_mass(sim);
  HdemBallView v = {sizeof v};
  host->ball_view(sim, &v);
  double m = 0;
  for (int64_t i = 0; i < v.n; i++) m += v.mass[i];
  return m;
}

static int
hammermill_quantity(void *data, HdemSim *sim, int64_t select, double *out)
{
  (void)select;
  const QuantityRef *ref = data;
  Hammermill *self = ref->mill;
  int tag = ref->tag;
  if (tag > Q_POWER && tag <= Q_POWER + HM_HAMMERS) {
    out[0] = self->p_hammer[tag - Q_POWER - 1];
    return HDEM_OK;
  }
  switch ((QuantityTag)tag) {
    case Q_POWER:
      out[0] = hammers_power(self);
      break;
    case Q_POWER_DRUM:
      out[0] = self->p_drum;
      break;
    case Q_POWER_ROTOR:
      out[0] = hammers_power(self) + self->p_drum;
      break;
    case Q_TORQUE:
      out[0] = self->torque;
      break;
    case Q_OMEGA:
      out[0] = self->omega;
      break;
    case Q_ROTOR_WORK:
      out[0] = self->rotor_work;
      break;
    case Q_KINETIC:
      out[0] = host->energy(sim, HDEM_ENERGY_KINETIC);
      break;
    case Q_STRAIN_CONTACTS:
      out[0] = host->energy(sim, HDEM_ENERGY_STRAIN) - host->energy(sim, HDEM_ENERGY_BOND);
      break;
    case Q_STRAIN_BONDS:
      out[0] = host->energy(sim, HDEM_ENERGY_BOND);
      break;
    case Q_BROKEN:
      out[0] = (double)host->bonds_broken(sim);
      break;
    case Q_MASS_INSIDE:
      out[0] = mass_inside(self, sim);
      break;
    case Q_MASS_PASSED:
      out[0] = self->mass_passed;
      break;
    case Q_MASS_LOST:
      out[0] = self->mass_lost;
      break;
    case Q_OVERLAP_HAMMER:
      out[0] = self->max_overlap_hammer;
      break;
    default:
      out[0] = NAN;
  }
  return HDEM_OK;
}

static int
hammermill_quantities(Hammermill *self, HdemSim *sim)
{
  static const struct {
    int tag;
    const char *name, *unit;
  } list[] = {
      {Q_POWER, "power", "W"},
      {Q_POWER + 1, "power_hammer1", "W"},
      {Q_POWER + 2, "power_hammer2", "W"},
      {Q_POWER + 3, "power_hammer3", "W"},
      {Q_POWER + 4, "power_hammer4", "W"},
      {Q_POWER + 5, "power_hammer5", "W"},
      {Q_POWER + 6, "power_hammer6", "W"},
      {Q_POWER_DRUM, "power_drum", "W"},
      {Q_POWER_ROTOR, "power_rotor", "W"},
      {Q_TORQUE, "torque", "N m"},
      {Q_OMEGA, "rotor_speed", "rad/s"},
      {Q_ROTOR_WORK, "rotor_work", "J"},
      {Q_KINETIC, "kinetic_energy", "J"},
      {Q_STRAIN_CONTACTS, "strain_energy_contacts", "J"},
      {Q_STRAIN_BONDS, "strain_energy_bonds", "J"},
      {Q_BROKEN, "broken_bonds", "1"},
      {Q_MASS_INSIDE, "mass_inside", "kg"},
      {Q_MASS_PASSED, "mass_passed", "kg"},
      {Q_MASS_LOST, "mass_lost", "kg"},
      {Q_OVERLAP_HAMMER, "hammer_overlap_ratio", "1"},
  };
  _Static_assert(sizeof list / sizeof list[0] == HM_QUANTITIES, "HM_QUANTITIES");
  QuantityRef *refs = self->refs;
  for (size_t k = 0; k < sizeof list / sizeof list[0]; k++) {
    refs[k].mill = self;
    refs[k].tag = list[k].tag;
    if (host->quantity_add(sim, list[k].name, list[k].unit, 1, HDEM_QUANTITY_RECORD,
                           hammermill_quantity, &refs[k]) != HDEM_OK)
      return HDEM_ERROR;
  }
  return HDEM_OK;
}

/* ---------------- geometry ---------------- */

/* Unit radial direction of hammer k at the start, in the x-z plane. */
static void
hammer_radial(int k, double e[3])
{
  double th = k * HM_PI / 3;
  e[0] = cos(th), e[1] = 0, e[2] = sin(th);
}

/* Unit normal of hammer k: its direction of motion, +y x e. */
static void
hammer_normal(int k, double n[3])
{
  double th = k * HM_PI / 3;
  n[0] = sin(th), n[1] = 0, n[2] = -cos(th);
}

static int
add_rect(HdemSim *sim, int32_t wall, const double c[3], const double n[3], const double u[3],
         double a, double b)
{
  HdemPrimitive r = {sizeof r};
  r.type = HDEM_PRIM_RECTANGLE;
  memcpy(r.p, c, sizeof r.p);
  memcpy(r.n, n, sizeof r.n);
  memcpy(r.u, u, sizeof r.u);
  r.a = a, r.b = b;
  return host->wall_add_primitive(sim, wall, &r);
}

/* Radial position of the axis of rod j of a thick hammer (m): the first rod
 * touches the drum, the last one's outer line is the hammer tip. */
static double
rod_radius_at(const Hammermill *self, int64_t j)
{
  double rc = 0.5 * self->p.hammer_thickness;
  double first = self->r_drum + rc, last = self->r_drum + self->p.hammer_reach - rc;
  return self->n_rods > 1 ? first + (last - first) * (double)j / (double)(self->n_rods - 1) : last;
}

static int
hammermill_walls(Hammermill *self, HdemSim *sim)
{
  const HammermillParams *p = &self->p;
  double W = p->hammer_width;
  int32_t mat = p->wall_material;
  const double *c = self->axis_point;
  char name[32];
  /* the drum: a cylinder, balls outside */
  self->drum = host->wall_create(sim, "drum", mat, c);
  if (self->drum < 0) return HDEM_ERROR;
  HdemPrimitive cyl = {sizeof cyl};
  cyl.type = HDEM_PRIM_CYLINDER;
  cyl.n[1] = 1;
  cyl.a = self->r_drum;
  cyl.b = W;
  cyl.side = +1;
  if (host->wall_add_primitive(sim, self->drum, &cyl) != HDEM_OK) return HDEM_ERROR;
  /* six hammers: rectangles from the drum surface outwards, each its own body */
  for (int k = 0; k < HM_HAMMERS; k++) {
    snprintf(name, sizeof name, "hammer%d", k + 1);
    self->hammer[k] = host->wall_create(sim, name, mat, c);
    if (self->hammer[k] < 0) return HDEM_ERROR;
    double e[3], n[3], ctr[3];
    hammer_radial(k, e);
    hammer_normal(k, n);
    if (self->n_rods > 0) {
      for (int64_t j = 0; j < self->n_rods; j++) {
        HdemPrimitive rod = {sizeof rod};
        rod.type = HDEM_PRIM_CYLINDER;
        double sj = rod_radius_at(self, j);
        rod.p[0] = sj * e[0], rod.p[2] = sj * e[2];
        rod.n[1] = 1;
        rod.a = 0.5 * p->hammer_thickness;
        rod.b = W;
        rod.side = +1;
        if (host->wall_add_primitive(sim, self->hammer[k], &rod) != HDEM_OK) return HDEM_ERROR;
      }
      continue;
    }
    double rm = self->r_drum + 0.5 * p->hammer_reach;
    for (int a = 0; a < 3; a++) ctr[a] = rm * e[a];
    ctr[1] = 0.5 * W;
    if (add_rect(sim, self->hammer[k], ctr, n, e, p->hammer_reach, W) != HDEM_OK) return HDEM_ERROR;
  }
  /* the screen: rings and axial wires on a cylinder around the axis */
  self->screen = host->wall_create(sim, "screen", mat, c);
  if (self->screen < 0) return HDEM_ERROR;
  HdemScreen s = {sizeof s};
  s.shape = HDEM_SCREEN_CYLINDER;
  s.normal[1] = 1;
  s.u[0] = 1;
  s.radius = self->r_screen;
  s.height = W;
  s.opening = p->opening;
  s.wire_diameter = p->wire_diameter;
  if (host->wall_add_screen(sim, self->screen, &s) != HDEM_OK) return HDEM_ERROR;
  self->screen_wires = s.n_wires;
  self->made_opening[0] = s.made_opening[0];
  self->made_opening[1] = s.made_opening[1];
  /* end plates and the box housing: one static body of one-sided planes (normals
   * inwards), so no ball, however deep it is pushed, goes through them */
  double H = self->half_housing;
  self->housing = host->wall_create(sim, "housing", mat, c);
  if (self->housing < 0) return HDEM_ERROR;
  const double faces[6][2][3] = {{{0, 0, 0}, {0, 1, 0}},  {{0, W, 0}, {0, -1, 0}},
                                 {{H, 0, 0}, {-1, 0, 0}}, {{-H, 0, 0}, {1, 0, 0}},
                                 {{0, 0, H}, {0, 0, -1}}, {{0, 0, -H}, {0, 0, 1}}};
  for (int k = 0; k < 6; k++) {
    HdemPrimitive pl = {sizeof pl};
    pl.type = HDEM_PRIM_PLANE;
    memcpy(pl.p, faces[k][0], sizeof pl.p);
    memcpy(pl.n, faces[k][1], sizeof pl.n);
    if (host->wall_add_primitive(sim, self->housing, &pl) != HDEM_OK) return HDEM_ERROR;
  }
  /* the rotor turns about +y through the axis point */
  HdemWallMotion m = {sizeof m};
  m.axis[1] = 1;
  memcpy(m.point, c, sizeof m.point);
  m.angular_speed = p->speed;
  m.ramp = p->ramp;
  if (host->wall_set_motion(sim, self->drum, &m) != HDEM_OK) return HDEM_ERROR;
  for (int k = 0; k < HM_HAMMERS; k++)
    if (host->wall_set_motion(sim, self->hammer[k], &m) != HDEM_OK) return HDEM_ERROR;
  return HDEM_OK;
}

/* The outlet: a cylinder region around the axis, a little beyond the
 * screen, open far beyond the end plates (they hold the pieces axially). */
static int
hammermill_outlet(Hammermill *self, HdemSim *sim)
{
  self->outlet = -1;
  if (!HOST_HAS(outlet_add)) {
    host->warn(sim, "hammermill: this host has no outlets (outlet_add); the machine removes "
                    "balls beyond the screen itself, one ball at a time");
    return HDEM_OK;
  }
  double W = self->p.hammer_width, d = self->p.outlet_margin;
  /* first the ends: a piece pushed through an end plate (a ball overlapping it by more
   * than its radius can pass a two-sided plate) is lost, not passed through the screen */
  static const char *const end_names[2] = {"end_low", "end_high"};
  for (int k = 0; k < 2; k++) {
    HdemOutlet e = {sizeof e};
    e.name = end_names[k];
    e.type = HDEM_OUTLET_PLANE;
    e.point[1] = k ? W + d : -d;
    e.normal[1] = k ? 1 : -1;
    self->outlet_end[k] = host->outlet_add(sim, &e);
    if (self->outlet_end[k] < 0) return HDEM_ERROR;
  }
  HdemOutlet o = {sizeof o};
  o.name = "screen";
  o.type = HDEM_OUTLET_REGION;
  o.region.struct_size = sizeof o.region;
  o.region.type = HDEM_REGION_CYLINDER;
  o.region.base[1] = -W - 2 * d;
  o.region.axis[1] = 1;
  o.region.radius = self->r_outlet;
  o.region.height = 3 * W + 4 * d;
  self->outlet = host->outlet_add(sim, &o);
  return self->outlet >= 0 ? HDEM_OK : HDEM_ERROR;
}

/* The feed: stem segments as clumps in the gap between the hammers at 60
 * and 120 deg, between the drum and the screen. */
static int
hammermill_feed(Hammermill *self, HdemSim *sim)
{
  const HammermillParams *p = &self->p;
  double margin = 0.5 * p->wire_diameter + 1e-3;
  double z_lo = self->r_drum + 1e-3;
  double x_h = z_lo * tan(HM_PI / 6) - 0.5 * p->hammer_thickness / cos(HM_PI / 6) - 1e-3;
  double r_in = self->r_screen - margin;
  if (!(x_h > 0) || !(r_in * r_in - x_h * x_h > z_lo * z_lo))
    return host->error(sim, "hammermill: no room for the feed between drum and screen");
  double z_hi = sqrt(r_in * r_in - x_h * x_h);
  double lo[3] = {-x_h, 1e-3, z_lo}, hi[3] = {x_h, p->hammer_width - 1e-3, z_hi};
  memcpy(self->region_lo, lo, sizeof lo);
  memcpy(self->region_hi, hi, sizeof hi);

  HdemPlace pl = {sizeof pl};
  pl.type = HDEM_TEMPLATE_STEM;
  pl.size[0] = p->outer_diameter;
  pl.size[1] = p->wall_thickness;
  pl.size[2] = p->segment_length;
  pl.as = HDEM_AS_CLUMP;
  pl.material = p->material;
  pl.bond_type = self->bond_type;
  pl.bond_gap = self->bond_gap;
  pl.mass_rule = 0;
  pl.count = p->segments != INT64_MIN ? p->segments : 0;
  pl.mass = p->segments != INT64_MIN ? 0 : p->feed_mass;
  pl.random = 1;
  pl.region.struct_size = sizeof pl.region;
  pl.region.type = HDEM_REGION_BOX;
  memcpy(pl.region.lo, lo, sizeof lo);
  memcpy(pl.region.hi, hi, sizeof hi);
  memcpy(pl.velocity, p->feed_velocity, sizeof pl.velocity);
  pl.particle_class = "stem";
  if (host->place(sim, &pl) != HDEM_OK) return HDEM_ERROR;
  self->first_clump = pl.first_clump;
  self->n_clumps = pl.placed;
  self->balls_per_segment = pl.balls_per_copy;
  self->n_balls = pl.n_balls;
  self->feed_mass = pl.placed_mass;
  return HDEM_OK;
}

static void hammermill_destroy(void *data);

static void *
hammermill_create(HdemSim *sim, const void *params)
{
  const HammermillParams *p = params;
  if (!HOST_HAS(wall_set_motion) || !HOST_HAS(wall_add_screen)) {
    host->error(sim, "hammermill needs a host with ABI 1.1 (wall_set_motion, wall_add_screen)");
    return NULL;
  }
  int32_t bond = host->bond_type(sim, p->bond);
  if (bond < 0) {
    host->error(sim, "hammermill: no bond type '%s' under bonds:", p->bond);
    return NULL;
  }
  Hammermill *self = host->alloc(sizeof *self);
  self->p = *p;
  self->bond_type = bond;
  self->bond_gap = isnan(p->bond_gap) ? 0.05 * 0.5 * p->wall_thickness : p->bond_gap;
  self->r_drum = 0.5 * p->drum_diameter;
  self->r_screen = self->r_drum + p->hammer_reach + p->screen_clearance;
  self->r_outlet = self->r_screen + 0.5 * p->wire_diameter + p->outlet_margin;
  self->half_housing = self->r_screen + p->housing_clearance;
  self->axis_point[1] = 0.5 * p->hammer_width;
  self->outlet = -1;
  if (p->hammer_thickness > 0) {
    if (p->hammer_thickness > p->hammer_reach) {
      host->error(sim, "hammermill: hammer_thickness %g m exceeds hammer_reach %g m",
                  p->hammer_thickness, p->hammer_reach);
      goto fail;
    }
    /* touching or overlapping rods: at most one diameter apart */
    self->n_rods = (int64_t)ceil((p->hammer_reach - p->hammer_thickness) / p->hammer_thickness) + 1;
  }
  if (p->screen_clearance <= 0.5 * p->wire_diameter) {
    host->error(sim, "hammermill: screen_clearance %g m must exceed the wire radius %g m",
                p->screen_clearance, 0.5 * p->wire_diameter);
    goto fail;
  }
  if (self->half_housing <= self->r_outlet + 0.5 * p->wall_thickness) {
    host->error(sim,
                "hammermill: the housing (%g m from the axis) must lie beyond the outlet "
                "radius %g m: raise housing_clearance above outlet_margin",
                self->half_housing, self->r_outlet);
    goto fail;
  }
  if (hammermill_walls(self, sim) != HDEM_OK || hammermill_outlet(self, sim) != HDEM_OK ||
      hammermill_feed(self, sim) != HDEM_OK || hammermill_quantities(self, sim) != HDEM_OK)
    goto fail;
  for (int k = 0; k < HM_HAMMERS; k++) self->p_hammer_max[k] = -HUGE_VAL;
  self->p_total_max = self->p_rotor_max = -HUGE_VAL;
  return self;
fail:
  hammermill_destroy(self);
  return NULL;
}

/* ---------------- hooks ---------------- */

/* Pieces that have left so far (host outflow, or the fallback's balls). */
static int64_t
pieces_out(const Hammermill *self, HdemSim *sim)
{
  if (self->outlet >= 0 && HOST_HAS(outflow_count)) return host->outflow_count(sim);
  return self->fb_count;
}

static int
hammermill_pre_step(void *data, HdemSim *sim)
{
  Hammermill *self = data;
  if (self->measured && self->beyond && pieces_out(self, sim) != self->out_seen) {
    /* what the outflow step removed after the last end_of_step: only a step with a ball
     * centre beyond the outlet can remove anything (the inside is convex) */
    self->out_kinetic += self->ke_last - host->energy(sim, HDEM_ENERGY_KINETIC);
    self->out_potential += self->pe_last - host->energy(sim, HDEM_ENERGY_POTENTIAL);
  }
  if (self->released || host->time(sim) < self->p.release) return HDEM_OK;
  for (int64_t c = self->first_clump; c < self->first_clump + self->n_clumps; c++)
    if (host->clump_release(sim, c, self->bond_type, self->bond_gap) != HDEM_OK) return HDEM_ERROR;
  self->released = 1;
  return HDEM_OK;
}

/* Rotor angle now (rad, right handed about +y) from the drum's pose. */
static double
rotor_angle(Hammermill *self, HdemSim *sim)
{
  HdemWallState st = {sizeof st};
  host->wall_state(sim, self->drum, &st);
  return 2 * atan2(st.rotation[2], st.rotation[0]);
}

/* Largest overlap / radius of balls on the hammers and on the drum. */
static void
rotor_overlaps(Hammermill *self, HdemSim *sim)
{
  double phi = rotor_angle(self, sim), cp = cos(phi), sp = sin(phi);
  HdemBallView v = {sizeof v};
  host->ball_view(sim, &v);
  double W = self->p.hammer_width, r0 = self->r_drum, r1 = self->r_drum + self->p.hammer_reach;
  double oh = 0, od = 0;
  double e[HM_HAMMERS][3], n[HM_HAMMERS][3];
  for (int k = 0; k < HM_HAMMERS; k++) hammer_radial(k, e[k]), hammer_normal(k, n[k]);
  double r_out2 = self->r_outlet * self->r_outlet;
  int beyond = 0;
  for (int64_t i = 0; i < v.n; i++) {
    double r = v.radius[i], y = v.x[i][1];
    if (v.x[i][0] * v.x[i][0] + v.x[i][2] * v.x[i][2] > r_out2 || y < 0 || y > W) beyond = 1;
    if (y < -r || y > W + r) continue;
    /* into the rotor frame: rotate by -phi about y (x' = c x - s z, z' = s x + c z) */
    double x = cp * v.x[i][0] - sp * v.x[i][2], z = sp * v.x[i][0] + cp * v.x[i][2];
    double rho = sqrt(x * x + z * z);
    if (rho > r1 + r) continue;
    if (y >= 0 && y <= W && rho < r0 + r) od = fmax(od, (r0 + r - rho) / r);
    double dy = y < 0 ? -y : y > W ? y - W : 0;
    for (int k = 0; k < HM_HAMMERS && self->n_rods > 0; k++) {
      if (y < 0 || y > W) break;
      double rc = 0.5 * self->p.hammer_thickness;
      double s = x * e[k][0] + z * e[k][2], t = x * n[k][0] + z * n[k][2];
      if (fabs(t) >= rc + r || s < r0 - r || s > r1 + r) continue;
      /* only the rods nearest along the hammer can touch */
      double first = rod_radius_at(self, 0), step = rod_radius_at(self, 1) - first;
      int64_t jc = self->n_rods > 1 ? (int64_t)floor((s - first) / step + 0.5) : 0;
      for (int64_t j = jc - 2; j <= jc + 2; j++) {
        if (j < 0 || j >= self->n_rods) continue;
        double sj = rod_radius_at(self, j), dx = x - sj * e[k][0], dz = z - sj * e[k][2];
        double d = sqrt(dx * dx + dz * dz);
        if (d < rc + r) oh = fmax(oh, (rc + r - d) / r);
      }
    }
    for (int k = 0; k < HM_HAMMERS && self->n_rods == 0; k++) {
      double s = x * e[k][0] + z * e[k][2], t = x * n[k][0] + z * n[k][2];
      if (fabs(t) >= r) continue;
      double ds = s < r0 ? r0 - s : s > r1 ? s - r1 : 0;
      double d = sqrt(ds * ds + dy * dy + t * t);
      if (d < r) oh = fmax(oh, (r - d) / r);
    }
  }
  self->beyond = beyond;
  self->max_overlap_hammer = oh;
  self->max_overlap_drum = od;
}

/* Fallback outflow: free balls whose centre lies beyond the outlet radius
 * are removed one by one (a host without outlets). */
static void
fallback_outflow(Hammermill *self, HdemSim *sim)
{
  HdemBallView v = {sizeof v};
  host->ball_view(sim, &v);
  double r2 = self->r_outlet * self->r_outlet;
  for (int64_t i = 0; i < v.n; i++) {
    double x = v.x[i][0], z = v.x[i][2];
    if (x * x + z * z <= r2) continue;
    double m = v.mass[i];
    self->mass_passed += m;
    self->fb_count++;
    double v2 = v.v[i][0] * v.v[i][0] + v.v[i][1] * v.v[i][1] + v.v[i][2] * v.v[i][2];
    self->fb_kinetic += 0.5 * m * v2;
    self->fb_longest = fmax(self->fb_longest, 2 * v.radius[i]);
    self->fb_length_sum += 2 * v.radius[i];
    int b = (int)(2 * v.radius[i] / self->p.size_bin);
    if (b >= HM_BINS) b = HM_BINS - 1;
    self->fb_bin_mass[b] += m;
    self->fb_bin_count[b]++;
    host->ball_remove(sim, i);
  }
}

static int
hammermill_end_of_step(void *data, HdemSim *sim)
{
  Hammermill *self = data;
  double t = host->time(sim);
  double torque = 0, work = 0;
  HdemWallState st = {sizeof st};
  for (int k = 0; k < HM_HAMMERS; k++) {
    host->wall_state(sim, self->hammer[k], &st);
    self->p_hammer[k] = st.power;
    torque -= st.torque[1];
    work += st.work;
  }
  host->wall_state(sim, self->drum, &st);
  self->p_drum = st.power;
  torque -= st.torque[1];
  work += st.work;
  self->omega = st.angular_velocity[1];
  self->torque = torque;
  self->rotor_work = work;
  if (self->outlet >= 0 && HOST_HAS(outflow_mass))
    self->mass_passed = host->outflow_mass(sim, self->outlet, -1),
    self->mass_lost = host->outflow_mass(sim, self->outlet_end[0], -1) +
                      host->outflow_mass(sim, self->outlet_end[1], -1);
  else if (self->outlet < 0)
    fallback_outflow(self, sim);
  rotor_overlaps(self, sim);

  double ptot = hammers_power(self), ke = host->energy(sim, HDEM_ENERGY_KINETIC);
  self->ke_last = ke;
  if (self->beyond) self->pe_last = host->energy(sim, HDEM_ENERGY_POTENTIAL);
  self->out_seen = pieces_out(self, sim);
  double strain = host->energy(sim, HDEM_ENERGY_STRAIN);
  if (!self->measured) {
    self->measured = 1;
    self->e0_kinetic = ke;
    self->e0_strain = strain;
    self->e0_potential = host->energy(sim, HDEM_ENERGY_POTENTIAL);
    self->e0_damping = host->energy(sim, HDEM_ENERGY_DAMPING);
    self->e0_dissipation = host->energy(sim, HDEM_ENERGY_CONTACT_DISSIPATION);
    self->e0_bond_broken = host->energy(sim, HDEM_ENERGY_BOND_BROKEN);
    self->t_last = t - host->timestep(sim);
  }
  double dt = t - self->t_last;
  self->torque_work += 0.5 * dt * (self->torque_last * self->omega_last + torque * self->omega);
  self->p_total_int += dt * ptot;
  self->t_last = t;
  self->torque_last = torque;
  self->omega_last = self->omega;
  if (ptot > self->p_total_max) self->p_total_max = ptot, self->p_total_max_time = t;
  if (ptot + self->p_drum > self->p_rotor_max) self->p_rotor_max = ptot + self->p_drum;
  for (int k = 0; k < HM_HAMMERS; k++)
    self->p_hammer_max[k] = fmax(self->p_hammer_max[k], self->p_hammer[k]) + 0.0;
  if (ke > self->ke_max) self->ke_max = ke, self->ke_max_time = t;
  self->strain_max = fmax(self->strain_max, strain);
  self->bond_strain_max = fmax(self->bond_strain_max, host->energy(sim, HDEM_ENERGY_BOND));
  if (self->max_overlap_hammer > self->overlap_hammer_max)
    self->overlap_hammer_max = self->max_overlap_hammer, self->overlap_max_time = t;
  self->overlap_drum_max = fmax(self->overlap_drum_max, self->max_overlap_drum);
  return HDEM_OK;
}

static int
hammermill_finished(void *data, HdemSim *sim)
{
  Hammermill *self = data;
  /* within half a step of spin_time */
  if (host->time(sim) + 0.5 * host->timestep(sim) < self->p.spin_time) return 0;
  host->request_stop(sim, "hammermill: spin_time reached");
  return 1;
}

/* ---------------- results ---------------- */

/* kWh/t from J/kg */
#define KWH_PER_T(j_per_kg) ((j_per_kg) / 3600.0)

static void
passed_distribution(Hammermill *self, HdemSim *sim, double *outflow_ke)
{
  double bin_mass[HM_BINS] = {0}, longest = 0, mean_len = 0;
  int64_t bin_count[HM_BINS] = {0}, pieces = 0, balls = 0;
  *outflow_ke = 0;
  if (self->outlet >= 0 && HOST_HAS(outflow_count) && HOST_HAS(outflow_record)) {
    int64_t n = host->outflow_count(sim);
    for (int64_t k = 0; k < n; k++) {
      HdemOutflowRecord r = {sizeof r};
      if (host->outflow_record(sim, k, &r) != HDEM_OK || r.outlet != self->outlet) continue;
      int b = (int)(r.length / self->p.size_bin);
      if (b >= HM_BINS) b = HM_BINS - 1;
      if (b < 0) b = 0;
      bin_mass[b] += r.mass;
      bin_count[b]++;
      pieces++;
      balls += r.balls;
      longest = fmax(longest, r.length);
      mean_len += r.length;
      double v2 = r.velocity[0] * r.velocity[0] + r.velocity[1] * r.velocity[1] +
                  r.velocity[2] * r.velocity[2];
      *outflow_ke += 0.5 * r.mass * v2;
    }
  } else {
    for (int b = 0; b < HM_BINS; b++)
      bin_mass[b] = self->fb_bin_mass[b], bin_count[b] = self->fb_bin_count[b];
    pieces = balls = self->fb_count;
    longest = self->fb_longest;
    mean_len = self->fb_length_sum;
    *outflow_ke = self->fb_kinetic;
  }
  host->result(sim, "passed_pieces", "1", (double)pieces);
  host->result(sim, "passed_balls", "1", (double)balls);
  host->result(sim, "passed_longest", "m", longest);
  host->result(sim, "passed_mean_length", "m", pieces ? mean_len / pieces : 0);
  char name[64];
  for (int b = 0; b < HM_BINS; b++) {
    snprintf(name, sizeof name, "passed_bin%d_lower", b);
    host->result(sim, name, "m", b * self->p.size_bin);
    snprintf(name, sizeof name, "passed_bin%d_mass", b);
    host->result(sim, name, "kg", bin_mass[b]);
    snprintf(name, sizeof name, "passed_bin%d_count", b);
    host->result(sim, name, "1", (double)bin_count[b]);
  }
}

static int
hammermill_summarize(void *data, HdemSim *sim)
{
  Hammermill *self = data;
  double m = self->feed_mass > 0 ? self->feed_mass : NAN;
  double T = self->t_last > 0 ? self->t_last : NAN;
  host->result(sim, "feed_mass", "kg", self->feed_mass);
  host->result(sim, "segments", "1", (double)self->n_clumps);
  host->result(sim, "balls_per_segment", "1", (double)self->balls_per_segment);
  host->result(sim, "balls", "1", (double)self->n_balls);
  host->result(sim, "screen_wires", "1", (double)self->screen_wires);
  host->result(sim, "rods_per_hammer", "1", (double)self->n_rods);
  host->result(sim, "screen_opening_rings", "m", self->made_opening[0]);
  host->result(sim, "screen_opening_axial", "m", self->made_opening[1]);
  host->result(sim, "tip_speed", "m/s", self->p.speed * (self->r_drum + self->p.hammer_reach));
  host->result(sim, "spin_time", "s", self->t_last);
  /* power: total of the six hammers, and the mean of the six (the thesis's "power") */
  host->result(sim, "power_max", "W", self->p_total_max);
  host->result(sim, "power_max_time", "s", self->p_total_max_time);
  host->result(sim, "power_mean", "W", self->p_total_int / T);
  host->result(sim, "hammer_power_max", "W", self->p_total_max / HM_HAMMERS);
  host->result(sim, "hammer_power_mean", "W", self->p_total_int / T / HM_HAMMERS);
  double mean_of_max = 0;
  char name[64];
  for (int k = 0; k < HM_HAMMERS; k++) {
    snprintf(name, sizeof name, "hammer%d_power_max", k + 1);
    host->result(sim, name, "W", self->p_hammer_max[k]);
    mean_of_max += self->p_hammer_max[k] / HM_HAMMERS;
  }
  host->result(sim, "hammer_power_max_mean", "W", mean_of_max);
  host->result(sim, "rotor_power_max", "W", self->p_rotor_max);
  /* energies */
  host->result(sim, "kinetic_energy_max", "J", self->ke_max);
  host->result(sim, "kinetic_energy_max_time", "s", self->ke_max_time);
  host->result(sim, "specific_kinetic_energy", "kWh/t", KWH_PER_T(self->ke_max / m));
  host->result(sim, "strain_energy_max", "J", self->strain_max);
  host->result(sim, "bond_strain_energy_max", "J", self->bond_strain_max);
  host->result(sim, "specific_strain_energy", "kWh/t", KWH_PER_T(self->strain_max / m));
  host->result(sim, "rotor_work", "J", self->rotor_work);
  host->result(sim, "rotor_torque_work", "J", self->torque_work);
  host->result(sim, "specific_rotor_energy", "kWh/t", KWH_PER_T(self->rotor_work / m));
  /* the balance: what the rotor put in against where it went */
  double outflow_ke;
  passed_distribution(self, sim, &outflow_ke);
  double dke = host->energy(sim, HDEM_ENERGY_KINETIC) - self->e0_kinetic;
  double dstrain = host->energy(sim, HDEM_ENERGY_STRAIN) - self->e0_strain;
  double dpot = host->energy(sim, HDEM_ENERGY_POTENTIAL) - self->e0_potential;
  double damp = host->energy(sim, HDEM_ENERGY_DAMPING) - self->e0_damping;
  double diss = host->energy(sim, HDEM_ENERGY_CONTACT_DISSIPATION) - self->e0_dissipation;
  double released = host->energy(sim, HDEM_ENERGY_BOND_BROKEN) - self->e0_bond_broken;
  host->result(sim, "balance_kinetic_change", "J", dke);
  host->result(sim, "balance_strain_change", "J", dstrain);
  host->result(sim, "balance_potential_change", "J", dpot);
  host->result(sim, "balance_damping", "J", damp);
  host->result(sim, "balance_contact_dissipation", "J", diss);
  host->result(sim, "balance_bond_broken", "J", released);
  /* kinetic and potential energy the removed balls took with them, measured as the drop
   * of the totals over the outflow step (the translational part of the pieces' centres
   * of mass, from the outflow records, beside it) */
  host->result(sim, "balance_outflow_kinetic", "J", self->out_kinetic);
  host->result(sim, "balance_outflow_potential", "J", self->out_potential);
  host->result(sim, "outflow_kinetic_centre_of_mass", "J", outflow_ke);
  host->result(sim, "balance_boundary_work", "J", host->energy(sim, HDEM_ENERGY_BOUNDARY));
  double out =
      dke + dstrain + dpot + damp + diss + released + self->out_kinetic + self->out_potential;
  host->result(sim, "balance_residual", "J", self->rotor_work - out);
  host->result(sim, "balance_residual_fraction", "1", (self->rotor_work - out) / self->rotor_work);
  /* breakage and passage */
  host->result(sim, "broken_bonds", "1", (double)host->bonds_broken(sim));
  host->result(sim, "intact_bonds", "1", (double)host->bond_count(sim));
  host->result(sim, "fragments", "1", (double)host->fragment_count(sim));
  double inside = mass_inside(self, sim);
  host->result(sim, "mass_inside", "kg", inside);
  host->result(sim, "mass_passed", "kg", self->mass_passed);
  host->result(sim, "mass_passed_fraction", "1", self->mass_passed / m);
  host->result(sim, "mass_lost", "kg", self->mass_lost);
  if (self->mass_lost > 0)
    host->warn(sim,
               "hammermill: %.3g kg (%.2g %% of the feed) left through the end plates (balls "
               "pushed through them): counted as mass_lost, not passed",
               self->mass_lost, 100 * self->mass_lost / m);
  /* overlaps on the rotor (ball-wall); ball-ball: contacts.max_overlap_ratio */
  host->result(sim, "hammer_overlap_ratio_max", "1", self->overlap_hammer_max);
  host->result(sim, "hammer_overlap_ratio_max_time", "s", self->overlap_max_time);
  host->result(sim, "drum_overlap_ratio_max", "1", self->overlap_drum_max);
  if (self->overlap_hammer_max > 0.1)
    host->warn(sim,
               "hammermill: balls overlapped a hammer by up to %.0f %% of their radius (at t = "
               "%g s): the ball stiffness is soft for the tip speed %.0f m/s",
               100 * self->overlap_hammer_max, self->overlap_max_time,
               self->p.speed * (self->r_drum + self->p.hammer_reach));
  return HDEM_OK;
}

/* Across a sweep: the mean over the members of the maximum power (the
 * thesis's 13.57 kW over its nine cases) and of the specific energies. */
static int
hammermill_analyze(HdemSim *ctx, const HdemSweep *sweep)
{
  (void)ctx;
  static const struct {
    const char *result, *analysis, *unit;
  } list[] = {
      {"hammer_power_max", "mean_hammer_power_max", "W"},
      {"power_max", "mean_power_max", "W"},
      {"specific_kinetic_energy", "mean_specific_kinetic_energy", "kWh/t"},
      {"specific_strain_energy", "mean_specific_strain_energy", "kWh/t"},
      {"specific_rotor_energy", "mean_specific_rotor_energy", "kWh/t"},
  };
  size_t n = host->sweep_size(sweep);
  for (size_t k = 0; k < sizeof list / sizeof list[0]; k++) {
    double sum = 0, v;
    size_t got = 0;
    for (size_t m = 0; m < n; m++)
      if (host->sweep_result(sweep, m, list[k].result, &v) == HDEM_OK && isfinite(v))
        sum += v, got++;
    if (got > 0) host->analysis(sweep, list[k].analysis, list[k].unit, sum / (double)got);
  }
  return HDEM_OK;
}

static void
hammermill_destroy(void *data)
{
  host->free(data);
}

/* Checkpoints (ABI 1.2): the struct as a blob; the parameters and the
 * quantities' references (pointers) are the resumed run's own. */
static int
hammermill_save(void *data, HdemSim *sim)
{
  return host->checkpoint_put(sim, "state", HDEM_CHECKPOINT_BYTES, sizeof(Hammermill), data);
}

static int
hammermill_restore(void *data, HdemSim *sim)
{
  Hammermill *self = data;
  Hammermill *saved = host->alloc(sizeof *saved);
  int r = host->checkpoint_get(sim, "state", HDEM_CHECKPOINT_BYTES, sizeof *saved, saved);
  if (r == HDEM_OK) {
    saved->p = self->p;
    memcpy(saved->refs, self->refs, sizeof saved->refs);
    *self = *saved;
  }
  host->free(saved);
  return r;
}

static const HdemMachineClass hammermill_class = {
    .struct_size = sizeof(HdemMachineClass),
    .name = "hammermill",
    .description = "hammermill (thesis ch. 5): drum, six hammers, cylindrical screen, box "
                   "housing; stem segments released into bonded clusters and milled",
    .params = hammermill_params,
    .params_size = sizeof(HammermillParams),
    .create = hammermill_create,
    .pre_step = hammermill_pre_step,
    .end_of_step = hammermill_end_of_step,
    .finished = hammermill_finished,
    .summarize = hammermill_summarize,
    .analyze = hammermill_analyze,
    .destroy = hammermill_destroy,
    .save = hammermill_save,
    .restore = hammermill_restore,
};

static int
hammermill_init(const HdemHost *h, HdemRegistrar *reg)
{
  host = h;
  return h->register_machine(reg, &hammermill_class);
}

HDEM_PLUGIN_DEFINE("hammermill", "0.1.0", "hammermill machine (thesis ch. 5)", hammermill_init)
