# expect: missing required key 'machine'
# at: 3:1
hempdem: 1
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4, ks: 5e4}
solver: {duration: 0.01 s}
