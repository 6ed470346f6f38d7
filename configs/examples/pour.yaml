# Pour 2000 balls into a box and let them settle under gravity.
# hempdem run configs/examples/pour.yaml  ->  out/pour/summary.json, results.h5
hempdem: 1
name: pour
seed: 1
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}
  steel: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.3}
contacts:
  - {between: [grain, grain], model: linear}
  - {between: [grain, steel], model: linear}
solver:
  timestep: auto
  safety: 0.3
  damping: {local: 0.3}
  gravity: [0, 0, -9.81 m/s^2]
  duration: 0.3 s
machine:
  plugin: scene
  params:
    walls:
      - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
      - {name: box, type: plane, point: [-20 mm, 0, 0], normal: [1, 0, 0], material: steel}
      - {name: box, type: plane, point: [20 mm, 0, 0], normal: [-1, 0, 0], material: steel}
      - {name: box, type: plane, point: [0, -20 mm, 0], normal: [0, 1, 0], material: steel}
      - {name: box, type: plane, point: [0, 20 mm, 0], normal: [0, -1, 0], material: steel}
    generate:
      - region: {type: box, lo: [-20 mm, -20 mm, 0], hi: [20 mm, 20 mm, 80 mm]}
        count: 2000
        radius: 1.2 mm
        radius_max: 1.5 mm
        material: grain
histories:
  - {name: ek, quantity: energy.kinetic}
  - {name: contacts, quantity: contacts.count}
  - {name: floor_force, quantity: wall.force, wall: floor, component: z}
  - {name: ball0, quantity: ball.position, id: 0}
output:
  dir: out/pour
  history_every: 0.005 s
  snapshot_every: 0.1 s
