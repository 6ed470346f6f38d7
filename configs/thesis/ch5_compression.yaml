# Thesis ch. 5, Fig. 5.3 and the sigma_c table: compression of a hemp stem between
# a flat base and a rod pressed down across its middle; calibration sweep of the
# parallel-bond strength sigma_c = tau_c = 2.0, 2.2, 2.5, 3.0, 4.0 MPa.
#
# Stem: outer diameter 10 mm, wall 4 mm, length 25 mm: balls of diameter t/2 = 2 mm in
# two radial layers, 13 rings of 12 + 6 = 234 balls, lying along x on the base.
# Balls kn = ks = 5e4 N/m, mu = 1.0; parallel bonds kn_bar = ks_bar = 2.5e9 Pa/m,
# lambda = 1, tau_c = sigma_c. Lab (Khan et al. 2010): mean maximum force 93.67 N.
# Thesis, simulated first peak (N): 84.65, 93.16, 107.59, 129.35, 352.47; 2.2 MPa chosen.
#
# The sweep moves sigma_c and tau_c together: the two paths in one key vary together.
#
# Assumptions (the thesis does not give them): rod radius 5 mm; rigid walls (a wall
# material without kn/ks: the contact takes the ball's stiffness) with friction 1.0,
# as the ch. 3 platens; loading rate 0.02 m/s (quasi_static_ratio ~ 1e-4; 0.1 m/s
# changes the first peak by about 1 %). The first peak: the largest force before the
# force, after at least one bond broke, falls to (1 - drop_fraction) of it. This file
# uses drop_fraction 0.1 instead of the machine's 0.2 because at 2.2 MPa the first
# failure drops the force by only about 11 % before the crushed stem stiffens again.
# With kn = 5e4 N/m and forces near 100 N the rod overlaps the top balls by about a
# third of their radius (the summary's overlap warning says how far): the thesis's
# soft ball stiffness, kept as it is.
#
# hempdem gives first peaks of 117.1 N (2.0 MPa, at 3.1 mm of travel), 123.9 N
# (2.2 MPa, 3.3 mm), 287.1 N (2.5 MPa, 5.5 mm, with the rod 90 % of a radius into
# the top balls) and no confirmed peak by 6 mm at 3.0 and 4.0 MPa (largest forces
# 382 N and 437 N, overlaps near 100 %): first failures 33-38 % above the thesis's
# values at 2.0-2.2 MPa and a much steeper rise beyond. About 2 min for the sweep.
hempdem: 1
name: ch5_compression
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
  damping: {local: 0.7}      # PFC's default; the thesis does not state a value
  gravity: [0, 0, -9.81 m/s^2]
  duration: 1 s              # a bound: the machine stops first
machine:
  plugin: compression_platen
  params:
    outer_diameter: 10 mm
    wall_thickness: 4 mm
    length: 25 mm
    material: core
    bond: stem
    indenter: rod
    rod_radius: 5 mm
    velocity: 0.02 m/s
    max_displacement: 6 mm
    drop_fraction: 0.1
    base_material: steel
output:
  history_every: 200
sweep:
  bonds.stem.params.tensile_strength, bonds.stem.params.shear_strength: [2.0 MPa, 2.2 MPa, 2.5 MPa, 3.0 MPa, 4.0 MPa]
