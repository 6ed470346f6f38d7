# A small direct shear test (shear_box) cut at 12 ms, after two stage changes
# (fill -> settle at step 4550, settle -> consolidate at step 9100); it ends
# "failed" (it never reaches the shear stage), the same way in one go as when
# stopped and resumed, which is what tests/test_checkpoint.py compares.
hempdem: 1
name: shear_ck
seed: 4
materials:
  g: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}
  ring: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0}
  cap: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 1}
contacts: [{between: [g, g], model: linear}, {between: [g, ring], model: linear},
           {between: [g, cap], model: linear}]
solver: {damping: {local: 0.7}, gravity: [0, 0, -9.81], duration: 12 ms}
machine: {plugin: shear_box, params: {diameter: 20 mm, ring_height: 6 mm, material: g,
  ring_material: ring, cap_material: cap, radius: 1 mm, porosity: 0.35,
  expand_time: 5 ms, settle_time: 5 ms, normal_stress: 20 kPa, hold_time: 2 ms,
  shear_velocity: 50 mm/s, shear_displacement: 1 mm}}
histories:
  - {name: ek, quantity: energy.kinetic}
output: {history_every: 50, snapshot_every: 2000, checkpoint_every: 3000}
