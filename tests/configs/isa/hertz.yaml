# A dense Hertz-Mindlin bed in a cylinder on a floor, with rolling resistance (epsd):
# tests/test_isa.py runs it on the baseline and on the dispatched instruction-set path
# and requires the same bits.
hempdem: 1
name: isa_hertz
seed: 7
materials:
  grain: {density: 1480 kg/m^3, youngs_modulus: 5 MPa, poisson_ratio: 0.3, restitution: 0.5,
          friction: 0.5}
  steel: {youngs_modulus: 200 GPa, poisson_ratio: 0.3, restitution: 0.7, friction: 0.3}
contacts:
  - {between: [grain, grain], model: hertz_mindlin, params: {rolling: epsd, rolling_friction: 0.1}}
  - {between: [grain, steel], model: hertz_mindlin}
solver: {timestep: 1e-5 s, damping: {local: 0.1}, gravity: [0, 0, -9.81 m/s^2],
         duration: 6 ms}
machine:
  plugin: scene
  params:
    walls:
      - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
      - {name: side, type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 12 mm,
         height: 40 mm, material: steel}
    generate:
      - {region: {type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 12 mm,
                  height: 30 mm},
         porosity: 0.6, radius: 0.9 mm, radius_max: 1.1 mm, material: grain,
         expand_time: 3 ms, velocity: [0.2, 0, -0.3]}
histories:
  - {name: ek, quantity: energy.kinetic}
  - {name: strain, quantity: energy.strain}
  - {name: dissipation, quantity: energy.contact_dissipation}
  - {name: contacts, quantity: contacts.count}
  - {name: side_force, quantity: wall.force, wall: side}
  - {name: ball3, quantity: ball.angular_velocity, id: 3}
output: {history_every: 20, snapshot_every: 200}
