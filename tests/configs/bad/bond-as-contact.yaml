# expect: expected [material, material]
# at: 6:22
hempdem: 1
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4, ks: 5e4}
contacts: [{between: grain, model: linear}]
solver: {duration: 0.01 s}
machine: {plugin: scene}
