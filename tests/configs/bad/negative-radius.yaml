# expect: must be > 0
# at: 11:56
hempdem: 1
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4, ks: 5e4}
solver: {duration: 0.01 s, timestep: 1e-6 s}
machine:
  plugin: scene
  params:
    balls:
      - {position: [0, 0, 0], material: grain, radius: -1 mm}
