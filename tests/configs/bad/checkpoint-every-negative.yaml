# expect: output.checkpoint_every: a step count must be an integer >= 1
# at: 8:28
hempdem: 1
materials: {a: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m}}
contacts: [{between: [a, a], model: linear}]
solver: {duration: 1 s}
machine: {plugin: scene, params: {balls: [{position: [0, 0, 0], radius: 1 mm, material: a}]}}
output: {checkpoint_every: -5}
