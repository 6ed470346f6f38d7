# expect: material 'grain' has no density
# at: 10:20
hempdem: 1
materials:
  grain: {kn: 5e4, ks: 5e4}
contacts: [{between: [grain, grain], model: linear}]
solver: {duration: 0.01 s}
machine:
  plugin: scene
  params: {balls: [{position: [0, 0, 0], radius: 1 mm, material: grain}]}
