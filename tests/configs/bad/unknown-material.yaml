# expect: unknown material 'grian': did you mean 'grain'?
# at: 6:30
hempdem: 1
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4, ks: 5e4}
contacts: [{between: [grain, grian], model: linear}]
solver: {duration: 0.01 s}
machine: {plugin: scene}
