# expect: expected a stiffness (N/m), got 'kPa'
# at: 5:37
hempdem: 1
materials:
  grain: {density: 1480 kg/m^3, kn: 5 kPa, ks: 5e4 N/m}
contacts: [{between: [grain, grain], model: linear}]
solver: {duration: 0.01 s}
machine: {plugin: scene}
