# Thesis ch. 6: the 3D vibratory separator (SWECO XS40, Fig. 6.5) screening the
# virtual hemp mixtures 1-3 of Table 6.5 (a sweep over `mixture`).
#
# Machine: docs/machines.md, "vibratory_separator". The thesis's separator: a
# cylindrical body, a screen of crossing lines at 20 mm spacing at two thirds of the
# height, a collecting pan; motor 1200 rpm, lead angle 35 deg, amplitude 3.9 mm in
# both directions; 100 g of mixture, 3 minutes. Thesis result (mass passed after
# 3 min): Mixture 1 33 %, Mixture 2 27 % (16 % at 1.5 min), Mixture 3 about 33 %;
# "separation performance" passed / chaff 127 %, 168 %, 91 % (lab efficiency at the
# best setting: 86.2 %).
#
# Assumptions (not in the thesis): body diameter 40 in = 1.016 m (the XS40's size),
# height 0.45 m (screen at 0.30 m); wire diameter 1 mm (PFC lines are bare lines);
# wall friction 0.5; half of each chaff class's mass as single balls
# (chaff_ball_fraction 0.5); the mixture is dropped from 5-105 mm above the screen
# within 0.6 R of the axis and falls onto the still screen for 0.2 s before the
# vibration starts. Contact damping 0.2 of critical instead of PFC's local damping
# 0.7 (local damping brakes free fall and the screen's throw).
#
# Motion: `gyratory` (a horizontal circle of radius 3.9 mm, vertical 3.9 mm at the
# 35 deg lead: peak accelerations 6.3 g). The thesis's eq. 6.4-6.6 read literally
# (`motion: thesis`: vx = vy = 3.9e-3 cos wt m/s, vz = 3.9e-3 sin(wt + phi) m/s)
# move the screen by only 31 um, a screen at rest in effect.
#
# Scalings (the digest's scale warning: 100 g at 0.30 mm is millions of balls and
# 1e14 Pa/m bonds need dt ~ 5e-8 s), all chosen so the three members run in well under
# an hour on 2 cores:
#   - mass: 20 g of the 100 g sample (mass_scale 0.2), about 3,000 balls; whole
#     pieces, so the fractions are within a few % of Table 6.5 (one Core A of 1.4 g
#     is 7 % of the feed against the thesis's 4 %); summary: feed_mass.<class>;
#   - fibre diameter 2 mm instead of 0.30 mm (Fibre A: 31 balls instead of 201; the
#     fibres are 44 times heavier each, so there are 44 times fewer of them for the
#     same mass);
#   - fibres and cores as rigid clumps instead of bonded clusters: the fibres' 1e14 Pa/m
#     bonds are rigid at the separator's loads anyway; the cores' bonds (kn_bar =
#     ks_bar = 2.5e9 Pa/m, sigma_c = tau_c = 2.2 MPa, under `bonds:` below) halve the
#     automatic time step (8.5e-7 s against 1.7e-6 s), and the thesis reports no core
#     breakage in the separator (`core_as: cluster` + `core_bond: core` restore them);
#   - chaff balls 2-4 mm across instead of 0.3-2.0 mm (a 0.3 mm ball alone would need
#     a time step (2/0.3)^1.5 = 17 times smaller at the same kn);
#   - time: 1.0 s of vibration (20 cycles) instead of 3 min (3600 cycles); the passed
#     fractions are reported at 0.5 s and 1.0 s standing in for 1.5 min and 3 min.
#     This is the weakest scaling: the thesis's curve (Fig. 6.12) rises slowly first
#     and faster later, over minutes.
#
# Cost: about 3,000 balls at dt = 1.67e-6 s, 720,000 steps per member; the six members
# took 775 CPU-s (13 min of one core; 22 min wall with --jobs 2 on a busy 2-core
# machine). Results: docs/reproduction.md, chapter 6.
hempdem: 1
name: ch6_separator
seed: 1
materials:
  fibre: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0, damping_normal: 0.2}
  core: {density: 1480 kg/m^3, kn: 8e4 N/m, ks: 8e4 N/m, friction: 1.0, damping_normal: 0.2}
  steel: {friction: 0.5}
contacts:
  - {between: [fibre, fibre], model: linear}
  - {between: [fibre, core], model: linear}
  - {between: [core, core], model: linear}
  - {between: [fibre, steel], model: linear}
  - {between: [core, steel], model: linear}
bonds:
  core: {model: parallel_bond, params: {kn: 2.5e9 Pa/m, ks: 2.5e9 Pa/m,
         tensile_strength: 2.2 MPa, shear_strength: 2.2 MPa, radius_multiplier: 1}}
solver:
  timestep: auto
  safety: 0.3
  gravity: [0, 0, -9.81 m/s^2]
  duration: 1.2 s
machine:
  plugin: vibratory_separator
  params:
    diameter: 1.016 m        # 40 in
    height: 0.45 m
    opening: 20 mm
    wire_diameter: 1 mm
    motor_speed: 1200 rpm
    motion: gyratory
    amplitude_horizontal: 3.9 mm
    amplitude_vertical: 3.9 mm
    lead_angle: 35 deg
    settle_time: 0.2 s
    wall_material: steel
    fibre_material: fibre
    core_material: core
    mixture: 1
    total_mass: 100 g
    mass_scale: 0.2
    fibre_diameter: 2 mm
    fibre_as: clump
    core_as: clump            # cluster + core_bond: core for the thesis's bonded cores
    chaff_ball_min: 2 mm
    chaff_ball_max: 4 mm
    feed_height: 0.1 m
    report_times: [0.5 s, 1.0 s]
output:
  dir: out/ch6_separator
  history_every: 0.01 s
sweep:
  machine.params.mixture: [1, 2, 3]
  # the thesis's eq. 6.4-6.6 read literally (a deck that moves 31 um) beside the
  # gyratory reading: how much of what passes comes from the drop alone
  machine.params.motion: [gyratory, thesis]
