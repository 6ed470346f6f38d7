# A bonded fibre of 11 balls pulled apart (tensile_tester): the first bond
# breaks near step 17300 (t = 6.9e-5 s). tests/test_checkpoint.py stops and
# resumes it and compares with the run done in one go.
hempdem: 1
name: tensile_ck
materials:
  fibre: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}
contacts:
  - {between: [fibre, fibre], model: linear}
bonds:
  fibre: {model: parallel_bond, params: {kn: 1e14 Pa/m, ks: 1e14 Pa/m,
          tensile_strength: 343 MPa, shear_strength: 343 MPa, radius_multiplier: 1}}
solver: {timestep: auto, damping: {local: 0.7}, gravity: [0, 0, 0], duration: 1 s}
machine:
  plugin: tensile_tester
  params: {length: 3 mm, diameter: 0.30 mm, material: fibre, bond: fibre,
           pull_velocity: 0.5 m/s, target_stress: 343 MPa}
histories:
  - {name: ek, quantity: energy.kinetic}
  - {name: x5, quantity: ball.position, id: 5}
output: {history_every: 20, snapshot_every: 500, checkpoint_every: 3000}
