# A scene with a porosity fill that grows (radius expansion), two stem clumps
# released into bonded clusters at 2 ms (near step 8000), a moving floor and an
# outlet that records 47 pieces over the run: tests/test_checkpoint.py stops it at
# step 1500 and resumes it.
hempdem: 1
name: scene_ck
seed: 3
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}
  core: {density: 300 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}
  steel: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.3}
contacts:
  - {between: [grain, grain], model: linear}
  - {between: ["*", "*"], model: linear}
bonds:
  stem_bond: {model: parallel_bond, params: {kn: 1e9 Pa/m, ks: 1e9 Pa/m, tensile_strength: 1 MPa, shear_strength: 1 MPa}}
solver: {timestep: auto, damping: {local: 0.3}, gravity: [0, 0, -9.81 m/s^2], duration: 0.004 s}
outlets:
  - {name: passed, type: plane, point: [9 mm, 0, 0], normal: [1, 0, 0]}
machine:
  plugin: scene
  params:
    walls:
      - {name: floor, type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], u: [1, 0, 0], size: [30 mm, 30 mm], material: steel, velocity: [0, 0, 0.01]}
    generate:
      - {region: {type: box, lo: [-10 mm, -10 mm, 1 mm], hi: [10 mm, 10 mm, 10 mm]}, porosity: 0.6, radius: 1 mm, material: grain, expand_time: 5 ms, velocity: [0.5, 0, 0]}
    particles:
      - {template: stem, outer_diameter: 6 mm, wall_thickness: 2 mm, length: 8 mm,
         as: clump, bond: stem_bond, release: 0.002 s, material: core, count: 2,
         region: {type: box, lo: [-15 mm, -15 mm, 15 mm], hi: [15 mm, 15 mm, 30 mm]}}
histories:
  - {name: ek, quantity: energy.kinetic}
output: {history_every: 50, snapshot_every: 1000}
