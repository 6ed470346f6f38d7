# A dense linear-spring bed growing in a box of walls (a floor, four side planes),
# with dashpots and rolling resistance (cdt): tests/test_isa.py runs it on the baseline
# and on the dispatched instruction-set path and requires the same bits.
hempdem: 1
name: isa_linear
seed: 3
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}
  steel: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.3}
contacts:
  - {between: [grain, grain], model: linear,
     params: {damping_normal: 0.2, damping_shear: 0.1, rolling: cdt, rolling_friction: 0.05}}
  - {between: [grain, steel], model: linear}
solver: {timestep: auto, safety: 0.3, damping: {local: 0.3}, gravity: [0, 0, -9.81 m/s^2],
         duration: 3 ms}
machine:
  plugin: scene
  params:
    walls:
      - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
      - {name: box, type: plane, point: [-10 mm, 0, 0], normal: [1, 0, 0], material: steel}
      - {name: box, type: plane, point: [10 mm, 0, 0], normal: [-1, 0, 0], material: steel}
      - {name: box, type: plane, point: [0, -10 mm, 0], normal: [0, 1, 0], material: steel}
      - {name: box, type: plane, point: [0, 10 mm, 0], normal: [0, -1, 0], material: steel}
    generate:
      - {region: {type: box, lo: [-10 mm, -10 mm, 0], hi: [10 mm, 10 mm, 30 mm]}, porosity: 0.55,
         radius: 0.9 mm, radius_max: 1.1 mm, material: grain, expand_time: 1.5 ms,
         velocity: [0, 0.2, -0.5]}
histories:
  - {name: ek, quantity: energy.kinetic}
  - {name: damping, quantity: energy.damping}
  - {name: dissipation, quantity: energy.contact_dissipation}
  - {name: contacts, quantity: contacts.count}
  - {name: floor_force, quantity: wall.force, wall: floor}
  - {name: ball0, quantity: ball.position, id: 0}
output: {history_every: 25, snapshot_every: 250}
