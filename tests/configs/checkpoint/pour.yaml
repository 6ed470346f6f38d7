# 3000 damped balls falling onto a floor: with a wide skin, enough
# neighbour-list entries for several pair chunks, so forces go through the
# cross-chunk slots and the per-ball sums over chunks. tests/test_checkpoint.py
# stops it at step 700 and resumes it.
hempdem: 1
name: pour_ck
seed: 5
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}
contacts: [{between: [grain, grain], model: linear}]
solver: {timestep: 5e-6 s, skin: 0.6 mm, damping: {local: 0.3}, gravity: [0, 0, -9.81 m/s^2],
         duration: 7.5 ms}
machine:
  plugin: scene
  params:
    walls: [{name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: grain}]
    generate:
      - {region: {type: box, lo: [0, 0, 0], hi: [24 mm, 24 mm, 24 mm]}, count: 3000,
         radius: 0.6 mm, material: grain, velocity: [0, 0, -0.5]}
histories:
  - {name: ek, quantity: energy.kinetic}
  - {name: damping, quantity: energy.damping}
output: {history_every: 25}
