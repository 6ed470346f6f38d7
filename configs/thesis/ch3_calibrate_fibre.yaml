# Thesis ch. 3, automated: calibrate the ball stiffness kn (= ks) of ground fibre so
# that the yield shear stresses at the three lab normal stresses match the lab's
# (43.08, 59.79, 85.51 kPa) in the least-squares sense. The thesis did this by hand
# and chose kn = 5e4 N/m with mu = 1.0.
#
#   hempdem run configs/thesis/ch3_calibrate_fibre.yaml  -> out/thesis/ch3_calibrate_fibre/
#
# Golden section on log(kn) over [2e4, 2e5] N/m to 10 % of kn: about 7 trials of
# 3 members each, ~2.5 h on 2 cores. Expect the search to end at an end of the
# interval with a warning: frictional spheres without rolling resistance reach a
# macroscopic friction coefficient near 0.5 whatever their stiffness (the members
# of ch3_shear_fibre give tau / sigma ~ 0.5 against the lab's 0.9), so no kn makes
# the yield stresses match; docs/reproduction.md discusses why.
hempdem: 1
name: ch3_calibrate_fibre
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
    servo_max_velocity: 0.5 m/s
    shear_velocity: 100 mm/s
    shear_displacement: 9 mm
output:
  dir: out/thesis/ch3_calibrate_fibre
  history_every: 0.0005 s
sweep:
  machine.params.normal_stress: [44.3 kPa, 67.8 kPa, 91.3 kPa]
calibrate:
  parameter: materials.fibre.kn
  also: [materials.fibre.ks]
  interval: [2e4 N/m, 2e5 N/m]
  scale: log
  target: {result: yield_shear_stress, values: [43.08 kPa, 59.79 kPa, 85.51 kPa]}
  tolerance: 0.1
  max_trials: 12
