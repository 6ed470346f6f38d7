# Thesis ch. 5, section 5.4.4 and 5.5.2: the virtual hammermill (after Baker 2009) at
# 1000, 2000, 3000 rpm x 80, 130, 260 g of feed: power of the hammers, kinetic and strain
# energy of the hemp, breakage. Thesis: maximum power (the mean of the six hammers)
# 4.52-6.54 kW at 1000 rpm, 7.03-11.7 kW at 2000 rpm, 22.6-30.1 kW at 3000 rpm; mean
# over the nine cases 13.57 kW (Baker measured 14.25 kW at 3600 rpm); specific kinetic
# energy 0.09-2.14 kWh/t, specific strain energy 1.93-8.68 kWh/t.
#
# Geometry (thesis): drum 560 mm, six hammers (three plates crossing at the axis)
# 175 mm beyond the drum, cylindrical screen of rings and axial wires with 20 mm
# openings, box housing (end plates and box of one-sided planes). Assumptions where
# the thesis is silent: screen 10 mm beyond the hammer tips, wire diameter 2 mm,
# housing 30 mm beyond the screen, a 10 ms linear spin-up, walls of friction 1.0
# without their own stiffness (the contact takes the ball's), the axial width of the
# mill (see scaling), no local damping, and the spin time. Hammers are the thesis's
# thin plates (hammer_thickness: 0).
#
# Damping: the thesis does not say; PFC's default local damping 0.7 is what the
# quasi-static lab machines use, but in the mill it takes 70 % of the unbalanced force
# off every ball the hammers push, so the hammers sink deeper into the balls: at
# 3000 rpm (143 m/s tips) they pass straight through the feed (8 g test: 22 bonds broken,
# nothing passed, specific kinetic energy 0.002 kWh/t), and the power falls with speed.
# Without damping the same test breaks 3369 bonds, passes 71 % and gives 2.2 kWh/t, the
# thesis's upper value. Run with --set solver.damping.local=0.7 to see the other case.
# Even undamped, balls of kn = 5e4 N/m overlap the hammers by up to their radius from
# 1000 rpm on (hammer_overlap_ratio_max = 1: the ball centre reached the plate, where a
# two-sided plate can let it through): the thesis's caution, measured.
#
# Feed: 40 mm segments of the ch. 5 stem (outer diameter 10 mm, wall 4 mm: 21 rings of
# 12 + 6 balls of 2 mm = 378 balls, 2.34 g each), placed as rigid clumps at random in
# the 60 deg gap between the two upper hammers, then released into clusters bonded
# with the calibrated parallel bond (sigma_c = tau_c = 2.2 MPa, kn_bar = ks_bar =
# 2.5e9 Pa/m, lambda = 1); balls kn = ks = 5e4 N/m, mu = 1.0, 1480 kg/m^3.
#
# SCALING (to run the nine cases on 2 cores in about half an hour): the thesis does not
# give the mill's axial width; we take a full mill of 100 mm and simulate a 40 mm slice
# of it (hammer_width: 40 mm) with 0.4 of the feed (32, 52, 104 g instead of 80, 130,
# 260 g: 14, 23, 45 whole segments), so the feed per unit width -- and so the specific
# energies (kWh/t) and the power per kg -- are those of the full mill; multiply the
# powers and energies in J by 2.5 to compare with the thesis's absolute numbers. The
# mill turns for 0.03 s (0.5 revolutions at 1000 rpm, 1.5 at 3000 rpm): enough for the
# first-impact power peak (5-15 ms in) and the kinetic-energy peak the thesis reads,
# not for the whole grinding (the thesis does not give its duration). The time step
# is about 7e-7 s (auto, safety 0.2): 41,000 steps a member. Cost: 1-4 CPU-s per gram
# of feed per 0.01 s (the denser feeds cost more per gram), about 0.5 CPU-h for the
# nine members: measured 1868 CPU-s (31 min of one core; 36 min wall with --jobs 2 on a
# busy 2-core machine). Results: docs/reproduction.md, chapter 5.
#
# Outputs per member (summary.json): power_max / hammer_power_max (total and mean of
# the six), power_mean, specific_kinetic_energy, specific_strain_energy, rotor_work
# and the balance_* terms, broken_bonds, fragments, mass_passed_fraction, the
# passed-piece length histogram (passed_bin*), hammer_overlap_ratio_max. The engine's
# own overlap warning covers every contact (ball-ball included).
hempdem: 1
name: ch5_hammermill
seed: 1
materials:
  core: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}
  steel: {friction: 1.0}
contacts:
  - {between: [core, core], model: linear}
  - {between: [core, steel], model: linear}
bonds:
  stem: {model: parallel_bond, params: {kn: 2.5e9 Pa/m, ks: 2.5e9 Pa/m,
         tensile_strength: 2.2 MPa, shear_strength: 2.2 MPa, radius_multiplier: 1}}
solver:
  timestep: auto
  damping: {local: 0}        # none: a dynamic run (0.7 = PFC default: see above)
  gravity: [0, 0, -9.81 m/s^2]
  duration: 1 s              # a bound: the machine stops at spin_time
machine:
  plugin: hammermill
  params:
    material: core
    bond: stem
    wall_material: steel
    drum_diameter: 560 mm
    hammer_reach: 175 mm
    hammer_width: 40 mm      # a 40 mm slice of an assumed 100 mm mill (scaling above)
    screen_clearance: 10 mm
    opening: 20 mm
    wire_diameter: 2 mm
    segment_length: 40 mm
    outer_diameter: 10 mm
    wall_thickness: 4 mm
    speed: 2000 rpm
    ramp: 0.01 s
    spin_time: 0.03 s
    feed_mass: 52 g          # 0.4 x 130 g
output:
  history_every: 0.0002 s
sweep:
  machine.params.speed: [1000 rpm, 2000 rpm, 3000 rpm]
  machine.params.feed_mass: [32 g, 52 g, 104 g]   # 0.4 x 80, 130, 260 g
