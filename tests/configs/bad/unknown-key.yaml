# expect: unknown key 'frction'; did you mean 'friction'?
# at: 5:51
hempdem: 1
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4, ks: 5e4, frction: 0.5}
contacts: [{between: [grain, grain], model: linear}]
solver: {duration: 0.01 s}
machine: {plugin: scene}
