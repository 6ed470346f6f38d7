# Thesis ch. 3: direct shear of ground hemp fibre, calibration normal stresses.
#
#   hempdem run configs/thesis/ch3_shear_fibre.yaml      -> out/thesis/ch3_shear_fibre/
#
# Apparatus and specimen as the thesis (digest ch. 3): rings of 52 mm inner
# diameter and 23 mm height each, bottom and lid friction 1.0, rings
# frictionless; uniform 2 mm balls, 1480 kg/m^3, 30 % porosity by radius
# expansion; linear contacts with the calibrated kn = ks = 5e4 N/m, mu = 1.0.
#
# What we scale, and why: the lab sheared at 0.2 mm/min (48 min per test); we
# shear at 100 mm/s, so a test is ~0.14 s of simulated time (~90k steps). It stays
# quasi-static: the inertial number I = gamma_dot d sqrt(rho / sigma), with
# gamma_dot = v / (10 d) (a shear band ten ball diameters thick), is reported in each
# member's summary.json: 1.8e-3 at 44.3 kPa, less at higher stress. The mu(I)
# rheology (GDR MiDi 2004: mu = mu_s + (mu_2 - mu_s) / (1 + I_0 / I), mu_2 - mu_s = 0.26,
# I_0 = 0.28) puts the rate effect at that I near 0.002 on the friction coefficient; a
# measured check at 44.3 kPa agrees: the mean shear stress over 1-3, 3-5, 5-7 and
# 7-9 mm differs by at most 3.5 % between 50 and 100 mm/s, less than the curve's own
# fluctuation (sd 0.4-1.5 kPa). The yield and peak stresses are means over a 1 mm
# window of the curve for the same reason.
#
# The specimen is generated at the thesis's 30 % porosity in a fixed box, which
# with these soft balls puts it near 1.1 MPa; the servo then unloads it (at up to
# 0.5 m/s) to the target, and it swells to ~45 % porosity, rising ~12 mm into the
# upper ring's collar. Damping: PFC's default local damping 0.7 (the thesis states
# none). The analysis fits Mohr-Coulomb to the yield stress (at 15 % relative
# displacement, as the lab) and to the peak stress (what the thesis's simulations
# took), freely and through the origin.
hempdem: 1
name: ch3_shear_fibre
seed: 3
materials:
  fibre: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}
  ring:  {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.0}
  cap:   {kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}
contacts:
  - {between: [fibre, fibre], model: linear}
  - {between: [fibre, ring], model: linear}
  - {between: [fibre, cap], model: linear}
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
    material: fibre
    ring_material: ring
    cap_material: cap
    radius: 1 mm
    porosity: 0.3
    expand_time: 0.01 s
    settle_time: 5 ms
    normal_stress: 44.3 kPa
    servo_max_velocity: 0.5 m/s # the generated specimen starts near 1 MPa: unload it quickly
    shear_velocity: 100 mm/s
    shear_displacement: 9 mm
    yield_fraction: 0.15
# the machine records shear_stress, shear_force, normal_stress, shear_displacement,
# lid_height, porosity, coordination and stage as histories by itself
output:
  dir: out/thesis/ch3_shear_fibre
  history_every: 0.0005 s
  snapshot_every: 0.05 s
sweep:
  machine.params.normal_stress: [44.3 kPa, 67.8 kPa, 91.3 kPa]
