# expect: solver.damping.local: must be in [0, 1)
# at: 9:20
hempdem: 1
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4, ks: 5e4}
contacts: [{between: [grain, grain], model: linear}]
solver:
  duration: 0.01 s
  damping: {local: 1.5}
machine: {plugin: scene}
