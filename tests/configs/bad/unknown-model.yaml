# expect: did you mean 'linear'?
# at: 6:45
hempdem: 1
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4, ks: 5e4}
contacts: [{between: [grain, grain], model: lineer}]
solver: {duration: 0.01 s}
machine: {plugin: scene}
