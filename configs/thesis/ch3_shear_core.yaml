# Thesis ch. 3: direct shear of ground hemp core, calibration normal stresses.
#
#   hempdem run configs/thesis/ch3_shear_core.yaml      -> out/thesis/ch3_shear_core/
#
# Apparatus and specimen as the thesis (digest ch. 3): rings of 52 mm inner
# diameter and 23 mm height each, bottom and lid friction 1.0, rings
# frictionless; uniform 2 mm balls, 1480 kg/m^3, 30 % porosity by radius
# expansion; linear contacts with the calibrated kn = ks = 8e4 N/m, mu = 1.0.
#
# What we scale, and why: the lab sheared at 0.2 mm/min (48 min per test);
# we shear at 50 mm/s so that a test takes ~0.2 s of simulated time. The run
# stays quasi-static: the inertial number I = gamma_dot d sqrt(rho / sigma)
# (gamma_dot = v / 10 d, a shear band of ten ball diameters) is reported in each
# member's summary.json and is below 1e-3 at all three stresses; halving the
# velocity changes the yield stress by less than the member-to-member scatter
# (docs/reproduction.md). Damping: PFC's default local damping 0.7 (the thesis
# states none). The analysis fits Mohr-Coulomb to the yield stress (at 15 %
# relative displacement, as the lab) and to the peak stress (what the thesis's
# simulations took), freely and through the origin.
hempdem: 1
name: ch3_shear_core
seed: 3
materials:
  core: {density: 1480 kg/m^3, kn: 8e4 N/m, ks: 8e4 N/m, friction: 1.0}
  ring:  {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.0}
  cap:   {kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}
contacts:
  - {between: [core, core], model: linear}
  - {between: [core, ring], model: linear}
  - {between: [core, cap], model: linear}
solver:
  timestep: auto
  safety: 0.3
  damping: {local: 0.7}
  gravity: [0, 0, -9.81 m/s^2]
machine:
  plugin: shear_box
  params:
    diameter: 52 mm
    ring_height: 23 mm
    material: core
    ring_material: ring
    cap_material: cap
    radius: 1 mm
    porosity: 0.3
    expand_time: 0.01 s
    settle_time: 0.01 s
    normal_stress: 44.3 kPa
    servo_max_velocity: 0.5 m/s # the generated specimen starts near 1 MPa: unload it quickly
    shear_velocity: 50 mm/s
    shear_displacement: 9 mm
    yield_fraction: 0.15
# the machine records shear_stress, shear_force, normal_stress, shear_displacement,
# lid_height, porosity, coordination and stage as histories by itself
output:
  dir: out/thesis/ch3_shear_core
  history_every: 0.0005 s
  snapshot_every: 0.05 s
sweep:
  machine.params.normal_stress: [44.3 kPa, 67.8 kPa, 91.3 kPa]
