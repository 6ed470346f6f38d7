# expect: no wall named 'lid'
# at: 11:51
hempdem: 1
materials:
  steel: {kn: 5e4, ks: 5e4}
solver: {duration: 0.01 s, timestep: 1e-6 s}
machine:
  plugin: scene
  params: {walls: [{name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}]}
histories:
  - {name: lid_force, quantity: wall.force, wall: lid}
